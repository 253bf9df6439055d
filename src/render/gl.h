// OpenGL 3.3 core entry points (Mesa/glvnd export them; GL_GLEXT_PROTOTYPES is set by the build).
#pragma once
#include <GL/gl.h>
#include <GL/glext.h>

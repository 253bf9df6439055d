#version 330 core
// The contact shadow's map: the sheet seen from straight above (u_map: world x, y to the map), each
// fragment's height above the ground as a share of u_reach.
layout(location = 0) in vec3 a_position;
uniform mat4 u_map;
uniform float u_ground;
uniform float u_reach;
out float v_height;
void main() {
  v_height = (a_position.z - u_ground) / u_reach;
  gl_Position = u_map * vec4(a_position.xy, 0.0, 1.0);
}

// The render layer: RAII OpenGL objects and renderers that take core output as plain arrays.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "render/gl.h"

namespace paperfold::render {

// Owns one GL object; move-only.
template <void (*Delete)(GLuint)>
class Handle {
 public:
  Handle() = default;
  explicit Handle(GLuint id) : id_(id) {}
  Handle(Handle&& o) noexcept : id_(o.id_) { o.id_ = 0; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) { reset(); id_ = o.id_; o.id_ = 0; }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }
  GLuint get() const { return id_; }
  void reset() { if (id_) Delete(id_); id_ = 0; }

 private:
  GLuint id_ = 0;
};
void delete_buffer(GLuint id);
void delete_vertex_array(GLuint id);
void delete_program(GLuint id);
void delete_texture(GLuint id);
using Buffer = Handle<delete_buffer>;
using VertexArray = Handle<delete_vertex_array>;
using Program = Handle<delete_program>;
using Texture = Handle<delete_texture>;

// An RGBA8 2D texture (rows bottom first), mipmapped, repeating.
Texture make_texture(int width, int height, const unsigned char* rgba);

// Compiles and links; on failure `error` holds the compiler/linker log naming the stage.
Program build_program(const std::string& vert, const std::string& geom, const std::string& frag, std::string& error);

using Mat4 = std::array<float, 16>;  // column-major

// Interleaved float vertex stream with `layout` = component counts per attribute.
class VertexStream {
 public:
  void init(std::vector<int> layout);
  void upload(const std::vector<float>& data);  // reuses the buffer when the size fits
  void draw(GLenum mode) const;
  int count() const { return count_; }

 private:
  VertexArray vao_;
  Buffer vbo_;
  std::vector<int> layout_;
  int stride_ = 0, count_ = 0;
  size_t capacity_ = 0;
};

// Thick line segments for the line program: upload pairs of (x y z r g b a) vertices, one pair per
// segment; each becomes two triangles expanded to screen width in the vertex shader.
class LineStream {
 public:
  void init();
  void upload(const std::vector<float>& segments);
  void draw() const { stream_.draw(GL_TRIANGLES); }
  int segments() const { return stream_.count() / 6; }

 private:
  VertexStream stream_;
  std::vector<float> expanded_;
};

struct Shaders {
  Program sheet, line, point;
  Program paper, ground, shadow, blur;  // the presentation render's
};
// Builds the three programs from the embedded shader files; empty string on success.
std::string load_shaders(Shaders& s);

struct ViewParams {
  Mat4 view_proj;
  std::array<float, 3> eye;
  int width, height;     // viewport in pixels
  bool flat = false;     // 2D pattern view
};

// Offscreen colour+depth framebuffer for screenshots at any resolution; with `samples` > 1 it is
// multisampled and read_rgba() resolves it first.
class OffscreenTarget {
 public:
  bool create(int width, int height, int samples = 1);  // false if the framebuffer is incomplete
  void bind() const;
  std::vector<unsigned char> read_rgba() const;  // top row first
  ~OffscreenTarget();
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  GLuint fbo_ = 0, color_ = 0, depth_ = 0;
  GLuint resolve_fbo_ = 0, resolve_color_ = 0;  // multisampled: the single-sample copy that is read
  int w_ = 0, h_ = 0, samples_ = 1;
};

// A colour texture to render into (one channel is enough for a shadow; RGBA8 for simplicity),
// sampled linearly and clamped to its edge.
class TextureTarget {
 public:
  bool create(int width, int height);  // keeps the texture when the size is unchanged
  void bind() const;                   // and sets the viewport to the whole texture
  GLuint texture() const { return tex_; }
  ~TextureTarget();
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  GLuint fbo_ = 0, tex_ = 0;
  int w_ = 0, h_ = 0;
};

// One triangle that covers the viewport (a full-screen pass): the vertex shader makes its corners
// from gl_VertexID, so the vertex array it binds is empty (the core profile needs one bound).
class FullscreenPass {
 public:
  void draw();
 private:
  VertexArray vao_;
};

// Reads the bound framebuffer's pixels (top row first) at the given rectangle.
std::vector<unsigned char> read_pixels(int x, int y, int w, int h);

}  // namespace paperfold::render

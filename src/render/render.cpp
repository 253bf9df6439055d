#include "render/render.h"

#include <algorithm>
#include <string_view>

namespace paperfold::shaders {
std::string_view find(std::string_view name);
}

namespace paperfold::render {

void delete_buffer(GLuint id) { glDeleteBuffers(1, &id); }
void delete_vertex_array(GLuint id) { glDeleteVertexArrays(1, &id); }
void delete_program(GLuint id) { glDeleteProgram(id); }
void delete_texture(GLuint id) { glDeleteTextures(1, &id); }

Texture make_texture(int width, int height, const unsigned char* rgba) {
  GLuint id = 0;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, 0);
  return Texture(id);
}

namespace {
GLuint compile(GLenum type, const std::string& src, const char* stage, std::string& error) {
  GLuint s = glCreateShader(type);
  const char* p = src.c_str();
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    error = std::string(stage) + " shader failed to compile: " + log;
    glDeleteShader(s);
    return 0;
  }
  return s;
}
}  // namespace

Program build_program(const std::string& vert, const std::string& geom, const std::string& frag, std::string& error) {
  GLuint vs = compile(GL_VERTEX_SHADER, vert, "vertex", error);
  GLuint gs = geom.empty() ? 0 : compile(GL_GEOMETRY_SHADER, geom, "geometry", error);
  GLuint fs = compile(GL_FRAGMENT_SHADER, frag, "fragment", error);
  if (!vs || !fs || (!geom.empty() && !gs)) return Program();
  GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  if (gs) glAttachShader(p, gs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDeleteShader(vs);
  if (gs) glDeleteShader(gs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    error = std::string("shader program failed to link: ") + log;
    glDeleteProgram(p);
    return Program();
  }
  return Program(p);
}

std::string load_shaders(Shaders& s) {
  auto src = [](const char* name) { return std::string(shaders::find(name)); };
  std::string err;
  s.sheet = build_program(src("sheet.vert"), "", src("sheet.frag"), err);
  if (!err.empty()) return "sheet: " + err;
  s.line = build_program(src("line.vert"), "", src("line.frag"), err);
  if (!err.empty()) return "line: " + err;
  s.point = build_program(src("point.vert"), "", src("point.frag"), err);
  if (!err.empty()) return "point: " + err;
  s.paper = build_program(src("paper.vert"), "", src("paper.frag"), err);
  if (!err.empty()) return "paper: " + err;
  s.ground = build_program(src("ground.vert"), "", src("ground.frag"), err);
  if (!err.empty()) return "ground: " + err;
  s.shadow = build_program(src("shadow.vert"), "", src("shadow.frag"), err);
  if (!err.empty()) return "shadow: " + err;
  s.blur = build_program(src("fullscreen.vert"), "", src("blur.frag"), err);
  if (!err.empty()) return "blur: " + err;
  return {};
}

void VertexStream::init(std::vector<int> layout) {
  layout_ = std::move(layout);
  stride_ = 0;
  for (int c : layout_) stride_ += c;
  GLuint vao = 0, vbo = 0;
  glGenVertexArrays(1, &vao);
  glGenBuffers(1, &vbo);
  vao_ = VertexArray(vao);
  vbo_ = Buffer(vbo);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  int offset = 0;
  for (size_t a = 0; a < layout_.size(); ++a) {
    glEnableVertexAttribArray(GLuint(a));
    glVertexAttribPointer(GLuint(a), layout_[a], GL_FLOAT, GL_FALSE, stride_ * sizeof(float),
                          reinterpret_cast<void*>(offset * sizeof(float)));
    offset += layout_[a];
  }
  glBindVertexArray(0);
}

void VertexStream::upload(const std::vector<float>& data) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.get());
  const size_t bytes = data.size() * sizeof(float);
  if (bytes > capacity_) {
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(bytes), data.data(), GL_DYNAMIC_DRAW);
    capacity_ = bytes;
  } else if (bytes) {
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(bytes), data.data());
  }
  count_ = stride_ ? int(data.size() / stride_) : 0;
}

void VertexStream::draw(GLenum mode) const {
  if (!count_) return;
  glBindVertexArray(vao_.get());
  glDrawArrays(mode, 0, count_);
  glBindVertexArray(0);
}

void LineStream::init() { stream_.init({3, 3, 4, 2}); }

void LineStream::upload(const std::vector<float>& seg) {
  // Corners (end, side) of the two triangles: (p,+) (p,-) (q,+), (q,+) (p,-) (q,-).
  static constexpr float kCorners[6][2] = {{0, 1}, {0, -1}, {1, 1}, {1, 1}, {0, -1}, {1, -1}};
  const size_t n = seg.size() / 14;
  expanded_.resize(n * 6 * 12);
  float* out = expanded_.data();
  for (size_t i = 0; i < n; ++i) {
    const float* p = &seg[i * 14];
    const float* q = p + 7;
    for (const auto& c : kCorners) {
      out = std::copy(p, p + 3, out);
      out = std::copy(q, q + 3, out);
      out = std::copy(p + 3, p + 7, out);
      *out++ = c[0];
      *out++ = c[1];
    }
  }
  stream_.upload(expanded_);
}

bool OffscreenTarget::create(int w, int h, int samples) {
  w_ = w;
  h_ = h;
  samples_ = std::max(1, samples);
  auto storage = [&](GLenum format) {
    if (samples_ > 1) glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, format, w, h);
    else glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
  };
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glGenRenderbuffers(1, &color_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  storage(GL_RGBA8);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  storage(GL_DEPTH_COMPONENT24);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  if (ok && samples_ > 1) {
    glGenFramebuffers(1, &resolve_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
    glGenRenderbuffers(1, &resolve_color_);
    glBindRenderbuffer(GL_RENDERBUFFER, resolve_color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_color_);
    ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return ok;
}

void OffscreenTarget::bind() const { glBindFramebuffer(GL_FRAMEBUFFER, fbo_); }

std::vector<unsigned char> read_pixels(int x, int y, int w, int h) {
  std::vector<unsigned char> px(size_t(w) * h * 4), flipped(px.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, y, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  for (int r = 0; r < h; ++r)
    std::copy_n(px.begin() + size_t(h - 1 - r) * w * 4, size_t(w) * 4, flipped.begin() + size_t(r) * w * 4);
  return flipped;
}

std::vector<unsigned char> OffscreenTarget::read_rgba() const {
  if (samples_ > 1) {  // resolve: the samples of each pixel averaged into the single-sample copy
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    glBlitFramebuffer(0, 0, w_, h_, 0, 0, w_, h_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  } else {
    bind();
  }
  auto px = read_pixels(0, 0, w_, h_);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return px;
}

OffscreenTarget::~OffscreenTarget() {
  if (resolve_color_) glDeleteRenderbuffers(1, &resolve_color_);
  if (resolve_fbo_) glDeleteFramebuffers(1, &resolve_fbo_);
  if (depth_) glDeleteRenderbuffers(1, &depth_);
  if (color_) glDeleteRenderbuffers(1, &color_);
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
}

bool TextureTarget::create(int w, int h) {
  if (tex_ && w == w_ && h == h_) return true;
  if (tex_) glDeleteTextures(1, &tex_);
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  w_ = w;
  h_ = h;
  glGenTextures(1, &tex_);
  glBindTexture(GL_TEXTURE_2D, tex_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex_, 0);
  const bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return ok;
}

void TextureTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, w_, h_);
}

TextureTarget::~TextureTarget() {
  if (tex_) glDeleteTextures(1, &tex_);
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
}

void FullscreenPass::draw() {
  if (!vao_.get()) {
    GLuint vao = 0;
    glGenVertexArrays(1, &vao);
    vao_ = VertexArray(vao);
  }
  glBindVertexArray(vao_.get());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
}

}  // namespace paperfold::render

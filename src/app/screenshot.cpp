// Screenshots: the window at 1x from the back buffer, or views at 1x/2x/4x through an offscreen
// framebuffer.
#include "app/studio.h"

#include <stb_image_write.h>
#include <cstdio>
#include <filesystem>

namespace paperfold::app {

using glm::mat4;
using glm::vec2;
using glm::vec3;
using glm::vec4;

std::string save_png(const std::string& path, int w, int h, const std::vector<unsigned char>& rgba) {
  // stb's writer tries five row filters and compresses hard by default: a 4x picture (20 Mpx) took
  // 2.4 s. The "up" filter alone at level 4 takes 1.3 s for files 1 % larger.
  stbi_write_png_compression_level = 4;
  stbi_write_force_png_filter = 2;
  if (!stbi_write_png(path.c_str(), w, h, 4, rgba.data(), w * 4)) return "cannot write " + path;
  return {};
}

// Whole window (at 1x, from the back buffer) or one view at `scale` through an offscreen framebuffer.
std::string screenshot(App& a, const std::string& path, int target, int scale) {
  if (a.presentation.enabled && target != 1) {
    // The presentation picture, without the panel: "whole window" is both views side by side, "sheet
    // view" the sheet alone, each at its size on screen.
    const bool both = target == 0;
    const int w = int((both ? a.rect2.w + a.rect3.w : a.rect3.w) * scale), h = int(a.rect3.h * scale);
    const bool kept = a.presentation.both_views;
    a.presentation.both_views = both;
    std::string err;
    const std::vector<unsigned char> px = render_presentation(a, w, h, float(scale), false, err);
    a.presentation.both_views = kept;
    return err.empty() ? save_png(path, w, h, px) : err;
  }
  if (target == 0 && scale == 1) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    return save_png(path, a.width, a.height, render::read_pixels(0, 0, a.width, a.height));
  }
  render::OffscreenTarget fb;
  // At 2x and 4x "window" is both views side by side (the panel is not drawn at other scales).
  const Rect both{a.rect2.x, 0, a.rect2.w + a.rect3.w, float(a.height)};
  const Rect r = target == 1 ? a.rect2 : target == 2 ? a.rect3 : both;
  const int w = int(r.w * scale), h = int(r.h * scale);
  if (!fb.create(w, h)) return "could not create a " + std::to_string(w) + "x" + std::to_string(h) + " framebuffer";
  fb.bind();
  glClearColor(0.2f, 0.2f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (target == 1) draw_view(a, true, view_proj2(a, r.w / r.h), vec3(a.cam2.center, 5.0f), 0, 0, w, h, float(scale));
  else if (target == 2) draw_view(a, false, view_proj3(a, r.w / r.h), eye3(a), 0, 0, w, h, float(scale));
  else {
    const Rect r2 = a.rect2, r3 = a.rect3;
    const int x2 = int((r2.x - both.x) * scale), x3 = int((r3.x - both.x) * scale);
    draw_view(a, true, view_proj2(a, r2.w / r2.h), vec3(a.cam2.center, 5.0f), x2, 0, x3 - x2, h, float(scale));
    draw_view(a, false, view_proj3(a, r3.w / r3.h), eye3(a), x3, 0, w - x3, h, float(scale));
  }
  auto px = fb.read_rgba();
  return save_png(path, w, h, px);
}

std::string next_shot_path(const std::string& dir, int& counter) {
  for (;;) {
    char name[64];
    std::snprintf(name, sizeof name, "paperfold-%03d.png", ++counter);
    const std::string path = (std::filesystem::path(dir) / name).string();
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return path;
  }
}

void take_screenshot(App& a) {
  const std::string path = next_shot_path(a.shot_dir, a.shot_counter);
  std::string err = screenshot(a, path, a.shot_target, a.shot_scale);
  a.last_shot = err.empty() ? "saved " + shown_path(path) : err;
  set_status(a, err.empty() ? "screenshot saved to " + shown_path(path) : err, !err.empty());
}

}  // namespace paperfold::app

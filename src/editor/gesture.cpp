#include "editor/gesture.h"

#include <cmath>

namespace paperfold::editor {

Message drag_refusal(const Scene& scene, bool crease_pattern) {
  if (!scene.cuts.empty() && !crease_pattern)
    return {Message::Severity::Error, "cuts_unsupported",
            "a sheet with cuts and no creases is not dragged yet: its lips would not follow the outline", -1};
  if (!scene.pieces.empty() && crease_pattern)
    return {Message::Severity::Error, "pieces_unsupported",
            "a crease pattern of several pieces is not dragged yet: the crease drag moves one sheet", -1};
  return {};
}

DragGesture DragGesture::press_sheet(const Scene& scene, const SubdivisionTree* tree, std::vector<int> grabbed, int hit,
                                     std::set<int> pinned, DragMode mode, const Ray& ray, const Vec3& plane_normal,
                                     const CreaseState* crease_state) {
  DragGesture g;
  g.view_ = View::Sheet;
  g.mode_ = mode;
  g.start_ = g.scene_ = scene;
  g.grabbed_ = std::move(grabbed);
  for (size_t i = 0; i < scene.pattern.size(); ++i) g.index_.push_back(int(i));
  const int n = int(scene.contour.size());
  if (mode == DragMode::Paper) {
    g.crease_ = CreaseDrag::make(scene, crease_state, g.grabbed_, pinned);
    if (!g.crease_) g.paper_ = std::make_shared<PaperDrag>(scene, tree, g.grabbed_, pinned);
  }
  const std::vector<Vec3>& at = g.start_positions();
  g.plane_point_ = hit >= 0 && hit < n ? at[hit] : Vec3::Zero();
  g.plane_normal_ = plane_normal.norm() > 0 ? plane_normal.normalized() : Vec3::UnitZ();
  const double den = ray.direction.dot(g.plane_normal_);
  g.start_hit_ = std::abs(den) > 1e-12
                     ? Vec3(ray.origin + ray.direction * ((g.plane_point_ - ray.origin).dot(g.plane_normal_) / den))
                     : g.plane_point_;
  if (mode != DragMode::Paper) g.chain_ = std::make_shared<ContourDrag>(scene, g.grabbed_, mode, pinned);
  return g;
}

DragGesture DragGesture::press_pattern(const Scene& scene, std::vector<int> grabbed, const Vec2& at) {
  DragGesture g;
  g.view_ = View::Pattern;
  g.start_ = g.scene_ = scene;
  g.grabbed_ = std::move(grabbed);
  for (size_t i = 0; i < scene.pattern.size(); ++i) g.index_.push_back(int(i));
  g.start_at_ = at;
  return g;
}

DragGesture DragGesture::press_anchor_sheet(const Scene& scene, int k, const Ray& ray, const Vec3& plane_normal) {
  DragGesture g = press_sheet(scene, nullptr, {}, -1, {}, DragMode::Free, ray, plane_normal);
  g.chain_.reset();
  g.anchor_ = k;
  g.plane_point_ = scene.anchors.at(k).position;
  const double den = ray.direction.dot(g.plane_normal_);
  g.start_hit_ = std::abs(den) > 1e-12
                     ? Vec3(ray.origin + ray.direction * ((g.plane_point_ - ray.origin).dot(g.plane_normal_) / den))
                     : g.plane_point_;
  return g;
}

DragGesture DragGesture::press_anchor_pattern(const Scene& scene, int k, const Vec2& at) {
  DragGesture g = press_pattern(scene, {}, at);
  g.anchor_ = k;
  scene.anchors.at(k);  // throws on a bad index, as press_anchor_sheet does
  return g;
}

bool DragGesture::move(const Ray& ray, int axis) {
  const double den = ray.direction.dot(plane_normal_);
  if (std::abs(den) < 1e-6) return false;  // the ray runs along the drag plane
  const Vec3 hit = ray.origin + ray.direction * ((plane_point_ - ray.origin).dot(plane_normal_) / den);
  Vec3 off = hit - start_hit_;
  if (axis >= 0 && axis < 3) off = Vec3::Unit(axis) * off[axis];
  return move_by(off);
}

bool DragGesture::move_by(const Vec3& offset) {
  if (view_ != View::Sheet || !offset.allFinite()) return false;
  offset_ = offset;
  if (anchor_ >= 0) {
    const Vec3 x = start_.anchors[anchor_].position + offset;
    if (x == scene_.anchors[anchor_].position) return false;
    scene_.anchors[anchor_].position = x;
    return true;
  }
  Scene next;
  if (paper_ || crease_) {
    PaperFrame f = crease_ ? crease_->solve(offset) : paper_->solve(offset);
    next = std::move(f.scene);
    index_ = std::move(f.index_of_start);
    inserted_after_ = std::move(f.inserted_after);
    reach_error_ = f.reach_error;
    limited_ = f.limited;
  } else {
    next = chain_->moved(offset);
  }
  // (A crease drag also moves the anchors: its frames always count.)
  if (!crease_ && next.pattern == scene_.pattern && next.contour == scene_.contour) return false;
  scene_ = std::move(next);
  return true;
}

bool DragGesture::settle(int frames) {
  bool changed = false;
  for (int k = 0; k < frames && (paper_ || crease_) && limited_; ++k) changed |= move_by(offset_);
  return changed;
}

bool DragGesture::move_to(const Vec2& at) {
  if (view_ != View::Pattern || !at.allFinite()) return false;
  if (anchor_ >= 0) {
    const Vec2 p = start_.anchors[anchor_].pattern + (at - start_at_);
    if (p == scene_.anchors[anchor_].pattern) return false;
    scene_.anchors[anchor_].pattern = p;
    return true;
  }
  Scene next = move_pattern(start_, grabbed_, at - start_at_);
  if (next.pattern == scene_.pattern) return false;
  scene_ = std::move(next);
  return true;
}

}  // namespace paperfold::editor

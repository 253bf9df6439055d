// The paper drag: every frame of a drag leaves a contour that is the border of a simple isometric sheet.
//
// The sheet is the fold result at press time. Its straight folds that run from border to border are
// hinges: they never cross, so they cut the pattern into planar pieces whose adjacency is a tree, and
// turning any hinge (the part beyond it rotated about its 3D line) is exactly isometric. A drag is
// inverse kinematics over those hinge angles: the grabbed points go to their targets, pinned points stay,
// and the rest moves as little as it can (least squares, Levenberg–Marquardt, warm-started from the
// previous frame). Where the grabbed piece itself must bend, the drag adds new creases across it (a
// family of straight lines of the sheet, chosen from the drag's first direction); a rigid move of the
// whole sheet is the last resort when nothing is pinned. The points where turned hinges meet the border
// join the contour (pattern and 3D), between their neighbours. The scene's prescribed creases are
// hinges like its straight folds, and its anchors and its holes' points turn with the piece that
// holds them.
#pragma once
#include <set>
#include <vector>

#include "core/sheet/scene.h"
#include "core/method/subdivision.h"

namespace paperfold::editor {

struct PaperDragOptions {
  double reach_weight = 300;    // grabbed points against their targets (the rest's motion has weight 1)
  double damping = 0.5;        // hinge angle change from the previous frame, radians
  int max_iterations = 40;      // Levenberg–Marquardt iterations per start
  int new_creases = 12;         // lines of the grabbed piece offered as new creases
  int max_active_hinges = 32;   // hinges turned by the solver: the grabbed points' chains, nearest first, then spread
  int max_motion_points = 64;   // start points (evenly spaced) whose motion the solver weighs
  double straight_tolerance = 1e-3;  // a new crease must keep its length in 3D within this share
  bool kicks = true;            // kicked starts when a flat hinge chain cannot turn toward the target
  double max_frame_move = 4;    // no point moves more than this times the hand's move in one frame (0: off)
};

// One frame of a drag: the scene (with any inserted points) and what it cost.
struct PaperFrame {
  Scene scene;
  std::vector<int> index_of_start;  // start point i is point index_of_start[i] of `scene`
  std::vector<int> inserted_after;  // per inserted point: the start index of the edge it splits
  double reach_error = 0;           // first grabbed point's distance from its target, scene units
  bool limited = false;             // the frame went only part of the way (max_frame_move)
};

class PaperDrag {
 public:
  // `tree`: the subdivision of `start` (its fold); null folds `start` with straight folds here.
  PaperDrag(const Scene& start, const SubdivisionTree* tree, std::vector<int> grabbed, std::set<int> pinned,
            PaperDragOptions options = {});
  // Grabbed points moved by `offset` from where they were at press time (the others keep their offsets
  // from the first one). Warm-starts from the previous call.
  PaperFrame solve(const Vec3& offset);
  // Each grabbed point toward its own target (targets in the order of `grabbed`).
  PaperFrame solve_targets(const std::vector<Vec3>& targets);
  // The rigid placement of the start sheet before any hinge turns: x -> R x + translation.
  void set_rigid(const Eigen::Matrix3d& R, const Vec3& translation);

 private:
  struct BorderPoint {
    int edge = 0;      // start contour edge edge -> edge + 1
    double t = 0;      // 0: the start point `edge` itself
    Vec2 pattern;
    Vec3 position;
  };
  struct Hinge {
    double key[2];     // border keys (edge + t) of its ends
    int end[2] = {0, 0};  // border positions (rebuilt)
    Vec3 q, w;         // axis point and unit direction at press time
    double theta = 0;
    bool frozen = false;
    bool active = false;  // a degree of freedom of the solver (on a grabbed point's chain, not frozen)
    int parent = -1;   // hinge whose far side holds this one (-1: the root piece)
    std::vector<char> far;  // per border position: moved by this hinge
    int far_size = 0;
  };

  int border_position(double key) const;
  BorderPoint point_at(double key) const;  // the start contour at border key edge + t
  void add_hinge(double ka, double kb);
  void rebuild();
  void add_crease_family(const Vec3& offset);
  // Positions of every border point for the current angles and rigid move; world hinge axes.
  // With `anchors`, also the scene's anchors, each with its piece.
  void forward(const std::vector<double>& theta, const Eigen::Matrix3d& Rg, const Vec3& tg,
               std::vector<Vec3>& x, std::vector<Vec3>& wq, std::vector<Vec3>& ww,
               std::vector<Vec3>* anchors = nullptr) const;
  double run(std::vector<double>& theta, Eigen::Matrix3d& Rg, Vec3& tg, const std::vector<Vec3>& targets,
             const std::vector<double>& theta_prev, int& iterations, int max_iterations) const;

  Scene start_;
  PaperDragOptions opt_;
  std::vector<int> grabbed_;
  std::set<int> pinned_;
  double diag_ = 1;
  std::vector<BorderPoint> border_;
  std::vector<int> border_of_start_;       // start point -> border position
  std::vector<Hinge> hinges_;
  std::vector<int> order_;                  // hinges, outermost first
  std::vector<std::vector<int>> chain_;     // per border position: its hinges, outermost first
  std::vector<int> motion_points_;           // start points weighed by the least-motion term
  std::vector<int> anchor_hinge_;            // per anchor: the hinge it turns with (-1: root piece)
  int scene_anchors_ = 0;                    // start_.anchors are the scene's, then its holes' points
  int root_ = 0;                            // border position in the piece that stays (or moves rigidly)
  int rigid_dofs_ = 0;                      // 6: free sheet, 3: one pin (rotation about it), 0
  Vec3 rigid_center_ = Vec3::Zero();
  bool family_added_ = false;
  bool kicked_ = false;
  std::vector<Vec3> last_targets_;  // the previous frame's targets
  double hand_step_ = 0;            // the hand's last non-zero move in one frame
  Eigen::Matrix3d Rg_ = Eigen::Matrix3d::Identity();
  Vec3 tg_ = Vec3::Zero();
};

}  // namespace paperfold::editor

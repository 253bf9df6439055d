// Folding a crease sheet (core/creases/crease_sheet) toward fold_amount × its crease angles, as
// rigid origami: every edge keeps its pattern length and every facet edge stays flat (hard: met to
// the solver's tolerance wherever the pattern has a rigid state near the targets), while each driven
// crease turns toward its share of its angle (soft) and free creases turn as they like.
// Levenberg–Marquardt over Eigen's sparse Cholesky (core/creases/levenberg_marquardt.h), with
// continuation from the current state: from the flat sheet the mountain and valley signs pick the
// branch. A soft solve (stiff facets, creases pulled toward their targets) is followed by the hard
// constraints alone: with flat facets when a rigid state lies near, otherwise without them, so that
// where no rigid state exists near the targets (a square twist) facets bend as little as the soft
// solve let them, and the result says how much. A fold is solved over the hinges' angles; a drag,
// whose goals are points, over the vertex positions.
#pragma once
#include <memory>
#include <vector>

#include "core/creases/crease_sheet.h"
#include "core/sheet/types.h"

namespace paperfold {

// A folded state of a crease sheet: per vertex positions, and per hinge its signed angle (radians,
// valley positive), tracked continuously through ±180°.
// How a state's facets were held: flat (a rigid state), bending as little as they must, or bending
// as freely as the creases turn (where stiffer facets hold the creases nearly flat).
enum class FacetMode { Flat, Stiff, Compliant };

struct CreaseState {
  std::vector<Vec3> position;
  std::vector<double> angle;
  FacetMode facets = FacetMode::Flat;  // a slider step folds on the same way
  // The sheet it was solved on, which the next fold of the same crease pattern reuses (and which
  // says whether a warm start belongs to it); null for a state made elsewhere.
  std::shared_ptr<const CreaseSheet> sheet;
};

struct CreaseSolveOptions {
  double fold_amount = 0.5;   // driven creases turn toward fold_amount × their angle
  int max_iterations = 1000;  // Levenberg–Marquardt steps over the whole solve
  // On the squared residual of the hard constraints (closure, flat facets): closure to ~1e-8, edges
  // to ~1e-8 of their length. Tighter costs iterations where vertices stay flat, as the closure
  // converges only linearly there.
  double tolerance = 1e-16;
  double max_step_degrees = 30;  // continuation: the targets move by at most this much per stage
};

struct CreaseSolveReport {
  bool converged = false;        // the hard constraints met to tolerance, the last stage at rest
  bool rigid = true;             // facets flat (false: the pattern has no rigid state near the targets)
  double crease_angle_rms_error = 0;  // degrees, driven creases against fold_amount × angle
  double crease_turn_min = 1, crease_turn_max = 1;  // achieved / target angle, over driven creases
  double facet_bending_max = 0;  // degrees, largest fold of a facet edge
  double max_edge_error = 0;     // largest |L - L̄| / L̄
  int iterations = 0;
  double time_ms = 0;
};

// The flat sheet (z = 0, every angle 0).
CreaseState flat_state(const CreaseSheet& sheet);

// Solves from `state` (the flat state, or a warm start: the last solve's state) and leaves the
// result in it. The triangle nearest the pattern's centre stays where the start has it. Solved over
// the fold angles, with the sheet closing up around every interior vertex
// (core/creases/fold_angle_solver.cpp).
CreaseSolveReport solve_crease_sheet(const CreaseSheet& sheet, CreaseState& state, const CreaseSolveOptions& options);

// A drag of a folded crease sheet, as the studio's paper drag does it: grabbed vertices pulled toward
// their targets (soft), every edge keeping its length and every facet flat (hard, where a rigid state
// lies near; otherwise the facets bend as little as the pull makes them), creases turning freely from
// their current angles, and the rest moving as little as it can from where the frame starts.
struct CreaseGoal {
  int vertex = -1;
  Vec3 target = Vec3::Zero();
  double weight = 1;  // against the others' (a pinned point: large)
};

struct CreaseDragOptions {
  int hold_triangle = -1;   // a triangle that stays put (-1: none; the least motion fixes the sheet)
  double stiffness = 10;    // lengths and flat facets against the goals in the soft solve
  double stay_weight = 0.05;  // every vertex's move from the frame's start, per sheet size
  int max_iterations = 100;  // per solve (soft, then hard)
  double rigid_reach = 0.02;  // a rigid state this far (share of the sheet's size) from the soft one is not near
};

// What a drag keeps from frame to frame: its solves' least-squares workspaces, whose sparsity
// patterns (and so their factors' orderings) are the same every frame. Opaque here, so that the
// sparse solver's headers stay inside crease_solver.cpp.
struct CreaseDragWorkspace;
std::shared_ptr<CreaseDragWorkspace> make_crease_drag_workspace();

// Moves `state` (a solved state of `sheet`) toward `goals`; the report as for a fold (its crease
// angle error is against the start's angles). `workspace`, when given, is reused across frames.
CreaseSolveReport drag_crease_sheet(const CreaseSheet& sheet, CreaseState& state, const std::vector<CreaseGoal>& goals,
                                    const CreaseDragOptions& options = {}, CreaseDragWorkspace* workspace = nullptr);

// The triangle nearest the pattern's centre (the one a fold holds still), among those with no vertex
// marked in `avoid` (per vertex; empty: any); -1 when there is none.
int centre_triangle(const CreaseSheet& sheet, const std::vector<char>& avoid = {});

// The report's figures for `state`: crease angle errors against `target` (per hinge; its turn is
// measured against fold_amount × the crease's angle), facet bending, edge errors, and whether the
// hard constraints are met.
void measure_crease_state(const CreaseSheet& sheet, const CreaseState& state, const std::vector<double>& target,
                          double fold_amount, CreaseSolveReport& report);

// The signed fold angle of a hinge at `position` (radians, valley positive, in (-π, π]).
double hinge_angle(const Hinge& h, const std::vector<Vec3>& position);

}  // namespace paperfold

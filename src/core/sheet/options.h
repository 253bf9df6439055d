// FoldOptions: every knob of the fold engine, with its default documented next to it.
// The same struct is filled from a scene's "settings", from CLI flags and from the studio panel,
// all through fold_option_fields(), the one table of names, help texts and ranges.
#pragma once
#include <map>
#include <span>
#include <string>

namespace paperfold {

// Values of FoldOptions::curve_solver.
inline constexpr int kSolverLevenbergMarquardt = 0;  // Eigen unsupported LevenbergMarquardt
inline constexpr int kSolverLBFGS = 1;               // LBFGSpp (BFGS family, as in the paper)

struct FoldOptions {
  // Straight fold acceptance, paper eq. (1): | |Γ(t1)-Γ(t2)| - |Γ̄(t1)-Γ̄(t2)| | <= length_tolerance * |Γ̄(t1)-Γ̄(t2)|.
  double length_tolerance = 1e-4;
  // A region is planar (a leaf) when the rigid fit of its pattern polygon onto its contour leaves an
  // RMS residual below planarity_tolerance * region diameter.
  double planarity_tolerance = 1e-4;
  // Search chord ends along contour edges (the paper's t1, t2), not only at vertices, when no vertex
  // pair is within tolerance (solved exactly: the squared-length difference is quadratic along an edge).
  bool edge_search = true;
  // Insert cubic curved folds where every chord is compressed (paper §3.2).
  bool curved_folds = true;
  // Also try a crease curved in the pattern (a cubic pattern path fitted with the cubic 3D path) where
  // every chord is compressed; kept only if it lowers E by curved_crease_min_gain against the best
  // straight, kinked or cubic candidate.
  bool curved_creases = false;
  double curved_crease_min_gain = 0.1;
  // Where no chord keeps its length and the region's least-error triangulation folds by more than
  // sharp_crease_angle (degrees) across a diagonal, first try a crease curved in the pattern there;
  // it is kept when it lowers the rms edge strain by sharp_crease_gain. The sharpest
  // sharp_crease_tries folds are fitted, and the lowest strain wins.
  bool sharp_creases = true;
  double sharp_crease_angle = 3.0;
  double sharp_crease_gain = 0.35;
  int sharp_crease_tries = 1;      // the sharpest folds fitted per region (the lowest rms strain wins)
  int sharp_crease_samples = 10;   // most interior points on the crease
  double sharp_crease_max_strain = 0.02;  // regions with a higher rms strain try the kinks' pairs only
  double sharp_crease_kink_angle = 12.0;  // degrees: a border vertex's least angle change to be a crease's end
  // Triangulate the pieces that are not flat by least edge error (their 3D edges closest to their
  // pattern lengths, so along the sheet's rulings and creases) rather than Delaunay in the pattern.
  bool min_error_leaves = true;
  // Also try a kinked fold (one free interior point) where every chord is compressed; the candidate
  // with the lowest E wins.
  bool kinked_folds = true;
  // When bent folds were used, also fold with straight folds only and keep the result with the lower
  // rms edge error (the notes' advice: measure curved folds against a straight-only run).
  bool compare_straight = true;
  // Fold from the border alone: the scene's prescribed creases and anchors are left out.
  bool ignore_creases = false;
  // Crease patterns (a flat sheet whose creases meet inside it, with no folded positions): the crease
  // solver (core/creases/crease_solver) turns every mountain and valley toward fold_amount × its
  // angle (180° when it has none) with rigid facets, and the sheet is folded from that state. 0 is
  // the flat pattern, 1 the full angles.
  double fold_amount = 0.5;
  // Crease-pattern points closer than this share of the pattern's diagonal are one point, and crease
  // ends this close to the border lie on it.
  double crease_vertex_tolerance = 1e-6;
  // Find the triangles where the folded sheet passes through itself (FoldResult::self_intersections,
  // a warning). The studio leaves it out of its drafts while a drag is in progress.
  bool check_self_intersections = true;
  // With the check: when the fold passes through itself and a plainer one does not (straight folds
  // only, with compare_straight; or, when sharp creases shaped it, the fold without them), the plainer
  // one is kept if its rms edge error is at most this many times the other's (1: never).
  double intersection_free_ratio = 1.5;
  // Global polish (after the subdivision): every vertex off the contour is moved to minimise
  // Σ (L - L̄)² plus polish_bending times a term that keeps the sheet affine across edges that are
  // not folds (flat pieces flat, creases sharp), by Levenberg-Marquardt (Eigen's sparse Cholesky)
  // with at most polish_iterations steps. The contour stays exact. With polish_max_edge > 0 the
  // non-rigid pieces first gain interior points (CGAL refinement in pattern space, edges up to that
  // share of the pattern diagonal), placed on the greedy sheet.
  bool polish = false;
  double polish_max_edge = 0.0;
  double polish_bending = 0.01;
  int polish_iterations = 30;
  // Polish: rounds of splitting the most compressed edges (at most a tenth of the edges per round,
  // those shorter than (1 - polish_split_strain) of their pattern length) at their middle, lifted so
  // the two halves keep their lengths, each followed by a solve: a chord too short for its paper
  // bends instead. The contour's points stay exact; a split border edge may leave its chord.
  int polish_splits = 3;
  double polish_split_strain = 1e-4;
  // Keep a cubic (or kinked fold) only if its length error E is at most (1 - curved_min_gain) * E of the straight chord.
  double curved_min_gain = 0.1;
  // A compressed (not within tolerance) straight split is kept only if it lowers the region's E by this share.
  double split_min_gain = 0.05;
  // Solver for the cubic's six free coefficients, and its iteration cap per start.
  int curve_solver = kSolverLevenbergMarquardt;
  int solver_max_iterations = 50;
  // Regions whose pattern diameter is below min_region_size * mean contour spacing are leaves.
  double min_region_size = 1.5;
  // Scenes with more contour points are refused (the chord search is quadratic in a region's size).
  int max_points = 10000;
  // Bounds on the recursion: depth of the subdivision tree and total number of splits.
  int max_depth = 40;
  int max_splits = 4000;
  // Mesh: CGAL Delaunay refinement of the planar pieces. shape bound b = 1/(4 B^2) with
  // B = circumradius / shortest edge (0.125 gives a 20.7 degree minimum angle away from small input
  // angles); 0 (the default) keeps the constrained Delaunay triangulation of the pieces' own points.
  // Refinement is cosmetic there (the map is affine on a planar piece) and costs most of the fold
  // time on thin strips between rulings, so it is opt-in.
  double mesh_shape_bound = 0.0;
  // Longest mesh edge as a share of the pattern's bounding-box diagonal; 0 means no size bound.
  double mesh_max_edge = 0.0;
  // Contour edges longer in 3D than in the pattern by more than this share give a warning. The same
  // share is paper elsewhere: below a sharp crease, a region whose least-error triangulation is
  // strained less (rms) seeks no further crease (core/method/sharp_crease.h).
  double stretch_tolerance = 1e-3;
  // Mesh edges whose 3D length is off their pattern length by more than this share give a warning
  // (the contour may admit no isometric sheet); 0 turns it off.
  double distortion_warning = 0.05;
  // Edges whose |dihedral angle| is below this (degrees) are classed flat; above it mountain/valley.
  double flat_angle_degrees = 1.0;

  bool operator==(const FoldOptions&) const = default;
};

// Reflection table over FoldOptions: one row per field, used by settings JSON, CLI flags and the GUI.
struct OptionField {
  enum class Type { Double, Int, Bool };
  const char* name;  // snake_case, as in JSON "settings" and as CLI flag --name (underscores -> dashes)
  const char* help;
  Type type;
  double min_value;
  double max_value;
  double* (*as_double)(FoldOptions&);
  int* (*as_int)(FoldOptions&);
  bool* (*as_bool)(FoldOptions&);
};

std::span<const OptionField> fold_option_fields();
const OptionField* find_option_field(const std::string& name);
// Checks ranges; returns an empty string when valid, otherwise a message naming the field.
std::string validate_options(const FoldOptions& options);

// Sets a number-valued field (double or int) after checking its range, and for an int that it is
// whole: the one check the CLI's flags and the Python module's keywords share. Returns an empty
// string, or a message that names the option as `shown` (--max-depth, max_depth) with `value_text`.
std::string set_option_number(const OptionField& f, double value, const std::string& shown, const std::string& value_text,
                              FoldOptions& options);
// Sets fields from text, as the CLI's --flags give them (name: snake_case field; value: a number, or
// true/false/1/0/on/off for a switch). Returns an empty string, or a message naming the bad flag.
std::string apply_option_texts(const std::map<std::string, std::string>& texts, FoldOptions& options);
// A field's CLI flag name: polish_splits -> polish-splits.
std::string option_flag_name(const std::string& field);

// The options with every bent fold and the polish off (cubics, kinked folds, creases curved in the
// pattern, sharp creases): the straight folds alone, as the drag's hinges, make valid and the
// studio's drafts use (the fold after the drag applies the polish when it is on).
FoldOptions straight_folds_only(FoldOptions options);

}  // namespace paperfold

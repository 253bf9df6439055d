#include "core/sheet/options.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace paperfold {
namespace {
#define PF_D(field) [](FoldOptions& o) -> double* { return &o.field; }, nullptr, nullptr
#define PF_I(field) nullptr, [](FoldOptions& o) -> int* { return &o.field; }, nullptr
#define PF_B(field) nullptr, nullptr, [](FoldOptions& o) -> bool* { return &o.field; }
const OptionField kFields[] = {
    {"length_tolerance", "Relative |3D - 2D| chord length accepted as a straight fold (eq. 1).",
     OptionField::Type::Double, 1e-9, 0.5, PF_D(length_tolerance)},
    {"planarity_tolerance", "Rigid-fit RMS residual / region diameter below which a region is planar.",
     OptionField::Type::Double, 1e-12, 0.5, PF_D(planarity_tolerance)},
    {"edge_search", "Search chord ends along contour edges, not only at vertices.",
     OptionField::Type::Bool, 0, 1, PF_B(edge_search)},
    {"curved_folds", "Insert cubic curved folds where every chord is compressed.",
     OptionField::Type::Bool, 0, 1, PF_B(curved_folds)},
    {"curved_creases", "Also try creases curved in the pattern (a cubic pattern path fitted with the 3D cubic).",
     OptionField::Type::Bool, 0, 1, PF_B(curved_creases)},
    {"curved_crease_min_gain", "Keep a crease curved in the pattern only if it lowers E by this share against the best other candidate.",
     OptionField::Type::Double, 0, 1, PF_D(curved_crease_min_gain)},
    {"sharp_creases", "Where no chord keeps its length, first try a curved crease along the sharpest fold of the least-error triangulation.",
     OptionField::Type::Bool, 0, 1, PF_B(sharp_creases)},
    {"sharp_crease_angle", "Sharp creases: least fold angle (degrees) across the diagonal.",
     OptionField::Type::Double, 0, 180, PF_D(sharp_crease_angle)},
    {"sharp_crease_gain", "Sharp creases: share by which the rms edge strain must fall.",
     OptionField::Type::Double, 0, 1, PF_D(sharp_crease_gain)},
    {"sharp_crease_tries", "Sharp creases: how many of the sharpest folds are fitted per region.",
     OptionField::Type::Int, 1, 50, PF_I(sharp_crease_tries)},
    {"sharp_crease_samples", "Sharp creases: most interior points on the crease.",
     OptionField::Type::Int, 3, 64, PF_I(sharp_crease_samples)},
    {"sharp_crease_max_strain", "Sharp creases: regions whose rms edge strain is above this try only the border's kinks.",
     OptionField::Type::Double, 0, 1, PF_D(sharp_crease_max_strain)},
    {"sharp_crease_kink_angle", "Sharp creases: least change (degrees) of a border vertex's angle for a crease to end there.",
     OptionField::Type::Double, 0, 180, PF_D(sharp_crease_kink_angle)},
    {"min_error_leaves", "Triangulate the pieces that are not flat by least edge error, not Delaunay in the pattern.",
     OptionField::Type::Bool, 0, 1, PF_B(min_error_leaves)},
    {"kinked_folds", "Also try kinked folds (two straight pieces meeting at a free point) on compressed chords.",
     OptionField::Type::Bool, 0, 1, PF_B(kinked_folds)},
    {"compare_straight", "When bent folds were used, also fold straight-only and keep the lower rms edge error.",
     OptionField::Type::Bool, 0, 1, PF_B(compare_straight)},
    {"ignore_creases", "Fold from the border alone, leaving out the scene's prescribed creases and anchors.",
     OptionField::Type::Bool, 0, 1, PF_B(ignore_creases)},
    {"fold_amount", "Crease patterns: how far the creases turn toward their angles (0 flat, 1 fully).",
     OptionField::Type::Double, 0, 1, PF_D(fold_amount)},
    {"crease_vertex_tolerance", "Crease patterns: points closer than this share of the diagonal merge.",
     OptionField::Type::Double, 0, 0.05, PF_D(crease_vertex_tolerance)},
    {"check_self_intersections", "Look for triangles where the folded sheet passes through itself (report and warning).",
     OptionField::Type::Bool, 0, 1, PF_B(check_self_intersections)},
    {"intersection_free_ratio", "Keep a plainer fold (straight-only, or without sharp creases) when the fold passes through itself and it does not, if its rms error is at most this many times the other's (1: never).",
     OptionField::Type::Double, 1, 1e6, PF_D(intersection_free_ratio)},
    {"polish", "After the subdivision, move every vertex off the contour to lower the edge length error, then split the most compressed edges so they can buckle (polish_splits rounds; polish_max_edge > 0: add interior points first).",
     OptionField::Type::Bool, 0, 1, PF_B(polish)},
    {"polish_max_edge", "Polish: first refine the non-rigid pieces to edges of this share of the pattern diagonal (0: none; slow with split rounds).",
     OptionField::Type::Double, 0, 1, PF_D(polish_max_edge)},
    {"polish_bending", "Polish: weight of the term keeping the sheet flat across edges that are not folds.",
     OptionField::Type::Double, 0, 100, PF_D(polish_bending)},
    {"polish_iterations", "Polish: Levenberg-Marquardt iteration cap.",
     OptionField::Type::Int, 1, 1000, PF_I(polish_iterations)},
    {"polish_splits", "Polish: rounds of splitting the most compressed edges at their middle (lifted so their halves keep their lengths), each followed by a solve.",
     OptionField::Type::Int, 0, 20, PF_I(polish_splits)},
    {"polish_split_strain", "Polish: split only edges shorter than (1 - this) of their pattern length.",
     OptionField::Type::Double, 1e-9, 1, PF_D(polish_split_strain)},
    {"curved_min_gain", "Keep a cubic only if it lowers E by this share against the straight chord.",
     OptionField::Type::Double, 0, 1, PF_D(curved_min_gain)},
    {"split_min_gain", "Keep a compressed straight split only if it lowers the region's E by this share.",
     OptionField::Type::Double, 0, 1, PF_D(split_min_gain)},
    {"curve_solver", "Cubic fit solver: 0 = Levenberg-Marquardt (Eigen), 1 = L-BFGS (LBFGSpp).",
     OptionField::Type::Int, 0, 1, PF_I(curve_solver)},
    {"solver_max_iterations", "Iteration cap of the cubic fit, per start.",
     OptionField::Type::Int, 1, 10000, PF_I(solver_max_iterations)},
    {"min_region_size", "Regions smaller than this many contour spacings are not split.",
     OptionField::Type::Double, 0, 1e6, PF_D(min_region_size)},
    {"max_points", "Largest contour accepted (the chord search is quadratic in a region's size).",
     OptionField::Type::Int, 3, 1000000, PF_I(max_points)},
    {"max_depth", "Deepest level of the subdivision tree.", OptionField::Type::Int, 0, 200, PF_I(max_depth)},
    {"max_splits", "Total number of splits allowed.", OptionField::Type::Int, 0, 1000000, PF_I(max_splits)},
    {"mesh_shape_bound", "CGAL shape bound 1/(4B^2) for Delaunay refinement; 0 turns refinement off.",
     OptionField::Type::Double, 0, 0.125, PF_D(mesh_shape_bound)},
    {"mesh_max_edge", "Longest mesh edge / pattern diagonal; 0 for no size bound.",
     OptionField::Type::Double, 0, 1, PF_D(mesh_max_edge)},
    {"stretch_tolerance",
     "Contour edges stretched beyond this share of the pattern length are warned about; below a sharp crease, a region "
     "strained less than this seeks no further crease.",
     OptionField::Type::Double, 0, 10, PF_D(stretch_tolerance)},
    {"distortion_warning", "Mesh edges off their pattern length by more than this share are warned about (0: never).",
     OptionField::Type::Double, 0, 10, PF_D(distortion_warning)},
    {"flat_angle_degrees", "Edges bent less than this (degrees) are classed flat.",
     OptionField::Type::Double, 0, 90, PF_D(flat_angle_degrees)},
};
#undef PF_D
#undef PF_I
#undef PF_B
}  // namespace

std::span<const OptionField> fold_option_fields() { return kFields; }

const OptionField* find_option_field(const std::string& name) {
  for (const auto& f : kFields)
    if (name == f.name) return &f;
  return nullptr;
}

std::string validate_options(const FoldOptions& options) {
  FoldOptions copy = options;
  for (const auto& f : kFields) {
    double v = 0;
    if (f.as_double) v = *f.as_double(copy);
    else if (f.as_int) v = *f.as_int(copy);
    else continue;
    if (!std::isfinite(v) || v < f.min_value || v > f.max_value) {
      std::ostringstream s;
      s << "option " << f.name << " = " << v << " is outside [" << f.min_value << ", " << f.max_value << "]";
      return s.str();
    }
  }
  return {};
}

std::string option_flag_name(const std::string& field) {
  std::string s = field;
  for (char& c : s)
    if (c == '_') c = '-';
  return s;
}

std::string set_option_number(const OptionField& f, double value, const std::string& shown, const std::string& value_text,
                              FoldOptions& options) {
  if (!(value >= f.min_value && value <= f.max_value))
    return shown + " = " + value_text + " is outside [" + (std::ostringstream() << f.min_value).str() + ", " +
           (std::ostringstream() << f.max_value).str() + "]";
  if (f.as_double) {
    *f.as_double(options) = value;
  } else if (f.as_int) {
    if (value != std::floor(value)) return shown + " takes a whole number, not " + value_text;
    *f.as_int(options) = int(value);
  }
  return {};
}

std::string apply_option_texts(const std::map<std::string, std::string>& texts, FoldOptions& options) {
  for (const auto& [field, value] : texts) {
    const OptionField* f = find_option_field(field);
    const std::string name = option_flag_name(field);
    if (!f) return "unknown option --" + name;
    try {
      size_t used = 0;
      if (f->type == OptionField::Type::Bool) {
        if (value == "true" || value == "1" || value == "on") *f->as_bool(options) = true;
        else if (value == "false" || value == "0" || value == "off") *f->as_bool(options) = false;
        else return "--" + name + " takes true or false, not '" + value + "'";
        continue;
      }
      double d = std::stod(value, &used);
      if (used != value.size()) throw std::invalid_argument(value);
      if (std::string bad = set_option_number(*f, d, "--" + name, value, options); !bad.empty()) return bad;
    } catch (const std::exception&) {
      return "--" + name + " takes a number, not '" + value + "'";
    }
  }
  return {};
}

FoldOptions straight_folds_only(FoldOptions o) {
  o.curved_folds = o.kinked_folds = o.curved_creases = o.sharp_creases = false;
  o.polish = false;
  return o;
}

}  // namespace paperfold

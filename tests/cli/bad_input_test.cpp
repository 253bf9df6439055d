// The bad-input table (also in the README): each row runs `paperfold fold FILE -o OUT.obj --report
// OUT.json` and asserts the exit code, the message class printed as "[code]" and, for refused input,
// that nothing was written.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

namespace {

struct Row {
  const char* name;
  std::function<std::string()> content;  // file text
  const char* extension;                 // ".json" or ".fold"
  int exit_code;                         // 2 refused, 0 folded
  const char* code;                      // message class expected on stderr
  const char* args = "";                 // more arguments of `paperfold fold`
};

std::string points_json(const std::vector<std::array<double, 2>>& p, const std::vector<std::array<double, 3>>& c) {
  std::ostringstream o;
  o.precision(17);
  o << "{\"pattern\": [";
  for (size_t i = 0; i < p.size(); ++i) o << (i ? "," : "") << "[" << p[i][0] << "," << p[i][1] << "]";
  o << "], \"contour\": [";
  for (size_t i = 0; i < c.size(); ++i) o << (i ? "," : "") << "[" << c[i][0] << "," << c[i][1] << "," << c[i][2] << "]";
  o << "]}";
  return o.str();
}
// The unit square's scene with more fields (`extra`: JSON members without braces).
std::string square_with(const std::string& extra) {
  const std::string sq = points_json({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  return sq.substr(0, sq.size() - 1) + ", " + extra + "}";
}
std::string square(double scale = 1, bool clockwise = false) {
  std::vector<std::array<double, 2>> p{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  if (clockwise) std::reverse(p.begin(), p.end());
  std::vector<std::array<double, 3>> c;
  for (auto& q : p) {
    q[0] *= scale;
    q[1] *= scale;
    c.push_back({q[0], q[1], 0});
  }
  return points_json(p, c);
}
// A convex hexagon with points along its edges, written with 12 significant digits: its collinear
// points have cross products of about 1e-13 either way.
std::string hexagon_12_digits() {
  std::ostringstream o;
  o.precision(12);
  std::vector<std::array<double, 2>> p;
  for (int k = 0; k < 6; ++k) {
    const double a0 = M_PI / 3 * k, a1 = M_PI / 3 * (k + 1);
    for (int j = 0; j < 5; ++j) {
      const double s = j / 5.0;
      p.push_back({(1 - s) * std::cos(a0) + s * std::cos(a1), (1 - s) * std::sin(a0) + s * std::sin(a1)});
    }
  }
  o << "{\"pattern\": [";
  for (size_t i = 0; i < p.size(); ++i) o << (i ? "," : "") << "[" << p[i][0] << "," << p[i][1] << "]";
  o << "], \"contour\": [";
  for (size_t i = 0; i < p.size(); ++i) o << (i ? "," : "") << "[" << p[i][0] << "," << p[i][1] << ",0]";
  o << "]}";
  return o.str();
}
std::string circle(int n) {
  std::vector<std::array<double, 2>> p;
  std::vector<std::array<double, 3>> c;
  for (int i = 0; i < n; ++i) {
    double a = 2 * M_PI * i / n;
    p.push_back({std::cos(a), std::sin(a)});
    c.push_back({std::cos(a), std::sin(a), 0});
  }
  return points_json(p, c);
}
const char* kFoldSquare = R"({"vertices_coords": [[0,0],[1,0],[1,1],[0,1]],
  "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,2]], "edges_assignment": ["B","B","B","B","V"],
  "faces_vertices": [[0,1,2],[0,2,3]]})";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  auto at = s.find(from);
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

const std::vector<Row>& rows() {
  static const std::vector<Row> r = {
      {"empty_file", [] { return std::string(); }, ".json", 2, "empty_file"},
      {"truncated_json", [] { return square().substr(0, 30); }, ".json", 2, "malformed_json"},
      {"wrong_types", [] { return std::string(R"({"pattern": "square", "contour": []})"); }, ".json", 2, "wrong_type"},
      {"nan_literal", [] { return replace(square(), "[1,1,0]", "[1,NaN,0]"); }, ".json", 2, "malformed_json"},
      {"infinite_number", [] { return replace(square(), "[1,1,0]", "[1,1e999,0]"); }, ".json", 2, "non_finite"},
      {"huge_coordinates", [] { return square(1e300); }, ".json", 2, "too_large"},
      {"all_points_equal", [] { return points_json({{1, 1}, {1, 1}, {1, 1}}, {{1, 1, 0}, {1, 1, 0}, {1, 1, 0}}); }, ".json", 2, "repeated_point"},
      {"collinear_pattern", [] { return points_json({{0, 0}, {1, 0}, {2, 0}}, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}); }, ".json", 2, "zero_area"},
      {"two_points", [] { return points_json({{0, 0}, {1, 0}}, {{0, 0, 0}, {1, 0, 0}}); }, ".json", 2, "too_few_points"},
      {"counts_differ", [] { return points_json({{0, 0}, {1, 0}, {1, 1}}, {{0, 0, 0}, {1, 0, 0}}); }, ".json", 2, "count_mismatch"},
      {"repeated_points", [] { return points_json({{0, 0}, {1, 0}, {1, 0}, {1, 1}}, {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 1, 0}}); }, ".json", 2, "repeated_point"},
      {"self_intersecting", [] { return points_json({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, {{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}}); }, ".json", 2, "self_intersecting"},
      {"outline_doubling_back", [] { return points_json({{0, 0}, {2, 0}, {1, 0}, {1, 1}}, {{0, 0, 0}, {2, 0, 0}, {1, 0, 0}, {1, 1, 0}}); }, ".json", 2, "self_intersecting"},
      {"outline_touching_itself", [] { return points_json({{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}}, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 1, 0}, {2, 2, 0}, {1, 2, 0}, {1, 1, 0}, {0, 1, 0}}); }, ".json", 2, "self_intersecting"},
      {"non_convex", [] { return points_json({{0, 0}, {2, 0}, {2, 2}, {1, 0.5}, {0, 2}}, {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {1, 0.5, 0}, {0, 2, 0}}); }, ".json", 0, ""},
      {"notch_far_below_the_size", [] { return points_json({{0, 0}, {1, 1e-10}, {2, 0}, {2, 2}, {0, 2}}, {{0, 0, 0}, {1, 0, 1e-10}, {2, 0, 0}, {2, 0, 2}, {0, 0, 2}}); }, ".json", 0, ""},
      {"counter_clockwise", [] { return square(); }, ".json", 0, ""},
      {"collinear_points_12_digits", [] { return hexagon_12_digits(); }, ".json", 0, ""},
      {"clockwise", [] { return square(1, true); }, ".json", 0, ""},
      {"contour_stretched_far", [] { return points_json({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 0, 0}, {5, 0, 0}, {5, 5, 0}, {0, 1, 0}}); }, ".json", 0, "stretched_edge"},
      {"no_isometric_sheet", [] { return points_json({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0.2, 0, 0}, {0.8, 0, 0}, {1, 1, 0}, {0, 1, 0}}); }, ".json", 0, "distorted"},
      {"contour_touches_itself", [] { return points_json({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {0, 1, 0}}); }, ".json", 0, ""},
      {"points_100000", [] { return circle(100000); }, ".json", 2, "too_many_points"},
      {"deeply_nested", [] { return std::string(200000, '['); }, ".json", 2, "too_deep"},
      {"fold_several_border_loops", [] { return std::string(R"({"vertices_coords": [[0,0],[1,0],[1,1],[0,1],[2,0],[3,0],[3,1],[2,1]],
          "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[4,5],[5,6],[6,7],[7,4]], "edges_assignment": ["B","B","B","B","B","B","B","B"],
          "faces_vertices": [[0,1,2,3],[4,5,6,7]]})"); }, ".fold", 0, "border_loops"},
      {"fold_sheet_with_a_hole", [] { return std::string(R"({"vertices_coords": [[0,0],[3,0],[3,3],[0,3],[1,1],[2,1],[2,2],[1,2]],
          "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[4,5],[5,6],[6,7],[7,4]], "edges_assignment": ["B","B","B","B","B","B","B","B"]})"); }, ".fold", 0, "border_loops"},
      {"fold_hole_with_a_crease_and_a_folded_frame", [] { return std::string(R"({"vertices_coords": [[0,0],[3,0],[3,3],[0,3],[1,1],[2,1],[2,2],[1,2],[0,1],[1,1.5]],
          "edges_vertices": [[0,1],[1,2],[2,3],[3,8],[8,0],[4,5],[5,6],[6,7],[7,4],[8,9]], "edges_assignment": ["B","B","B","B","B","B","B","B","B","F"],
          "file_frames": [{"frame_parent": 0, "frame_inherit": true, "vertices_coords": [[0,0,0],[3,0,0],[3,3,0],[0,3,0],[1,1,0],[2,1,0],[2,2,0],[1,2,0],[0,1,0],[1,1.5,0]]}]})"); }, ".fold", 0, "creases_ignored"},
      {"fold_hole_with_a_crease_folds", [] { return std::string(R"({"vertices_coords": [[0,0],[3,0],[3,3],[0,3],[1,1],[2,1],[2,2],[1,2],[0,1.5],[1,1.5]],
          "edges_vertices": [[0,1],[1,2],[2,3],[3,8],[8,0],[4,5],[5,6],[6,7],[7,4],[8,9]], "edges_assignment": ["B","B","B","B","B","B","B","B","B","V"]})"); }, ".fold", 0, "border_loops"},
      {"fold_c_edges_cut_a_crease_pattern", [] { return std::string(R"({"vertices_coords": [[0,0],[10,0],[10,10],[0,10],[0,5],[6,5],[6,10]],
          "edges_vertices": [[0,1],[1,2],[2,6],[6,3],[3,4],[4,0],[4,5],[5,6],[5,1]], "edges_assignment": ["B","B","B","B","B","B","C","V","F"]})"); }, ".fold", 0, ""},
      {"fold_c_edges_closed_around_a_part", [] { return std::string(R"({"vertices_coords": [[0,0],[10,0],[10,10],[0,10],[2,2],[4,2],[3,4],[8,8]],
          "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,7],[4,5],[5,6],[6,4]], "edges_assignment": ["B","B","B","B","V","C","C","C"]})"); }, ".fold", 0, "cuts_ignored"},
      {"fold_c_edges_parting_the_sheet", [] { return std::string(R"({"vertices_coords": [[0,0],[10,0],[10,10],[0,10],[3,4],[8,8]],
          "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,5],[3,4],[4,1]], "edges_assignment": ["B","B","B","B","V","C","C"]})"); }, ".fold", 0, "cuts_ignored"},
      {"crease_leaving_the_sheet", [] { return square_with(R"("creases": [{"pattern": [[0, 0.5], [3, 0.5]], "assignment": "V"}])"); }, ".json", 2, "crease_outside"},
      {"crease_of_one_point", [] { return square_with(R"("creases": [{"pattern": [[0.5, 0.5]]}])"); }, ".json", 2, "bad_crease"},
      {"crease_unknown_assignment", [] { return square_with(R"("creases": [{"pattern": [[0, 0.5], [1, 0.5]], "assignment": "Q"}])"); }, ".json", 2, "unknown_assignment"},
      {"creases_not_an_array", [] { return square_with(R"("creases": 5)"); }, ".json", 2, "wrong_type"},
      {"crease_angle_not_a_number", [] { return square_with(R"("creases": [{"pattern": [[0, 0.5], [1, 0.5]], "angle": "90"}])"); }, ".json", 2, "wrong_type"},
      {"hole_outside_the_sheet", [] { return square_with(R"("holes": [{"pattern": [[0.2, 0.2], [1.5, 0.2], [0.2, 0.8]], "contour": [[0.2, 0.2, 0], [1.5, 0.2, 0], [0.2, 0.8, 0]]}])"); }, ".json", 2, "hole_outside"},
      {"a_slit_from_the_border", [] { return square_with(R"("cuts": [{"pattern": [[0, 0.5], [0.5, 0.5]], "left": [[0, 0.5, 0], [0.5, 0.5, 0]], "right": [[0, 0.5, 0], [0.5, 0.5, 0]]}])"); }, ".json", 0, ""},
      {"cut_leaving_the_sheet", [] { return square_with(R"("cuts": [{"pattern": [[0.5, 0.5], [1.5, 0.5]], "left": [[0.5, 0.5, 0], [1.5, 0.5, 0]], "right": [[0.5, 0.5, 0], [1.5, 0.5, 0]]}])"); }, ".json", 2, "cut_outside"},
      {"cut_at_a_corner", [] { return square_with(R"("cuts": [{"pattern": [[0, 0], [0.5, 0.5]], "left": [[0, 0, 0], [0.5, 0.5, 0]], "right": [[0, 0, 0], [0.5, 0.5, 0]]}])"); }, ".json", 2, "cut_at_corner"},
      {"cuts_crossing", [] { return square_with(R"("cuts": [{"pattern": [[0.2, 0.5], [0.8, 0.5]], "left": [[0.2, 0.5, 0], [0.8, 0.5, 0]], "right": [[0.2, 0.5, 0], [0.8, 0.5, 0]]}, {"pattern": [[0.5, 0.2], [0.5, 0.8]], "left": [[0.5, 0.2, 0], [0.5, 0.8, 0]], "right": [[0.5, 0.2, 0], [0.5, 0.8, 0]]}])"); }, ".json", 2, "cuts_cross"},
      {"cut_lips_count_mismatch", [] { return square_with(R"("cuts": [{"pattern": [[0.2, 0.5], [0.8, 0.5]], "left": [[0.2, 0.5, 0]], "right": [[0.2, 0.5, 0], [0.8, 0.5, 0]]}])"); }, ".json", 2, "count_mismatch"},
      {"cut_of_one_point", [] { return square_with(R"("cuts": [{"pattern": [[0.2, 0.5]], "left": [[0.2, 0.5, 0]], "right": [[0.2, 0.5, 0]]}])"); }, ".json", 2, "bad_cut"},
      {"cut_with_placed_creases", [] { return square_with(R"("cuts": [{"pattern": [[0.2, 0.5], [0.8, 0.5]], "left": [[0.2, 0.5, 0], [0.8, 0.5, 0.1]], "right": [[0.2, 0.5, 0], [0.8, 0.5, 0]]}], "creases": [{"pattern": [[0.5, 0], [0.5, 0.3]]}])"); }, ".json", 2, "cuts_unsupported"},
      {"crease_pattern_with_a_cut_folds", [] { return square_with(R"("cuts": [{"pattern": [[0.2, 0.5], [0.8, 0.5]], "left": [[0.2, 0.5, 0], [0.8, 0.5, 0]], "right": [[0.2, 0.5, 0], [0.8, 0.5, 0]]}], "creases": [{"pattern": [[0.5, 0], [0.5, 0.5]], "assignment": "V"}])"); }, ".json", 0, ""},
      {"crease_pattern_cut_apart", [] { return square_with(R"("cuts": [{"pattern": [[0, 0.5], [1, 0.5]], "left": [[0, 0.5, 0], [1, 0.5, 0]], "right": [[0, 0.5, 0], [1, 0.5, 0]]}], "creases": [{"pattern": [[0.5, 0], [0.5, 0.5]], "assignment": "V"}])"); }, ".json", 2, "cuts_part_sheet"},
      {"crease_pattern_cut_off_the_paper", [] { return square_with(R"("cuts": [{"pattern": [[0.5, 0.5], [1.5, 0.5]], "left": [[0.5, 0.5, 0], [1.5, 0.5, 0]], "right": [[0.5, 0.5, 0], [1.5, 0.5, 0]]}], "creases": [{"pattern": [[0.5, 0], [0.5, 0.5]], "assignment": "V"}])"); }, ".json", 2, "cut_outside"},
      {"cuts_not_an_array", [] { return square_with(R"("cuts": {"pattern": []})"); }, ".json", 2, "wrong_type"},
      {"two_pieces", [] { return square_with(R"("pieces": [{"pattern": [[2, 0], [3, 0], [3, 1], [2, 1]], "contour": [[2, 0, 0], [3, 0, 0], [3, 0, 1], [2, 0, 1]]}])"); }, ".json", 0, ""},
      {"pieces_overlapping", [] { return square_with(R"("pieces": [{"pattern": [[0.5, 0.5], [1.5, 0.5], [1.5, 1.5], [0.5, 1.5]], "contour": [[0.5, 0.5, 0], [1.5, 0.5, 0], [1.5, 1.5, 0], [0.5, 1.5, 0]]}])"); }, ".json", 2, "pieces_overlap"},
      {"piece_inside_the_sheet", [] { return square_with(R"("pieces": [{"pattern": [[0.2, 0.2], [0.4, 0.2], [0.4, 0.4]], "contour": [[0.2, 0.2, 0], [0.4, 0.2, 0], [0.4, 0.4, 0]]}])"); }, ".json", 2, "pieces_overlap"},
      {"piece_count_mismatch", [] { return square_with(R"("pieces": [{"pattern": [[2, 0], [3, 0], [3, 1]], "contour": [[2, 0, 0], [3, 0, 0]]}])"); }, ".json", 2, "count_mismatch"},
      {"pieces_with_keyframes", [] { return square_with(R"("pieces": [{"pattern": [[2, 0], [3, 0], [3, 1]], "contour": [[2, 0, 0], [3, 0, 0], [3, 1, 0]]}], "keyframes": [{"time": 0, "contour": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]}, {"time": 1, "contour": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]}])"); }, ".json", 2, "pieces_unsupported"},
      {"pieces_not_an_array", [] { return square_with(R"("pieces": {"pattern": []})"); }, ".json", 2, "wrong_type"},
      {"holes_crossing", [] { return square_with(R"("holes": [{"pattern": [[0.2, 0.2], [0.6, 0.2], [0.6, 0.6], [0.2, 0.6]], "contour": [[0.2, 0.2, 0], [0.6, 0.2, 0], [0.6, 0.6, 0], [0.2, 0.6, 0]]}, {"pattern": [[0.4, 0.4], [0.8, 0.4], [0.8, 0.8], [0.4, 0.8]], "contour": [[0.4, 0.4, 0], [0.8, 0.4, 0], [0.8, 0.8, 0], [0.4, 0.8, 0]]}])"); }, ".json", 2, "holes_cross"},
      {"hole_inside_a_hole", [] { return square_with(R"("holes": [{"pattern": [[0.1, 0.1], [0.9, 0.1], [0.9, 0.9], [0.1, 0.9]], "contour": [[0.1, 0.1, 0], [0.9, 0.1, 0], [0.9, 0.9, 0], [0.1, 0.9, 0]]}, {"pattern": [[0.4, 0.4], [0.6, 0.4], [0.5, 0.6]], "contour": [[0.4, 0.4, 0], [0.6, 0.4, 0], [0.5, 0.6, 0]]}])"); }, ".json", 2, "holes_cross"},
      {"hole_of_two_points", [] { return square_with(R"("holes": [{"pattern": [[0.2, 0.2], [0.6, 0.2]], "contour": [[0.2, 0.2, 0], [0.6, 0.2, 0]]}])"); }, ".json", 2, "bad_hole"},
      {"hole_counts_differ", [] { return square_with(R"("holes": [{"pattern": [[0.2, 0.2], [0.6, 0.2], [0.4, 0.6]], "contour": [[0.2, 0.2, 0], [0.6, 0.2, 0]]}])"); }, ".json", 2, "count_mismatch"},
      {"hole_crossing_itself", [] { return square_with(R"("holes": [{"pattern": [[0.2, 0.2], [0.7, 0.6], [0.7, 0.2], [0.2, 0.5]], "contour": [[0.2, 0.2, 0], [0.7, 0.6, 0], [0.7, 0.2, 0], [0.2, 0.5, 0]]}])"); }, ".json", 2, "self_intersecting"},
      {"hole_with_placed_creases_folds", [] { return square_with(R"("holes": [{"pattern": [[0.2, 0.2], [0.4, 0.2], [0.3, 0.4]], "contour": [[0.2, 0.2, 0.01], [0.4, 0.2, 0], [0.3, 0.4, 0]]}], "creases": [{"pattern": [[0, 0.7], [1, 0.7]], "assignment": "V"}])"); }, ".json", 0, ""},
      {"hole_with_keyframes", [] { return square_with(R"("holes": [{"pattern": [[0.2, 0.2], [0.4, 0.2], [0.3, 0.4]], "contour": [[0.2, 0.2, 0], [0.4, 0.2, 0], [0.3, 0.4, 0]]}], "keyframes": [{"time": 0, "contour": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]}, {"time": 1, "contour": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]}])"); }, ".json", 2, "holes_unsupported"},
      {"crease_pattern_with_a_hole_folds", [] { return square_with(R"("holes": [{"pattern": [[0.2, 0.2], [0.4, 0.2], [0.3, 0.4]], "contour": [[0.2, 0.2, 0], [0.4, 0.2, 0], [0.3, 0.4, 0]]}], "creases": [{"pattern": [[0, 0.7], [1, 0.7]], "assignment": "V"}])"); }, ".json", 0, ""},
      {"holes_not_an_array", [] { return square_with(R"("holes": {"pattern": []})"); }, ".json", 2, "wrong_type"},
      {"a_square_hole_folds", [] { return square_with(R"("holes": [{"pattern": [[0.3, 0.3], [0.7, 0.3], [0.7, 0.7], [0.3, 0.7]], "contour": [[0.3, 0.3, 0], [0.7, 0.3, 0], [0.7, 0.7, 0], [0.3, 0.7, 0]]}])"); }, ".json", 0, ""},
      {"anchor_outside_the_sheet", [] { return square_with(R"("anchors": [{"pattern": [2, 0.5], "position": [2, 0.5, 0]}])"); }, ".json", 2, "anchor_outside"},
      {"anchor_on_the_border", [] { return square_with(R"("anchors": [{"pattern": [1, 0.5], "position": [1, 0.5, 0]}])"); }, ".json", 2, "anchor_outside"},
      {"anchor_without_position", [] { return square_with(R"("anchors": [{"pattern": [0.5, 0.5]}])"); }, ".json", 2, "wrong_type"},
      {"anchor_lifted_off_a_flat_sheet", [] { return square_with(R"("anchors": [{"pattern": [0.5, 0.5], "position": [0.5, 0.5, 2]}])"); }, ".json", 0, "stretched_anchor"},
      {"crease_ending_inside", [] { return square_with(R"("creases": [{"pattern": [[0, 0.5], [0.5, 0.5]], "assignment": "M"}])"); }, ".json", 0, "crease_ends_inside"},
      {"crease_angle_out_of_range", [] { return square_with(R"("creases": [{"pattern": [[0, 0.5], [1, 0.5]], "assignment": "V", "angle": 720}])"); }, ".json", 2, "bad_crease_angle"},
      {"fold_amount_over_one", [] { return square_with(R"("creases": [{"pattern": [[0, 0.5], [1, 0.5]], "assignment": "V"}])"); }, ".json", 2, "bad_option", "--fold-amount 1.5"},
      {"fold_amount_not_a_number", [] { return square(); }, ".json", 2, "bad_option", "--fold-amount nan"},
      {"fold_amount_in_settings_negative", [] { return square_with(R"("settings": {"fold_amount": -0.5})"); }, ".json", 2, "bad_option"},
      {"crease_vertex_tolerance_too_large", [] { return square(); }, ".json", 2, "bad_option", "--crease-vertex-tolerance 0.5"},
      {"svg_border_gap_within_the_tolerance", [] { return std::string(R"(<svg><polyline stroke="#000" points="0,0 100,0 100,100 0,100 0,0.01"/><line stroke="#00f" x1="50" y1="0" x2="50" y2="100"/></svg>)"); }, ".svg", 0, ""},
      {"svg_border_gap_beyond_a_set_tolerance", [] { return std::string(R"(<svg><polyline stroke="#000" points="0,0 100,0 100,100 0,100 0,0.01"/></svg>)"); }, ".svg", 2, "open_border", "--crease-vertex-tolerance 1e-6"},
      {"creases_crossing", [] { return square_with(R"("creases": [{"pattern": [[0, 0.5], [1, 0.5]], "assignment": "V"}, {"pattern": [[0.5, 0], [0.5, 1]], "assignment": "M"}])"); }, ".json", 0, ""},
      {"ignore_creases_not_a_switch", [] { return square(); }, ".json", 2, "bad_option", "--ignore-creases=maybe"},
      {"polish_not_a_switch", [] { return square(); }, ".json", 2, "bad_option", "--polish=often"},
      {"polish_bending_negative", [] { return square(); }, ".json", 2, "bad_option", "--polish --polish-bending -1"},
      {"polish_iterations_zero", [] { return square(); }, ".json", 2, "bad_option", "--polish --polish-iterations 0"},
      {"polish_splits_negative", [] { return square(); }, ".json", 2, "bad_option", "--polish --polish-splits -1"},
      {"polish_split_strain_zero", [] { return square(); }, ".json", 2, "bad_option", "--polish --polish-split-strain 0"},
      {"polish_max_edge_too_small", [] { return square(); }, ".json", 2, "bad_option", "--polish-max-edge 2"},
      {"curved_crease_gain_over_one", [] { return square(); }, ".json", 2, "bad_option", "--curved-creases --curved-crease-min-gain 1.5"},
      {"sharp_creases_not_a_switch", [] { return square(); }, ".json", 2, "bad_option", "--sharp-creases=sometimes"},
      {"sharp_crease_gain_over_one", [] { return square(); }, ".json", 2, "bad_option", "--sharp-crease-gain 2"},
      {"sharp_crease_angle_negative", [] { return square(); }, ".json", 2, "bad_option", "--sharp-crease-angle -5"},
      {"sharp_crease_samples_too_few", [] { return square(); }, ".json", 2, "bad_option", "--sharp-crease-samples 1"},
      {"sharp_crease_tries_zero", [] { return square(); }, ".json", 2, "bad_option", "--sharp-crease-tries 0"},
      {"sharp_crease_max_strain_negative", [] { return square(); }, ".json", 2, "bad_option", "--sharp-crease-max-strain -0.1"},
      {"sharp_crease_kink_angle_out_of_range", [] { return square(); }, ".json", 2, "bad_option", "--sharp-crease-kink-angle 200"},
      {"min_error_leaves_not_a_switch", [] { return square(); }, ".json", 2, "bad_option", "--min-error-leaves=2"},
      {"sharp_creases_in_settings_not_a_bool", [] { return square_with(R"("settings": {"sharp_creases": 1.5})"); }, ".json", 2, "wrong_type"},
      {"polish_in_settings_not_a_bool", [] { return square_with(R"("settings": {"polish": "yes"})"); }, ".json", 2, "wrong_type"},
      {"ignore_creases_on_a_creased_scene", [] { return square_with(R"("creases": [{"pattern": [[0, 0.5], [1, 0.5]], "assignment": "V"}])"); }, ".json", 0, "", "--ignore-creases"},
      {"svg_open_border", [] { return std::string(R"(<svg><line id="top" stroke="#000" x1="0" y1="0" x2="4" y2="0"/><polyline stroke="#000" points="4,0 4,3 0,3"/></svg>)"); }, ".svg", 2, "open_border"},
      {"svg_branching_border", [] { return std::string(R"(<svg><rect stroke="#000" x="0" y="0" width="4" height="3"/><line stroke="#000" x1="4" y1="0" x2="0" y2="3"/></svg>)"); }, ".svg", 2, "branching_border"},
      {"svg_border_spur", [] { return std::string(R"(<svg><rect stroke="#000" x="0" y="0" width="4" height="3"/><line stroke="#000" x1="4" y1="0" x2="6" y2="-1"/></svg>)"); }, ".svg", 0, "border_spur"},
      {"svg_sheet_with_a_hole", [] { return std::string(R"(<svg><rect stroke="#000" x="0" y="0" width="4" height="4"/><rect stroke="#000" x="1" y="1" width="1" height="1"/></svg>)"); }, ".svg", 0, "border_loops"},
      {"svg_cuts_without_creases", [] { return std::string(R"(<svg><rect stroke="#000" x="0" y="0" width="4" height="4"/><line stroke="#0f0" x1="0" y1="2" x2="2" y2="2"/></svg>)"); }, ".svg", 0, ""},
      {"svg_cuts_with_creases", [] { return std::string(R"(<svg><rect stroke="#000" x="0" y="0" width="4" height="4"/><line stroke="#0f0" x1="0" y1="2" x2="2" y2="2"/><line stroke="#f00" x1="3" y1="0" x2="3" y2="4"/></svg>)"); }, ".svg", 0, ""},
      {"svg_cuts_parting_a_crease_pattern", [] { return std::string(R"(<svg><rect stroke="#000" x="0" y="0" width="4" height="4"/><line stroke="#0f0" x1="0" y1="2" x2="4" y2="2"/><line stroke="#f00" x1="3" y1="0" x2="3" y2="4"/></svg>)"); }, ".svg", 0, "cuts_ignored"},
      {"svg_two_sheets", [] { return std::string(R"(<svg><rect stroke="#000" x="0" y="0" width="1" height="1"/><rect stroke="#000" x="3" y="0" width="1" height="1"/></svg>)"); }, ".svg", 0, "border_loops"},
      {"svg_not_xml", [] { return std::string("<svg><rect"); }, ".svg", 2, "malformed_svg"},
      {"svg_malformed_path", [] { return std::string(R"(<svg><path stroke="#000" d="M 0 0 L 1 Z"/></svg>)"); }, ".svg", 2, "malformed_path"},
      {"svg_malformed_transform", [] { return std::string(R"svg(<svg><g transform="spin(3)"><rect stroke="#000" width="1" height="1"/></g></svg>)svg"); }, ".svg", 2, "malformed_transform"},
      {"svg_coordinate_overflowing", [] { return std::string(R"svg(<svg><g transform="scale(1e300)"><rect stroke="#000" width="1e300" height="1"/></g></svg>)svg"); }, ".svg", 2, "non_finite"},
      {"svg_creases_meeting_inside", [] { return std::string(R"(<svg><rect stroke="#000" width="10" height="10"/><line stroke="#00f" stroke-opacity="0.5" x1="5" y1="0" x2="5" y2="10"/><line stroke="#f00" stroke-opacity="0.5" x1="0" y1="5" x2="10" y2="5"/></svg>)"); }, ".svg", 0, ""},
      {"svg_no_outline", [] { return std::string(R"(<svg><line stroke="#f00" x1="0" y1="0" x2="1" y2="1"/></svg>)"); }, ".svg", 2, "no_outline"},
      {"svg_border_in_pieces_with_curves", [] { return std::string(R"svg(<svg><style>.b{stroke:#000}</style><g transform="scale(2)"><path class="b" d="M 0 0 h 4 v 2"/><path class="b" d="M 4 2 C 4 3 0 3 0 2 L 0 0"/></g><line stroke="#f00" stroke-opacity="0.5" x1="2" y1="0" x2="2" y2="2"/></svg>)svg"); }, ".svg", 0, ""},
      {"fold_no_faces", [] { return replace(kFoldSquare, R"("faces_vertices": [[0,1,2],[0,2,3]])", R"("faces_vertices": [])"); }, ".fold", 0, ""},
      {"fold_folded_only", [] { return std::string(R"({"frame_classes": ["foldedForm"], "vertices_coords": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0.5, 0.8660254037844386]], "edges_vertices": [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]], "edges_assignment": ["B", "B", "B", "B", "V"], "faces_vertices": [[0, 1, 2], [0, 2, 3]]})"); }, ".fold", 0, "unfolded"},
      // A pyramid so flat its apex is 359.86 degrees, as a file's rounding leaves a folded bird base.
      {"fold_folded_only_rounded", [] { return std::string(R"({"frame_classes": ["foldedForm"], "vertices_coords": [[0, 0, 0.025], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]], "edges_vertices": [[1, 2], [2, 3], [3, 4], [4, 1], [0, 1], [0, 2], [0, 3], [0, 4]], "edges_assignment": ["B", "B", "B", "B", "M", "M", "M", "M"], "faces_vertices": [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]})"); }, ".fold", 0, "rounded_unfold"},
      {"fold_folded_only_not_developable", [] { return std::string(R"({"frame_classes": ["foldedForm"], "vertices_coords": [[0, 0, 1], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]], "edges_vertices": [[1, 2], [2, 3], [3, 4], [4, 1], [0, 1], [0, 2], [0, 3], [0, 4]], "edges_assignment": ["B", "B", "B", "B", "M", "M", "M", "M"], "faces_vertices": [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]})"); }, ".fold", 2, "not_developable"},
      {"fold_folded_only_overlapping", [] { return std::string(R"({"frame_classes": ["foldedForm"], "vertices_coords": [[0, 0, 0], [1.0, 0.0, 0.0], [0.173648177667, 0.984807753012, 0.1], [-0.939692620786, 0.342020143326, 0.2], [-0.5, -0.866025403784, 0.3], [0.766044443119, -0.642787609687, 0.4], [0.766044443119, 0.642787609687, 0.5]], "edges_vertices": [[0, 1], [0, 2], [0, 3], [0, 4], [0, 5], [0, 6], [1, 2], [2, 3], [3, 4], [4, 5], [5, 6]], "edges_assignment": ["B", "V", "V", "V", "V", "B", "B", "B", "B", "B", "B"], "faces_vertices": [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 5], [0, 5, 6]]})"); }, ".fold", 2, "overlapping_unfold"},
      {"fold_folded_only_without_faces", [] { return std::string(R"({"frame_classes": ["foldedForm"], "vertices_coords": [[0,1,0],[0,0,1],[0,-1,0],[1,0,0]], "edges_vertices": [[0,1],[1,2],[2,3],[3,0]], "edges_assignment": ["B","B","B","B"], "faces_vertices": []})"); }, ".fold", 2, "bad_face"},
      {"fold_unknown_assignment", [] { return replace(kFoldSquare, R"("V"])", R"("Q"])"); }, ".fold", 2, "unknown_assignment"},
      {"fold_frames_of_other_patterns", [] { return replace(kFoldSquare, R"("faces_vertices": [[0,1,2],[0,2,3]])", R"("faces_vertices": [[0,1,2],[0,2,3]], "file_frames": [{"vertices_coords": [[0,0,0],[1,0,0],[1,1,0]]}])"); }, ".fold", 0, "frames_skipped"},
      {"fold_folded_pieces_apart", [] { return std::string(R"({"vertices_coords": [[0,0,0],[1,0,0],[0,1,0],[5,0,1],[6,0,1],[5,0,2]], "faces_vertices": [[0,1,2],[3,4,5]]})"); }, ".fold", 0, "border_loops"},
      {"fold_folded_pieces_meeting_at_a_vertex", [] { return std::string(R"({"vertices_coords": [[0,0,0],[1,0,0],[0,1,0],[1,1,1],[1,0,1]], "faces_vertices": [[0,1,2],[1,3,4]]})"); }, ".fold", 2, "several_pieces"},
      // A flap cut from the left edge along y = 1 to (1, 1), turned up about x = 1: both lips on the border.
      {"fold_border_along_both_lips_of_a_cut", [] { return std::string(R"({"vertices_coords": [[0,0],[2,0],[2,2],[1,2],[0,2],[0,1],[1,1],[0,1]],
          "edges_vertices": [[0,1],[1,2],[2,3],[3,4],[4,5],[5,6],[6,7],[7,0],[3,6]], "edges_assignment": ["B","B","B","B","B","B","B","B","V"],
          "faces_vertices": [[0,1,2,3,6,7],[6,3,4,5]],
          "file_frames": [{"frame_parent": 0, "frame_inherit": true, "vertices_coords": [[0,0,0],[2,0,0],[2,2,0],[1,2,0],[1,2,1],[1,1,1],[1,1,0],[0,1,0]]}]})"); }, ".fold", 0, "cut_lips_opened"},
      {"fold_mismatched_lengths", [] { return replace(kFoldSquare, R"(,"V"])", "]"); }, ".fold", 2, "count_mismatch"},
      {"fold_no_border", [] { return replace(replace(kFoldSquare, R"(["B","B","B","B","V"])", R"(["F","F","F","F","V"])"), R"("faces_vertices": [[0,1,2],[0,2,3]])", R"("faces_vertices": [])"); }, ".fold", 2, "no_border"},
      // Faces make the border plain where the edges do not give it.
      {"fold_border_from_faces", [] { return replace(kFoldSquare, R"(["B","B","B","B","V"])", R"(["F","F","F","F","V"])"); }, ".fold", 0, "border_from_faces"},
      {"fold_border_vertex_with_one_border_edge", [] { return replace(kFoldSquare, R"(["B","B","B","B","V"])", R"(["B","B","B","U","V"])"); }, ".fold", 0, "border_from_faces"},
      // A strip folded flat in half, given as its folded form's faces alone.
      {"fold_folded_only_faces_without_edges", [] { return std::string(R"({"frame_classes": ["foldedForm"], "vertices_coords": [[0,0],[1,0],[0,0],[0,1],[1,1],[0,1]], "faces_vertices": [[0,1,4,5],[1,2,3,4]]})"); }, ".fold", 0, "edges_from_faces"},
      {"fold_faces_without_edges", [] { return std::string(R"({"vertices_coords": [[0,0],[1,0],[1,1],[0,1],[0.5,0.5]], "faces_vertices": [[0,1,4],[1,2,4],[2,3,4],[3,0,4]]})"); }, ".fold", 0, "edges_from_faces"},
  };
  return r;
}

// A fresh scratch folder for one row (removed first if a previous run left it).
std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("pf_bad_" + std::to_string(getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Runs `paperfold ARGS` with stderr kept in DIR/stderr.txt: the exit code and that text.
std::pair<int, std::string> run_paperfold(const std::filesystem::path& dir, const std::string& args) {
  const auto err = dir / "stderr.txt";
  const std::string cmd = std::string("timeout 60 ") + PAPERFOLD_BIN + " " + args + " 2>" + err.string();
  const int s = std::system(cmd.c_str());
  std::ifstream e(err);
  std::stringstream text;
  text << e.rdbuf();
  return {WIFEXITED(s) ? WEXITSTATUS(s) : -1, text.str()};
}

class BadInput : public ::testing::TestWithParam<size_t> {};

TEST_P(BadInput, AnswersWithTheRightMessageAndWritesNothingElse) {
  const Row& row = rows()[GetParam()];
  const auto dir = fresh_dir(row.name);
  const auto in = dir / (std::string("input") + row.extension);
  std::ofstream(in, std::ios::binary) << row.content();
  const auto [code, text] = run_paperfold(dir, "fold " + in.string() + " -o " + (dir / "out.obj").string() +
                                                      " --report " + (dir / "report.json").string() + " " + row.args);
  EXPECT_EQ(code, row.exit_code) << row.name << ": " << text;
  if (*row.code) {
    EXPECT_NE(text.find(std::string("[") + row.code + "]"), std::string::npos) << row.name << ": " << text;
  }
  size_t files = 0;
  for (const auto& f : std::filesystem::directory_iterator(dir)) files += f.path().filename() != "stderr.txt" && f.path() != in;
  if (row.exit_code != 0) {
    EXPECT_EQ(files, 0u) << row.name << ": refused input must write nothing";
  } else {
    EXPECT_EQ(files, 2u) << row.name << ": mesh and report";
  }
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Table, BadInput, ::testing::Range<size_t>(0, rows().size()),
                         [](const auto& info) { return std::string(rows()[info.param].name); });

// `paperfold drag` rows: bad arguments exit 2 with a [code] and write nothing.
struct DragRow {
  const char* name;
  const char* args;  // after `paperfold drag SCENE`
  const char* code;
  const char* output = "out.json";
  const char* scene = nullptr;  // the input scene (default: the unit square)
};
const char* kBowtie = R"({"pattern": [[0,0],[1,1],[1,0],[0,1]], "contour": [[0,0,0],[1,1,0],[1,0,0],[0,1,0]]})";
const char* kSlitSquare = R"({"pattern": [[0,0],[1,0],[1,1],[0,1]], "contour": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]],
  "cuts": [{"pattern": [[0, 0.5], [0.5, 0.5]], "left": [[0, 0.5, 0], [0.5, 0.5, 0]], "right": [[0, 0.5, 0], [0.5, 0.5, 0]]}]})";
const char* kTwoCreasedSquares = R"({"pattern": [[0,0],[2,0],[2,2],[0,2]], "contour": [[0,0,0],[2,0,0],[2,2,0],[0,2,0]],
  "creases": [{"pattern": [[1,0],[1,2]], "assignment": "V", "angle": 90}, {"pattern": [[0,1],[2,1]], "assignment": "M", "angle": 90},
              {"pattern": [[4,0],[4,2]], "assignment": "V", "angle": 90}, {"pattern": [[3,1],[5,1]], "assignment": "M", "angle": 90}],
  "pieces": [{"pattern": [[3,0],[5,0],[5,2],[3,2]], "contour": [[3,0,0],[5,0,0],[5,2,0],[3,2,0]]}]})";

const std::vector<DragRow>& drag_rows() {
  static const std::vector<DragRow> r = {
      {"point_out_of_range", "--point 999 --by=0,0,1", "bad_index"},
      {"negative_point", "--point -1 --by=0,0,1", "bad_index"},
      {"pin_out_of_range", "--point 0 --pin 999 --by=0,0,1", "bad_index"},
      {"pinned_and_grabbed", "--point 0 --pin 0 --by=0,0,1", "pinned_and_grabbed"},
      {"non_finite_vector", "--point 0 --by=0,inf,1", "bad_vector"},
      {"nan_vector", "--point 0 --to=nan,0,1", "bad_vector"},
      {"two_numbers", "--point 0 --by=0,1", "bad_vector"},
      {"missing_move", "--point 0", "missing_move"},
      {"both_moves", "--point 0 --by=0,0,1 --to=0,0,1", "missing_move"},
      {"missing_point", "--by=0,0,1", "missing_point"},
      {"unknown_mode", "--point 0 --by=0,0,1 --mode rubber", "bad_mode"},
      {"zero_steps", "--point 0 --by=0,0,1 --steps 0", "bad_steps"},
      {"not_a_scene_output", "--point 0 --by=0,0,1", "unknown_extension", "out.obj"},
      {"make_valid_unfoldable", "--point 0 --by=0,0,0", "self_intersecting", "out.json", kBowtie},
      {"sheet_with_cuts", "--point 1 --by=0,0,0.1", "cuts_unsupported", "out.json", kSlitSquare},
      {"crease_pattern_of_two_pieces", "--point 1 --by=0,0,0.1", "pieces_unsupported", "out.json", kTwoCreasedSquares},
      {"piece_out_of_range", "--point 1 --by=0,0,0.1 --piece 2", "bad_piece", "out.json", kTwoCreasedSquares},
      {"negative_piece", "--point 1 --by=0,0,0.1 --piece -1", "bad_piece"},
      {"piece_of_a_single_sheet", "--point 1 --by=0,0,0.1 --piece 1", "bad_piece", "out.json", kSlitSquare},
  };
  return r;
}

class DragBadInput : public ::testing::TestWithParam<size_t> {};

TEST_P(DragBadInput, ExitsTwoWithItsCodeAndWritesNothing) {
  const DragRow& row = drag_rows()[GetParam()];
  const auto dir = fresh_dir(std::string("drag_") + row.name);
  const auto in = dir / "input.json";
  std::ofstream(in) << (row.scene ? std::string(row.scene) : square());
  const auto [code, text] = run_paperfold(dir, "drag " + in.string() + " " + row.args + " -o " + (dir / row.output).string() +
                                                   " --report " + (dir / "report.json").string());
  EXPECT_EQ(code, 2) << row.name << ": " << text;
  EXPECT_NE(text.find(std::string("[") + row.code + "]"), std::string::npos) << row.name << ": " << text;
  EXPECT_FALSE(std::filesystem::exists(dir / row.output));
  EXPECT_FALSE(std::filesystem::exists(dir / "report.json"));
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Table, DragBadInput, ::testing::Range<size_t>(0, drag_rows().size()),
                         [](const auto& info) { return std::string(drag_rows()[info.param].name); });

// `paperfold animate` rows: bad keyframes and arguments exit 2 with a [code] and write nothing.
std::string keyed_square(const std::string& keyframes) {
  return R"({"pattern": [[0,0],[1,0],[1,1],[0,1]], "contour": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "keyframes": )" + keyframes + "}";
}
const char* kFlatKey = R"([[0,0,0],[1,0,0],[1,1,0],[0,1,0]])";

struct AnimateRow {
  const char* name;
  std::string scene;
  const char* args;  // after `paperfold animate SCENE`
  const char* code;
};

const std::vector<AnimateRow>& animate_rows() {
  static const std::vector<AnimateRow> r = {
      {"no_keyframes", square(), "-o out.glb", "no_keyframes"},
      {"one_keyframe", keyed_square(std::string(R"([{"time": 0, "contour": )") + kFlatKey + "}]"), "-o out.glb", "bad_keyframes"},
      {"times_not_increasing",
       keyed_square(std::string(R"([{"time": 1, "contour": )") + kFlatKey + R"(}, {"time": 1, "contour": )" + kFlatKey + "}]"),
       "-o out.glb", "keyframe_order"},
      {"keyframe_point_count", keyed_square(std::string(R"([{"time": 0, "contour": )") + kFlatKey +
                                            R"(}, {"time": 1, "contour": [[0,0,0],[1,0,0],[1,1,0]]}])"),
       "-o out.glb", "count_mismatch"},
      {"huge_keyframe_coordinate", keyed_square(std::string(R"([{"time": 0, "contour": )") + kFlatKey +
                                                R"(}, {"time": 1, "contour": [[0,0,0],[1,0,0],[1,1,1e300],[0,1,0]]}])"),
       "-o out.glb", "non_finite"},
      {"keyframes_not_an_array", keyed_square(R"("soon")"), "-o out.glb", "wrong_type"},
      {"keyframe_without_time", keyed_square(std::string(R"([{"contour": )") + kFlatKey + "}]"), "-o out.glb", "wrong_type"},
      {"zero_fps", keyed_square(std::string(R"([{"time": 0, "contour": )") + kFlatKey + R"(}, {"time": 1, "contour": )" + kFlatKey + "}]"),
       "--fps 0 -o out.glb", "bad_fps"},
      {"plain_obj", keyed_square(std::string(R"([{"time": 0, "contour": )") + kFlatKey + R"(}, {"time": 1, "contour": )" + kFlatKey + "}]"),
       "-o out.obj", "unknown_extension"},
      {"ply", keyed_square(std::string(R"([{"time": 0, "contour": )") + kFlatKey + R"(}, {"time": 1, "contour": )" + kFlatKey + "}]"),
       "-o out.glb -o out.ply", "unknown_extension"},
      {"fold_sweep_beyond_one", square_with(R"("creases": [{"pattern": [[0, 0.5], [1, 0.5]], "assignment": "V"}])"),
       "--fold-sweep 0,2 -o out.glb", "bad_sweep"},
      {"fold_sweep_one_number", square_with(R"("creases": [{"pattern": [[0, 0.5], [1, 0.5]], "assignment": "V"}])"),
       "--fold-sweep 0.5 -o out.glb", "bad_sweep"},
      {"fold_sweep_zero_duration", square_with(R"("creases": [{"pattern": [[0, 0.5], [1, 0.5]], "assignment": "V"}])"),
       "--fold-sweep 0,1 --duration 0 -o out.glb", "bad_sweep"},
      {"fold_sweep_without_creases", square(), "--fold-sweep 0,1 -o out.glb", "not_a_crease_pattern"},
  };
  return r;
}

class AnimateBadInput : public ::testing::TestWithParam<size_t> {};

TEST_P(AnimateBadInput, ExitsTwoWithItsCodeAndWritesNothing) {
  const AnimateRow& row = animate_rows()[GetParam()];
  const auto dir = fresh_dir(std::string("animate_") + row.name);
  const auto in = dir / "input.json";
  std::ofstream(in) << row.scene;
  std::string args = row.args;
  for (const char* f : {"out.glb", "out.obj", "out.ply"})
    if (auto at = args.find(f); at != std::string::npos) args.replace(at, std::strlen(f), (dir / f).string());
  const auto [code, text] = run_paperfold(dir, "animate " + in.string() + " " + args + " --report " + (dir / "report.json").string());
  EXPECT_EQ(code, 2) << row.name << ": " << text;
  EXPECT_NE(text.find(std::string("[") + row.code + "]"), std::string::npos) << row.name << ": " << text;
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    files += e.path().filename() != "input.json" && e.path().filename() != "stderr.txt";
  EXPECT_EQ(files, 0u) << row.name << ": nothing written";
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Table, AnimateBadInput, ::testing::Range<size_t>(0, animate_rows().size()),
                         [](const auto& info) { return std::string(animate_rows()[info.param].name); });

}  // namespace

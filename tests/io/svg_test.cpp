// SVG crease patterns in Origami Simulator's convention: borders chained from black strokes of any
// shape, colour syntax and transform; creases kept with their opacity; refusals that name the stroke.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "core/examples/examples.h"
#include "core/fold.h"
#include "core/sheet/scene.h"
#include "io/mesh_formats.h"
#include "io/svg_format.h"
#include "io/svg_paths.h"

using namespace paperfold;

namespace {

io::SvgCreasePattern parse(const std::string& body, const std::string& head = "") {
  return io::parse_svg_crease_pattern("<svg xmlns=\"http://www.w3.org/2000/svg\">" + head + body + "</svg>", "t.svg");
}
std::string code(const io::SvgCreasePattern& P) { return P.load.errors.empty() ? "" : P.load.errors[0].code; }
std::string text(const io::SvgCreasePattern& P) { return P.load.errors.empty() ? "" : P.load.errors[0].text; }

}  // namespace

TEST(SvgPaths, RelativeAndAbsoluteCommandsAndCurvesFlattenedToTheirTolerance) {
  auto l = io::svg::parse_path("M 0 0 L 4 0 l 0 3 H 0 Z");
  ASSERT_EQ(l.size(), 1u);
  EXPECT_TRUE(l[0].closed);
  EXPECT_EQ(l[0].points, (std::vector<Vec2>{{0, 0}, {4, 0}, {4, 3}, {0, 3}}));
  // Numbers packed as SVG allows: "1.5.5" is 1.5 then .5, "2-1" is 2 then -1.
  l = io::svg::parse_path("m1.5.5l2-1v1h-2z");
  // (its last point is its first again: Z closes it without a repeated point)
  ASSERT_EQ(l[0].points.size(), 3u);
  EXPECT_EQ(l[0].points[1], Vec2(3.5, -0.5));
  EXPECT_EQ(l[0].points[2], Vec2(3.5, 0.5));
  // A unit circle as two arcs (chords of 2): every point on it, no segment farther from it than
  // 0.1 % of the chord, so the area is within 2/3 × 0.002 × 2π of π.
  l = io::svg::parse_path("M 1 0 A 1 1 0 0 1 -1 0 A 1 1 0 0 1 1 0 Z");
  ASSERT_EQ(l.size(), 1u);
  double area = 0;
  const auto& p = l[0].points;
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(p[i].norm(), 1, 1e-9);
    EXPECT_GT((0.5 * (p[i] + p[(i + 1) % p.size()])).norm(), 1 - 2e-3 - 1e-12);
    area += 0.5 * (p[i].x() * p[(i + 1) % p.size()].y() - p[i].y() * p[(i + 1) % p.size()].x());
  }
  EXPECT_NEAR(std::abs(area), std::numbers::pi, 2.0 / 3 * 2e-3 * 2 * std::numbers::pi);
  // A cubic (a quarter circle's usual approximation) and a quadratic: the polyline stays within
  // 0.1 % of the control polygon's length of the curve.
  l = io::svg::parse_path("M 1 0 C 1 0.5523 0.5523 1 0 1 Q -1 1 -1 0");
  EXPECT_GT(l[0].points.size(), 8u);
  for (size_t i = 0; i < l[0].points.size() / 2; ++i) EXPECT_NEAR(l[0].points[i].norm(), 1, 2e-3);
  EXPECT_THROW(io::svg::parse_path("M 0 0 L 1"), io::svg::SyntaxError);
  EXPECT_THROW(io::svg::parse_path("M 0 0 X 1 1"), io::svg::SyntaxError);
}

TEST(SvgPaths, TransformsAndColours) {
  const auto t = io::svg::parse_transform("translate(10, 0) scale(2) rotate(90)");
  EXPECT_TRUE((t(Vec2(1, 0)) - Vec2(10, 2)).norm() < 1e-12);
  const auto r = io::svg::parse_transform("rotate(180 1 1)");
  EXPECT_TRUE((r(Vec2(0, 0)) - Vec2(2, 2)).norm() < 1e-12);
  EXPECT_TRUE((io::svg::parse_transform("matrix(1 0 0 1 3 4)")(Vec2(0, 0)) - Vec2(3, 4)).norm() < 1e-12);
  EXPECT_THROW(io::svg::parse_transform("spin(3)"), io::svg::SyntaxError);
  using io::svg::classify;
  using io::svg::parse_color;
  using io::svg::StrokeRole;
  EXPECT_EQ(classify(*parse_color("#000")), StrokeRole::Border);
  EXPECT_EQ(classify(*parse_color("#FF0000")), StrokeRole::Mountain);
  EXPECT_EQ(classify(*parse_color("blue")), StrokeRole::Valley);
  EXPECT_EQ(classify(*parse_color("rgb(255, 0, 255)")), StrokeRole::Undriven);
  EXPECT_EQ(classify(*parse_color("rgb(100%, 100%, 0%)")), StrokeRole::Facet);
  EXPECT_EQ(classify(*parse_color("#00ff00")), StrokeRole::Cut);
  EXPECT_EQ(classify(*parse_color("#888888")), StrokeRole::Other);
  EXPECT_FALSE(parse_color("none"));
}

TEST(SvgCreasePattern, BlackStrokesInAnyPiecesChainIntoTheBorder) {
  // A U drawn as shuffled, reversed black lines in a group with a transform; stroke given every way.
  const std::string head = "<style>.b{stroke:#000000;fill:none}</style>";
  const std::string body = R"svg(<g transform="translate(100 50) scale(10)">
      <line class="b" x1="3" y1="0" x2="0" y2="0"/>
      <line stroke="black" x1="0" y1="2" x2="0" y2="0"/>
      <polyline style="stroke: #000; fill: none" points="3,0 3,2 2,2 2,0.8"/>
      <path stroke="rgb(0,0,0)" d="M 2 0.8 H 1 v 1.2 L 0 2"/>
      <line stroke="#ff0000" stroke-opacity="0.5" x1="0" y1="1.5" x2="1" y2="1.5"/>
      <line style="stroke:#0000ff;opacity:0.25" x1="2" y1="1.5" x2="3" y2="1.5"/>
      <line stroke="magenta" x1="0.5" y1="0" x2="0.5" y2="0.8"/>
      <line stroke="yellow" x1="1" y1="0" x2="2" y2="0.8"/>
    </g>)svg";
  const io::SvgCreasePattern P = parse(body, head);
  ASSERT_TRUE(P.load.ok()) << text(P);
  const Scene& s = *P.load.scene;
  EXPECT_EQ(s.pattern.size(), 8u);
  EXPECT_NEAR(std::abs(signed_area(s.pattern)), 100 * (3 * 2 - 1 * 1.2), 1e-9);
  EXPECT_TRUE(validate_scene(s, FoldOptions{}).ok());
  for (const Vec2& p : s.pattern) EXPECT_LE(p.y(), -50 + 1e-9) << "y flipped: SVG's y points down";
  ASSERT_EQ(P.creases.size(), 4u);
  EXPECT_EQ(P.creases[0].assignment, 'M');
  EXPECT_NEAR(P.creases[0].angle_degrees, 90, 1e-9);
  EXPECT_EQ(P.creases[1].assignment, 'V');
  EXPECT_NEAR(P.creases[1].angle_degrees, 45, 1e-9);
  EXPECT_EQ(P.creases[2].assignment, 'U');
  EXPECT_EQ(P.creases[3].assignment, 'F');
  EXPECT_TRUE((P.creases[0].pattern[0] - Vec2(100, -65)).norm() < 1e-9);
  EXPECT_TRUE(fold(s, FoldOptions{}).ok);
  // As a scene, the strokes are prescribed creases: the flat sheet keeps its mountain and valley.
  const io::SceneLoad L = io::parse_svg_scene("<svg>" + head + body + "</svg>", "t.svg");
  ASSERT_TRUE(L.ok());
  ASSERT_EQ(L.scene->creases.size(), 4u);
  EXPECT_EQ(L.scene->creases[0].angle, 90);
  const FoldResult R = fold(*L.scene, FoldOptions{});
  ASSERT_TRUE(R.ok) << R.errors[0].text;
  // The magenta one ends inside the sheet (x = 0.5 at y = 0.8 is in the left arm): it stays flat, and said.
  EXPECT_EQ(R.prescribed_creases, 3);
  EXPECT_TRUE(std::any_of(R.warnings.begin(), R.warnings.end(), [](const Message& w) { return w.code == "crease_ends_inside"; }));
  int m = 0, v = 0;
  for (EdgeClass c : R.mesh.edge_class) m += c == EdgeClass::Mountain, v += c == EdgeClass::Valley;
  EXPECT_EQ(m, 1);
  EXPECT_EQ(v, 1);
}

TEST(SvgCreasePattern, ASheetReadFlatFoldsByItsAngles) {
  // A blue line at half opacity across a black square: a 90 degree valley, the far half turned up.
  io::SceneLoad L = io::parse_svg_scene(R"(<svg><rect stroke="#000" x="0" y="0" width="10" height="10"/>
      <line stroke="#0000ff" stroke-opacity="0.5" x1="5" y1="0" x2="5" y2="10"/></svg>)", "v.svg");
  ASSERT_TRUE(L.ok()) << L.errors[0].text;
  for (const Vec3& x : L.scene->contour) EXPECT_EQ(x.z(), 0);  // read flat; the fold turns it
  FoldOptions full;
  full.fold_amount = 1;
  const FoldResult R = fold(*L.scene, full);
  ASSERT_TRUE(R.ok);
  EXPECT_LT(R.stats.max_rel_edge_error, 1e-12);
  double extent = 0;  // one half turned by 90 degrees stands 5 above (or below) the other
  for (const Vec3& x : R.mesh.position) extent = std::max(extent, std::abs(x.z()));
  EXPECT_NEAR(extent, 5, 1e-6);
  // Creases that meet inside the sheet fold too, by the crease solver.
  L = io::parse_svg_scene(R"(<svg><rect stroke="#000" x="0" y="0" width="10" height="10"/>
      <line stroke="#0000ff" stroke-opacity="0.5" x1="5" y1="0" x2="5" y2="10"/>
      <line stroke="#ff0000" stroke-opacity="0.5" x1="0" y1="5" x2="5" y2="5"/>
      <line stroke="#0000ff" stroke-opacity="0.5" x1="5" y1="5" x2="10" y2="5"/></svg>)", "x.svg");
  ASSERT_TRUE(L.ok());
  const FoldResult X = fold(*L.scene, FoldOptions{});
  ASSERT_TRUE(X.ok);
  EXPECT_TRUE(X.crease_pattern.solved && X.crease_pattern.report.converged);
  EXPECT_LT(X.stats.max_rel_edge_error, 1e-6);
}

TEST(SvgCreasePattern, ABlackRectIsABorderAndAPlainShapeIsAnOutline) {
  io::SvgCreasePattern P = parse(R"(<rect x="0" y="0" width="10" height="5" stroke="#000" fill="none"/>
                                    <path stroke="#f00" d="M 0 0 L 10 5"/>)");
  ASSERT_TRUE(P.load.ok()) << text(P);
  EXPECT_EQ(P.load.scene->pattern.size(), 4u);
  EXPECT_EQ(P.creases.size(), 1u);
  // No stroke colours at all: the first closed shape is the outline (as plain outline files are).
  P = parse(R"(<polygon points="0,0 10,0 10,5 0,5"/>)");
  ASSERT_TRUE(P.load.ok()) << text(P);
  EXPECT_EQ(P.load.scene->contour[2], Vec3(10, -5, 0));
  EXPECT_EQ(code(parse("<rect/>")), "no_outline");
}

TEST(SvgCreasePattern, OpenAndBranchingBordersAreRefusedByName) {
  io::SvgCreasePattern P = parse(R"(<line id="top" stroke="#000" x1="0" y1="0" x2="4" y2="0"/>
                                    <polyline stroke="#000" points="4,0 4,3 0,3"/>)");
  EXPECT_EQ(code(P), "open_border");
  EXPECT_NE(text(P).find("<line id=\"top\">"), std::string::npos) << text(P);
  EXPECT_NE(text(P).find("(0, 0)"), std::string::npos) << text(P);
  // A black chord across the sheet, border to border: the border branches at both its ends.
  P = parse(R"(<rect stroke="#000" x="0" y="0" width="4" height="3"/>
               <line id="chord" stroke="#000" x1="4" y1="0" x2="0" y2="3"/>)");
  EXPECT_EQ(code(P), "branching_border");
  EXPECT_NE(text(P).find("(4, 0)"), std::string::npos) << text(P);
  // A spur (black strokes from the border to a loose end) bounds no paper: left out, and said.
  P = parse(R"(<rect stroke="#000" x="0" y="0" width="4" height="3"/>
               <line id="spur" stroke="#000" x1="4" y1="0" x2="6" y2="-1"/><line stroke="#000" x1="6" y1="-1" x2="7" y2="-1"/>)");
  ASSERT_TRUE(P.load.ok()) << text(P);
  EXPECT_EQ(P.load.scene->pattern.size(), 4u);
  bool spur_said = false;
  for (const Message& m : P.load.warnings) spur_said |= m.code == "border_spur";
  EXPECT_TRUE(spur_said);
  P = parse(R"(<path id="p" stroke="#000" d="M 0 0 L 1 Z"/>)");
  EXPECT_EQ(code(P), "malformed_path");
  EXPECT_NE(text(P).find("<path id=\"p\">"), std::string::npos) << text(P);
  EXPECT_EQ(code(io::parse_svg_crease_pattern("<svg><rect", "t.svg")), "malformed_svg");
}

TEST(SvgCreasePattern, BlackLoopsInsideOthersAreHolesAndLoopsSideBySidePieces) {
  // A frame with a hole, and beside it a small square with a square hole holding a smaller square.
  io::SvgCreasePattern P = parse(R"(<rect stroke="#000" x="0" y="0" width="4" height="4"/><rect stroke="#000" x="1" y="1" width="1" height="1"/>
      <rect stroke="#000" x="6" y="0" width="3" height="3"/><rect stroke="#000" x="6.5" y="0.5" width="2" height="2"/>
      <rect stroke="#000" x="7" y="1" width="1" height="1"/>)");
  ASSERT_TRUE(P.load.ok()) << text(P);
  const Scene& s = *P.load.scene;
  EXPECT_EQ(s.pattern.size(), 4u);
  EXPECT_NEAR(std::abs(signed_area(s.pattern)), 16, 1e-12);  // the largest piece first
  ASSERT_EQ(s.holes.size(), 1u);
  EXPECT_NEAR(std::abs(signed_area(s.holes[0].pattern)), 1, 1e-12);
  ASSERT_EQ(s.pieces.size(), 2u);
  EXPECT_NEAR(std::abs(signed_area(s.pieces[0].pattern)), 9, 1e-12);
  ASSERT_EQ(s.pieces[0].holes.size(), 1u);
  EXPECT_NEAR(std::abs(signed_area(s.pieces[0].holes[0].pattern)), 4, 1e-12);
  EXPECT_NEAR(std::abs(signed_area(s.pieces[1].pattern)), 1, 1e-12);  // the square in the hole
  EXPECT_TRUE(s.pieces[1].holes.empty());
  bool said = false;
  for (const Message& m : P.load.warnings) said |= m.code == "border_loops" && m.text.find("3 pieces and 2 holes") != std::string::npos;
  EXPECT_TRUE(said);
  // Flat, it folds: three pieces, the one in the hole apart from the frame around it.
  const FoldResult R = fold(s, FoldOptions{});
  ASSERT_TRUE(R.ok) << (R.errors.empty() ? "" : R.errors[0].text);
  EXPECT_LT(R.stats.max_rel_edge_error, 1e-12);
  EXPECT_NEAR(R.stats.area_pattern, 16 - 1 + 9 - 4 + 1, 1e-9);
}

TEST(SvgCreasePattern, GreenStrokesCutASheetWithoutCreases) {
  // A slit from the left edge (its end within the tolerance of the border snaps onto it) and a slit inside.
  io::SceneLoad L = io::parse_svg_scene(R"(<svg><rect stroke="#000" x="0" y="0" width="10" height="10"/>
      <line stroke="#0f0" x1="0.005" y1="5" x2="4" y2="5"/><polyline stroke="#00ff00" fill="none" points="6,2 8,2 8,4"/></svg>)", "cut.svg");
  ASSERT_TRUE(L.ok()) << L.errors[0].text;
  ASSERT_EQ(L.scene->cuts.size(), 2u);
  EXPECT_EQ(L.scene->cuts[0].pattern[0], Vec2(0, -5));  // on the border (y flipped)
  EXPECT_EQ(L.scene->cuts[1].pattern.size(), 3u);
  const FoldResult R = fold(*L.scene, FoldOptions{});
  ASSERT_TRUE(R.ok) << R.errors[0].text;
  EXPECT_LT(R.stats.max_rel_edge_error, 1e-12);
  EXPECT_NEAR(R.stats.area_pattern, 100, 1e-9);
  // With creases the sheet folds by the crease solver, which opens the cuts: the flap below the slit
  // turns on the crease, and the lips part.
  L = io::parse_svg_scene(R"(<svg><rect stroke="#000" x="0" y="0" width="10" height="10"/>
      <line stroke="#0f0" x1="0" y1="5" x2="6" y2="5"/><line stroke="#00f" x1="6" y1="5" x2="6" y2="10"/></svg>)", "cut.svg");
  ASSERT_TRUE(L.ok());
  ASSERT_EQ(L.scene->cuts.size(), 1u);
  FoldOptions half;
  half.fold_amount = 0.5;
  const FoldResult C = fold(*L.scene, half);
  ASSERT_TRUE(C.ok) << C.errors[0].text;
  EXPECT_LT(C.stats.max_rel_edge_error, 1e-9);
  const Cut& lips = C.crease_pattern.folded_frame.cuts.at(0);
  EXPECT_GT((lips.left[0] - lips.right[0]).norm(), 1.0);  // the mouth opens
  // A cut from border to border would cut the crease pattern in two: it is left out, and said.
  L = io::parse_svg_scene(R"(<svg><rect stroke="#000" x="0" y="0" width="10" height="10"/>
      <line stroke="#0f0" x1="0" y1="5" x2="10" y2="5"/><line stroke="#f00" x1="7" y1="0" x2="7" y2="10"/></svg>)", "cut.svg");
  ASSERT_TRUE(L.ok());
  EXPECT_TRUE(L.scene->cuts.empty());
  bool said = false;
  for (const Message& m : L.warnings) said |= m.code == "cuts_ignored";
  EXPECT_TRUE(said);
}

TEST(SvgCreasePattern, PaperfoldsOwnExportRoundTrips) {
  // A non-convex sheet: its exported border comes back as the mesh's border loop (scaled), and every
  // crease with its fold angle from the stroke opacity.
  const ExampleScene ex = make_example("letter-u", 48);
  const FoldResult R = fold(ex.scene, FoldOptions{});
  ASSERT_TRUE(R.ok);
  const io::SvgCreasePattern P = io::parse_svg_crease_pattern(io::mesh_to_svg(R.mesh, R.tree, false), "u.svg");
  ASSERT_TRUE(P.load.ok()) << text(P);
  const Scene& s = *P.load.scene;
  int boundary = 0, creases = 0;
  for (size_t e = 0; e < R.mesh.edges.size(); ++e) {
    boundary += R.mesh.edge_class[e] == EdgeClass::Boundary;
    creases += R.mesh.edge_class[e] == EdgeClass::Mountain || R.mesh.edge_class[e] == EdgeClass::Valley;
  }
  ASSERT_EQ(int(s.pattern.size()), boundary);
  ASSERT_EQ(int(P.creases.size()), creases);
  // The export scales the pattern to 960 units across: the similarity maps mesh point 0 and its match.
  Eigen::AlignedBox2d box, back;
  for (const Vec2& p : ex.scene.pattern) box.extend(p);
  for (const Vec2& p : s.pattern) back.extend(p);
  const double k = back.sizes().maxCoeff() / box.sizes().maxCoeff();
  EXPECT_NEAR(std::abs(signed_area(s.pattern)), k * k * std::abs(signed_area(ex.scene.pattern)), 1e-6 * k * k);
  for (const Vec2& q : s.pattern) {
    const Vec2 p = box.min() + (q - back.min()) / k;
    double d = 1e9;
    for (const Vec2& m : ex.scene.pattern) d = std::min(d, (m - p).norm());
    EXPECT_LT(d, 1e-6) << "a border point that is no contour point";
  }
  // Each crease stroke is a mesh crease edge; its opacity gives back the fold angle (to 0.02°).
  for (const io::SvgCrease& c : P.creases) {
    ASSERT_EQ(c.pattern.size(), 2u);
    const Vec2 a = box.min() + (c.pattern[0] - back.min()) / k, b = box.min() + (c.pattern[1] - back.min()) / k;
    bool found = false;
    for (size_t e = 0; e < R.mesh.edges.size() && !found; ++e) {
      const Vec2 &u = R.mesh.pattern[R.mesh.edges[e][0]], &v = R.mesh.pattern[R.mesh.edges[e][1]];
      if (std::min((u - a).norm() + (v - b).norm(), (u - b).norm() + (v - a).norm()) > 1e-6) continue;
      found = true;
      EXPECT_EQ(c.assignment, R.mesh.edge_class[e] == EdgeClass::Mountain ? 'M' : 'V');
      EXPECT_NEAR(c.angle_degrees, std::abs(R.mesh.edge_dihedral[e]) * 180 / std::numbers::pi, 0.02);
    }
    EXPECT_TRUE(found) << c.stroke;
  }
}

// Crease patterns with no rigid state half way (Origami Simulator's single square twist and
// flapping bird, the FOLD crane) open visibly folded, with exact edges, rather than held flat: the
// sheet's thickness (its spread off its best plane) is a good share of its diagonal.
TEST(SvgCreasePattern, PatternsWithNoRigidStateOpenVisiblyFolded) {
  const std::filesystem::path shared = std::filesystem::path(PAPERFOLD_SOURCE_DIR) / ".." / "shared";
  const std::vector<std::filesystem::path> files = {shared / "svg-examples" / "Origami__singlesquaretwist.svg",
                                                    shared / "svg-examples" / "Origami__flappingBird.svg",
                                                    shared / "fold-examples" / "crane-cp.fold"};
  for (const std::filesystem::path& f : files) {
    if (!std::filesystem::exists(f)) GTEST_SKIP() << "no shared examples";
    const io::SceneLoad L = io::load_any_scene(f.string());
    ASSERT_TRUE(L.ok()) << f;
    FoldOptions o = L.scene->settings;
    o.fold_amount = 0.5;
    const FoldResult R = fold(*L.scene, o);
    ASSERT_TRUE(R.ok && R.crease_pattern.solved) << f;
    const CreaseSolveReport& S = R.crease_pattern.report;
    EXPECT_TRUE(S.converged) << f;
    EXPECT_LT(S.max_edge_error, 1e-6) << f;
    EXPECT_FALSE(S.rigid) << f << ": no rigid state folds it half way";
    EXPECT_LT(S.facet_bending_max, 180.0) << f;
    Eigen::Matrix3Xd X(3, R.mesh.position.size());
    for (size_t v = 0; v < R.mesh.position.size(); ++v) X.col(v) = R.mesh.position[v];
    const Eigen::Matrix3Xd centred = X.colwise() - X.rowwise().mean();
    const double thickness = std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(centred * centred.transpose() / double(X.cols())).eigenvalues()[0]);
    Eigen::AlignedBox2d box;
    for (const Vec2& p : L.scene->pattern) box.extend(p);
    EXPECT_GT(thickness / box.diagonal().norm(), 0.03) << f;
  }
}

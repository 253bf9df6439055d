#include "io/svg_format.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <pugixml.hpp>
#include <set>
#include <sstream>
#include <unordered_map>

#include "core/sheet/pieces.h"
#include "core/sheet/polygon.h"
#include "io/sheet_cuts.h"
#include "io/svg_paths.h"

namespace paperfold::io {
namespace {

using svg::Affine;
using svg::Polyline;
using svg::StrokeRole;

constexpr int kMaxDepth = 200;

// The stroke an element draws with: colour (as written) and opacity, inherited down the groups.
struct Style {
  std::string stroke;       // empty: not set
  double stroke_opacity = 1;
  double opacity = 1;       // group opacities multiply down the tree
};

// One drawn element, in document coordinates.
struct Shape {
  std::vector<Polyline> lines;
  StrokeRole role = StrokeRole::Other;
  bool stroked = false;     // it has a stroke colour
  double opacity = 1;       // stroke-opacity × opacity
  std::string where;        // "<line id="a"> (element 7)"
};

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// "prop: value; prop: value" into pairs, in order.
std::vector<std::pair<std::string, std::string>> declarations(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ';')) {
    const size_t colon = item.find(':');
    if (colon == std::string::npos) continue;
    out.emplace_back(trim(item.substr(0, colon)), trim(item.substr(colon + 1)));
  }
  return out;
}

// Class rules of every <style> block (".a, .b { ... }"); other selectors are left out.
using ClassRules = std::map<std::string, std::vector<std::pair<std::string, std::string>>>;
void read_css(const std::string& css_raw, ClassRules& rules) {
  std::string css;
  for (size_t i = 0; i < css_raw.size(); ++i) {  // drop comments
    if (css_raw.compare(i, 2, "/*") == 0) {
      const size_t e = css_raw.find("*/", i + 2);
      if (e == std::string::npos) break;
      i = e + 1;
    } else {
      css.push_back(css_raw[i]);
    }
  }
  size_t i = 0;
  while (true) {
    const size_t open = css.find('{', i);
    if (open == std::string::npos) break;
    const size_t close = css.find('}', open);
    if (close == std::string::npos) break;
    const auto decls = declarations(css.substr(open + 1, close - open - 1));
    std::istringstream sel(css.substr(i, open - i));
    std::string one;
    while (std::getline(sel, one, ',')) {
      one = trim(one);
      const size_t dot = one.rfind('.');
      if (dot == std::string::npos || one.find_first_of(" >+~:[", dot) != std::string::npos) continue;
      auto& r = rules[one.substr(dot + 1)];
      r.insert(r.end(), decls.begin(), decls.end());
    }
    i = close + 1;
  }
}

void apply(Style& s, const std::string& prop, const std::string& value) {
  auto number = [&](double& out) {
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (end != value.c_str() && std::isfinite(v)) out = std::clamp(*end == '%' ? v / 100 : v, 0.0, 1.0);
  };
  if (prop == "stroke") s.stroke = value;
  else if (prop == "stroke-opacity") number(s.stroke_opacity);
  else if (prop == "opacity") {
    double o = 1;
    number(o);
    s.opacity *= o;
  }
}

class Reader {
 public:

  // Fills shapes_ from the document; false with error_ set on bad content.
  bool read(const pugi::xml_node& root) {
    for (const auto& st : root.select_nodes("//*[local-name()='style']")) read_css(st.node().child_value(), rules_);
    Style s;
    return walk(root, Affine{}, s, 0);
  }
  std::vector<Shape> shapes_;
  std::string code_, error_;

 private:
  ClassRules rules_;
  int elements_ = 0;
  int uses_ = 0;
  static constexpr int kMaxUses = 100000;  // a <use> of a group of <use>s of ... stays bounded

  static std::string local(const char* name) {
    std::string n = name;
    const size_t colon = n.find(':');
    return colon == std::string::npos ? n : n.substr(colon + 1);
  }
  bool fail(const std::string& code, const std::string& msg) {
    code_ = code;
    error_ = msg;
    return false;
  }
  static double num(const pugi::xml_node& n, const char* attr) { return std::strtod(n.attribute(attr).value(), nullptr); }

  bool walk(const pugi::xml_node& node, const Affine& parent, const Style& inherited, int depth) {
    if (depth > kMaxDepth) return fail("too_deep", "groups nested more than " + std::to_string(kMaxDepth) + " deep");
    for (pugi::xml_node n = node.first_child(); n; n = n.next_sibling())
      if (n.type() == pugi::node_element && !element(n, parent, inherited, depth, false)) return false;
    return true;
  }

  // One element and what it draws. `referenced`: reached through a <use>, so a <symbol> draws too.
  bool element(const pugi::xml_node& n, const Affine& parent, const Style& inherited, int depth, bool referenced) {
    if (depth > kMaxDepth) return fail("too_deep", "groups and uses nested more than " + std::to_string(kMaxDepth) + " deep");
    {
      const std::string tag = local(n.name());
      static const std::set<std::string> skipped{"defs", "clipPath", "mask", "symbol", "marker", "pattern",
                                                 "style", "metadata", "title", "desc", "text", "linearGradient",
                                                 "radialGradient", "filter", "foreignObject"};
      if (skipped.count(tag) && !(referenced && tag == "symbol")) return true;
      ++elements_;
      std::string where = "<" + tag;
      if (const char* id = n.attribute("id").value(); *id) where += std::string(" id=\"") + id + "\"";
      where += "> (element " + std::to_string(elements_) + ")";
      Affine M = parent;
      Style s = inherited;
      try {
        if (auto t = n.attribute("transform")) M = parent * svg::parse_transform(t.value());
      } catch (const svg::SyntaxError& e) {
        return fail("malformed_transform", where + ": " + e.what());
      }
      for (const char* p : {"stroke", "stroke-opacity", "opacity"})
        if (auto a = n.attribute(p)) apply(s, p, trim(a.value()));
      std::istringstream classes(n.attribute("class").value());
      for (std::string c; classes >> c;)
        if (auto it = rules_.find(c); it != rules_.end())
          for (const auto& [p, v] : it->second) apply(s, p, v);
      for (const auto& [p, v] : declarations(n.attribute("style").value())) apply(s, p, v);
      if (tag == "g" || tag == "svg" || tag == "a" || tag == "switch" || tag == "symbol") return walk(n, M, s, depth + 1);
      if (tag == "use") {
        // A copy of the element it names (#id), moved by its x and y.
        const char* href = n.attribute("href").value();
        if (!*href) href = n.attribute("xlink:href").value();
        if (*href != '#') return true;
        const pugi::xml_node target = n.root().find_node([&](const pugi::xml_node& t) {
          return t.type() == pugi::node_element && std::string(t.attribute("id").value()) == href + 1;
        });
        if (!target) return true;
        if (++uses_ > kMaxUses) return fail("too_many_uses", where + ": more than " + std::to_string(kMaxUses) + " <use> copies");
        Affine T;
        T.e = num(n, "x"), T.f = num(n, "y");
        return element(target, M * T, s, depth + 1, true);
      }
      Shape shape;
      shape.where = where;
      try {
        if (tag == "rect") {
          const double x = num(n, "x"), y = num(n, "y"), w = num(n, "width"), h = num(n, "height");
          double rx = num(n, "rx"), ry = num(n, "ry");
          if (!n.attribute("rx")) rx = ry;
          if (!n.attribute("ry")) ry = rx;
          rx = std::clamp(rx, 0.0, w / 2), ry = std::clamp(ry, 0.0, h / 2);
          if (w > 0 && h > 0 && (rx > 0 && ry > 0)) {
            // Rounded corners: the outline as path data with quarter arcs.
            std::ostringstream d;
            d.precision(17);
            d << "M" << x + rx << "," << y << " H" << x + w - rx << " A" << rx << "," << ry << " 0 0 1 " << x + w << ","
              << y + ry << " V" << y + h - ry << " A" << rx << "," << ry << " 0 0 1 " << x + w - rx << "," << y + h
              << " H" << x + rx << " A" << rx << "," << ry << " 0 0 1 " << x << "," << y + h - ry << " V" << y + ry
              << " A" << rx << "," << ry << " 0 0 1 " << x + rx << "," << y << " Z";
            shape.lines = svg::parse_path(d.str());
          } else if (w > 0 && h > 0) {
            shape.lines.push_back({{{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}}, true});
          }
        } else if (tag == "circle" || tag == "ellipse") {
          const double cx = num(n, "cx"), cy = num(n, "cy");
          const double rx = tag == "circle" ? num(n, "r") : num(n, "rx"), ry = tag == "circle" ? rx : num(n, "ry");
          if (rx > 0 && ry > 0) {
            std::ostringstream d;  // two half arcs
            d.precision(17);
            d << "M" << cx - rx << "," << cy << " A" << rx << "," << ry << " 0 1 0 " << cx + rx << "," << cy << " A" << rx
              << "," << ry << " 0 1 0 " << cx - rx << "," << cy << " Z";
            shape.lines = svg::parse_path(d.str());
          }
        } else if (tag == "line") {
          shape.lines.push_back({{{num(n, "x1"), num(n, "y1")}, {num(n, "x2"), num(n, "y2")}}, false});
        } else if (tag == "polyline" || tag == "polygon") {
          shape.lines.push_back({svg::parse_points(n.attribute("points").value()), tag == "polygon"});
        } else if (tag == "path") {
          shape.lines = svg::parse_path(n.attribute("d").value());
        } else {
          return true;  // images and the like: not crease-pattern strokes
        }
      } catch (const svg::SyntaxError& e) {
        return fail("malformed_path", where + ": " + e.what());
      }
      for (auto& l : shape.lines)
        for (Vec2& p : l.points) {
          p = M(p);
          if (!p.allFinite()) return fail("non_finite", where + ": a coordinate is not a finite number (after its transforms)");
        }
      shape.opacity = s.stroke_opacity * s.opacity;
      if (const auto c = svg::parse_color(s.stroke)) {
        shape.stroked = true;
        shape.role = svg::classify(*c);
      }
      shapes_.push_back(std::move(shape));
    }
    return true;
  }
};

std::string at(const Vec2& p) {
  std::ostringstream o;
  o.precision(6);
  o << "(" << p.x() << ", " << p.y() << ")";
  return o.str();
}

// Chains the border segments into loops of points; an empty result with `error` set when the border
// is open or branches.
struct Border {
  std::vector<std::vector<Vec2>> loops;
  std::string code, error;
  int spurs = 0;  // black chains left out: loose at one end, they bound no paper
};
Border chain_border(const std::vector<Shape>& shapes, double tolerance) {
  Border B;
  std::vector<Vec2> node;
  struct Seg {
    int a, b, shape;
  };
  std::vector<std::array<Vec2, 2>> raw;
  std::vector<int> raw_shape;
  Eigen::AlignedBox2d box;
  for (size_t k = 0; k < shapes.size(); ++k) {
    if (shapes[k].role != StrokeRole::Border) continue;
    for (const Polyline& l : shapes[k].lines) {
      const size_t n = l.points.size();
      for (size_t i = 0; i + 1 < n + (l.closed ? 1 : 0); ++i) {
        raw.push_back({l.points[i], l.points[(i + 1) % n]});
        raw_shape.push_back(int(k));
        box.extend(l.points[i]);
      }
      for (const Vec2& p : l.points) box.extend(p);
    }
  }
  if (raw.empty()) return B;
  const double eps = std::max(tolerance * box.diagonal().norm(), 1e-12);
  // Points within eps are one node (a grid of 2 eps cells, neighbours searched).
  std::unordered_map<long long, std::vector<int>> grid;
  auto key = [&](long long i, long long j) { return (i << 32) ^ (j & 0xffffffffLL); };
  auto find_or_add = [&](const Vec2& p) {
    const long long ci = (long long)std::floor((p.x() - box.min().x()) / (2 * eps));
    const long long cj = (long long)std::floor((p.y() - box.min().y()) / (2 * eps));
    for (long long di = -1; di <= 1; ++di)
      for (long long dj = -1; dj <= 1; ++dj)
        if (auto it = grid.find(key(ci + di, cj + dj)); it != grid.end())
          for (int id : it->second)
            if ((node[id] - p).norm() <= eps) return id;
    node.push_back(p);
    grid[key(ci, cj)].push_back(int(node.size()) - 1);
    return int(node.size()) - 1;
  };
  std::vector<Seg> seg;
  for (size_t s = 0; s < raw.size(); ++s) seg.push_back({find_or_add(raw[s][0]), find_or_add(raw[s][1]), raw_shape[s]});
  // A stroke may end on another one's middle (a border drawn in pieces of different lengths): split
  // segments at the nodes on them, so that every meeting is at a node.
  std::set<std::pair<int, int>> edges;
  std::map<std::pair<int, int>, int> edge_shape;
  const bool split = double(seg.size()) * double(node.size()) <= 5e7;
  for (const Seg& s : seg) {
    if (s.a == s.b) continue;
    std::vector<std::pair<double, int>> on{{0.0, s.a}, {1.0, s.b}};
    if (split) {
      const Vec2 A = node[s.a], D = node[s.b] - A;
      const double len2 = D.squaredNorm();
      for (int v = 0; v < int(node.size()); ++v) {
        if (v == s.a || v == s.b) continue;
        const double t = (node[v] - A).dot(D) / len2;
        if (t <= 0 || t >= 1) continue;
        if ((A + t * D - node[v]).norm() <= eps) on.push_back({t, v});
      }
      std::sort(on.begin(), on.end());
    }
    for (size_t i = 0; i + 1 < on.size(); ++i) {
      const auto e = std::minmax(on[i].second, on[i + 1].second);
      if (edges.insert(e).second) edge_shape[e] = s.shape;
    }
  }
  std::vector<std::vector<int>> nb(node.size());
  for (const auto& [u, v] : edges) nb[u].push_back(v), nb[v].push_back(u);
  // A black spur (a chain of strokes from a loose end to a point where the border goes on both
  // ways) bounds no paper: it is left out, and said. A chain loose at both ends is an open border.
  for (int v = 0; v < int(node.size()); ++v) {
    if (nb[v].size() != 1) continue;
    std::vector<int> chain{v};
    int prev = v, cur = nb[v][0];
    while (nb[cur].size() == 2) {
      chain.push_back(cur);
      const int next = nb[cur][0] == prev ? nb[cur][1] : nb[cur][0];
      prev = cur;
      cur = next;
    }
    if (nb[cur].size() < 3) continue;  // loose at both ends
    ++B.spurs;
    chain.push_back(cur);
    for (size_t k = 0; k + 1 < chain.size(); ++k) {
      const int a = chain[k], b = chain[k + 1];
      nb[a].erase(std::find(nb[a].begin(), nb[a].end(), b));
      nb[b].erase(std::find(nb[b].begin(), nb[b].end(), a));
    }
  }
  for (int v = 0; v < int(node.size()); ++v) {
    if (nb[v].empty() || nb[v].size() == 2) continue;
    auto stroke = [&](int w) { return shapes[edge_shape[std::minmax(v, w)]].where; };
    if (nb[v].size() == 1) {
      B.code = "open_border";
      B.error = "the border is open: " + stroke(nb[v][0]) + " ends at " + at(node[v]) + " and no other black stroke goes on from there";
    } else {
      B.code = "branching_border";
      B.error = "the border branches at " + at(node[v]) + ": " + std::to_string(nb[v].size()) + " black strokes meet there (" +
                stroke(nb[v][0]) + ", " + stroke(nb[v][1]) + ", " + stroke(nb[v][2]) + (nb[v].size() > 3 ? ", ..." : "") + ")";
    }
    return B;
  }
  std::vector<char> seen(node.size(), 0);
  for (int s = 0; s < int(node.size()); ++s) {
    if (nb[s].empty() || seen[s]) continue;
    std::vector<Vec2> loop;
    int prev = -1, cur = s;
    while (!seen[cur]) {
      seen[cur] = 1;
      loop.push_back(node[cur]);
      const int next = nb[cur][0] == prev ? nb[cur][1] : nb[cur][0];
      prev = cur;
      cur = next;
    }
    B.loops.push_back(std::move(loop));
  }
  return B;
}

}  // namespace

SvgCreasePattern parse_svg_crease_pattern(const std::string& text, const std::string& source, double vertex_tolerance) {
  if (!(vertex_tolerance > 0)) vertex_tolerance = kSvgVertexTolerance;
  SvgCreasePattern out;
  SceneLoad& L = out.load;
  auto fail = [&](const std::string& code, const std::string& msg) {
    L.errors.push_back({Message::Severity::Error, code, source + ": " + msg, -1});
    return out;
  };
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
  if (!parsed) return fail("malformed_svg", std::string("not well-formed XML at byte ") + std::to_string(parsed.offset) + ": " + parsed.description());
  Reader R;
  if (!R.read(doc)) return fail(R.code_, R.error_);
  const Border border = chain_border(R.shapes_, vertex_tolerance);
  if (!border.code.empty()) return fail(border.code, border.error);
  // Black loops nested in others are holes, loops side by side pieces (core/sheet/pieces.h).
  std::vector<std::vector<Vec2>> loops = border.loops;
  if (loops.empty()) {
    // No black stroke: the first closed shape that is not a crease is the outline.
    for (const Shape& s : R.shapes_) {
      if (s.stroked && s.role != StrokeRole::Other) continue;
      for (const Polyline& l : s.lines)
        if (l.closed && l.points.size() >= 3 && loops.empty()) loops.push_back(l.points);
    }
    if (loops.empty())
      return fail("no_outline", "no black border strokes, and no closed shape (polygon, rect or closed path) to take as the outline");
  }
  const LoopNesting nesting = nest_loops(loops);
  // SVG y points down; the pattern's y points up. A flat sheet's contour is its pattern.
  auto flip = [&](int k, std::vector<Vec2>& pattern, std::vector<Vec3>& contour) {
    for (const Vec2& p : loops[k]) {
      pattern.emplace_back(p.x(), -p.y());
      contour.emplace_back(p.x(), -p.y(), 0.0);
    }
  };
  Scene s;
  s.name = source;
  size_t holes = 0;
  for (size_t p = 0; p < nesting.outlines.size(); ++p) {
    Piece piece;
    flip(nesting.outlines[p], piece.pattern, piece.contour);
    for (int k : nesting.holes[p]) {
      Hole h;
      flip(k, h.pattern, h.contour);
      piece.holes.push_back(std::move(h));
      ++holes;
    }
    if (p == 0) s.pattern = std::move(piece.pattern), s.contour = std::move(piece.contour), s.holes = std::move(piece.holes);
    else s.pieces.push_back(std::move(piece));
  }
  L.scene = std::move(s);
  if (loops.size() > 1)
    L.warnings.push_back({Message::Severity::Warning, "border_loops",
                          source + ": the black border has " + std::to_string(loops.size()) + " loops: " +
                              std::to_string(nesting.outlines.size()) + (nesting.outlines.size() == 1 ? " piece" : " pieces") +
                              " and " + std::to_string(holes) + (holes == 1 ? " hole" : " holes"),
                          -1});
  L.warnings.push_back({Message::Severity::Warning, "flat_only", source + ": an SVG crease pattern has no 3D positions; it is folded by its crease angles", -1});
  if (border.spurs > 0)
    L.warnings.push_back({Message::Severity::Warning, "border_spur",
                          source + ": " + std::to_string(border.spurs) +
                              (border.spurs == 1 ? " black stroke leads" : " black strokes lead") +
                              " from the border to a loose end; left out (they bound no paper)",
                          -1});
  for (const Shape& sh : R.shapes_) {
    char a = 0;
    switch (sh.role) {
      case StrokeRole::Mountain: a = 'M'; break;
      case StrokeRole::Valley: a = 'V'; break;
      case StrokeRole::Undriven: a = 'U'; break;
      case StrokeRole::Facet: a = 'F'; break;
      case StrokeRole::Cut:
        for (const Polyline& l : sh.lines) {
          std::vector<Vec2> c;
          for (const Vec2& p : l.points) c.emplace_back(p.x(), -p.y());
          if (c.size() >= 2) out.cuts.push_back(std::move(c));
        }
        continue;
      default: continue;
    }
    for (const Polyline& l : sh.lines) {
      SvgCrease c;
      for (const Vec2& p : l.points) c.pattern.emplace_back(p.x(), -p.y());
      if (l.closed && !l.points.empty()) c.pattern.emplace_back(l.points[0].x(), -l.points[0].y());
      c.assignment = a;
      c.angle_degrees = (a == 'M' || a == 'V') ? std::clamp(sh.opacity, 0.0, 1.0) * 180.0 : 0.0;
      c.stroke = sh.where;
      if (c.pattern.size() >= 2) out.creases.push_back(std::move(c));
    }
  }
  // Crease points within the tolerance of the border lie on it (files round their coordinates).
  std::vector<const std::vector<Vec2>*> border_loops{&L.scene->pattern};
  for (const Hole& h : L.scene->holes) border_loops.push_back(&h.pattern);
  for (const Piece& piece : L.scene->pieces) {
    border_loops.push_back(&piece.pattern);
    for (const Hole& h : piece.holes) border_loops.push_back(&h.pattern);
  }
  Eigen::AlignedBox2d box;
  for (const auto* P : border_loops)
    for (const Vec2& p : *P) box.extend(p);
  const double eps = vertex_tolerance * box.diagonal().norm();
  int snapped = 0;
  std::vector<std::vector<Vec2>*> lines;
  for (SvgCrease& c : out.creases) lines.push_back(&c.pattern);
  for (auto& c : out.cuts) lines.push_back(&c);
  for (auto* line : lines)
    for (Vec2& p : *line) {
      double best = eps;
      Vec2 onto = p;
      for (const auto* loop : border_loops) {
        const std::vector<Vec2>& P = *loop;
        for (size_t i = 0; i < P.size(); ++i) {
          double t = 0;
          const double d = segment_distance(p, P[i], P[(i + 1) % P.size()], &t);
          if (d <= best && d > 0) best = d, onto = (1 - t) * P[i] + t * P[(i + 1) % P.size()];
        }
      }
      if (onto != p) p = onto, ++snapped;
    }
  L.scene->settings.crease_vertex_tolerance = vertex_tolerance;
  out.vertex_tolerance = eps;
  if (snapped > 0) {
    std::ostringstream t;
    t.precision(3);
    t << source << ": " << snapped << " crease end" << (snapped == 1 ? "" : "s") << " within the vertex tolerance ("
      << eps << " units, " << 100 * vertex_tolerance << " % of the diagonal) moved onto the border";
    L.warnings.push_back({Message::Severity::Warning, "vertex_tolerance", t.str(), -1});
  }
  return out;
}

SceneLoad parse_svg_scene(const std::string& text, const std::string& source, double vertex_tolerance) {
  SvgCreasePattern P = parse_svg_crease_pattern(text, source, vertex_tolerance);
  if (P.load.ok())
    for (const SvgCrease& c : P.creases) {
      Crease k;
      k.pattern = c.pattern;
      k.assignment = c.assignment;
      if (c.assignment == 'M' || c.assignment == 'V') k.angle = c.angle_degrees;
      P.load.scene->creases.push_back(std::move(k));
    }
  if (P.load.ok()) {  // flat: both lips of each cut lie where its pattern is
    std::vector<std::vector<Vec3>> lips;
    for (const auto& c : P.cuts) {
      lips.emplace_back();
      for (const Vec2& p : c) lips.back().emplace_back(p.x(), p.y(), 0.0);
    }
    add_cuts_if_taken(*P.load.scene, P.cuts, lips, source, "green cut stroke", P.load.warnings);
  }
  // No 3D positions: the sheet stays flat here, and the fold folds it by its crease angles to the
  // scene's fold amount (core/creases/crease_pattern).
  return std::move(P.load);
}

std::string mesh_to_svg(const FoldMesh& M, const SubdivisionTree& T, bool labels) {
  Eigen::AlignedBox2d box;
  for (const auto& p : M.pattern) box.extend(p);
  const double size = std::max(box.sizes().maxCoeff(), 1e-300);
  const double W = 1000.0, margin = 20.0, k = (W - 2 * margin) / size;
  const double H = box.sizes().y() * k + 2 * margin, Wd = box.sizes().x() * k + 2 * margin;
  auto X = [&](const Vec2& p) { return margin + (p.x() - box.min().x()) * k; };
  auto Y = [&](const Vec2& p) { return margin + (box.max().y() - p.y()) * k; };  // SVG y points down
  std::ostringstream o;
  o.precision(9);
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << Wd
    << "\" height=\"" << H << "\" viewBox=\"0 0 " << Wd << " " << H << "\">\n";
  o << "<!-- paperfold crease pattern: border black, mountain red dash-dot, valley blue dashed; a crease's "
       "stroke-opacity is its fold angle / 180 degrees (Origami Simulator's convention) -->\n";
  const char* style[3] = {"stroke=\"#000000\" stroke-width=\"2\"",
                          "stroke=\"#ff0000\" stroke-width=\"1.5\" stroke-dasharray=\"10 3 2 3\"",
                          "stroke=\"#0000ff\" stroke-width=\"1.5\" stroke-dasharray=\"6 4\""};
  const char* group[3] = {"border", "mountain", "valley"};
  for (int c = 0; c < 3; ++c) {
    o << "<g id=\"" << group[c] << "\" fill=\"none\" " << style[c] << ">\n";
    for (size_t e = 0; e < M.edges.size(); ++e) {
      if (int(M.edge_class[e]) != c) continue;
      const Vec2 &a = M.pattern[M.edges[e][0]], &b = M.pattern[M.edges[e][1]];
      o << "<line x1=\"" << X(a) << "\" y1=\"" << Y(a) << "\" x2=\"" << X(b) << "\" y2=\"" << Y(b) << "\"";
      if (c > 0) {
        const double share = std::clamp(std::abs(M.edge_dihedral[e]) / M_PI, 0.0, 1.0);
        o << " stroke-opacity=\"" << std::round(share * 1e4) / 1e4 << "\"";
      }
      o << "/>\n";
    }
    o << "</g>\n";
  }
  if (labels) {
    o << "<g id=\"labels\" font-family=\"sans-serif\" font-size=\"10\" fill=\"#333333\">\n";
    for (size_t e = 0; e < M.edges.size(); ++e) {
      if (M.edge_class[e] != EdgeClass::Mountain && M.edge_class[e] != EdgeClass::Valley) continue;
      const Vec2 m = 0.5 * (M.pattern[M.edges[e][0]] + M.pattern[M.edges[e][1]]);
      const int s = M.edge_split[e];
      o << "<text x=\"" << X(m) << "\" y=\"" << Y(m) << "\">" << std::lround(M.edge_dihedral[e] * 180 / M_PI) << "°";
      if (s >= 0 && s < int(T.splits.size())) o << " L" << T.splits[s].level;
      o << "</text>\n";
    }
    o << "</g>\n";
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace paperfold::io

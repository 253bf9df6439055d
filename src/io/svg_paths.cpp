#include "io/svg_paths.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <numbers>

namespace paperfold::io::svg {
namespace {

constexpr double kPi = std::numbers::pi;

// Reads numbers and command letters from path data or argument lists ("1.5.5" is 1.5 then .5,
// "1-2" is 1 then -2, as SVG allows).
class Scanner {
 public:
  explicit Scanner(const std::string& s) : s_(s) {}
  void skip() {
    while (i_ < s_.size() && (std::isspace(static_cast<unsigned char>(s_[i_])) || s_[i_] == ',')) ++i_;
  }
  bool done() {
    skip();
    return i_ >= s_.size();
  }
  bool at_number() {
    skip();
    if (i_ >= s_.size()) return false;
    const char c = s_[i_];
    return std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.';
  }
  char peek() {
    skip();
    return i_ < s_.size() ? s_[i_] : '\0';
  }
  char letter() { return s_[i_++]; }
  double number() {
    if (!at_number()) throw SyntaxError("a number was expected at character " + std::to_string(i_));
    size_t j = i_;
    if (s_[j] == '-' || s_[j] == '+') ++j;
    bool dot = false, digits = false;
    while (j < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[j])) || (s_[j] == '.' && !dot))) {
      dot |= s_[j] == '.';
      digits |= s_[j] != '.';
      ++j;
    }
    if (!digits) throw SyntaxError("a number was expected at character " + std::to_string(i_));
    if (j < s_.size() && (s_[j] == 'e' || s_[j] == 'E')) {
      size_t k = j + 1;
      if (k < s_.size() && (s_[k] == '-' || s_[k] == '+')) ++k;
      if (k < s_.size() && std::isdigit(static_cast<unsigned char>(s_[k]))) {
        j = k;
        while (j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]))) ++j;
      }
    }
    const double v = std::strtod(s_.substr(i_, j - i_).c_str(), nullptr);
    if (!std::isfinite(v)) throw SyntaxError("a number out of range at character " + std::to_string(i_));
    i_ = j;
    return v;
  }
  // An arc flag: a single 0 or 1 (may be written without separators: "a1 1 0 00 1 1").
  bool flag() {
    skip();
    if (i_ < s_.size() && (s_[i_] == '0' || s_[i_] == '1')) return s_[i_++] == '1';
    throw SyntaxError("an arc flag (0 or 1) was expected at character " + std::to_string(i_));
  }

 private:
  const std::string& s_;
  size_t i_ = 0;
};

// Appends the points of a cubic Bézier after p0, subdividing until its control points are within
// `tol` of the chord.
void flatten_cubic(const Vec2& p0, const Vec2& p1, const Vec2& p2, const Vec2& p3, double tol, int depth,
                   std::vector<Vec2>& out) {
  const Vec2 d = p3 - p0;
  const double len = d.norm();
  auto off = [&](const Vec2& p) {
    return len > 0 ? std::abs(d.x() * (p - p0).y() - d.y() * (p - p0).x()) / len : (p - p0).norm();
  };
  if (depth >= 16 || std::max(off(p1), off(p2)) <= tol) {
    out.push_back(p3);
    return;
  }
  const Vec2 a = 0.5 * (p0 + p1), b = 0.5 * (p1 + p2), c = 0.5 * (p2 + p3);
  const Vec2 ab = 0.5 * (a + b), bc = 0.5 * (b + c), m = 0.5 * (ab + bc);
  flatten_cubic(p0, a, ab, m, tol, depth + 1, out);
  flatten_cubic(m, bc, c, p3, tol, depth + 1, out);
}

// The elliptical arc from p0 to p1 (SVG implementation notes, F.6.5: endpoint to centre form).
void flatten_arc(const Vec2& p0, double rx, double ry, double phi_deg, bool large, bool sweep, const Vec2& p1,
                 double flatness, std::vector<Vec2>& out) {
  rx = std::abs(rx);
  ry = std::abs(ry);
  if (rx == 0 || ry == 0 || p0 == p1) {  // a straight line, as the spec says
    out.push_back(p1);
    return;
  }
  const double phi = phi_deg * kPi / 180, cp = std::cos(phi), sp = std::sin(phi);
  const Vec2 h = 0.5 * (p0 - p1);
  const Vec2 q(cp * h.x() + sp * h.y(), -sp * h.x() + cp * h.y());
  const double lambda = q.x() * q.x() / (rx * rx) + q.y() * q.y() / (ry * ry);
  if (lambda > 1) {
    rx *= std::sqrt(lambda);
    ry *= std::sqrt(lambda);
  }
  const double num = rx * rx * ry * ry - rx * rx * q.y() * q.y() - ry * ry * q.x() * q.x();
  const double den = rx * rx * q.y() * q.y() + ry * ry * q.x() * q.x();
  double k = den > 0 ? std::sqrt(std::max(0.0, num / den)) : 0;
  if (large == sweep) k = -k;
  const Vec2 cq(k * rx * q.y() / ry, -k * ry * q.x() / rx);
  const Vec2 c(cp * cq.x() - sp * cq.y() + 0.5 * (p0.x() + p1.x()), sp * cq.x() + cp * cq.y() + 0.5 * (p0.y() + p1.y()));
  auto angle = [](const Vec2& u, const Vec2& v) { return std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v)); };
  const Vec2 u((q.x() - cq.x()) / rx, (q.y() - cq.y()) / ry), v((-q.x() - cq.x()) / rx, (-q.y() - cq.y()) / ry);
  const double t1 = angle(Vec2(1, 0), u);
  double dt = angle(u, v);
  if (!sweep && dt > 0) dt -= 2 * kPi;
  if (sweep && dt < 0) dt += 2 * kPi;
  const double r = std::max(rx, ry), tol = std::max(flatness * (p1 - p0).norm(), 1e-12 * r);
  const double step = tol < r ? 2 * std::acos(1 - tol / r) : kPi / 2;
  const int n = std::clamp(int(std::ceil(std::abs(dt) / step)), 1, 1024);
  for (int i = 1; i <= n; ++i) {
    const double t = t1 + dt * i / n;
    const Vec2 e(rx * std::cos(t), ry * std::sin(t));
    out.push_back(i == n ? p1 : Vec2(cp * e.x() - sp * e.y() + c.x(), sp * e.x() + cp * e.y() + c.y()));
  }
}

}  // namespace

Affine Affine::operator*(const Affine& o) const {
  Affine r;
  r.a = a * o.a + c * o.b;
  r.b = b * o.a + d * o.b;
  r.c = a * o.c + c * o.d;
  r.d = b * o.c + d * o.d;
  r.e = a * o.e + c * o.f + e;
  r.f = b * o.e + d * o.f + f;
  return r;
}

double Affine::scale() const { return std::sqrt(std::abs(a * d - b * c)); }

Affine parse_transform(const std::string& text) {
  Affine m;
  size_t i = 0;
  while (true) {
    while (i < text.size() && (std::isspace(static_cast<unsigned char>(text[i])) || text[i] == ',')) ++i;
    if (i >= text.size()) break;
    size_t open = text.find('(', i), close = text.find(')', i);
    if (open == std::string::npos || close == std::string::npos || close < open)
      throw SyntaxError("a transform function without its parentheses");
    std::string name = text.substr(i, open - i);
    while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.pop_back();
    const std::string args_text = text.substr(open + 1, close - open - 1);
    Scanner sc(args_text);
    std::vector<double> v;
    while (!sc.done()) v.push_back(sc.number());
    Affine t;
    auto need = [&](size_t lo, size_t hi) {
      if (v.size() < lo || v.size() > hi) throw SyntaxError("transform " + name + " with " + std::to_string(v.size()) + " numbers");
    };
    if (name == "matrix") {
      need(6, 6);
      t = {v[0], v[1], v[2], v[3], v[4], v[5]};
    } else if (name == "translate") {
      need(1, 2);
      t.e = v[0];
      t.f = v.size() > 1 ? v[1] : 0;
    } else if (name == "scale") {
      need(1, 2);
      t.a = v[0];
      t.d = v.size() > 1 ? v[1] : v[0];
    } else if (name == "rotate") {
      if (v.size() != 1 && v.size() != 3) need(1, 1);
      const double r = v[0] * kPi / 180, cr = std::cos(r), sr = std::sin(r);
      t = {cr, sr, -sr, cr, 0, 0};
      if (v.size() == 3) {
        const Affine to{1, 0, 0, 1, v[1], v[2]}, back{1, 0, 0, 1, -v[1], -v[2]};
        t = to * t * back;
      }
    } else if (name == "skewX") {
      need(1, 1);
      t.c = std::tan(v[0] * kPi / 180);
    } else if (name == "skewY") {
      need(1, 1);
      t.b = std::tan(v[0] * kPi / 180);
    } else {
      throw SyntaxError("unknown transform '" + name + "'");
    }
    m = m * t;
    i = close + 1;
  }
  return m;
}

std::vector<Polyline> parse_path(const std::string& d, double flatness) {
  std::vector<Polyline> out;
  Scanner sc(d);
  Vec2 cur(0, 0), start(0, 0), last_ctrl(0, 0);
  char prev = 0;  // the previous command (upper case), for the reflected control points of S and T
  Polyline* open = nullptr;
  auto begin = [&](const Vec2& p) {
    out.push_back({{p}, false});
    open = &out.back();
  };
  auto line_to = [&](const Vec2& p) {
    if (!open) begin(cur);
    open->points.push_back(p);
    cur = p;
  };
  char cmd = 0;
  while (!sc.done()) {
    if (!sc.at_number()) {
      const char c = sc.peek();
      if (!std::isalpha(static_cast<unsigned char>(c))) throw SyntaxError(std::string("unexpected '") + c + "' in path data");
      cmd = sc.letter();
      if (!std::strchr("MmLlHhVvCcSsQqTtAaZz", cmd)) throw SyntaxError(std::string("unknown path command '") + cmd + "'");
      if (cmd == 'Z' || cmd == 'z') {
        if (open) {
          if (open->points.size() > 1 && open->points.back() == open->points.front()) open->points.pop_back();
          open->closed = true;
        }
        open = nullptr;
        cur = start;
        prev = 'Z';
        continue;
      }
    } else if (cmd == 0) {
      throw SyntaxError("path data starts with a number, not a command");
    } else if (cmd == 'Z' || cmd == 'z') {
      throw SyntaxError("numbers after a Z command");
    }
    const bool rel = std::islower(static_cast<unsigned char>(cmd));
    const Vec2 base = rel ? cur : Vec2(0, 0);
    auto point = [&] {
      const double x = sc.number(), y = sc.number();
      return Vec2(base + Vec2(x, y));
    };
    const char up = char(std::toupper(static_cast<unsigned char>(cmd)));
    switch (up) {
      case 'M': {
        const Vec2 p = point();
        begin(p);
        cur = start = p;
        cmd = rel ? 'l' : 'L';  // further pairs are line-tos
        break;
      }
      case 'L': line_to(point()); break;
      case 'H': line_to(Vec2((rel ? cur.x() : 0) + sc.number(), cur.y())); break;
      case 'V': line_to(Vec2(cur.x(), (rel ? cur.y() : 0) + sc.number())); break;
      case 'C':
      case 'S':
      case 'Q':
      case 'T': {
        Vec2 c1, c2, p;
        if (up == 'C') {
          c1 = point(), c2 = point(), p = point();
        } else if (up == 'S') {
          c1 = (prev == 'C' || prev == 'S') ? Vec2(2 * cur - last_ctrl) : cur;
          c2 = point(), p = point();
        } else {
          const Vec2 q = up == 'Q' ? point() : ((prev == 'Q' || prev == 'T') ? Vec2(2 * cur - last_ctrl) : cur);
          p = point();
          c1 = cur + 2.0 / 3.0 * (q - cur);  // the quadratic as a cubic
          c2 = p + 2.0 / 3.0 * (q - p);
          last_ctrl = q;
        }
        if (!open) begin(cur);
        const double poly = (c1 - cur).norm() + (c2 - c1).norm() + (p - c2).norm();
        flatten_cubic(cur, c1, c2, p, std::max(flatness * poly, 1e-300), 0, open->points);
        if (up == 'C' || up == 'S') last_ctrl = c2;
        cur = p;
        break;
      }
      case 'A': {
        const double rx = sc.number(), ry = sc.number(), rot = sc.number();
        const bool large = sc.flag(), sweep = sc.flag();
        const Vec2 p = point();
        if (!open) begin(cur);
        flatten_arc(cur, rx, ry, rot, large, sweep, p, flatness, open->points);
        cur = p;
        break;
      }
    }
    prev = up;
  }
  return out;
}

std::vector<Vec2> parse_points(const std::string& text) {
  Scanner sc(text);
  std::vector<Vec2> out;
  while (!sc.done()) {
    const double x = sc.number();
    if (sc.done()) throw SyntaxError("an odd count of numbers in points");
    out.emplace_back(x, sc.number());
  }
  return out;
}

std::optional<Vec3> parse_color(const std::string& raw) {
  std::string t;
  for (char c : raw)
    if (!std::isspace(static_cast<unsigned char>(c))) t.push_back(char(std::tolower(static_cast<unsigned char>(c))));
  if (t.empty() || t == "none") return std::nullopt;
  auto hex = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) ? c - '0' : c - 'a' + 10; };
  if (t[0] == '#') {
    for (size_t i = 1; i < t.size(); ++i)
      if (!std::isxdigit(static_cast<unsigned char>(t[i]))) return std::nullopt;
    if (t.size() == 4) return Vec3(hex(t[1]) / 15.0, hex(t[2]) / 15.0, hex(t[3]) / 15.0);
    if (t.size() == 7)
      return Vec3((16 * hex(t[1]) + hex(t[2])) / 255.0, (16 * hex(t[3]) + hex(t[4])) / 255.0,
                  (16 * hex(t[5]) + hex(t[6])) / 255.0);
    return std::nullopt;
  }
  if (t.rfind("rgb(", 0) == 0 && t.back() == ')') {
    Vec3 c;
    size_t i = 4;
    for (int k = 0; k < 3; ++k) {
      size_t j = i;
      while (j < t.size() - 1 && t[j] != ',') ++j;
      const std::string part = t.substr(i, j - i);
      if (part.empty()) return std::nullopt;
      char* end = nullptr;
      const double v = std::strtod(part.c_str(), &end);
      const bool percent = end && *end == '%';
      c[k] = std::clamp(percent ? v / 100 : v / 255, 0.0, 1.0);
      i = j + 1;
    }
    return c;
  }
  static const std::pair<const char*, Vec3> names[] = {
      {"black", {0, 0, 0}},   {"white", {1, 1, 1}},     {"red", {1, 0, 0}},         {"blue", {0, 0, 1}},
      {"lime", {0, 1, 0}},    {"green", {0, 0.5, 0}},   {"yellow", {1, 1, 0}},      {"magenta", {1, 0, 1}},
      {"fuchsia", {1, 0, 1}}, {"cyan", {0, 1, 1}},      {"aqua", {0, 1, 1}},        {"gray", {0.5, 0.5, 0.5}},
      {"grey", {0.5, 0.5, 0.5}}, {"orange", {1, 0.647, 0}}, {"purple", {0.5, 0, 0.5}}, {"navy", {0, 0, 0.5}},
      {"maroon", {0.5, 0, 0}}};
  for (const auto& [n, c] : names)
    if (t == n) return c;
  return std::nullopt;
}

StrokeRole classify(const Vec3& rgb) {
  static const std::pair<StrokeRole, Vec3> palette[] = {
      {StrokeRole::Border, {0, 0, 0}},   {StrokeRole::Mountain, {1, 0, 0}}, {StrokeRole::Valley, {0, 0, 1}},
      {StrokeRole::Undriven, {1, 0, 1}}, {StrokeRole::Facet, {1, 1, 0}},    {StrokeRole::Cut, {0, 1, 0}},
      {StrokeRole::Cut, {0, 0.5, 0}}};
  StrokeRole best = StrokeRole::Other;
  double dist = 0.35;  // a colour farther than this from all of them has no role
  for (const auto& [role, c] : palette) {
    const double d = (rgb - c).norm();
    if (d < dist) dist = d, best = role;
  }
  return best;
}

const char* to_string(StrokeRole r) {
  switch (r) {
    case StrokeRole::Border: return "border";
    case StrokeRole::Mountain: return "mountain";
    case StrokeRole::Valley: return "valley";
    case StrokeRole::Undriven: return "undriven";
    case StrokeRole::Facet: return "facet";
    case StrokeRole::Cut: return "cut";
    case StrokeRole::Other: return "other";
  }
  return "?";
}

}  // namespace paperfold::io::svg

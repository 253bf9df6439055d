#include "io/scene_json.h"

#include "io/files.h"
#include "io/json_read.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace paperfold::assets {
std::string_view default_json();
}

namespace paperfold::io {
namespace {

using json = nlohmann::json;

}  // namespace

// Deepest bracket nesting outside strings (so deeply nested input is refused before parsing).
int json_nesting_depth(const std::string& text) {
  int depth = 0, worst = 0;
  bool in_string = false, escape = false;
  for (char c : text) {
    if (in_string) {
      if (escape) escape = false;
      else if (c == '\\') escape = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    else if (c == '[' || c == '{') worst = std::max(worst, ++depth);
    else if (c == ']' || c == '}') --depth;
  }
  return worst;
}

namespace {

void line_column(const std::string& text, size_t byte, int& line, int& column) {
  line = 1;
  column = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') { ++line; column = 1; }
    else ++column;
  }
}

}  // namespace

Message file_error(const std::string& source, const std::string& code, const std::string& text, int index) {
  return {Message::Severity::Error, code, source + ": " + text, index};
}

std::optional<json> parse_json(const std::string& text, const std::string& source, std::vector<Message>& errors) {
  if (json_nesting_depth(text) > kMaxJsonNesting) {
    errors.push_back(file_error(source, "too_deep", "JSON nested deeper than " + std::to_string(kMaxJsonNesting) + " levels"));
    return std::nullopt;
  }
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    int line, col;
    line_column(text, e.byte > 0 ? e.byte - 1 : 0, line, col);
    std::string what = e.what();
    auto pos = what.find("syntax error");
    errors.push_back(file_error(source, "malformed_json",
                                "malformed JSON at line " + std::to_string(line) + ", column " + std::to_string(col) +
                                    ": " + (pos != std::string::npos ? what.substr(pos) : what)));
  } catch (const json::out_of_range& e) {  // e.g. 1e999: a number beyond double
    errors.push_back(file_error(source, "non_finite", std::string("a number is beyond the range of doubles: ") + e.what()));
  } catch (const json::exception& e) {
    errors.push_back(file_error(source, "malformed_json", std::string("malformed JSON: ") + e.what()));
  }
  return std::nullopt;
}

namespace {

bool read_point(const json& j, int dim, double* out) {
  if (!j.is_array() || int(j.size()) != dim) return false;
  for (int k = 0; k < dim; ++k) {
    if (!j[k].is_number()) return false;
    out[k] = j[k].get<double>();
  }
  return true;
}

}  // namespace

namespace {

// A list of loops, each {"pattern": [[x, y], ...], "contour": [[x, y, z], ...]} (holes, or pieces'
// outlines); `field` names them in messages.
template <class Bad>
bool read_loops(const json& list, const std::string& field, std::vector<Hole>& out, Bad& bad) {
  if (!list.is_array()) return bad("\"" + field + "\" must be an array of {\"pattern\", \"contour\"}", -1);
  for (size_t h = 0; h < list.size(); ++h) {
    const json& H = list[h];
    const std::string at = field + "[" + std::to_string(h) + "]";
    if (!H.is_object() || !H.contains("pattern") || !H["pattern"].is_array() || !H.contains("contour") || !H["contour"].is_array())
      return bad(at + " must be {\"pattern\": [[x, y], ...], \"contour\": [[x, y, z], ...]}", -1);
    Hole loop;
    for (size_t k = 0; k < H["pattern"].size(); ++k) {
      double v[2];
      if (!read_point(H["pattern"][k], 2, v)) return bad(at + ".pattern[" + std::to_string(k) + "] must be [x, y] numbers", -1);
      loop.pattern.emplace_back(v[0], v[1]);
    }
    for (size_t k = 0; k < H["contour"].size(); ++k) {
      double x[3];
      if (!read_point(H["contour"][k], 3, x)) return bad(at + ".contour[" + std::to_string(k) + "] must be [x, y, z] numbers", -1);
      loop.contour.emplace_back(x[0], x[1], x[2]);
    }
    out.push_back(std::move(loop));
  }
  return true;
}

// "creases": [{"pattern": [[x, y], ...], "assignment": "M"|"V"|"F"|"U", "angle": degrees}, ...],
// "holes": [{"pattern": [[x, y], ...], "contour": [[x, y, z], ...]}, ...],
// "cuts": [{"pattern": [[x, y], ...], "left": [[x, y, z], ...], "right": [[x, y, z], ...]}, ...],
// "pieces": [{"pattern": ..., "contour": ..., "holes": [...]}, ...] (further sheets),
// "anchors": [{"pattern": [x, y], "position": [x, y, z]}, ...] and
// "keyframes": [{"time": seconds, "contour": [[x, y, z], ...]}, ...]; the index is named in messages.
bool read_creases_anchors_keyframes(const json& j, const std::string& source, Scene& s, std::vector<Message>& errors) {
  auto bad = [&](const std::string& what, int) {  // the index is named in the text, not a contour point
    errors.push_back(file_error(source, "wrong_type", what, -1));
    return false;
  };
  if (j.contains("creases")) {
    if (!j["creases"].is_array()) return bad("\"creases\" must be an array of {\"pattern\", \"assignment\", \"angle\"}", -1);
    for (size_t c = 0; c < j["creases"].size(); ++c) {
      const json& K = j["creases"][c];
      const std::string at = "creases[" + std::to_string(c) + "]";
      if (!K.is_object() || !K.contains("pattern") || !K["pattern"].is_array())
        return bad(at + " must be an object with a \"pattern\" array of [x, y] points", -1);
      Crease crease;
      for (size_t k = 0; k < K["pattern"].size(); ++k) {
        double v[2];
        if (!read_point(K["pattern"][k], 2, v)) return bad(at + ".pattern[" + std::to_string(k) + "] must be [x, y] numbers", -1);
        crease.pattern.emplace_back(v[0], v[1]);
      }
      if (K.contains("assignment")) {
        if (!K["assignment"].is_string() || K["assignment"].get<std::string>().size() != 1)
          return bad(at + ".assignment must be \"M\", \"V\", \"F\" or \"U\"", -1);
        crease.assignment = char(std::toupper(static_cast<unsigned char>(K["assignment"].get<std::string>()[0])));
      }
      if (K.contains("angle")) {
        if (!K["angle"].is_number()) return bad(at + ".angle must be a number (degrees)", -1);
        crease.angle = K["angle"].get<double>();
      }
      s.creases.push_back(std::move(crease));
    }
  }
  if (j.contains("holes") && !read_loops(j["holes"], "holes", s.holes, bad)) return false;
  if (j.contains("cuts")) {
    if (!j["cuts"].is_array()) return bad("\"cuts\" must be an array of {\"pattern\", \"left\", \"right\"}", -1);
    for (size_t c = 0; c < j["cuts"].size(); ++c) {
      const json& K = j["cuts"][c];
      const std::string at = "cuts[" + std::to_string(c) + "]";
      if (!K.is_object() || !K.contains("pattern") || !K["pattern"].is_array() || !K.contains("left") || !K["left"].is_array() ||
          !K.contains("right") || !K["right"].is_array())
        return bad(at + " must be {\"pattern\": [[x, y], ...], \"left\": [[x, y, z], ...], \"right\": [[x, y, z], ...]}", -1);
      Cut cut;
      for (size_t k = 0; k < K["pattern"].size(); ++k) {
        double v[2];
        if (!read_point(K["pattern"][k], 2, v)) return bad(at + ".pattern[" + std::to_string(k) + "] must be [x, y] numbers", -1);
        cut.pattern.emplace_back(v[0], v[1]);
      }
      for (const char* side : {"left", "right"})
        for (size_t k = 0; k < K[side].size(); ++k) {
          double x[3];
          if (!read_point(K[side][k], 3, x))
            return bad(at + "." + side + "[" + std::to_string(k) + "] must be [x, y, z] numbers", -1);
          (side[0] == 'l' ? cut.left : cut.right).emplace_back(x[0], x[1], x[2]);
        }
      s.cuts.push_back(std::move(cut));
    }
  }
  if (j.contains("pieces")) {
    if (!j["pieces"].is_array()) return bad("\"pieces\" must be an array of {\"pattern\", \"contour\", \"holes\"}", -1);
    std::vector<Hole> outlines;
    if (!read_loops(j["pieces"], "pieces", outlines, bad)) return false;
    for (size_t p = 0; p < outlines.size(); ++p) {
      Piece piece{std::move(outlines[p].pattern), std::move(outlines[p].contour), {}};
      const json& P = j["pieces"][p];
      if (P.contains("holes") && !read_loops(P["holes"], "pieces[" + std::to_string(p) + "].holes", piece.holes, bad)) return false;
      s.pieces.push_back(std::move(piece));
    }
  }
  if (j.contains("anchors")) {
    if (!j["anchors"].is_array()) return bad("\"anchors\" must be an array of {\"pattern\", \"position\"}", -1);
    for (size_t a = 0; a < j["anchors"].size(); ++a) {
      const json& A = j["anchors"][a];
      const std::string at = "anchors[" + std::to_string(a) + "]";
      double p[2], x[3];
      if (!A.is_object() || !A.contains("pattern") || !A.contains("position") || !read_point(A["pattern"], 2, p) ||
          !read_point(A["position"], 3, x))
        return bad(at + " must be {\"pattern\": [x, y], \"position\": [x, y, z]}", -1);
      s.anchors.push_back({Vec2(p[0], p[1]), Vec3(x[0], x[1], x[2])});
    }
  }
  if (j.contains("keyframes")) {
    if (!j["keyframes"].is_array()) return bad("\"keyframes\" must be an array of {\"time\", \"contour\"}", -1);
    for (size_t k = 0; k < j["keyframes"].size(); ++k) {
      const json& K = j["keyframes"][k];
      const std::string at = "keyframes[" + std::to_string(k) + "]";
      if (!K.is_object() || !K.contains("time") || !K["time"].is_number() || !K.contains("contour") || !K["contour"].is_array())
        return bad(at + " must be {\"time\": seconds, \"contour\": [[x, y, z], ...]}", -1);
      Keyframe key;
      key.time = K["time"].get<double>();
      for (size_t i = 0; i < K["contour"].size(); ++i) {
        double x[3];
        if (!read_point(K["contour"][i], 3, x)) return bad(at + ".contour[" + std::to_string(i) + "] must be [x, y, z] numbers", -1);
        key.contour.emplace_back(x[0], x[1], x[2]);
      }
      s.keyframes.push_back(std::move(key));
    }
  }
  return true;
}

}  // namespace

SceneLoad parse_scene_json(const std::string& text, const std::string& source, const FoldOptions& defaults) {
  SceneLoad L;
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    L.errors.push_back(file_error(source, "empty_file", "the file is empty"));
    return L;
  }
  std::optional<json> parsed = parse_json(text, source, L.errors);
  if (!parsed) return L;
  json j = std::move(*parsed);
  if (!j.is_object()) {
    L.errors.push_back(file_error(source, "wrong_type", "the top level must be an object with \"pattern\" and \"contour\""));
    return L;
  }
  Scene s;
  s.settings = defaults;
  if (j.contains("name")) {
    if (!j["name"].is_string()) {
      L.errors.push_back(file_error(source, "wrong_type", "\"name\" must be a string"));
      return L;
    }
    s.name = j["name"].get<std::string>();
  }
  for (const char* key : {"pattern", "contour"}) {
    if (!j.contains(key)) {
      L.errors.push_back(file_error(source, "missing_field", std::string("missing \"") + key + "\""));
      return L;
    }
    if (!j[key].is_array()) {
      L.errors.push_back(file_error(source, "wrong_type", std::string("\"") + key + "\" must be an array of points"));
      return L;
    }
  }
  const json& P = j["pattern"];
  const json& C = j["contour"];
  for (size_t i = 0; i < P.size(); ++i) {
    double v[2];
    if (!read_point(P[i], 2, v)) {
      L.errors.push_back(file_error(source, "wrong_type", "pattern[" + std::to_string(i) + "] must be [x, y] numbers", int(i)));
      return L;
    }
    s.pattern.emplace_back(v[0], v[1]);
  }
  for (size_t i = 0; i < C.size(); ++i) {
    double v[3];
    if (!read_point(C[i], 3, v)) {
      L.errors.push_back(file_error(source, "wrong_type", "contour[" + std::to_string(i) + "] must be [x, y, z] numbers", int(i)));
      return L;
    }
    s.contour.emplace_back(v[0], v[1], v[2]);
  }
  if (!read_creases_anchors_keyframes(j, source, s, L.errors)) return L;
  if (j.contains("settings")) {
    const json& S = j["settings"];
    if (!S.is_object()) {
      L.errors.push_back(file_error(source, "wrong_type", "\"settings\" must be an object"));
      return L;
    }
    for (auto it = S.begin(); it != S.end(); ++it) {
      const OptionField* f = find_option_field(it.key());
      if (!f) {
        L.warnings.push_back({Message::Severity::Warning, "unknown_setting",
                              source + ": unknown setting \"" + it.key() + "\" ignored", -1});
        continue;
      }
      const json& v = it.value();
      bool good = f->type == OptionField::Type::Bool ? v.is_boolean()
                  : f->type == OptionField::Type::Int ? v.is_number_integer()
                                                      : v.is_number();
      if (!good) {
        const char* want = f->type == OptionField::Type::Bool ? "true or false"
                           : f->type == OptionField::Type::Int ? "an integer" : "a number";
        L.errors.push_back(file_error(source, "wrong_type", "settings." + it.key() + " must be " + want));
        return L;
      }
      if (f->type != OptionField::Type::Bool) {
        const double d = v.get<double>();
        if (!(d >= f->min_value && d <= f->max_value)) {
          std::ostringstream m;
          m << "settings." << it.key() << " = " << v.dump() << " is outside [" << f->min_value << ", " << f->max_value << "]";
          L.errors.push_back(file_error(source, "bad_option", m.str()));
          return L;
        }
      }
      if (f->as_double) *f->as_double(s.settings) = v.get<double>();
      else if (f->as_int) *f->as_int(s.settings) = v.get<int>();
      else *f->as_bool(s.settings) = v.get<bool>();
    }
    if (std::string bad = validate_options(s.settings); !bad.empty()) {
      L.errors.push_back(file_error(source, "bad_option", "settings: " + bad));
      return L;
    }
  }
  L.scene = std::move(s);
  return L;
}

SceneLoad load_scene_file(const std::string& path, const FoldOptions& defaults) {
  std::string text;
  if (!read_file(path, text)) {
    SceneLoad L;
    L.errors.push_back(file_error(path, "cannot_open", "cannot open the file"));
    return L;
  }
  SceneLoad L = parse_scene_json(text, path, defaults);
  if (L.scene && L.scene->name.empty()) L.scene->name = std::filesystem::path(path).stem().string();
  return L;
}

std::string scene_to_json(const Scene& s) {
  // Hand-laid for readability: one point per line.
  std::ostringstream out;
  out.precision(17);
  out << "{\n  \"name\": " << json(s.name).dump() << ",\n  \"pattern\": [\n";
  for (size_t i = 0; i < s.pattern.size(); ++i)
    out << "    [" << s.pattern[i].x() << ", " << s.pattern[i].y() << "]" << (i + 1 < s.pattern.size() ? ",\n" : "\n");
  out << "  ],\n  \"contour\": [\n";
  for (size_t i = 0; i < s.contour.size(); ++i)
    out << "    [" << s.contour[i].x() << ", " << s.contour[i].y() << ", " << s.contour[i].z() << "]"
        << (i + 1 < s.contour.size() ? ",\n" : "\n");
  // Only settings that differ from the defaults are stored.
  json settings = json::object();
  FoldOptions def, cur = s.settings;
  for (const auto& f : fold_option_fields()) {
    if (f.as_double && *f.as_double(cur) != *f.as_double(def)) settings[f.name] = *f.as_double(cur);
    if (f.as_int && *f.as_int(cur) != *f.as_int(def)) settings[f.name] = *f.as_int(cur);
    if (f.as_bool && *f.as_bool(cur) != *f.as_bool(def)) settings[f.name] = *f.as_bool(cur);
  }
  out << "  ],\n";
  if (!s.creases.empty()) {
    out << "  \"creases\": [\n";
    for (size_t c = 0; c < s.creases.size(); ++c) {
      const Crease& K = s.creases[c];
      out << "    {\"pattern\": [";
      for (size_t k = 0; k < K.pattern.size(); ++k) out << (k ? ", [" : "[") << K.pattern[k].x() << ", " << K.pattern[k].y() << "]";
      out << "], \"assignment\": \"" << K.assignment << "\"";
      if (!std::isnan(K.angle)) out << ", \"angle\": " << K.angle;
      out << "}" << (c + 1 < s.creases.size() ? ",\n" : "\n");
    }
    out << "  ],\n";
  }
  auto loop = [&](const std::vector<Vec2>& P, const std::vector<Vec3>& C, const char* indent) {
    out << "{\"pattern\": [";
    for (size_t k = 0; k < P.size(); ++k) out << (k ? ", [" : "[") << P[k].x() << ", " << P[k].y() << "]";
    out << "],\n" << indent << "\"contour\": [";
    for (size_t k = 0; k < C.size(); ++k) out << (k ? ", [" : "[") << C[k].x() << ", " << C[k].y() << ", " << C[k].z() << "]";
    out << "]";
  };
  if (!s.holes.empty()) {
    out << "  \"holes\": [\n";
    for (size_t h = 0; h < s.holes.size(); ++h) {
      out << "    ";
      loop(s.holes[h].pattern, s.holes[h].contour, "     ");
      out << "}" << (h + 1 < s.holes.size() ? ",\n" : "\n");
    }
    out << "  ],\n";
  }
  if (!s.cuts.empty()) {
    out << "  \"cuts\": [\n";
    for (size_t c = 0; c < s.cuts.size(); ++c) {
      const Cut& K = s.cuts[c];
      out << "    {\"pattern\": [";
      for (size_t k = 0; k < K.pattern.size(); ++k) out << (k ? ", [" : "[") << K.pattern[k].x() << ", " << K.pattern[k].y() << "]";
      for (const auto* lip : {&K.left, &K.right}) {
        out << "],\n     \"" << (lip == &K.left ? "left" : "right") << "\": [";
        for (size_t k = 0; k < lip->size(); ++k)
          out << (k ? ", [" : "[") << (*lip)[k].x() << ", " << (*lip)[k].y() << ", " << (*lip)[k].z() << "]";
      }
      out << "]}" << (c + 1 < s.cuts.size() ? ",\n" : "\n");
    }
    out << "  ],\n";
  }
  if (!s.pieces.empty()) {
    out << "  \"pieces\": [\n";
    for (size_t p = 0; p < s.pieces.size(); ++p) {
      const Piece& P = s.pieces[p];
      out << "    ";
      loop(P.pattern, P.contour, "     ");
      if (!P.holes.empty()) {
        out << ",\n     \"holes\": [";
        for (size_t h = 0; h < P.holes.size(); ++h) {
          out << (h ? ",\n       " : "");
          loop(P.holes[h].pattern, P.holes[h].contour, "        ");
          out << "}";
        }
        out << "]";
      }
      out << "}" << (p + 1 < s.pieces.size() ? ",\n" : "\n");
    }
    out << "  ],\n";
  }
  if (!s.anchors.empty()) {
    out << "  \"anchors\": [\n";
    for (size_t a = 0; a < s.anchors.size(); ++a) {
      const Anchor& A = s.anchors[a];
      out << "    {\"pattern\": [" << A.pattern.x() << ", " << A.pattern.y() << "], \"position\": [" << A.position.x()
          << ", " << A.position.y() << ", " << A.position.z() << "]}" << (a + 1 < s.anchors.size() ? ",\n" : "\n");
    }
    out << "  ],\n";
  }
  if (!s.keyframes.empty()) {
    out << "  \"keyframes\": [\n";
    for (size_t k = 0; k < s.keyframes.size(); ++k) {
      const Keyframe& K = s.keyframes[k];
      out << "    {\"time\": " << K.time << ", \"contour\": [";
      for (size_t i = 0; i < K.contour.size(); ++i)
        out << (i ? ", [" : "[") << K.contour[i].x() << ", " << K.contour[i].y() << ", " << K.contour[i].z() << "]";
      out << "]}" << (k + 1 < s.keyframes.size() ? ",\n" : "\n");
    }
    out << "  ],\n";
  }
  out << "  \"settings\": " << settings.dump() << "\n}\n";
  return out.str();
}

std::string save_scene_file(const std::string& path, const Scene& scene) {
  return write_file_atomic(path, scene_to_json(scene));
}

std::string default_scene_json() { return std::string(assets::default_json()); }

Scene default_scene() {
  SceneLoad L = parse_scene_json(default_scene_json(), "embedded default scene");
  return L.scene ? *L.scene : Scene{};
}

}  // namespace paperfold::io

// The `paperfold` Python module (pybind11): fold(pattern, contour, **options) -> Fold, load(path) ->
// Scene, fold_scene(scene, **options), drag(scene, ...), example(name). The engine runs with the GIL
// released; bad input raises paperfold.Error with the CLI's "[code]: text".
#include <pybind11/stl.h>

#include <algorithm>
#include <filesystem>
#include <memory>

#include "core/animation/animation.h"
#include "core/examples/examples.h"
#include "core/fold.h"
#include "editor/drag_run.h"
#include "editor/make_valid.h"
#include "io/animation_formats.h"
#include "io/files.h"
#include "io/image.h"
#include "io/mesh_formats.h"
#include "io/report.h"
#include "io/scene_json.h"
#include "python/convert.h"

namespace paperfold::python {
namespace {

// One fold, or one level of it: the result is shared by the Fold of every level.
struct Fold {
  std::shared_ptr<const FoldResult> result;
  std::shared_ptr<const FoldMesh> mesh;  // the full mesh (aliasing result) or a level's
  FoldOptions options;
  std::string name;
  int level = 0;  // as the report's "level": the depth for the full mesh
};

[[noreturn]] void raise_os_error(const std::string& text) {
  PyErr_SetString(PyExc_OSError, text.c_str());
  throw py::error_already_set();
}

Fold fold_now(Scene scene, const FoldOptions& options) {
  auto result = std::make_shared<FoldResult>();
  {
    py::gil_scoped_release release;
    *result = fold(scene, options);
  }
  if (!result->ok) raise_error(result->errors);
  warn(result->warnings);
  Fold f;
  f.mesh = std::shared_ptr<const FoldMesh>(result, &result->mesh);
  f.result = std::move(result);
  f.options = options;
  f.name = scene.name;
  f.level = f.result->depth;
  return f;
}

Fold level_of(const Fold& f, int k) {
  if (k > f.result->depth)
    warn({{Message::Severity::Warning, "level_beyond_depth",
           "level " + std::to_string(k) + " is beyond the depth " + std::to_string(f.result->depth) + "; the full mesh", -1}});
  if (k < 0 || k >= f.result->depth) {
    Fold full = f;
    full.mesh = std::shared_ptr<const FoldMesh>(f.result, &f.result->mesh);
    full.level = f.result->depth;
    return full;
  }
  auto mesh = std::make_shared<FoldMesh>();
  {
    py::gil_scoped_release release;
    *mesh = mesh_at_level(f.result->tree, k, f.options);
  }
  Fold out = f;
  out.mesh = std::move(mesh);
  out.level = k;
  return out;
}

template <typename Ids>
py::array_t<long long> index_array(const std::vector<Ids>& rows) {
  constexpr py::ssize_t w = std::tuple_size<Ids>::value;
  py::array_t<long long> a({py::ssize_t(rows.size()), w});
  auto r = a.mutable_unchecked<2>();
  for (size_t i = 0; i < rows.size(); ++i)
    for (py::ssize_t k = 0; k < w; ++k) r(py::ssize_t(i), k) = rows[i][size_t(k)];
  return a;
}

py::object report_of(const Fold& f) {
  return py::module_::import("json").attr("loads")(io::report_json(*f.result, *f.mesh, f.level));
}

void save(const Fold& f, const std::string& path, bool textured, const std::string& texture, bool svg_labels,
          bool fold_join_edges) {
  if (!io::can_write_mesh(path))
    raise_error("unknown_extension", "cannot write '" + path + "': unknown extension (supported: " +
                                         io::supported_mesh_extensions() + ")");
  io::ExportOptions o;
  o.obj_textured = textured || !texture.empty();
  o.texture_image = texture;
  o.svg_labels = svg_labels;
  o.fold.join_flat_edges = fold_join_edges;
  if (!texture.empty()) {
    io::Image image;
    if (std::string e = io::read_image(texture, image); !e.empty()) raise_error("bad_image", e);
  }
  std::string e;
  {
    py::gil_scoped_release release;
    e = io::write_mesh_file(path, *f.mesh, f.result->tree, f.name, o);
  }
  if (!e.empty()) raise_os_error("[write_failed]: " + e);  // as the CLI's exit 1: not bad input
}

Scene scene_from(const py::handle& pattern, const py::handle& contour) {
  Scene s;
  s.pattern = points2(pattern, "pattern");
  s.contour = points3(contour, "contour");
  return s;
}

py::list creases_of(const Scene& s) {
  py::list out;
  for (const auto& c : s.creases) {
    py::dict d;
    d["pattern"] = array_of(c.pattern);
    d["assignment"] = std::string(1, c.assignment);
    d["angle"] = c.angle;
    out.append(d);
  }
  return out;
}

py::list anchors_of(const Scene& s) {
  py::list out;
  for (const auto& a : s.anchors) {
    py::dict d;
    d["pattern"] = py::make_tuple(a.pattern.x(), a.pattern.y());
    d["position"] = py::make_tuple(a.position.x(), a.position.y(), a.position.z());
    out.append(d);
  }
  return out;
}

Scene load(const std::string& path) {
  io::SceneLoad L;
  {
    py::gil_scoped_release release;
    L = io::load_any_scene(path);
  }
  warn(L.warnings);
  if (!L.ok()) raise_error(L.errors);
  return *L.scene;
}

py::tuple drag(const Scene& scene, const py::object& points, const py::object& to, const py::object& by,
               const std::vector<int>& pins, const std::string& mode, int steps, int piece) {
  editor::DragRequest r;
  r.points = py::isinstance<py::int_>(points) ? std::vector<int>{points.cast<int>()} : points.cast<std::vector<int>>();
  r.pins = pins;
  r.mode = mode;
  r.steps = steps;
  r.piece = piece;
  if (!to.is_none()) r.to = points3(py::module_::import("numpy").attr("reshape")(to, py::make_tuple(1, 3)), "to")[0];
  if (!by.is_none()) r.by = points3(py::module_::import("numpy").attr("reshape")(by, py::make_tuple(1, 3)), "by")[0];
  editor::DragRun run;
  {
    py::gil_scoped_release release;
    run = editor::run_drag(scene, r);
  }
  if (!run.ok()) raise_error(run.errors);
  py::object report = py::module_::import("json").attr("loads")(editor::drag_report_json(run));
  return py::make_tuple(run.scene, report);
}

// An animation: the keyframes folded into frames of one mesh (core/animation), as `paperfold animate`.
struct Animation {
  std::shared_ptr<const AnimatedFold> result;
  double fps = 24;
  std::string name;
};

Animation animate_scene(const Scene& scene, double fps, const py::kwargs& options) {
  const FoldOptions o = options_from(scene.settings, options);
  AnimationOptions ao;
  ao.fps = fps;
  ao.make_valid = editor::valid_contour;  // the drag's hinge solver, as `fold --make-valid`
  auto result = std::make_shared<AnimatedFold>();
  {
    py::gil_scoped_release release;
    *result = animate(scene, o, ao);
  }
  if (!result->ok) raise_error(result->errors);
  warn(result->warnings);
  return {std::move(result), fps, scene.name};
}

void save_animation(const Animation& a, const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".glb" && ext != ".fold" && !(ext == ".obj" && io::is_frame_pattern(path)))
    raise_error("unknown_extension", "animate writes .glb, .fold or a frame_%04d.obj sequence, not '" + path + "'");
  std::string e;
  {
    py::gil_scoped_release release;
    if (ext == ".glb") e = io::write_animated_glb(path, *a.result, a.name, a.fps);
    else if (ext == ".fold") e = io::write_file_atomic(path, io::animated_fold_text(*a.result, a.name));
    else e = io::write_obj_sequence(path, *a.result, a.name);
  }
  if (!e.empty()) raise_os_error("[write_failed]: " + e);
}

}  // namespace
}  // namespace paperfold::python

PYBIND11_MODULE(paperfold, m) {
  using namespace paperfold;
  using namespace paperfold::python;
  m.doc() = "paperfold: folded-paper geometry from a 2D pattern and a 3D contour (Eurographics 2011).";
  m.attr("__version__") = PAPERFOLD_VERSION;
  register_error_types(m);
  m.attr("EDGE_CLASSES") = py::make_tuple("boundary", "mountain", "valley", "flat");
  m.attr("OPTIONS") = options_dict(FoldOptions{});

  py::class_<Scene>(m, "Scene", "A pattern (n, 2), its contour (n, 3), holes, creases, anchors and fold settings.")
      .def(py::init([](const py::object& pattern, const py::object& contour, const std::string& name, const py::kwargs& settings) {
             Scene s = scene_from(pattern, contour);
             s.name = name;
             s.settings = options_from(FoldOptions{}, settings);
             return s;
           }),
           py::arg("pattern"), py::arg("contour"), py::arg("name") = "")
      .def_readwrite("name", &Scene::name)
      .def_property("pattern", [](const Scene& s) { return array_of(s.pattern); },
                    [](Scene& s, const py::object& v) { s.pattern = points2(v, "pattern"); })
      .def_property("contour", [](const Scene& s) { return array_of(s.contour); },
                    [](Scene& s, const py::object& v) { s.contour = points3(v, "contour"); })
      .def_property("settings", [](const Scene& s) { return options_dict(s.settings); },
                    [](Scene& s, const py::dict& d) { s.settings = options_from(FoldOptions{}, py::kwargs(d)); })
      .def_property("holes", [](const Scene& s) {
             py::list out;
             for (const auto& h : s.holes) out.append(py::make_tuple(array_of(h.pattern), array_of(h.contour)));
             return out;
           },
           [](Scene& s, const py::iterable& holes) {
             std::vector<Hole> out;
             for (const auto& h : holes) {
               const auto pair = h.cast<py::tuple>();
               if (pair.size() != 2) raise_error("bad_hole", "a hole is (pattern (k, 2), contour (k, 3))");
               out.push_back({points2(pair[0], "hole pattern"), points3(pair[1], "hole contour")});
             }
             s.holes = std::move(out);
           }, "[(pattern (k, 2), contour (k, 3)), ...]: inner loops of the sheet")
      .def_property("cuts", [](const Scene& s) {
             py::list out;
             for (const auto& c : s.cuts) out.append(py::make_tuple(array_of(c.pattern), array_of(c.left), array_of(c.right)));
             return out;
           },
           [](Scene& s, const py::iterable& cuts) {
             std::vector<Cut> out;
             for (const auto& c : cuts) {
               const auto t = c.cast<py::tuple>();
               if (t.size() != 3) raise_error("bad_cut", "a cut is (pattern (k, 2), left lip (k, 3), right lip (k, 3))");
               out.push_back({points2(t[0], "cut pattern"), points3(t[1], "cut left lip"), points3(t[2], "cut right lip")});
             }
             s.cuts = std::move(out);
           }, "[(pattern (k, 2), left (k, 3), right (k, 3)), ...]: slits, each lip placed in 3D")
      .def_property("pieces", [](const Scene& s) {
             py::list out;
             for (const auto& p : s.pieces) {
               py::list holes;
               for (const auto& h : p.holes) holes.append(py::make_tuple(array_of(h.pattern), array_of(h.contour)));
               out.append(py::make_tuple(array_of(p.pattern), array_of(p.contour), holes));
             }
             return out;
           },
           [](Scene& s, const py::iterable& pieces) {
             std::vector<Piece> out;
             for (const auto& p : pieces) {
               const auto t = p.cast<py::tuple>();
               if (t.size() != 2 && t.size() != 3)
                 raise_error("bad_piece", "a piece is (pattern (n, 2), contour (n, 3)[, holes])");
               Piece piece{points2(t[0], "piece pattern"), points3(t[1], "piece contour"), {}};
               if (t.size() == 3)
                 for (const auto& h : t[2].cast<py::iterable>()) {
                   const auto pair = h.cast<py::tuple>();
                   if (pair.size() != 2) raise_error("bad_hole", "a hole is (pattern (k, 2), contour (k, 3))");
                   piece.holes.push_back({points2(pair[0], "hole pattern"), points3(pair[1], "hole contour")});
                 }
               out.push_back(std::move(piece));
             }
             s.pieces = std::move(out);
           }, "[(pattern (n, 2), contour (n, 3), [holes]), ...]: further sheets beside this one, each folded on its own")
      .def_property_readonly("creases", &creases_of, "[{'pattern': (k, 2), 'assignment': 'M'|'V'|'F'|'U', 'angle': degrees or nan}]")
      .def_property_readonly("anchors", &anchors_of, "[{'pattern': (u, v), 'position': (x, y, z)}]")
      .def_property("keyframes", [](const Scene& s) {
             py::list out;
             for (const auto& k : s.keyframes) out.append(py::make_tuple(k.time, array_of(k.contour)));
             return out;
           },
           [](Scene& s, const py::iterable& keys) {
             std::vector<Keyframe> out;
             for (const auto& k : keys) {
               const auto pair = k.cast<py::tuple>();
               if (pair.size() != 2) raise_error("bad_keyframes", "a keyframe is (time, contour (n, 3))");
               out.push_back({pair[0].cast<double>(), points3(pair[1], "keyframe contour")});
             }
             s.keyframes = std::move(out);
           }, "[(time, contour (n, 3)), ...]: an animated scene's keyframes")
      .def("save", [](const Scene& s, const std::string& path) {
             if (std::string e = io::save_scene_file(path, s); !e.empty()) raise_os_error("[write_failed]: " + e);
           }, py::arg("path"), "Writes the scene as .json.")
      .def("__repr__", [](const Scene& s) {
        return "<paperfold.Scene '" + s.name + "': " + std::to_string(s.pattern.size()) + " points, " +
               std::to_string(s.holes.size()) + " holes, " + std::to_string(s.pieces.size()) + " more pieces, " +
               std::to_string(s.creases.size()) + " creases, " +
               std::to_string(s.anchors.size()) + " anchors>";
      });

  py::class_<Fold>(m, "Fold", "A folded sheet: the full mesh, or one level of the recursion.")
      .def_property_readonly("vertices", [](const Fold& f) { return array_of(f.mesh->position); }, "(m, 3) 3D positions")
      .def_property_readonly("uv", [](const Fold& f) { return array_of(f.mesh->pattern); }, "(m, 2) pattern coordinates, scene units")
      .def_property_readonly("triangles", [](const Fold& f) { return index_array(f.mesh->triangles); },
                             "(k, 3) vertex ids, counter-clockwise in the pattern")
      .def_property_readonly("edges", [](const Fold& f) { return index_array(f.mesh->edges); }, "(e, 2) vertex ids")
      .def_property_readonly("edge_rel_error", [](const Fold& f) { return py::array_t<double>(py::ssize_t(f.mesh->edge_rel_error.size()), f.mesh->edge_rel_error.data()); },
                             "(e,) |L - L̄| / L̄")
      .def_property_readonly("edge_dihedral", [](const Fold& f) { return py::array_t<double>(py::ssize_t(f.mesh->edge_dihedral.size()), f.mesh->edge_dihedral.data()); },
                             "(e,) signed fold angle in radians: + valley, - mountain")
      .def_property_readonly("edge_class", [](const Fold& f) {
             py::array_t<long long> a(py::ssize_t(f.mesh->edge_class.size()));
             auto w = a.mutable_unchecked<1>();
             for (size_t e = 0; e < f.mesh->edge_class.size(); ++e) w(py::ssize_t(e)) = int(f.mesh->edge_class[e]);
             return a;
           }, "(e,) 0 boundary, 1 mountain, 2 valley, 3 flat (paperfold.EDGE_CLASSES)")
      .def_property_readonly("report", &report_of, "the CLI report (dict, the same keys and values)")
      .def_property_readonly("depth", [](const Fold& f) { return f.result->depth; })
      .def_property_readonly("level_index", [](const Fold& f) { return f.level; })
      .def_property_readonly("warnings", [](const Fold& f) {
        py::list out;
        for (const auto& w : f.result->warnings) out.append("[" + w.code + "]: " + w.text);
        return out;
      })
      .def("level", &level_of, py::arg("k"), "The mesh of the recursion cut at level k (0: no folds; >= depth: full).")
      .def("save", &save, py::arg("path"), py::kw_only(), py::arg("textured") = false, py::arg("texture") = "",
           py::arg("svg_labels") = false, py::arg("fold_join_edges") = false,
           "Writes .obj, .glb, .ply, .fold or .svg by extension, as the CLI's -o.")
      .def("__repr__", [](const Fold& f) {
        return "<paperfold.Fold: " + std::to_string(f.mesh->position.size()) + " vertices, " +
               std::to_string(f.mesh->triangles.size()) + " triangles, level " + std::to_string(f.level) + " of " +
               std::to_string(f.result->depth) + ">";
      });

  py::class_<Animation>(m, "Animation", "Frames of one mesh: paperfold.animate(scene).")
      .def_property_readonly("times", [](const Animation& a) { return py::array_t<double>(py::ssize_t(a.result->times.size()), a.result->times.data()); })
      .def_property_readonly("frames", [](const Animation& a) {
        const auto& F = a.result->frames;
        const py::ssize_t m = F.empty() ? 0 : py::ssize_t(F[0].size());
        py::array_t<double> out({py::ssize_t(F.size()), m, py::ssize_t(3)});
        auto w = out.mutable_unchecked<3>();
        for (size_t f = 0; f < F.size(); ++f)
          for (py::ssize_t v = 0; v < m; ++v)
            for (int c = 0; c < 3; ++c) w(py::ssize_t(f), v, c) = F[f][size_t(v)][c];
        return out;
      }, "(frames, m, 3): every mesh vertex's position per frame")
      .def_property_readonly("uv", [](const Animation& a) { return array_of(a.result->base.mesh.pattern); })
      .def_property_readonly("triangles", [](const Animation& a) { return index_array(a.result->base.mesh.triangles); })
      .def_property_readonly("report", [](const Animation& a) {
        return py::module_::import("json").attr("loads")(io::animation_report_json(*a.result, a.fps));
      }, "the `paperfold animate` report (dict)")
      .def("save", &save_animation, py::arg("path"), "Writes .glb, .fold or a frame_%04d.obj sequence, as `animate -o`.");

  m.def("animate", &animate_scene, py::arg("scene"), py::kw_only(), py::arg("fps") = 24.0,
        "Folds a scene's keyframes into frames of one mesh, as `paperfold animate`; keyword FoldOptions.");
  m.def("fold", [](const py::object& pattern, const py::object& contour, const py::kwargs& options) {
          return fold_now(scene_from(pattern, contour), options_from(FoldOptions{}, options));
        }, py::arg("pattern"), py::arg("contour"),
        "Folds the contour (n, 3) of the pattern (n, 2); options by their FoldOptions names.");
  m.def("fold_scene", [](const Scene& scene, const py::kwargs& options) {
          return fold_now(scene, options_from(scene.settings, options));
        }, py::arg("scene"), "Folds a scene with its settings; keyword options override them.");
  m.def("load", &load, py::arg("path"), "Reads a scene: .json, .fold or .svg.");
  m.def("example", [](const std::string& name, int points) {
          try {
            const auto animated = animated_example_names();
            if (std::find(animated.begin(), animated.end(), name) != animated.end()) return make_animated_example(name, points).scene;
            return make_example(name, points).scene;
          } catch (const std::invalid_argument& e) {
            raise_error("unknown_example", e.what());
          }
        }, py::arg("name"), py::arg("points") = 48, "A built-in example scene (paperfold.example_names()).");
  m.def("example_names", [] {
    auto names = example_names();
    for (const auto& n : animated_example_names()) names.push_back(n);
    return names;
  });
  m.def("drag", &drag, py::arg("scene"), py::arg("points"), py::kw_only(), py::arg("to") = py::none(),
        py::arg("by") = py::none(), py::arg("pins") = std::vector<int>{}, py::arg("mode") = "paper", py::arg("steps") = 20,
        py::arg("piece") = 0, "The studio's drag, as `paperfold drag`: returns (dragged Scene, report dict).");
}

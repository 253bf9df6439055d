// Folds a scene read from JSON with the installed engine and writes an OBJ; exits 1 if anything is off.
#include <cstdio>
#include <paperfold/core/examples/examples.h>
#include <paperfold/core/fold.h>
#include <paperfold/io/mesh_formats.h>
#include <paperfold/io/scene_json.h>

int main(int argc, char** argv) {
  const paperfold::Scene made = paperfold::make_example("cylinder", 64).scene;
  paperfold::io::SceneLoad load = paperfold::io::parse_scene_json(paperfold::io::scene_to_json(made), "consumer");
  if (!load.ok()) return std::puts("scene did not parse"), 1;
  const paperfold::FoldResult r = paperfold::fold(*load.scene, load.scene->settings);
  if (!r.ok) return std::puts("fold refused the scene"), 1;
  const std::string out = argc > 1 ? argv[1] : "consumer.obj";
  if (std::string e = paperfold::io::write_mesh_file(out, r.mesh, r.tree, "consumer"); !e.empty())
    return std::printf("%s\n", e.c_str()), 1;
  std::printf("consumer: %zu vertices, %zu triangles, max edge error %.2e\n", r.mesh.position.size(),
              r.mesh.triangles.size(), r.stats.max_rel_edge_error);
  return r.stats.max_rel_edge_error < 1e-3 ? 0 : 1;
}

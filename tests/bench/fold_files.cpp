// Prints how far each FOLD file's fold lies from the file's own folded form, with its creases and
// anchors (the default) and from the border alone (--ignore-creases): the largest distance at the
// same pattern point, sampled over the mesh's triangles and the file's faces, in % of the folded
// form's diagonal; the mesh's max edge error; and the fold time.
//   build/tests/fold_files [DIR]   (default ../shared/fold-examples)
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/fold.h"
#include "io/fold_format.h"
#include "support/truth.h"

using namespace paperfold;

namespace {
double distance(const FoldResult& R, const io::FoldForm& form) {
  return test_support::form_distance(R.mesh, form.flat, form.folded, form.faces);
}
}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path dir = argc > 1 ? argv[1] : "../shared/fold-examples";
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".fold") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::printf("| file | creases | anchors | with creases: dist / max edge err / ms | border only: dist / max edge err |\n");
  std::printf("|---|---|---|---|---|\n");
  for (const auto& f : files) {
    std::ifstream in(f);
    std::stringstream text;
    text << in.rdbuf();
    io::FoldForm form;
    const io::SceneLoad L = io::parse_fold(text.str(), f.filename().string(), &form);
    if (!L.ok() || form.faces.empty()) {
      std::printf("| %s | refused or no faces | | | |\n", f.filename().string().c_str());
      continue;
    }
    FoldOptions border = L.scene->settings;
    border.ignore_creases = true;
    const FoldResult a = fold(*L.scene, L.scene->settings), b = fold(*L.scene, border);
    std::printf("| %s | %zu | %zu | %.4f%% / %.4f%% / %.2f | %.2f%% / %.1f%% |\n", f.filename().string().c_str(),
                L.scene->creases.size(), L.scene->anchors.size(), 100 * distance(a, form), 100 * a.stats.max_rel_edge_error,
                a.time_ms, 100 * distance(b, form), 100 * b.stats.max_rel_edge_error);
  }
}

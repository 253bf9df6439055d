// The engine alone (paperfold::core): no formats, no JSON.
#include <cstdio>
#include <paperfold/core/examples/examples.h>
#include <paperfold/core/fold.h>

int main() {
  const paperfold::FoldResult r = paperfold::fold(paperfold::make_example("oblique-fold", 32).scene, {});
  std::printf("core_only: ok=%d depth=%d straight folds=%d\n", int(r.ok), r.depth, r.straight_folds);
  return r.ok && r.straight_folds > 0 ? 0 : 1;
}

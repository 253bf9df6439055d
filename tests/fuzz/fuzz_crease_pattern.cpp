// The crease-pattern solver's input: bytes become a sheet (a square or a few border points), creases
// between points on and inside it (crossing, touching, dangling, overlapping), their assignments and
// angles, and a fold amount. fold() answers with a sheet or a message, in bounded time; a sheet has
// finite positions, and a converged solve keeps every edge length.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "core/fold.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 4) return 0;
  size_t at = 0;
  auto byte = [&]() -> uint8_t { return at < size ? data[at++] : 0; };
  auto coord = [&]() { return double(byte()) / 255.0 * 4.0; };
  paperfold::Scene s;
  const uint8_t flags = byte();
  if (flags & 1) {
    s.pattern = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  } else {
    const int n = 3 + byte() % 6;
    for (int i = 0; i < n; ++i) s.pattern.emplace_back(coord(), coord());
  }
  for (const auto& p : s.pattern) s.contour.emplace_back(p.x(), p.y(), 0);
  const int creases = byte() % 24;
  static const char kinds[] = {'M', 'V', 'U', 'F'};
  for (int c = 0; c < creases && at + 5 <= size; ++c) {
    paperfold::Crease k;
    k.pattern = {{coord(), coord()}, {coord(), coord()}};
    const uint8_t a = byte();
    k.assignment = kinds[a % 4];
    k.angle = (a & 16) ? std::numeric_limits<double>::quiet_NaN() : double(a) * 180.0 / 255.0;
    s.creases.push_back(k);
  }
  paperfold::FoldOptions o;
  o.fold_amount = double(byte()) / 255.0;
  o.check_self_intersections = flags & 2;
  const paperfold::FoldResult R = paperfold::fold(s, o);
  if (!R.ok) {
    if (R.errors.empty()) __builtin_trap();  // a refusal always says why
    return 0;
  }
  for (const auto& x : R.mesh.position)
    if (!x.allFinite()) __builtin_trap();
  if (R.crease_pattern.solved && R.crease_pattern.report.converged && R.crease_pattern.report.max_edge_error > 1e-5)
    __builtin_trap();
  return 0;
}

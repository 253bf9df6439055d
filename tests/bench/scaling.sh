#!/bin/bash
# Fold time against contour size, from 1,024 to 50,000 points: the convex cylinder, the non-convex
# star rolled on a cylinder (and its ratio to the cylinder), the curved fold, and ten holes in a
# rolled plate (points counted with the holes'). The engine's own `time_ms` (the fold alone, without
# the self-intersection check), the median of RUNS runs of `paperfold fold` per cell. The runs of a
# size are interleaved across the scenes, so a slow spell of a shared machine touches all of them.
#
#   tests/bench/scaling.sh [BUILD_DIR] [RUNS]
set -euo pipefail
build=${1:-build}
runs=${2:-5}
cli="$build/src/paperfold"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
scenes=(cylinder star-cylinder curved-fold ten-holes)

time_ms() {
  "$cli" fold "$1" --max-points 200000 --check-self-intersections false --report - 2>/dev/null |
    python3 -c 'import json, sys; print(json.load(sys.stdin)["time_ms"])'
}
median() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }

echo "| points | cylinder ms | star-cylinder ms | star ÷ cylinder | curved fold ms | ten holes ms |"
echo "|---|---|---|---|---|---|"
for n in 1024 2048 4096 8192 16384 50000; do
  for scene in "${scenes[@]}"; do "$cli" example "$scene" -n "$n" -o "$dir/$scene.json"; : > "$dir/$scene.times"; done
  for _ in $(seq "$runs"); do
    for scene in "${scenes[@]}"; do time_ms "$dir/$scene.json" >> "$dir/$scene.times"; done
  done
  row=()
  for scene in "${scenes[@]}"; do row+=("$(median < "$dir/$scene.times")"); done
  ratio=$(python3 -c "print(f'{${row[1]} / ${row[0]}:.2f}×')")
  printf '| %s | %.4g | %.4g | %s | %.4g | %.4g |\n' "$n" "${row[0]}" "${row[1]}" "$ratio" "${row[2]}" "${row[3]}"
done

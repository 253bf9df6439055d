#!/bin/bash
# Frame time of the studio while a contour point is dragged (the target: median < 16 ms for
# contours up to 256 points), on the example scenes, under Xvfb.
#
#   tests/bench/drag_frames.sh [BUILD_DIR] [RUNS] [FRAMES] [SIZE]
#
# Each run opens the real window (`paperfold view --bench-drag FRAMES`), which moves contour point 0
# frame by frame (the studio's default paper drag, solver included), refolds, uploads, draws both views and the panel and swaps, and
# prints the median frame. Runs of the scenes are interleaved, so a slow spell of the shared machine
# touches all of them; the table gives the median over RUNS runs and the range. "draft" is what the
# studio folds during a drag (straight folds only, the full fold on release); "full" folds every frame
# with every option. Both wait for the fold before drawing (fold + upload + draw + swap, the sum). The
# "studio loop" columns are the studio's own loop with drafts: the fold runs on the worker thread while
# the frame draws the newest mesh it has; "edit to screen" is the time from an edit to the end of the
# frame that shows its mesh.
set -euo pipefail
build=${1:-build}
runs=${2:-3}
frames=${3:-60}
size=${4:-1400x820}
bin=$(cd "$build" && pwd)/src/paperfold
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

scenes=()
add() {  # name example points
  "$bin" example "$2" -n "$3" -o "$work/$1.json" >/dev/null
  scenes+=("$1")
}
add accordion accordion 52
add cylinder-64 cylinder 64
add cylinder-256 cylinder 256
add curved-fold-64 curved-fold 64
add curved-fold-256 curved-fold 256

declare -A frame fold points loop latency
renderer=
for ((r = 0; r < runs; ++r)); do
  for s in "${scenes[@]}"; do
    for mode in draft full; do
      extra=()
      [ "$mode" = full ] && extra=(--full-folds)
      if ! out=$(xvfb-run -a -s "-screen 0 1920x1080x24" "$bin" view "$work/$s.json" --size "$size" \
                   --screenshot "$work/shot.png" --bench-drag "$frames" "${extra[@]}" 2>&1); then
        echo "drag_frames: the studio failed on $s ($mode):" >&2
        echo "$out" >&2
        exit 1
      fi
      line=$(grep "drag frame median" <<<"$out")
      renderer=$(grep -m1 "renderer" <<<"$out" | sed 's/paperfold: renderer //')
      if [ "$mode" = draft ]; then
        studio=$(grep "studio loop" <<<"$out")
        loop[$s]+="$(sed -E 's/.*frame median ([0-9.]+) ms.*/\1/' <<<"$studio") "
        latency[$s]+="$(sed -E 's/.*edit to screen median ([0-9.]+) ms.*/\1/' <<<"$studio") "
      fi
      frame[$s.$mode]+="$(sed -E 's/.*drag frame median ([0-9.]+) ms.*/\1/' <<<"$line") "
      fold[$s.$mode]+="$(sed -E 's/.*folding ([0-9.]+) ms.*/\1/' <<<"$line") "
      points[$s]=$(sed -E 's/.*, ([0-9]+) contour points.*/\1/' <<<"$line")
    done
  done
done

stat() {  # "median (min-max)" of the numbers given
  tr ' ' '\n' <<<"$1" | grep . | sort -g | awk '{v[NR]=$1} END {printf "%.1f (%.1f-%.1f)", v[int((NR+1)/2)], v[1], v[NR]}'
}
echo "Drag frame medians in ms: the median of $runs runs ($frames frames each) and their range."
echo "Renderer: $renderer"
echo
echo "| scene | points | draft frame | of it: fold | full-folds frame | of it: fold | studio loop frame | edit to screen | draft < 16 ms |"
echo "|---|---|---|---|---|---|---|---|---|"
for s in "${scenes[@]}"; do
  med=$(stat "${frame[$s.draft]}" | cut -d' ' -f1)
  ok=$(awk -v m="$med" 'BEGIN {print (m < 16 ? "yes" : "NO")}')
  echo "| $s | ${points[$s]} | $(stat "${frame[$s.draft]}") | $(stat "${fold[$s.draft]}") | $(stat "${frame[$s.full]}") | $(stat "${fold[$s.full]}") | $(stat "${loop[$s]}") | $(stat "${latency[$s]}") | $ok |"
done

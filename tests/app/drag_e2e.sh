#!/usr/bin/env bash
# End-to-end, as a person would: the real studio under Xvfb, driven by xdotool: F12, press on contour
# point 0 in the 3D view and drag it up, F12, Ctrl+Q (unsaved changes: the studio asks and stays),
# S (save, then quit). Run inside xvfb-run.
# Usage: drag_e2e.sh PAPERFOLD_BIN SCENE WORKDIR
# Leaves WORKDIR/scene.json (saved from the prompt), WORKDIR/paperfold-001.png, -002.png (before, after;
# a second run adds -003 and -004),
# WORKDIR/asked (the studio was still running after Ctrl+Q) and WORKDIR/exit_code.
set -euo pipefail
bin=$1; scene=$2; work=$3
mkdir -p "$work"
shots() { find "$work" -maxdepth 1 -name 'paperfold-*.png' | wc -l; }
before=$(shots)  # a second run in the same folder numbers past the first one's screenshots
cp "$scene" "$work/scene.json"
. "$(dirname "$0")/studio_e2e_lib.sh"
start_studio "$bin" "$work" "$work/scene.json"
x=$((X + px)); y=$((Y + py))
step() { xdotool "$@"; sleep 0.15; }
# Waits (up to 20 s: a sanitizer build beside other tests is slow) until F12 has saved screenshot N.
wait_shots() { for _ in $(seq 200); do [ "$(shots)" -ge $((before + $1)) ] && break; sleep 0.1; done; }
step mousemove 900 600
step key F12
wait_shots 1
step mousemove "$x" "$y"
step mousedown 1
for k in 1 2 3 4 5 6 7 8 9 10; do step mousemove "$x" $((y - 8 * k)); done
step mouseup 1
sleep 1
step key F12
wait_shots 2
step key ctrl+q
sleep 1
kill -0 "$pid" 2>/dev/null && touch "$work/asked"
step key s
for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
trap - EXIT
if kill -0 "$pid" 2>/dev/null; then
  kill "$pid"
  echo "still running" > "$work/exit_code"
else
  wait "$pid" && echo 0 > "$work/exit_code" || echo $? > "$work/exit_code"
fi

#!/usr/bin/env bash
# End-to-end: the real studio under Xvfb; the mouse rests on contour point 0 of the 3D view and F12
# takes a screenshot. Run inside xvfb-run.
# Usage: hover_e2e.sh PAPERFOLD_BIN SCENE WORKDIR
# Leaves WORKDIR/paperfold-001.png and WORKDIR/point.txt ("x y": point 0 in the PNG's pixels).
set -euo pipefail
bin=$1; scene=$2; work=$3
. "$(dirname "$0")/studio_e2e_lib.sh"
start_studio "$bin" "$work" "$scene"
echo "$px $py" > "$work/point.txt"
xdotool mousemove $((X + px)) $((Y + py)); sleep 0.4
xdotool key F12
for _ in $(seq 50); do [ -f "$work/paperfold-001.png" ] && break; sleep 0.1; done

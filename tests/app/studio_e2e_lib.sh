# Sourced by the studio's end-to-end scripts (run inside xvfb-run): start_studio BIN WORKDIR [ARGS...]
# starts the studio, waits for its first frames and sets pid, X, Y (the window's position on the
# screen) and px, py (contour point 0 in the 3D view, window pixels). The studio is killed on exit.
start_studio() {
  local bin=$1 work=$2
  shift 2
  mkdir -p "$work"
  PAPERFOLD_LAYOUT_OUT="$work/layout.txt" PAPERFOLD_SHOT_DIR="$work" "$bin" "$@" > "$work/studio.log" 2>&1 &
  pid=$!
  trap 'kill $pid 2>/dev/null || true' EXIT
  for _ in $(seq 150); do [ -f "$work/layout.txt" ] && break; sleep 0.1; done
  [ -f "$work/layout.txt" ] || { echo "the studio did not come up"; cat "$work/studio.log"; exit 1; }
  local wid
  wid=$(xdotool search --sync --name "paperfold studio" | head -1)
  eval "$(xdotool getwindowgeometry --shell "$wid")"
  read -r px py < "$work/layout.txt"
}

#!/usr/bin/env bash
# paperfold on a folder of crease-pattern SVGs (Origami Simulator's examples), one file at a time:
# Usage: tests/bench/crease_files.sh BINARY [SVG_DIR=/tmp/os-examples] [OUT_DIR=SVG_DIR/out] [FOLD_AMOUNT=0.5] [TABLE=OUT_DIR/table.md]
# Inputs: every SVG_DIR/*.svg (Origami Simulator's are named Folder__name.svg).
# Per example: convert (timeout 60 s); if it succeeds, fold at FOLD_AMOUNT (timeout 60 s) with a report.
# Writes OUT_DIR/results.jsonl (one JSON line per example), then crease_files_table.py (next to this script) -> TABLE.
set -u
BIN=${1:?usage: crease_files.sh BINARY [SVG_DIR] [OUT_DIR] [FOLD_AMOUNT]}
SVG_DIR=${2:-/tmp/os-examples}
OUT=${3:-$SVG_DIR/out}
AMT=${4:-0.5}
TABLE=${5:-$OUT/table.md}
HERE=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$OUT"
# Snapshot the binary so a rebuild during the run cannot mix two builds (or fail with rc 126 mid-relink).
cp -p "$BIN" "$OUT/paperfold.snapshot" || exit 1
{ echo "binary: $BIN"; echo "mtime: $(stat -c %y "$BIN")"; echo "sha256: $(sha256sum "$OUT/paperfold.snapshot" | cut -d' ' -f1)";
  echo "start: $(date -u +%FT%TZ)  load: $(cut -d' ' -f1-3 /proc/loadavg)"; } > "$OUT/binary.txt"
BIN="$OUT/paperfold.snapshot"
RES="$OUT/results.jsonl"
: > "$RES"
for svg in "$SVG_DIR"/*.svg; do
  name=$(basename "$svg" .svg)
  json="$OUT/$name.json"; rep="$OUT/$name.report.json"; obj="$OUT/$name.obj"
  rm -f "$json" "$rep" "$obj"
  timeout 60 "$BIN" convert "$svg" "$json" > "$OUT/$name.convert.log" 2>&1
  crc=$?
  frc=""; wall=""
  if [ $crc -eq 0 ]; then
    /usr/bin/time -f %e -o "$OUT/$name.fold.time" \
      timeout 60 "$BIN" fold "$json" --fold-amount "$AMT" --report "$rep" -o "$obj" > "$OUT/$name.fold.log" 2>&1
    frc=$?
    wall=$(tail -n 1 "$OUT/$name.fold.time")
  fi
  python3 - "$name" "$crc" "$frc" "$wall" "$OUT" >> "$RES" <<'PY'
import json, sys, os
name, crc, frc, wall, out = sys.argv[1:6]
def read(p):
    try: return open(p, encoding='utf-8', errors='replace').read()
    except OSError: return ''
r = {'name': name, 'convert_rc': int(crc), 'convert_msg': read(os.path.join(out, name + '.convert.log')).strip()}
if frc != '':
    r['fold_rc'] = int(frc)
    r['fold_msg'] = read(os.path.join(out, name + '.fold.log')).strip()
    try: r['wall_s'] = float(wall)
    except ValueError: r['wall_s'] = None
    try: r['report'] = json.load(open(os.path.join(out, name + '.report.json')))
    except (OSError, ValueError): r['report'] = None
print(json.dumps(r))
PY
  echo "$name convert=$crc fold=${frc:--} wall=${wall:--}" >&2
done
echo "end: $(date -u +%FT%TZ)  load: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$OUT/binary.txt"
python3 "$HERE/crease_files_table.py" "$RES" "$AMT" > "$TABLE"
{ echo; echo "Run info:"; echo; sed 's/^/    /' "$OUT/binary.txt"; } >> "$TABLE"
echo "table: $TABLE" >&2

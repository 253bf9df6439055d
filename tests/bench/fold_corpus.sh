#!/usr/bin/env bash
# Folds every .fold and .svg file of a folder with `paperfold fold`, each in its own process (60 s
# limit), and prints a Markdown table: the file, its exit code, the message codes it said, and the
# first error's text; then how many folded. Corpora are not part of the repository: Rabbit Ear's test
# files and Origami Simulator's examples are read where they were saved.
#   tests/bench/fold_corpus.sh build/src/paperfold DIR [OUT_DIR]
set -u
BIN=${1:?usage: fold_corpus.sh BINARY DIR [OUT_DIR]}
DIR=${2:?usage: fold_corpus.sh BINARY DIR [OUT_DIR]}
OUT=${3:-$(mktemp -d)}
mkdir -p "$OUT"
total=0 folded=0
echo "| file | exit | codes | error |"
echo "|---|---|---|---|"
for f in "$DIR"/*.fold "$DIR"/*.svg; do
  [ -e "$f" ] || continue
  name=$(basename "$f")
  timeout 60 "$BIN" fold "$f" -o "$OUT/$name.obj" --report "$OUT/$name.report.json" > "$OUT/$name.log" 2>&1
  rc=$?
  codes=$(grep -o '\[[a-z_]*\]' "$OUT/$name.log" | sort -u | tr -d '[]' | tr '\n' ' ')
  error=$(grep -m1 'error \[' "$OUT/$name.log" | sed 's/.*error \[[a-z_]*\]: //; s/|/\\|/g' | cut -c1-160)
  echo "| $name | $rc | $codes | $error |"
  total=$((total + 1))
  [ $rc -eq 0 ] && folded=$((folded + 1))
done
echo
echo "$folded of $total fold."

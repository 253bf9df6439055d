#!/usr/bin/env bash
# Long fuzzing, outside CI: every libFuzzer target for MINUTES each, two at a time (one per core), in
# the `fuzz` preset's build. The corpora live in build-fuzz/long/corpus_<target> and grow from run to
# run; they start from the same seeds as the bounded runs of the test suite. Prints, per target, the
# executions and the units the run added to its corpus, and stops at the first sanitizer report or
# crash with the reproducer's path.
# Usage: tests/fuzz/long.sh MINUTES [TARGET ...]   (targets: the fuzz_* programs, without the prefix)
set -euo pipefail
minutes=${1:?usage: tests/fuzz/long.sh MINUTES [TARGET ...]}
shift
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz
bin=build-fuzz/tests/fuzz
if [ $# -gt 0 ]; then targets=("$@"); else
  targets=()
  for f in "$bin"/fuzz_*; do [ -x "$f" ] && targets+=("$(basename "$f" | sed 's/^fuzz_//')"); done
fi
out=build-fuzz/long
mkdir -p "$out"
seconds=$((minutes * 60))

seed() {  # seed a fresh corpus the way tests/fuzz/run_fuzz.cmake does
  local t=$1 dir=$2
  mkdir -p "$dir"
  local seeds=()
  case $t in
    fold_file) seeds=("$root"/../shared/fold-examples/*.fold) ;;
    svg_file) seeds=("$root"/tests/fuzz/svg_seeds/*.svg "$root"/../shared/svg-examples/*.svg) ;;
    *) seeds=("$root"/assets/*.json) ;;
  esac
  for s in "${seeds[@]}"; do [ -f "$s" ] && cp -n "$s" "$dir/seed_$(basename "$s")"; done
  return 0
}

run_one() {  # target: runs it, writes its log; exit status is the fuzzer's
  local t=$1 corpus=$out/corpus_$t
  seed "$t" "$corpus"
  ls "$corpus" | wc -l > "$out/$t.before"
  "$bin/fuzz_$t" "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$out/$t-" > "$out/$t.log" 2>&1
}

report() {  # target
  local t=$1 execs units before
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$out/$t.log" | grep -o '[0-9]*$' || echo "?")
  before=$(cat "$out/$t.before")
  units=$(( $(ls "$out/corpus_$t" | wc -l) - before ))
  printf '| %-12s | %5d min | %12s | %9d | %9d |\n' "$t" "$minutes" "$execs" "$units" "$((before + units))"
}

echo "fuzzing ${#targets[@]} targets for $minutes min each, two at a time; logs in $out/"
declare -A pid_of
failed=""
i=0
running=()
start_next() {
  if [ $i -lt ${#targets[@]} ]; then
    local t=${targets[$i]}
    i=$((i + 1))
    run_one "$t" &
    pid_of[$!]=$t
    running+=($!)
  fi
}
start_next
start_next
results=()
while [ ${#running[@]} -gt 0 ]; do
  set +e
  wait -n -p done_pid "${running[@]}"
  rc=$?
  set -e
  t=${pid_of[$done_pid]}
  running=("${running[@]/$done_pid}")
  running=($(printf '%s\n' "${running[@]}" | grep -v '^$' || true))
  if [ $rc -ne 0 ]; then
    failed=$t
    for p in "${running[@]}"; do kill "$p" 2> /dev/null || true; done
    break
  fi
  results+=("$(report "$t")")
  start_next
done

echo "| target       | time      |   executions | new units | corpus    |"
echo "|---|---|---|---|---|"
for r in "${results[@]}"; do echo "$r"; done
if [ -n "$failed" ]; then
  echo "fuzz_$failed stopped with a report (log: $out/$failed.log):"
  grep -E 'ERROR: |SUMMARY: |runtime error' "$out/$failed.log" | head -5 || true
  repro=$(grep -o "Test unit written to [^ ]*" "$out/$failed.log" | sed 's/Test unit written to //' | tail -1)
  echo "reproducer: ${repro:-see the log}"
  echo "replay: $bin/fuzz_$failed ${repro:-REPRODUCER}"
  exit 1
fi

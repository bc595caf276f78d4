#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz preset: clang, ASan + UBSan) and runs each for SECONDS
# (as many at once as the machine has cores) on its committed seed corpus (fuzz/corpus/<harness>/,
# read only: new inputs go to a scratch directory). A crash, a sanitizer report, a timeout or an
# OOM fails the run; the input that caused it is kept in build/fuzz/findings/<harness>/.
# Usage: scripts/fuzz.sh [SECONDS] [--markdown FILE]
#   SECONDS      per harness (default 10: what CI runs)
#   --markdown   put the figures (execs, new corpus entries, crashes) between the
#                <!-- fuzz:begin --> and <!-- fuzz:end --> markers of FILE (docs/reliability.md)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh >/dev/null   # clang, libFuzzer, clang-tidy, cppcheck
seconds=10
markdown=""
while [ $# -gt 0 ]; do
  case "$1" in
    --markdown) markdown="$2"; shift 2 ;;
    [0-9]*) seconds="$1"; shift ;;
    *) echo "usage: scripts/fuzz.sh [SECONDS] [--markdown FILE]" >&2; exit 2 ;;
  esac
done

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
bin=build/fuzz/fuzz
findings=build/fuzz/findings
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

declare -A max_len=([fuzz_dbw_codec]=16 [fuzz_candump]=4096 [fuzz_load_vehicle]=4096
                    [fuzz_load_controller]=4096 [fuzz_load_sim]=4096 [fuzz_load_scenario]=8192
                    [fuzz_controller]=16384)
harnesses=(fuzz_dbw_codec fuzz_candump fuzz_load_vehicle fuzz_load_controller fuzz_load_sim
           fuzz_load_scenario fuzz_controller)
rows=()
# One harness per core at a time (each is one process on one core; its SECONDS are wall
# time), then the figures in the order above.
run_harness() {
  local h="$1" status=0
  mkdir -p "$scratch/$h" "$findings/$h"
  "$bin/$h" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="${max_len[$h]}" \
    -print_final_stats=1 -artifact_prefix="$findings/$h/" "$scratch/$h" "fuzz/corpus/$h" \
    >"$scratch/$h.log" 2>&1 || status=$?
  echo "$status" >"$scratch/$h.status"
}
for h in "${harnesses[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$(nproc)" ]; do wait -n || true; done
  run_harness "$h" &
done
wait
failed=0
total_execs=0
for h in "${harnesses[@]}"; do
  log="$scratch/$h.log"
  status="$(cat "$scratch/$h.status")"
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  rate="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)"
  seeds="$(find "fuzz/corpus/$h" -type f | wc -l)"
  found="$(find "$scratch/$h" -type f | wc -l)"
  cov="$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)"
  if [ "$status" -eq 0 ]; then verdict="no crash"; else
    why="$(grep -aoE "invariant broken: [^|]*|SUMMARY: [^|]*" "$log" | head -1)"
    verdict="**FAILED (exit $status)**${why:+: $why}"; failed=1
    echo "fuzz: $h failed; its log:" >&2
    grep -aE "ERROR|invariant|SUMMARY|Test unit written|runtime error" "$log" | head -20 >&2 || true
  fi
  total_execs=$((total_execs + ${execs:-0}))
  echo "fuzz: $h: ${execs:-?} execs (${rate:-?}/s), coverage ${cov:-?} edges, $seeds seeds + $found new inputs, $verdict"
  rows+=("| $h | $seconds s | ${execs:-?} | ${rate:-?} | ${cov:-?} | $seeds | $found | $verdict |")
done

if [ -n "$markdown" ]; then
  table="$(printf '%s\n' \
    "Produced by \`scripts/fuzz.sh $seconds --markdown $markdown\` ($(clang++ --version | head -1), $(nproc) cores)." \
    "" \
    "| harness | time | execs | execs/s | edges | seeds | new inputs | result |" \
    "|---|---|---|---|---|---|---|---|" "${rows[@]}" "" \
    "Total: $total_execs executions.")"
  python3 - "$markdown" "$table" <<'PY'
import sys
path, body = sys.argv[1], sys.argv[2]
text = open(path).read()
b, e = "<!-- fuzz:begin -->", "<!-- fuzz:end -->"
i, j = text.find(b), text.find(e)
if i < 0 or j < i:
    sys.exit(path + ": needs the markers " + b + " and " + e)
with open(path, "w") as f:
    f.write(text[:i + len(b)] + "\n" + body + "\n" + text[j:])
PY
fi
exit "$failed"

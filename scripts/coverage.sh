#!/usr/bin/env bash
# Runs the test command on the coverage preset (gcc --coverage: build, every test), then writes the gcovr report and
# enforces the floors of scripts/coverage_floors.txt.
#   build/coverage/coverage/index.html   the report, line by line
#   build/coverage/coverage/summary.json per-file figures (gcovr --json-summary)
# Usage: scripts/coverage.sh [--markdown FILE]  (the per-directory table between the
#        <!-- coverage:begin --> and <!-- coverage:end --> markers of FILE, docs/reliability.md)
set -euo pipefail
cd "$(dirname "$0")/.."
markdown=""
if [ "${1:-}" = "--markdown" ]; then markdown="$2"; fi
bash scripts/test.sh coverage   # the README's test command: build, then every test
out=build/coverage/coverage
mkdir -p "$out"
# Counted: the library (ulc/), can_io/ and apps/, not the tests, benchmarks or fuzz harnesses.
gcovr -j 2 --root . --object-directory build/coverage \
  --filter 'ulc/' --filter 'can_io/' --filter 'apps/' \
  --exclude-throw-branches --exclude-unreachable-branches \
  --html-details "$out/index.html" --json-summary "$out/summary.json" --json-summary-pretty \
  --print-summary >"$out/summary.txt"
cat "$out/summary.txt"
python3 scripts/coverage_check.py "$out/summary.json" scripts/coverage_floors.txt ${markdown:+--markdown "$markdown"}

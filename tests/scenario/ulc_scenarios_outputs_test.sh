#!/usr/bin/env bash
# ulc_scenarios checks every write: an unwritable --json path is refused before any run, a
# trace file or stdout that cannot be written is an error naming it, exit status 2.
# Usage: ulc_scenarios_outputs_test.sh ULC_SCENARIOS   (run from the source tree)
set -euo pipefail
prog="$1"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

expect_error() {  # expect_error PATTERN STDOUT CMD...: exit 2 and PATTERN on stderr
  local pattern="$1" out="$2"; shift 2
  local status=0
  "$@" >"$out" 2>"$tmp/err" || status=$?
  cat "$tmp/err" >&2
  [ "$status" -eq 2 ] || fail "$*: exit $status, want 2"
  grep -q -- "$pattern" "$tmp/err" || fail "$*: stderr lacks '$pattern'"
}

# Refused at start-up: with stdout on a file we can see that no run line was printed.
expect_error "$tmp/no/r.json: cannot write the JSON results: No such file or directory" "$tmp/out" \
  "$prog" stop_and_go --controllers ulc --json "$tmp/no/r.json"
[ ! -s "$tmp/out" ] || fail "a scenario ran before the --json path was refused"

mkdir -p "$tmp/trace/stop_and_go.ulc.csv"   # a directory where the trace file must go
expect_error "$tmp/trace/stop_and_go.ulc.csv: cannot write the trace" /dev/null \
  "$prog" stop_and_go --controllers ulc --quiet --trace-dir "$tmp/trace"

expect_error "stdout: writing failed: No space left on device" /dev/full "$prog" --list
# A run line that cannot be written stops the program at once, naming stdout.
expect_error "stdout: writing failed: No space left on device" /dev/full \
  "$prog" stop_and_go --controllers ulc
echo "ok"

#!/usr/bin/env bash
# ulc_node --sim --record: the record starts at the fixed epoch kSimRecordEpochNs
# (1700000000 s, apps/ulc_node/frame_recorder.hpp), two --fast runs give identical records, and
# can-utils' log2asc (scripts/setup.sh installs it) converts it with one header, as Vector tools
# need (a log starting at t = 0 made log2asc repeat its header for every frame of the first
# second). Usage: sim_record_epoch_test.sh ULC_NODE
set -euo pipefail
node="$1"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
command -v log2asc >/dev/null || fail "log2asc missing: run scripts/setup.sh (can-utils)"

for run in 1 2; do
  "$node" --sim --fast --scenario demo_drive --duration 3 --no-telemetry --quiet \
    --record "$tmp/r$run.log" || fail "ulc_node exit $?"
done
cmp -s "$tmp/r1.log" "$tmp/r2.log" || fail "two --fast runs gave different records"

first="$(head -n 1 "$tmp/r1.log" | sed -e 's/^(\([0-9.]*\)).*/\1/')"
last="$(tail -n 1 "$tmp/r1.log" | sed -e 's/^(\([0-9.]*\)).*/\1/')"
case "$first" in
  1700000000.*) ;;
  *) fail "the record starts at $first, not at the epoch 1700000000 s" ;;
esac
case "$last" in
  1700000002.* | 1700000003.*) ;;
  *) fail "a 3 s run ends at $last, not 2 to 4 s after the epoch" ;;
esac

iface="$(head -n 1 "$tmp/r1.log" | awk '{print $2}')"
TZ=UTC log2asc -I "$tmp/r1.log" "$iface" > "$tmp/r1.asc" || fail "log2asc exit $?"
headers="$(grep -c '^date ' "$tmp/r1.asc" || true)"
[ "$headers" -eq 1 ] || fail "log2asc wrote $headers headers, expected 1"
grep -q '^date Tue Nov 14 22:13:20 2023' "$tmp/r1.asc" || fail "log2asc header: $(grep '^date' "$tmp/r1.asc")"
frames="$(wc -l < "$tmp/r1.log")"
lines="$(grep -c ' Rx \| Tx ' "$tmp/r1.asc" || true)"
[ "$lines" -eq "$frames" ] || fail "log2asc wrote $lines frames of $frames"
echo "ok: record starts at $first, $frames frames, one log2asc header"

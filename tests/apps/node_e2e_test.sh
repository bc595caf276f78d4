#!/usr/bin/env bash
# End-to-end tests of ulc_node, one per CASE (ctest runs each as its own test):
#   sim_fast          --sim --fast on demo_drive: exit 0, sane summary JSON, the record decodes
#                     frame by frame (record_check) and with ulc_decode
#   sigterm           real time, SIGTERM mid-run: exit 0, complete record ending in EN=0 commands
#   bad_can           --can nonexistent0: exit 1 with a message naming the interface
#   unknown_scenario  --scenario no_such: exit 1 listing the scenarios there are
#   bad_params        a parameter file with a bad field: exit 1 naming the field
#   no_lcm            --no-telemetry: the node runs without joining LCM at all
#   telemetry_netns   telemetry received by a second process and logged by lcm-logger, inside a
#                     private network namespace (nothing leaves the machine)
#   lcm_commands_netns  --sim --command-source lcm in real time, driven by a second process
#                     (lcm_stack_probe) over udpm inside a private network namespace: the car
#                     drives off, the NaN command is rejected, the scenario's commands stay off
#   unwritable_summary  --summary in a missing directory: exit 1 at start-up (no run), naming it
#   unwritable_outputs  stdout on /dev/full, then the record on /dev/full: exit 1 naming each
#   lcm_unreachable_netns  no multicast route: the default URL failing costs telemetry only (a
#                     warning), but --command-source lcm without LCM is an error naming it
# Usage: node_e2e_test.sh CASE ULC_NODE RECORD_CHECK TELEMETRY_PROBE SOURCE_DIR ULC_DECODE
#                         LCM_STACK_PROBE
set -euo pipefail
case_="$1"; node="$2"; check="$3"; probe="$4"; src="$5"; decode="$6"; stack="$7"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# Every other test talks LCM only inside the process.
lcm=(--lcm memq://)

case "$case_" in
sim_fast)
  "$node" --sim --fast --scenario demo_drive "${lcm[@]}" --quiet \
    --summary "$tmp/s.json" --record "$tmp/r.log" || fail "exit $?"
  python3 - "$tmp/s.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
def need(cond, what):
    if not cond: sys.exit("summary: " + what + ": " + json.dumps(s, indent=1))
need(s["mode"] == "sim (fast)", "mode")
need(s["end_reason"] == "scenario end", "end_reason")
need(s["cycles"] >= 2500, "cycles")                      # 50 s at 50 Hz
need(s["distance_m"] > 100, "distance")                  # it drove
need(abs(s["final_speed_mps"]) < 0.05, "stopped at the end")
need(s["frames"]["rejected"] == 0, "no rejected frames")
need(s["frames"]["sent"] > 5 * 2000, "sent frames")
need(s["frames"]["received"] > 10 * 2000, "received frames")
need(s["loop"]["overruns"] == 0, "overruns")
need(s["telemetry"]["published"] == s["cycles"], "one telemetry message per cycle")
need(s["record"]["frames"] == s["frames"]["sent"] + s["frames"]["received"], "record complete")
print("summary ok")
PY
  "$check" "$tmp/r.log" --released
  "$decode" --summary-only "$tmp/r.log" || fail "ulc_decode refused the record"
  ;;
sigterm)
  "$node" --sim --scenario demo_drive "${lcm[@]}" --quiet --record "$tmp/r.log" \
    --summary "$tmp/s.json" &
  pid=$!
  sleep 1.5
  kill -TERM "$pid"
  status=0; wait "$pid" || status=$?
  [ "$status" -eq 0 ] || fail "exit $status after SIGTERM"
  python3 -c "import json,sys; s=json.load(open(sys.argv[1])); assert s['end_reason']=='SIGTERM', s['end_reason']" "$tmp/s.json"
  "$check" "$tmp/r.log" --released
  ;;
bad_can)
  status=0; "$node" --can nonexistent0 "${lcm[@]}" 2>"$tmp/err" || status=$?
  cat "$tmp/err"
  [ "$status" -eq 1 ] || fail "exit $status, want 1"
  grep -q "nonexistent0" "$tmp/err" || fail "the message does not name the interface"
  ;;
unknown_scenario)
  status=0; "$node" --sim --fast --scenario no_such "${lcm[@]}" 2>"$tmp/err" || status=$?
  cat "$tmp/err"
  [ "$status" -eq 1 ] || fail "exit $status, want 1"
  grep -q "no_such" "$tmp/err" || fail "the message does not name the scenario"
  grep -q "demo_drive" "$tmp/err" || fail "the message does not list the scenarios"
  ;;
bad_params)
  cat "$src/params/pacifica.yaml" "$src/params/controller.yaml" \
    | sed 's/^\(  wheelbase_m:\).*/\1 -3.0/' > "$tmp/all.yaml"
  mkdir "$tmp/scenarios"
  status=0; "$node" --sim --fast --params "$tmp/all.yaml" "${lcm[@]}" 2>"$tmp/err" || status=$?
  cat "$tmp/err"
  [ "$status" -eq 1 ] || fail "exit $status, want 1"
  grep -q "vehicle.wheelbase_m" "$tmp/err" || fail "the message does not name the field"
  ;;
telemetry_netns)
  if [ "${ULC_IN_NETNS:-}" != 1 ]; then
    exec env ULC_IN_NETNS=1 unshare -n -- "$0" "$@"
  fi
  ip link set lo up
  ip route add 224.0.0.0/4 dev lo
  url='udpm://239.255.76.67:7667?ttl=0'
  lcm-logger -q --lcm-url="$url" -c ULC_TELEMETRY --flush-interval=10 "$tmp/t.lcmlog" &
  logger=$!
  ULC_PROBE_NODE=1 "$probe" receive "$url" ULC_TELEMETRY 100 "$tmp/ready" &
  receiver=$!
  for _ in $(seq 100); do [ -e "$tmp/ready" ] && break; sleep 0.05; done
  sleep 0.2   # lcm-logger has been starting meanwhile
  "$node" --sim --scenario demo_drive --duration 3 --lcm "$url" --quiet || fail "node exit $?"
  wait "$receiver" || fail "the second process did not receive 100 good messages"
  kill -INT "$logger"; wait "$logger" || true
  ULC_PROBE_NODE=1 "$probe" read-log "$tmp/t.lcmlog" ULC_TELEMETRY 100
  ;;
no_lcm)
  "$node" --sim --fast --no-telemetry --quiet --summary "$tmp/s.json" 2>"$tmp/err" \
    || fail "exit $?"
  cat "$tmp/err"
  if grep -q LCM "$tmp/err"; then fail "LCM mentioned though not needed"; fi
  python3 - "$tmp/s.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert s["telemetry"]["published"] == 0, s["telemetry"]
assert s["commands"] == {"source": "can", "can_ignored": {"command": 0, "config": 0},
                         "lcm": None}, s["commands"]
assert s["distance_m"] > 100, s["distance_m"]
print("summary ok")
PY
  ;;
lcm_commands_netns)
  if [ "${ULC_IN_NETNS:-}" != 1 ]; then
    exec env ULC_IN_NETNS=1 unshare -n -- "$0" "$@"
  fi
  ip link set lo up
  ip route add 224.0.0.0/4 dev lo
  url='udpm://239.255.76.67:7667?ttl=0'
  "$stack" "$url" 3.0 20 "$tmp/ready" &
  stack_pid=$!
  for _ in $(seq 100); do [ -e "$tmp/ready" ] && break; sleep 0.05; done
  [ -e "$tmp/ready" ] || fail "the stack never got ready"
  "$node" --sim --scenario demo_drive --duration 5 --command-source lcm --lcm "$url" --quiet \
    --summary "$tmp/s.json" --record "$tmp/r.log" || fail "node exit $?"
  kill -TERM "$stack_pid"
  wait "$stack_pid" || fail "the stack did not see its commands echoed in the telemetry"
  python3 - "$tmp/s.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
c = s["commands"]
def need(cond, what):
    if not cond: sys.exit("summary: " + what + ": " + json.dumps(c, indent=1))
need(c["source"] == "lcm", "source")
need(c["lcm"]["command"]["used"] > 150, "LCM commands used")           # 5 s at 50 Hz
need(c["lcm"]["command"]["rejected"] == 1, "the NaN command rejected")
need("lin_vel_mps = nan" in c["lcm"]["last_rejection"], "the rejection named")
need(c["lcm"]["config"]["used"] > 15, "LCM configs used")
need(c["can_ignored"] == {"command": 0, "config": 0}, "the scenario's commands stayed off")
need(s["distance_m"] > 1.0, "the car drove off: %.2f m" % s["distance_m"])
print("summary ok: %.1f m driven on LCM commands" % s["distance_m"])
PY
  if grep -qE ' 07[67]#' "$tmp/r.log"; then fail "0x076/0x077 on the bus"; fi
  "$check" "$tmp/r.log" --released
  ;;
lcm_unreachable_netns)
  if [ "${ULC_IN_NETNS:-}" != 1 ]; then
    exec env ULC_IN_NETNS=1 unshare -n -- "$0" "$@"
  fi
  # Not even lo is up: LCM's default udpm URL has no route.
  env -u LCM_DEFAULT_URL "$node" --sim --fast --quiet --summary "$tmp/s.json" 2>"$tmp/err" \
    || fail "exit $? with telemetry only"
  cat "$tmp/err"
  grep -q "warning: LCM cannot open its default URL" "$tmp/err" || fail "no warning"
  grep -q "running without telemetry" "$tmp/err" || fail "the warning does not say the cost"
  python3 - "$tmp/s.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert s["telemetry"]["published"] == 0 and s["commands"]["lcm"] is None, s
assert s["distance_m"] > 100, s["distance_m"]
PY
  status=0
  env -u LCM_DEFAULT_URL "$node" --sim --command-source lcm --duration 1 2>"$tmp/err" || status=$?
  cat "$tmp/err"
  [ "$status" -eq 1 ] || fail "exit $status, want 1"
  grep -q "command-source lcm needs it" "$tmp/err" || fail "the error does not say why"
  ;;
unwritable_summary)
  # The scenario is 50 s of simulated time; refused at start-up, the node never plays it.
  status=0
  "$node" --sim --fast --scenario demo_drive "${lcm[@]}" --quiet --summary "$tmp/no/s.json" \
    --record "$tmp/r.log" 2>"$tmp/err" || status=$?
  cat "$tmp/err"
  [ "$status" -eq 1 ] || fail "exit $status, want 1"
  grep -q "$tmp/no/s.json: cannot write the summary: No such file or directory" "$tmp/err" \
    || fail "the error does not name the path and the reason"
  [ ! -s "$tmp/r.log" ] || fail "the node ran before refusing the summary path"
  ;;
unwritable_outputs)
  status=0
  "$node" --sim --fast --duration 1 "${lcm[@]}" >/dev/full 2>"$tmp/err" || status=$?
  cat "$tmp/err"
  [ "$status" -eq 1 ] || fail "stdout on /dev/full: exit $status, want 1"
  grep -q "stdout: writing the summary table failed: No space left on device" "$tmp/err" \
    || fail "the error does not name stdout and the reason"
  status=0
  "$node" --sim --fast --duration 1 "${lcm[@]}" --quiet --record /dev/full 2>"$tmp/err" \
    || status=$?
  cat "$tmp/err"
  [ "$status" -eq 1 ] || fail "record on /dev/full: exit $status, want 1"
  grep -q "/dev/full" "$tmp/err" || fail "the error does not name the record"
  status=0
  "$node" --sim --fast --duration 1 "${lcm[@]}" --quiet --summary /dev/full 2>"$tmp/err" \
    || status=$?
  cat "$tmp/err"
  [ "$status" -eq 1 ] || fail "summary on /dev/full: exit $status, want 1"
  grep -q "/dev/full: writing the summary failed: No space left on device" "$tmp/err" \
    || fail "the error does not name the summary and the reason"
  ;;
*)
  fail "unknown case $case_"
  ;;
esac
echo "ok: $case_"

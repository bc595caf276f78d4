#!/usr/bin/env bash
# Telemetry across processes, inside a private network namespace so that no packet can leave
# this machine: one process publishes on LCM's UDP multicast, a second receives and checks every
# message, and lcm-logger records the channel; the log is read back with lcm::LogFile.
# Usage: telemetry_netns_test.sh PATH/TO/telemetry_probe   (needs root for unshare -n)
set -euo pipefail
probe="$1"
if [ "${ULC_IN_NETNS:-}" != 1 ]; then
  exec env ULC_IN_NETNS=1 unshare -n -- "$0" "$@"
fi
ip link set lo up
ip route add 224.0.0.0/4 dev lo
url='udpm://239.255.76.67:7667?ttl=0'
tmp="$(mktemp -d)"
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; rm -rf "$tmp"; }
trap cleanup EXIT

lcm-logger -q --lcm-url="$url" -c ULC_TELEMETRY --flush-interval=10 "$tmp/telemetry.lcmlog" &
logger=$!; pids+=("$logger")
"$probe" receive "$url" ULC_TELEMETRY 50 "$tmp/ready" &
receiver=$!; pids+=("$receiver")
for _ in $(seq 100); do [ -e "$tmp/ready" ] && break; sleep 0.05; done
[ -e "$tmp/ready" ] || { echo "receiver never got ready"; exit 1; }

"$probe" publish "$url" ULC_TELEMETRY 30 &
publisher=$!; pids+=("$publisher")
wait "$receiver"          # fails the script (set -e) unless 50 good messages arrived
sleep 1                   # another ~100 messages for the logger
kill -TERM "$publisher"; wait "$publisher"
kill -INT "$logger"; wait "$logger" || true
"$probe" read-log "$tmp/telemetry.lcmlog" ULC_TELEMETRY 50
echo "telemetry crossed processes and was logged by lcm-logger"

#!/usr/bin/env bash
# Runs every benchmark (bench/*), the ulc_node load test, the decoding peers and the scaling runs,
# and writes docs/performance.md from what it measured (machine, date, commit and command with
# every table). No number in that file is typed by hand: regenerate it, do not edit it.
#
# Usage: scripts/bench.sh [--quick] [--preset NAME] [--out FILE] [--keep DIR]
#   --quick        a smoke run (under a minute on a built tree): tiny logs, short load runs, the
#                  scenario suites and the 1 h drive left out. For CI: proves the script works;
#                  its numbers mean nothing.
#   --preset NAME  the CMake preset to build and measure (default release; CI's quick run names
#                  release, which its release step has built already)
#   --out FILE     where the report goes (default docs/performance.md)
#   --keep DIR     keep the raw results (benchmark JSON, time -v output) in DIR
# A full run takes about 12 minutes on an idle 2-core machine (686 s on 2026-12-17, 60 s less
# since the SCHED_FIFO BM_SleepFloor runs beside cyclictest, 60 s more for BM_IoFloor plus the
# node's callgrind run since), most of it the six 60 s load runs of
# ulc_node (three buses, normal and SCHED_FIFO), the platform's wake-up floor and the hour-long
# drive; run it on a quiet machine, with nothing else building. The
# SCHED_FIFO runs (chrt -f 80, mlockall) need root or CAP_SYS_NICE and CAP_IPC_LOCK; without them
# the report says "not run".
#
# The sweep against the number of cars runs `$ULC_SWEEP_CMD` with {cars} replaced by the count
# when it is set (for the robustness sweep program); otherwise it runs the scenario suite once
# per car, each car a different simulator seed (ulc_scenarios --seed K).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD

quick=0
preset=release
out=docs/performance.md
keep=""
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --preset) preset="$2"; shift ;;
    --out) out="$2"; shift ;;
    --keep) keep="$2"; shift ;;
    -h|--help) sed -n '2,24p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "bench.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

export PATH="$ROOT/.venv/bin:${ULC_VENV:+$ULC_VENV/bin:}$PATH"
if ! python3 -c "import cantools, can" 2>/dev/null; then
  echo "bench.sh: python3 lacks cantools or python-can; run scripts/setup.sh" >&2
  exit 1
fi
for tool in /usr/bin/time strace valgrind cyclictest; do
  command -v "$tool" >/dev/null || { echo "bench.sh: $tool is missing; run scripts/setup.sh" >&2; exit 1; }
done

BUILD="build/$preset"
TARGETS=(bench_core bench_scenario bench_sim bench_dbw bench_can_io bench_node ulc_node ulc_decode ulc_scenarios)
echo "bench.sh: building ${TARGETS[*]} ($preset)" >&2
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" --target "${TARGETS[@]}" >/dev/null

if [ -n "$keep" ]; then mkdir -p "$keep"; W=$(cd "$keep" && pwd); else W=$(mktemp -d); trap 'rm -rf "$W"' EXIT; fi
started=$(date +%s)

# --- what the report says about the run --------------------------------------------------------
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
if [ -n "$(git status --porcelain --untracked-files=no 2>/dev/null)" ]; then commit="$commit+changes"; fi
cpu_model=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)
python3 - "$W/meta.json" "$commit" "$preset" "$quick" "$cpu_model" <<'EOF'
import gzip, json, os, platform, re, sys, datetime
path, commit, preset, quick, cpu = sys.argv[1:6]
# The kernel's preemption model bounds the SCHED_FIFO jitter: the one in force where debugfs says
# it ("none voluntary (full)"), else the build's default from /proc/config.gz.
preempt = "unknown"
try:
    m = re.search(r"\((\w+)\)", open("/sys/kernel/debug/sched/preempt").read())
    preempt = m.group(1) if m else preempt
except OSError:
    try:
        cfg = gzip.open("/proc/config.gz", "rt").read()
        for model in ("RT", "NONE", "VOLUNTARY", "PREEMPT"):
            if re.search(r"^CONFIG_PREEMPT%s=y$" % ("" if model == "PREEMPT" else "_" + model), cfg, re.M):
                preempt = {"RT": "rt", "NONE": "none", "VOLUNTARY": "voluntary", "PREEMPT": "full"}[model] + " (the build's default)"
                break
    except OSError:
        pass
    m = re.search(r"\bpreempt=(\w+)", open("/proc/cmdline").read())
    if m:
        preempt = m.group(1) + " (preempt= on the kernel command line)"
json.dump({"commit": commit, "preset": preset, "quick": quick == "1", "cpu": cpu,
           "cores": os.cpu_count(), "kernel": platform.release(), "preempt": preempt,
           "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
           "load_start": os.getloadavg()[0]}, open(path, "w"))
EOF

# Each measurement appends one line to commands.txt: "KEY<TAB>command as run", and the report
# quotes it with the table.
note_cmd() { printf '%s\t%s\n' "$1" "$2" >> "$W/commands.txt"; }
loadavg() { cut -d' ' -f1 /proc/loadavg; }

if [ "$quick" = 1 ]; then
  MIN_TIME=0.01; REPS=1; LOAD_S=2; LOG_REPEATS=5; PEER_REPEATS=5
else
  MIN_TIME=0.5; REPS=5; LOAD_S=60; LOG_REPEATS=500; PEER_REPEATS=100
fi

# Google Benchmark: JSON results into $W/NAME.json, the command noted.
gbench() {
  local key=$1 bin=$2; shift 2
  local cmd=("$BUILD/bench/${bin#bench_}/$bin" "$@" --benchmark_out="$W/$key.json" --benchmark_out_format=json)
  echo "bench.sh: $key" >&2
  note_cmd "$key" "${cmd[*]//$W\//}"
  echo "$key $(loadavg)" >> "$W/load.txt"
  "${cmd[@]}" > "$W/$key.console" 2>&1 || { cat "$W/$key.console" >&2; exit 1; }
}

# CPU (user, system: microseconds, from wait4's rusage, where /usr/bin/time rounds to 10 ms) and
# wall time of one command, in /usr/bin/time -v's words, to $W/KEY.time; its peak RSS from
# /usr/bin/time -f %M to $W/KEY.rss (a small launcher: a Python parent would leave its own RSS in
# the child's peak across exec); its stdout to $W/KEY.out, its stderr to $W/KEY.err.
RUSAGE_RUNNER='
import os, subprocess, sys, time
t0 = time.monotonic()
child = subprocess.Popen(["/usr/bin/time", "-f", "%M", "-o", sys.argv[1] + ".rss"] + sys.argv[2:])
_, status, ru = os.wait4(child.pid, 0)
wall = time.monotonic() - t0
with open(sys.argv[1] + ".time", "w") as f:
    f.write("User time (seconds): %.6f\n" % ru.ru_utime)
    f.write("System time (seconds): %.6f\n" % ru.ru_stime)
    f.write("Elapsed (wall clock) time (h:mm:ss or m:ss): 0:%.6f\n" % wall)
    f.write("Voluntary context switches: %d\n" % ru.ru_nvcsw)
sys.exit(os.waitstatus_to_exitcode(status))
'
timed() { timed_out "$W/$1.out" "$@"; }
# timed_out FILE KEY CMD...: timed, with the command's stdout to FILE (ulc_decode's listings go to
# /dev/null, as the peers' do: a file's page-cache writes are the kernel's work, not the decoder's).
timed_out() {
  local out=$1 key=$2; shift 2
  echo "bench.sh: $key" >&2
  if [ "$out" = /dev/null ]; then note_cmd "$key" "$* > /dev/null"; else note_cmd "$key" "$*"; fi
  echo "$key $(loadavg)" >> "$W/load.txt"
  python3 -c "$RUSAGE_RUNNER" "$W/$key" "$@" > "$out" 2> "$W/$key.err" || { cat "$W/$key.err" >&2; exit 1; }
}

AGG=(--benchmark_repetitions="$REPS" --benchmark_report_aggregates_only=true --benchmark_min_time="$MIN_TIME")

# --- core step, the baseline's step, the player, the suite ------------------------------------
gbench core bench_core "${AGG[@]}"
if [ "$quick" = 1 ]; then
  gbench scenario bench_scenario "${AGG[@]}" --benchmark_filter='Step|Player'
else
  gbench scenario bench_scenario "${AGG[@]}"
fi

# Instructions per core step and per simulated second (callgrind, counted inside the function
# only: --toggle-collect), the figures a loaded machine does not blur. The step is averaged
# over the calls of a 0.3 s benchmark run; the simulated second is the first one of a fresh car
# (one iteration: the car's state, and so the cost, changes from second to second).
callgrind_calls() {  # NAME BINARY FILTER MIN_TIME FUNCTION
  note_cmd "$1" "valgrind --tool=callgrind --toggle-collect='$5*' $BUILD/$2 --benchmark_filter=$3 --benchmark_min_time=$4"
  echo "bench.sh: $1" >&2
  valgrind --tool=callgrind --callgrind-out-file="$W/$1.callgrind" --toggle-collect="$5*" "$BUILD/$2" \
    --benchmark_filter="$3" --benchmark_min_time="$4" > /dev/null 2>&1
  callgrind_annotate --inclusive=yes --tree=caller "$W/$1.callgrind" > "$W/$1.txt"
}
callgrind_calls callgrind_step bench/core/bench_core BM_StepCruising 0.3 'ulc::core::Controller::step'
callgrind_calls callgrind_sim bench/sim/bench_sim BM_SimulatedSecond 0.01 'ulc::sim::VirtualPacifica::advance_to'

# --- simulator ---------------------------------------------------------------------------------
gbench sim bench_sim "${AGG[@]}"
# ulc_node --sim --fast: kernel share from time -v, system calls per cycle from strace -c.
timed sim_fast "$BUILD/apps/ulc_node" --sim --fast --quiet --no-telemetry --summary "$W/sim_fast.json"
note_cmd sim_fast_strace "strace -f -c -o FILE $BUILD/apps/ulc_node --sim --fast --quiet --no-telemetry"
strace -f -c -o "$W/sim_fast.strace" "$BUILD/apps/ulc_node" --sim --fast --quiet --no-telemetry \
  --summary "$W/sim_fast_strace.json" > /dev/null 2>&1
# The same with telemetry published in-process (LCM memq://): what LCM adds.
timed sim_fast_lcm "$BUILD/apps/ulc_node" --sim --fast --quiet --lcm memq:// --summary "$W/sim_fast_lcm.json"
note_cmd sim_fast_lcm_strace "strace -f -c -o FILE $BUILD/apps/ulc_node --sim --fast --quiet --lcm memq://"
strace -f -c -o "$W/sim_fast_lcm.strace" "$BUILD/apps/ulc_node" --sim --fast --quiet --lcm memq:// \
  > /dev/null 2>&1

# --- codec, candump, transports ---------------------------------------------------------------
if [ "$quick" = 1 ]; then
  gbench dbw bench_dbw --benchmark_min_time="$MIN_TIME" --benchmark_filter=-DecodeLog
else
  gbench dbw bench_dbw --benchmark_min_time="$MIN_TIME"
fi
gbench can_io bench_can_io --benchmark_min_time="$MIN_TIME"

# --- ulc_node: one cycle, load runs ---------------------------------------------------------
gbench node_cycle bench_node "${AGG[@]}" --benchmark_filter=BM_NodeCycle
# BM_SleepFloor (a bare clock_nanosleep loop, same grid, same length) and BM_IoFloor (the same
# loop plus the node's receive and send on bus 2, nothing decoded or stepped) run with the load
# runs, under the same scheduling: the floors they are read against.
load_filter="BM_SleepFloor/s:$LOAD_S/|BM_IoFloor/s:$LOAD_S/|BM_LoadRun/s:$LOAD_S/"
if [ "$quick" = 1 ]; then load_filter="BM_SleepFloor/s:$LOAD_S/|BM_IoFloor/s:$LOAD_S/|BM_LoadRun/s:$LOAD_S/bus:2"; fi
gbench node_load bench_node --benchmark_filter="$load_filter"
# System calls of the node thread per cycle: the 2 s load run on the socketpair with the kernel
# filter under strace -ff (one file per thread; the node loop runs on the main thread, whose file
# is the one named by the process id). Counts, not times: strace slows every call.
note_cmd node_strace "strace -ff -o FILE $BUILD/bench/node/bench_node --benchmark_filter=BM_LoadRun/s:2/bus:2"
echo "bench.sh: node_strace" >&2
echo "node_strace $(loadavg)" >> "$W/load.txt"
mkdir -p "$W/node_strace"
strace -ff -o "$W/node_strace/t" "$BUILD/bench/node/bench_node" --benchmark_filter=BM_LoadRun/s:2/bus:2 \
  --benchmark_out="$W/node_strace.json" --benchmark_out_format=json > "$W/node_strace.console" 2>&1 \
  || { cat "$W/node_strace.console" >&2; exit 1; }
# Instructions of the node's own work per cycle (callgrind, inside UlcNode::drain and
# UlcNode::cycle only): the same 2 s load run, which a loaded machine does not blur.
node_cg_cmd=(valgrind --tool=callgrind "--toggle-collect=ulc::node::UlcNode::drain*"
  "--toggle-collect=ulc::node::UlcNode::cycle*" --callgrind-out-file="$W/callgrind_node.callgrind"
  "$BUILD/bench/node/bench_node" --benchmark_filter=BM_LoadRun/s:2/bus:2)
note_cmd callgrind_node "valgrind --tool=callgrind --toggle-collect='ulc::node::UlcNode::drain*' --toggle-collect='ulc::node::UlcNode::cycle*' $BUILD/bench/node/bench_node --benchmark_filter=BM_LoadRun/s:2/bus:2"
echo "bench.sh: callgrind_node" >&2
"${node_cg_cmd[@]}" > /dev/null 2>&1
callgrind_annotate --inclusive=yes --tree=caller "$W/callgrind_node.callgrind" > "$W/callgrind_node.txt" 2>/dev/null
# The same under SCHED_FIFO with memory locked, where permitted (root, CAP_SYS_NICE and
# CAP_IPC_LOCK); the report says "not run" otherwise.
if chrt -f 80 true 2>/dev/null; then
  fifo_cmd=(chrt -f 80 "$BUILD/bench/node/bench_node" --lock-memory --benchmark_filter="BM_LoadRun/s:$LOAD_S/")
  if [ "$quick" = 1 ]; then fifo_cmd=(chrt -f 80 "$BUILD/bench/node/bench_node" --lock-memory --benchmark_filter="BM_LoadRun/s:$LOAD_S/bus:2"); fi
  echo "bench.sh: node_load_fifo" >&2
  note_cmd node_load_fifo "${fifo_cmd[*]}"
  echo "node_load_fifo $(loadavg)" >> "$W/load.txt"
  "${fifo_cmd[@]}" --benchmark_out="$W/node_load_fifo.json" --benchmark_out_format=json \
    > "$W/node_load_fifo.console" 2>&1 || { cat "$W/node_load_fifo.console" >&2; exit 1; }
fi

# --- the platform's wake-up floor under SCHED_FIFO (cyclictest, rt-tests) ---------------------
# The standard measure beside bench_node's own BM_SleepFloor: a bare SCHED_FIFO 80
# clock_nanosleep loop with memory locked at the node's 20 ms period, as long as a load run; its
# latency (wake-up minus deadline) is the floor under the node's lateness. --default-system: the
# system untuned (no /dev/cpu_dma_latency), as the node runs. Its CPU is not used (its main
# thread wakes every 10 ms too): BM_SleepFloor gives the CPU of a bare wake-up. The two bare
# loops run at the same time, so that they sample the same minute of the platform: on a shared
# or virtual machine the wake-up tail changes from one minute to the next by more than any
# difference between two bare loops (two runs one after the other differed 10x at p99).
if chrt -f 80 true 2>/dev/null; then
  floor_cmd=(chrt -f 80 "$BUILD/bench/node/bench_node" --lock-memory --benchmark_filter="BM_SleepFloor/s:$LOAD_S/")
  echo "bench.sh: node_floor_fifo" >&2
  note_cmd node_floor_fifo "${floor_cmd[*]}"
  echo "node_floor_fifo $(loadavg)" >> "$W/load.txt"
  "${floor_cmd[@]}" --benchmark_out="$W/node_floor_fifo.json" --benchmark_out_format=json \
    > "$W/node_floor_fifo.console" 2>&1 &
  floor_pid=$!
  timed floor_fifo cyclictest -q -i 20000 -D "$LOAD_S" -h 25000 --default-system -m -p 80 --json="$W/floor_fifo.json"
  wait "$floor_pid" || { cat "$W/node_floor_fifo.console" >&2; exit 1; }
fi

# --- ulc_decode and its peers on the same log; scaling 1x, 4x, 16x ---------------------------
python3 - "$ROOT/tests/data/sample_drive.log" "$W" "$LOG_REPEATS" <<'EOF'
import sys
src, w, repeats = sys.argv[1], sys.argv[2], int(sys.argv[3])
lines = [l for l in open(src) if l.startswith("(")]
# The sample drive repeated with its time running on, so the log stays a valid, ordered drive.
t0 = float(lines[0][1:lines[0].index(")")])
span = float(lines[-1][1:lines[-1].index(")")]) - t0 + 0.001
for mult in (1, 4, 16):
    with open("%s/log_%dx.log" % (w, mult), "w") as out:
        for k in range(repeats * mult):
            for l in lines:
                t = float(l[1:l.index(")")]) + k * span
                out.write("(%.6f)%s" % (t, l[l.index(")") + 1:]))
EOF
for mult in 1 4 16; do
  timed_out /dev/null "decode_text_${mult}x" "$BUILD/apps/ulc_decode" --no-summary "$W/log_${mult}x.log"
  timed_out /dev/null "decode_summary_${mult}x" "$BUILD/apps/ulc_decode" --summary-only "$W/log_${mult}x.log"
done
# The fixed cost (start-up, the file opened, the summary printed): the log's first line alone.
head -n 1 "$W/log_1x.log" > "$W/log_one.log"
timed_out /dev/null decode_summary_one "$BUILD/apps/ulc_decode" --summary-only "$W/log_one.log"
timed_out /dev/null decode_json_1x "$BUILD/apps/ulc_decode" --json --no-summary "$W/log_1x.log"
# Peers on a smaller slice of the same drive (they are ~100x slower); rates are per frame.
head -n "$((PEER_REPEATS * $(grep -c '^(' tests/data/sample_drive.log)))" "$W/log_1x.log" > "$W/log_peer.log"
timed_out /dev/null decode_text_peer "$BUILD/apps/ulc_decode" --no-summary "$W/log_peer.log"
timed peer_cantools python3 bench/peers/decode_peer.py "$W/log_peer.log"
timed peer_cantools_json python3 bench/peers/decode_peer.py --json "$W/log_peer.log"
timed peer_python_can python3 bench/peers/decode_peer.py --reader python-can "$W/log_peer.log"
# Instructions per frame (callgrind), which a loaded machine does not blur: the peers' slice
# minus a one-frame log (the start-up), per frame.
note_cmd decode_callgrind "valgrind --tool=callgrind $BUILD/apps/ulc_decode {--no-summary | --json --no-summary | --summary-only} \$TMP/log_peer.log, and the same on its first line alone"
echo "bench.sh: decode_callgrind" >&2
for mode in text json summary; do
  case $mode in
    text) args=(--no-summary) ;;
    json) args=(--json --no-summary) ;;
    summary) args=(--summary-only) ;;
  esac
  for log in log_peer log_one; do
    valgrind --tool=callgrind --callgrind-out-file=/dev/null "$BUILD/apps/ulc_decode" "${args[@]}" "$W/$log.log" \
      2>&1 >/dev/null | sed -n 's/.*Collected : //p' > "$W/callgrind_${mode}_$log.txt"
  done
done

# --- ulc_node over a long drive that keeps driving: 10, 30, 60 simulated minutes -------------
if [ "$quick" = 1 ]; then drive_minutes=(1 2); else drive_minutes=(10 30 60); fi
for m in "${drive_minutes[@]}"; do
  timed "drive_${m}min" "$BUILD/apps/ulc_node" --sim --fast --quiet --no-telemetry \
    --scenario bench/node/long_drive.yaml --duration "$((m * 60))" --summary "$W/drive_${m}min.json"
done

# --- the sweep against the number of cars ----------------------------------------------------
if [ "$quick" = 1 ]; then cars_list=(1 2); sweep_scenarios=(demo_drive); else cars_list=(1 4 16); sweep_scenarios=(); fi
for cars in "${cars_list[@]}"; do
  if [ -n "${ULC_SWEEP_CMD:-}" ]; then
    timed "sweep_${cars}" bash -c "${ULC_SWEEP_CMD//\{cars\}/$cars}"
  else
    timed "sweep_${cars}" bash -c "for k in \$(seq 1 $cars); do $BUILD/apps/ulc_scenarios --quiet --controllers ulc --seed \$k ${sweep_scenarios[*]} >/dev/null || exit 1; done"
  fi
done

python3 - "$W/meta.json" "$(($(date +%s) - started))" "$(loadavg)" <<'EOF'
import json, sys
m = json.load(open(sys.argv[1])); m["run_s"] = int(sys.argv[2]); m["load_end"] = float(sys.argv[3])
json.dump(m, open(sys.argv[1], "w"))
EOF
python3 scripts/bench_report.py "$W" "$BUILD" > "$out.tmp"
mv "$out.tmp" "$out"
echo "bench.sh: wrote $out ($(($(date +%s) - started)) s)" >&2

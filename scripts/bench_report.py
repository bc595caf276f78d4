#!/usr/bin/env python3
"""Writes docs/performance.md (on stdout) from the raw results of scripts/bench.sh.

Usage: bench_report.py RESULTS_DIR BUILD_DIR   (scripts/bench.sh runs it; not meant by hand)

Every number printed comes from a file in RESULTS_DIR: Google Benchmark JSON (KEY.json),
CPU times from wait4 (KEY.time), max RSS from /usr/bin/time (KEY.rss), ulc_node summaries, strace -c tables and the peers' JSON
lines (KEY.out). A measurement that is missing (left out by --quick, or SCHED_FIFO refused)
prints as "not run", never as a number.
"""

import json
import os
import re
import sys

W, BUILD = sys.argv[1], sys.argv[2]
META = json.load(open(os.path.join(W, "meta.json")))

COMMANDS = {}
for line in open(os.path.join(W, "commands.txt")):
    key, cmd = line.rstrip("\n").split("\t", 1)
    COMMANDS[key] = cmd.replace(W + "/", "$TMP/").replace(W, "$TMP")
LOADS = {}
for line in open(os.path.join(W, "load.txt")):
    key, load = line.split()
    LOADS[key] = load

UNIT_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def path(name):
    return os.path.join(W, name)


def have(name):
    return os.path.exists(path(name))


# --- readers ------------------------------------------------------------------------------------

def gb(key):
    """Benchmark name -> {field: value}; aggregates by name_median etc., times in ns."""
    if not have(key + ".json"):
        return {}
    runs = {}
    for b in json.load(open(path(key + ".json")))["benchmarks"]:
        scale = UNIT_NS.get(b.get("time_unit", "ns"), 1.0)
        b = dict(b)
        for f in ("real_time", "cpu_time"):
            if f in b:
                b[f] = b[f] * scale
        name = b["name"]
        runs[name] = b
    return runs


def pick(runs, name, agg="median"):
    """The aggregate (median by default) of a benchmark, or its single run; a benchmark run with
    arguments (`NAME/iterations:3/real_time`) is found by its name too."""
    found = runs.get(name + "_" + agg) or runs.get(name)
    if found:
        return found
    for key, run in runs.items():
        if key.startswith(name + "/") and key.endswith("_" + agg):
            return run
    return None


def timev(key):
    """bench.sh's KEY.time (/usr/bin/time -v's words) and KEY.rss: user, sys, wall seconds, max RSS
    (MB), voluntary switches."""
    if not have(key + ".time"):
        return None
    t = {}
    for line in open(path(key + ".time")):
        k, _, v = line.strip().rpartition(": ")
        if k == "User time (seconds)":
            t["user"] = float(v)
        elif k == "System time (seconds)":
            t["sys"] = float(v)
        elif k == "Maximum resident set size (kbytes)":
            t["rss_mb"] = int(v) / 1024.0
        elif k.startswith("Elapsed (wall clock) time"):
            parts = [float(p) for p in v.split(":")]
            s = 0.0
            for p in parts:
                s = s * 60 + p
            t["wall"] = s
        elif k == "Voluntary context switches":
            t["vcsw"] = int(v)
    t["cpu"] = t["user"] + t["sys"]
    if have(key + ".rss"):  # /usr/bin/time's %M: the command's own peak, not its launcher's
        t["rss_mb"] = int(open(path(key + ".rss")).read().split()[-1]) / 1024.0
    return t


def strace_calls(name):
    """Total system calls counted by strace -c (every thread)."""
    total = 0
    for line in open(path(name)):
        tok = line.split()
        if len(tok) >= 5 and re.match(r"^\d+\.\d+$", tok[0]) and tok[-1] != "total":
            total += int(tok[3])
    return total


def callgrind_per_call(key, function):
    """Instructions per call of FUNCTION (bench.sh's callgrind_calls, `callgrind_annotate
    --inclusive=yes --tree=caller`): its inclusive cost over the calls from its callers (the
    `< caller (Nx)` lines above it). None when not measured."""
    if not have(key + ".txt"):
        return None
    lines = open(path(key + ".txt")).read().splitlines()
    for i, line in enumerate(lines):
        if re.search(r"\*  \S*:%s\(" % re.escape(function), line):
            calls = 0
            for above in reversed(lines[:i]):
                m = re.search(r"^\s*[\d,]+ .*< .*\(([\d,]+)x\)", above)
                if not m:
                    break
                calls += int(m.group(1).replace(",", ""))
            return int(line.split()[0].replace(",", "")) / calls if calls else None
    return None


def node_thread_calls():
    """System calls per name of bench_node's main thread (the node loop) under strace -ff: the
    file of the lowest thread id, the process's own. None when not measured."""
    d = path("node_strace")
    if not os.path.isdir(d):
        return None
    files = [f for f in os.listdir(d) if re.match(r"^t\.\d+$", f)]
    if not files:
        return None
    main = min(files, key=lambda f: int(f.split(".")[1]))
    calls = {}
    for line in open(os.path.join(d, main)):
        m = re.match(r"^(\w+)\(", line)
        if m:
            calls[m.group(1)] = calls.get(m.group(1), 0) + 1
    return calls


def cyclictest_floor(key):
    """cyclictest's run KEY (its --json): wake-up latency p50/p99/max and mean in us (from its
    1 us histogram) and wake-ups. None when not run."""
    if not have(key + ".json"):
        return None
    t = json.load(open(path(key + ".json")))["thread"]["0"]
    hist = sorted((int(k), v) for k, v in t["histogram"].items())
    n = sum(v for _, v in hist)

    def q(frac):
        seen = 0
        for us, count in hist:
            seen += count
            if seen >= frac * n:
                return float(us)
        return float(t["max"])

    return {"p50": q(0.50), "p99": q(0.99), "max": float(t["max"]), "avg": float(t["avg"]), "cycles": n}


def lines_of(name):
    return sum(1 for l in open(path(name)) if l.startswith("("))


def peer(key):
    return json.loads(open(path(key + ".out")).read().strip().splitlines()[-1])


# --- formatting ---------------------------------------------------------------------------------

def num(x, digits=3):
    """x with `digits` significant digits, thousands separated."""
    if x is None:
        return "not run"
    if x == 0:
        return "0"
    mag = abs(x)
    decimals = max(0, digits - 1 - int(f"{mag:e}".split("e")[1]))
    return f"{x:,.{decimals}f}"


def ns(x):
    if x is None:
        return "not run"
    if x < 1e3:
        return num(x) + " ns"
    if x < 1e6:
        return num(x / 1e3) + " us"
    if x < 1e9:
        return num(x / 1e6) + " ms"
    return num(x / 1e9) + " s"


def header(key, extra_keys=()):
    keys = [key] + list(extra_keys)
    cmds = [COMMANDS[k] for k in keys if k in COMMANDS]
    loads = [LOADS[k] for k in keys if k in LOADS]
    s = "Command: " + "; ".join("`%s`" % c for c in cmds) + "."
    if loads:
        s += " Load average at the start: " + ", ".join(loads) + "."
    return s + "\n"


def table(head, rows):
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        out.append("| " + " | ".join(str(c) for c in r) + " |")
    return "\n".join(out) + "\n"


def met(ok):
    if ok is None:
        return "not run"
    return "yes" if ok else "**no**"


# --- the measurements ---------------------------------------------------------------------------

core = gb("core")
scen = gb("scenario")
sim = gb("sim")
dbw = gb("dbw")
cio = gb("can_io")
ncyc = gb("node_cycle")
nload = gb("node_load")
nfifo = gb("node_load_fifo")
nfloor_fifo = gb("node_floor_fifo")  # BM_SleepFloor under SCHED_FIFO, run beside cyclictest

doc = []
w = doc.append

w("# Performance\n")
w("<!-- Written by scripts/bench.sh from what it measured; do not edit by hand: run\n"
  "     `scripts/bench.sh` (about 11 minutes, on a quiet machine) to regenerate. -->\n")
w("Every number in this file was measured by `scripts/bench.sh` in one run and written here by it"
  " (`scripts/bench_report.py`); no number is typed by hand. Regenerate with `scripts/bench.sh`"
  " on a quiet machine (about 11 minutes); `scripts/bench.sh --quick` is CI's smoke run of the"
  " same script, whose numbers mean nothing.\n")
w(table(["run", "value"], [
    ["date", META["date"]],
    ["commit", "`%s`" % META["commit"]],
    ["machine", "%s, %d cores, Linux %s, preemption %s" % (META["cpu"], META["cores"], META["kernel"],
                                                            META.get("preempt", "unknown"))],
    ["build", "`%s` preset (%s)" % (META["preset"], BUILD)],
    ["load average", "%.2f at the start, %.2f at the end" % (META["load_start"], META.get("load_end", 0.0))],
    ["mode", "**--quick (smoke run: the numbers mean nothing)**" if META["quick"] else "full"],
    ["duration", "%d s" % META.get("run_s", 0)],
]))
w("Google Benchmark figures are CPU time per item, the median of the repetitions (Debian's"
  " libbenchmark prints \"Library was built as DEBUG\": that is the library, not our code). On a"
  " loaded machine read CPU columns, not wall-clock ones.\n")

# values used by several tables
step = pick(core, "BM_StepCruising")
core_step = pick(scen, "BM_CoreStep")
base_step = pick(scen, "BM_BaselineStep")
simsec = pick(sim, "BM_SimulatedSecond")
sim_rtf = 1e9 / simsec["cpu_time"] if simsec else None
fast = timev("sim_fast")
fast_sum = json.load(open(path("sim_fast.json"))) if have("sim_fast.json") else None
fast_kernel = 100.0 * fast["sys"] / fast["cpu"] if fast and fast["cpu"] > 0 else None
fast_calls = strace_calls("sim_fast.strace") if have("sim_fast.strace") else None
fast_cycles = fast_sum["cycles"] if fast_sum else None


def first_run(runs, name, arg=None):
    """The first run of benchmark NAME with arguments (`NAME/...`), with argument ARG (e.g.
    "bus:2") when given; None when there is none."""
    for key, b in runs.items():
        if key.startswith(name + "/") and (arg is None or "/%s/" % arg in key + "/"):
            return b
    return None


def load_row(runs, bus):
    return first_run(runs, "BM_LoadRun", "bus:%d" % bus)


# The goals' node rows: the SocketCAN transport on the socketpair with the kernel's filter, the
# configuration of the car (bus 2 of bench_node's BM_LoadRun).
sp_normal = load_row(nload, 2)
sp_fifo = load_row(nfifo, 2)

floor_normal = first_run(nload, "BM_SleepFloor")  # bench_node's bare clock_nanosleep loop, in the same run
io_floor = first_run(nload, "BM_IoFloor")  # the same loop plus the node's receive and send, in the same run
floor_fifo_sleep = first_run(nfloor_fifo, "BM_SleepFloor") or first_run(nfifo, "BM_SleepFloor")
floor_fifo = cyclictest_floor("floor_fifo")

# --- goals --------------------------------------------------------------------------------------
w("## Goals\n")
w("Issue 12's goals against this run (benchmarks, not timed tests). The node's rows are the load"
  " run over the SocketCAN transport on a socketpair with the kernel's receive filter, as on the"
  " car (below); the jitter and latency rows are its SCHED_FIFO run.\n")
rows = []
if sp_normal:
    measured = "%s %%, %d dropped" % (num(sp_normal["cpu_share_pct"]), sp_normal["dropped"])
    if floor_normal:
        measured += "; a bare 50 Hz sleep (`BM_SleepFloor`) costs %s %%" % num(floor_normal["cpu_share_pct"])
    if io_floor:
        measured += ", the sleep plus the node's receive and send alone (`BM_IoFloor`) %s %%" % num(
            io_floor["cpu_share_pct"])
    rows.append(["node CPU at 4,505 frames/s, 0 dropped", "<= 0.5 % of a core, 0", measured,
                 met(sp_normal["cpu_share_pct"] <= 0.5 and sp_normal["dropped"] == 0)])
if sp_fifo:
    ok = sp_fifo["jitter_p99_us"] <= 100 and sp_fifo["jitter_max_us"] <= 500
    verdict = met(ok)
    measured = "p99 %s us, max %s us" % (num(sp_fifo["jitter_p99_us"]), num(sp_fifo["jitter_max_us"]))
    fl = ((floor_fifo["p99"], floor_fifo["max"], "cyclictest") if floor_fifo else
          (floor_fifo_sleep["lateness_p99_us"], floor_fifo_sleep["lateness_max_us"], "`BM_SleepFloor`")
          if floor_fifo_sleep else None)
    if fl:
        measured += "; the platform's floor (a bare SCHED_FIFO sleep, %s): wake-up p99 %s us, max %s us" % (
            fl[2], num(fl[0]), num(fl[1]))
        if not ok and (fl[0] > 100 or fl[1] > 500):
            verdict += " (blocked: the platform's floor is above the goal)"
    rows.append(["loop jitter under SCHED_FIFO", "p99 <= 100 us, max <= 500 us", measured, verdict])
else:
    rows.append(["loop jitter under SCHED_FIFO", "p99 <= 100 us, max <= 500 us", "not run (no SCHED_FIFO)", "not run"])
lat = sp_fifo or sp_normal
if lat:
    rows.append(["deadline to transmit%s" % (" (SCHED_FIFO)" if sp_fifo else ""), "p99 <= 1 ms",
                 "p99 %s us" % num(lat["deadline_tx_p99_us"]), met(lat["deadline_tx_p99_us"] <= 1000)])
if sim_rtf:
    rows.append(["simulator, one car", ">= 5,000x real time", "%sx" % num(sim_rtf), met(sim_rtf >= 5000)])
# The kernel's share is read from the longest drive: the demo drive lasts 0.08 s of CPU, start-up
# (loading, page faults) is most of its kernel time, and getrusage's user/system split is sampled
# per clock tick, one tick being about 5 % of that run. Its system calls per cycle say the same.
if fast_calls is not None and fast_cycles:
    rows.append(["`ulc_node --sim --fast` system calls", "none per cycle in the loop",
                 "%s per cycle over the demo drive, start-up included (%s in all)"
                 % (num(fast_calls / fast_cycles), num(fast_calls)), "-"])
long_keys = sorted([k for k in COMMANDS if k.startswith("drive_")], key=lambda k: int(k[6:-3]))
if long_keys:
    lt = timev(long_keys[-1])
    lk = 100.0 * lt["sys"] / lt["cpu"] if lt["cpu"] > 0 else None
    rows.append(["`ulc_node --sim --fast` in the kernel, the longest drive", "< 5 % of its CPU time",
                 "%s %% (%s simulated min)" % (num(lk, 2), long_keys[-1][6:-3]), met(lk is not None and lk < 5)])
if step:
    rows.append(["core step (cruising), allocations", "median <= 0.6 us, 0",
                 "%s, %s per step" % (ns(step["cpu_time"]), num(step.get("allocs_per_step", 0.0))),
                 met(step["cpu_time"] <= 600 and step.get("allocs_per_step", 1) == 0)])
# ulc_decode (item 3 of the issue, engineer dbw's): the program on the 1x log, against cantools.
t_text, t_json, t_sum = timev("decode_text_1x"), timev("decode_json_1x"), timev("decode_summary_1x")
n_1x = lines_of("log_1x.log")
t_peer, p_cantools = timev("decode_text_peer"), peer("peer_cantools")
if t_text and t_json and t_sum and t_peer:
    r_text, r_json, r_sum = (n_1x / t["cpu"] for t in (t_text, t_json, t_sum))
    ratio = (lines_of("log_peer.log") / t_peer["cpu"]) / p_cantools["frames_per_s"]
    ratio_json = r_json / peer("peer_cantools_json")["frames_per_s"]  # against cantools printing JSON
    rows.append(["`ulc_decode` text and JSON", ">= 6 M frames/s, >= 50x cantools",
                 "%s M and %s M frames/s; %sx and %sx cantools" % (num(r_text / 1e6), num(r_json / 1e6),
                                                                  num(ratio), num(ratio_json)),
                 met(min(r_text, r_json) >= 6e6 and min(ratio, ratio_json) >= 50)])
    rows.append(["`ulc_decode --summary-only`", ">= 15 M frames/s", "%s M frames/s" % num(r_sum / 1e6),
                 met(r_sum >= 15e6)])
w(table(["goal", "target", "measured", "met"], rows))

# --- core step --------------------------------------------------------------------------------
w("## Controller step (bench/core, bench/scenario)\n")
w(header("core", ["scenario"]))
rows = []
for name, what in [("BM_StepCruising", "cruising at 20 m/s, steering and pedals active"),
                   ("BM_StepHolding", "standstill, holding"),
                   ("BM_StepTimedOut", "command timed out (cheapest path)")]:
    b = pick(core, name)
    if b:
        rows.append(["`%s`" % name, what, ns(b["cpu_time"]), num(b.get("allocs_per_step", 0.0))])
for name, what in [("BM_CoreStep", "`core::Controller::step`, 15 m/s in a curve"),
                   ("BM_BaselineStep", "`baseline::TwistController::step`, same inputs"),
                   ("BM_PlayerCycle", "the scenario player's frames of one 20 ms cycle")]:
    b = pick(scen, name)
    if b:
        rows.append(["`%s`" % name, what, ns(b["cpu_time"]), ""])
w(table(["benchmark", "what", "CPU per call", "allocations per step"], rows))
step_ir = callgrind_per_call("callgrind_step", "ulc::core::Controller::step")
if step_ir:
    w(header("callgrind_step"))
    w("Instructions per `BM_StepCruising` step (callgrind, inside `Controller::step` only): %s.\n"
      % num(step_ir))
w("`bench_core`, `bench_scenario`, `ulc_node` and `ulc_scenarios` link the core link-time optimised"
  " (GCC's LTO over ulc::core's files: the step's stages inline across them; `ULC_CORE_LTO`,"
  " ulc/core/CMakeLists.txt). A program that links `libulc_core.a` gets the same step with"
  " `-flto` on its link line (the same GCC), and the step's plain machine code without it.\n")
if core_step and base_step:
    w("The ULC's step costs %sx the twist-controller baseline's (%s vs %s, same run). At %s per"
      " 20 ms cycle the step is %s %% of one core in real time.\n" % (
          num(core_step["cpu_time"] / base_step["cpu_time"]), ns(core_step["cpu_time"]),
          ns(base_step["cpu_time"]), ns(core_step["cpu_time"]),
          num(100 * core_step["cpu_time"] / 20e6, 2)))

suite_u = pick(scen, "BM_ScenarioSuiteUlc")
suite_b = pick(scen, "BM_ScenarioSuiteBaseline")
w("## Scenario suite (bench/scenario)\n")
if suite_u and suite_b:
    w(header("scenario"))
    w(table(["benchmark", "scenarios", "wall per suite", "simulated s per wall s"], [
        ["`BM_ScenarioSuiteUlc`", num(suite_u["scenarios"]), ns(suite_u["real_time"]), num(suite_u["sim_s_per_wall_s"])],
        ["`BM_ScenarioSuiteBaseline`", num(suite_b["scenarios"]), ns(suite_b["real_time"]), num(suite_b["sim_s_per_wall_s"])],
    ]))
else:
    w("not run (--quick)\n")

# --- simulator ----------------------------------------------------------------------------------
w("## Simulator (bench/sim, ulc_node --sim --fast)\n")
w(header("sim", ["sim_fast", "sim_fast_strace", "sim_fast_lcm", "sim_fast_lcm_strace"]))
rows = []
if simsec:
    rows.append(["`BM_SimulatedSecond`: one simulated second of the Pacifica (1000 steps of 1 ms,"
                 " reports encoded, commands decoded)", ns(simsec["cpu_time"]) + " CPU", "%sx real time" % num(sim_rtf)])
if fast and fast_sum:
    rows.append(["`ulc_node --sim --fast`: the demo drive, %s simulated s, %d cycles" % (
        num(fast_sum["duration_s"]), fast_sum["cycles"]),
        "%s s user + %s s system, %s MB max RSS" % (num(fast["user"]), num(fast["sys"]), num(fast["rss_mb"])),
        "%sx real time; %s %% in the kernel" % (num(fast_sum["duration_s"] / fast["cpu"]) if fast["cpu"] > 0 else "-",
                                                num(fast_kernel, 2))])
if fast_calls is not None and fast_cycles:
    rows.append(["system calls of the same run (strace -f -c), start-up included",
                 "%s calls" % num(fast_calls), "%s per cycle" % num(fast_calls / fast_cycles)])
lcm_t = timev("sim_fast_lcm")
if lcm_t and have("sim_fast_lcm.json"):
    ls = json.load(open(path("sim_fast_lcm.json")))
    rows.append(["the same with telemetry on LCM `memq://` (one message per cycle)",
                 "%s s user + %s s system, %s MB max RSS" % (num(lcm_t["user"]), num(lcm_t["sys"]), num(lcm_t["rss_mb"])),
                 "%sx real time; %s %% in the kernel" % (num(ls["duration_s"] / lcm_t["cpu"]) if lcm_t["cpu"] > 0 else "-",
                                                         num(100.0 * lcm_t["sys"] / lcm_t["cpu"], 2) if lcm_t["cpu"] > 0 else "-")])
    if have("sim_fast_lcm.strace"):
        c = strace_calls("sim_fast_lcm.strace")
        rows.append(["system calls of that run (strace -f -c)", "%s calls" % num(c), "%s per cycle" % num(c / ls["cycles"])])
w(table(["what", "cost", "rate"], rows))
sim_ir = callgrind_per_call("callgrind_sim", "ulc::sim::VirtualPacifica::advance_to")
if sim_ir:
    w(header("callgrind_sim"))
    w("Instructions per simulated second (callgrind, inside `VirtualPacifica::advance_to` only, the"
      " first second of a fresh car as in `BM_SimulatedSecond`): %s M, %s per 1 ms step.\n"
      % (num(50 * sim_ir / 1e6, 3), num(50 * sim_ir / 1000)))

# --- node -------------------------------------------------------------------------------------
w("## ulc_node (bench/node)\n")
w("The kernel here has no CAN. `BM_NodeCycle` is one cycle's work on the in-process virtual bus;"
  " the load runs feed 4,505 frames/s (a full 500 kbit/s bus of 8-byte frames: the car's reports,"
  " the stack's 0x076/0x077, other ECUs) from another thread in 1 ms batches for the whole run,"
  " to the node loop (`run_loop`), which sleeps to each 20 ms deadline and drains then. Buses:"
  " the in-process virtual bus; the SocketCAN transport over an AF_UNIX socketpair (the node's"
  " real receive path: `recvmmsg`, `SO_TIMESTAMPNS`) without a kernel filter, so"
  " the node dequeues all 4,505 frames/s and filters them itself (a worst case); and the same"
  " socketpair with the kernel filter a raw CAN socket has (a BPF socket filter with"
  " `CAN_RAW_FILTER`'s rule, from the node's own id list), so only the ids the node reads are"
  " queued to it, as on the car. \"read/s\" is what the node dequeued. Dropped: the node's"
  " overflow count (`SO_RXQ_OVFL`, which a unix socket never sends) plus the feeder's sends the"
  " full socket refused (the feeder's send buffer is the node's receive buffer: a unix datagram"
  " is charged to its sender). Wake-ups are the node"
  " thread's voluntary context switches. Deadline to transmit: the cycle's 20 ms deadline to the"
  " end of its sends; receive to transmit: the newest 0x076's kernel receive time to the end of"
  " the sends (mostly the wait for the deadline, by design). Normal rows ran under the default"
  " scheduler on the machine as it was; SCHED_FIFO rows ran the whole program under `chrt -f 80`"
  " with its memory locked (`--lock-memory`: mlockall), the feeder thread one priority below the"
  " node (the car's frames arrive by interrupt, not from a task at the node's priority).\n")
w(header("node_cycle", ["node_load", "node_load_fifo"]))
b = pick(ncyc, "BM_NodeCycle")
if b:
    w("`BM_NodeCycle` (drain 90 frames, decode, step, encode, send): %s median.\n" % ns(b["real_time"]))
BUS_LABELS = {0: "virtual bus", 1: "socketpair (SocketCAN), no kernel filter",
              2: "socketpair (SocketCAN) + kernel filter"}
rows = []
for label, runs in [("normal", nload), ("SCHED_FIFO 80, mlockall", nfifo)]:
    for bus in (0, 1, 2):
        r = load_row(runs, bus)
        if not r:
            continue
        rows.append([label, BUS_LABELS[bus],
                     num(r["bus_frames_per_s"]), num(r["node_read_per_s"]), num(r["cpu_share_pct"]),
                     num(r["wakeups_per_s"]), "%d" % r["dropped"], "%d" % r["overruns"],
                     "%s / %s / %s" % (num(r["jitter_p50_us"]), num(r["jitter_p99_us"]), num(r["jitter_max_us"])),
                     "%s / %s / %s" % (num(r["deadline_tx_p50_us"]), num(r["deadline_tx_p99_us"]), num(r["deadline_tx_max_us"])),
                     "%s / %s" % (num(r["rx_tx_p50_us"] / 1e3), num(r["rx_tx_p99_us"] / 1e3))])
w(table(["scheduling", "bus", "bus frames/s", "read/s", "node CPU %", "wake-ups/s", "dropped", "overruns",
         "jitter p50/p99/max us", "deadline to tx p50/p99/max us", "rx to tx p50/p99 ms"], rows))

rows = []
for label, runs in [("normal", nload), ("SCHED_FIFO 80, mlockall", nfifo)]:
    for bus in (0, 1, 2):
        r = load_row(runs, bus)
        if r and "cpu_per_cycle_us" in r:
            rows.append([label, BUS_LABELS[bus], num(r["cpu_per_cycle_us"]),
                         num(r["system_share_pct"]), num(r["tx_per_cycle"])])
if rows:
    w("CPU per cycle of the node thread in the same runs, the kernel's share of it (getrusage's"
      " user/system split, sampled per clock tick and scaled to the total), and the frames it sent"
      " per cycle (the controller engaged: 0x064, 0x060, 0x062, 0x078, in one `send_batch`).\n")
    w(table(["scheduling", "bus", "CPU per cycle us", "in the kernel %", "frames sent per cycle"], rows))

# The platform's floor: what a bare sleep at the node's period costs and how late it wakes.
rows = []
for label, fl, ct, runs in [("normal", floor_normal, None, nload),
                            ("SCHED_FIFO 80, mlockall", floor_fifo_sleep, floor_fifo, nfifo)]:
    if ct:
        rows.append([label, "cyclictest: a bare `clock_nanosleep` loop", "%d" % ct["cycles"],
                     "%s / %s / %s" % (num(ct["p50"]), num(ct["p99"]), num(ct["max"])), "-", "-", "-"])
    if fl:
        rows.append([label, "`BM_SleepFloor`: a bare `clock_nanosleep` loop", "%d" % fl["cycles"],
                     "%s / %s / %s" % (num(fl["lateness_p50_us"]), num(fl["lateness_p99_us"]), num(fl["lateness_max_us"])),
                     "- / %s / %s" % (num(fl["jitter_p99_us"]), num(fl["jitter_max_us"])),
                     num(fl["cpu_per_cycle_us"]), num(fl["cpu_share_pct"])])
    io = io_floor if runs is nload else None
    if io:
        rows.append([label, "`BM_IoFloor`: that loop plus the node's receive (socketpair + kernel filter,"
                     " %s frames/s read) and its %s frames sent per cycle" % (num(io["node_read_per_s"]),
                                                                          num(io["tx_per_cycle"])),
                     "%d" % io["cycles"], "-", "-", num(io["cpu_per_cycle_us"]), num(io["cpu_share_pct"])])
    r = load_row(runs, 2)
    if r and "lateness_p99_us" in r:
        rows.append([label, "the node, socketpair (SocketCAN) + kernel filter", "%d" % r["cycles"],
                     "%s / %s / %s" % (num(r["lateness_p50_us"]), num(r["lateness_p99_us"]), num(r["lateness_max_us"])),
                     "%s / %s / %s" % (num(r["jitter_p50_us"]), num(r["jitter_p99_us"]), num(r["jitter_max_us"])),
                     num(r["cpu_per_cycle_us"]), num(r["cpu_share_pct"])])
if rows:
    w("### The platform's floor\n")
    w(header("floor_fifo", ["node_load", "node_floor_fifo"]))
    w("A bare loop that sleeps to absolute 20 ms deadlines (`clock_nanosleep(TIMER_ABSTIME)`) and"
      " does nothing else, on this machine, for as long as a load run: `BM_SleepFloor` runs in"
      " bench_node under the scheduling of the load runs (with normal scheduling in the same"
      " program; under SCHED_FIFO, as the load runs, in a program of its own at the same time as"
      " cyclictest, rt-tests, SCHED_FIFO 80, memory locked, the standard measure of the same: two"
      " bare loops in the same minute, where on a shared or virtual machine the tail of the"
      " wake-ups changes from one minute to the next by more than any difference between two bare"
      " loops). Its wake-up"
      " lateness (cyclictest's latency: wake-up minus deadline) is the floor under the node's, and"
      " its CPU the cost of one wake-up per cycle, which no node can go below. `BM_IoFloor` adds to"
      " that loop, at every deadline, what the node asks of the kernel on the bus of the load run"
      " with the kernel filter (fed by the same thread): its receive until the socket is drained"
      " (`recvmmsg`, the timestamp and overflow control messages) and the 4 frames it sends while"
      " engaged (one `sendmmsg`), nothing decoded, stepped or encoded; the node's row minus it is"
      " the node's own work, cold caches included. Period jitter is the"
      " difference of two consecutive latenesses, so it can reach twice the worst lateness. The"
      " node's rows repeat the load runs above.\n")
    w(table(["scheduling", "what", "wake-ups", "lateness p50/p99/max us", "period jitter p50/p99/max us",
             "CPU per wake-up us", "CPU % of a core"], rows))

calls = node_thread_calls()
strace_run = load_row(gb("node_strace"), 2)
if calls and strace_run:
    w(header("node_strace"))
    n_cycles = strace_run["cycles"]
    loop_calls = ["ppoll", "clock_nanosleep", "recvmmsg", "sendto", "sendmmsg"]
    rows = [[c, "%d" % calls.get(c, 0), num(calls.get(c, 0) / n_cycles)] for c in loop_calls if calls.get(c, 0)]
    rows.append(["everything (start-up included)", "%d" % sum(calls.values()), num(sum(calls.values()) / n_cycles)])
    w("System calls of the node thread in the 2 s load run on the socketpair with the kernel filter"
      " (%d cycles), counted by strace (counts only: strace slows every call, so its other figures"
      " are not used).\n" % n_cycles)
    w(table(["system call", "calls", "per cycle"], rows))
drain_ir = callgrind_per_call("callgrind_node", "ulc::node::UlcNode::drain")
cycle_ir = callgrind_per_call("callgrind_node", "ulc::node::UlcNode::cycle")
if drain_ir and cycle_ir:
    w(header("callgrind_node"))
    w("Instructions of the node's own work per cycle in the 2 s load run on the socketpair with the"
      " kernel filter, under callgrind (inside `UlcNode::drain` and `UlcNode::cycle` only; slowed"
      " down, the loop may find a frame more per drain than at full speed): %s, of which the drain"
      " (the receive, its control messages and the decode of what passed the kernel filter) %s and"
      " the cycle (the step, the encode and the send) %s.\n" % (num(drain_ir + cycle_ir), num(drain_ir), num(cycle_ir)))

# --- decoding -------------------------------------------------------------------------------
w("## ulc_decode and its peers\n")
w("The sample drive (`tests/data/sample_drive.log`) repeated with its time running on. Rates are"
  " frames per CPU second (user + system) of the whole process; the peers' are of their read,"
  " decode and print loop only (interpreter start-up and DBC load left out), on a slice of the same"
  " log; every decoder prints its one line per frame to /dev/null. cantools: `bench/peers/decode_peer.py`"
  " (lines split by hand, `cantools` decodes); python-can + cantools: `can.LogReader` reads,"
  " `cantools` decodes.\n")
w(header("decode_text_1x", ["decode_json_1x", "decode_summary_1x", "decode_text_peer", "peer_cantools",
                            "peer_cantools_json", "peer_python_can"]))
rows = []
n1 = lines_of("log_1x.log")
npeer = lines_of("log_peer.log")
ulc_rates = {}
for key, what in [("decode_text_1x", "`ulc_decode` text"), ("decode_json_1x", "`ulc_decode --json`"),
                  ("decode_summary_1x", "`ulc_decode --summary-only`")]:
    t = timev(key)
    rate = n1 / t["cpu"] if t["cpu"] > 0 else None
    ulc_rates[key] = rate
    rows.append([what, num(n1), "%s s" % num(t["cpu"]), num(rate), num(t["rss_mb"]) + " MB", ""])
tpeer = timev("decode_text_peer")
ulc_peer_rate = npeer / tpeer["cpu"] if tpeer["cpu"] > 0 else None
rows.append(["`ulc_decode` text, the peers' slice", num(npeer), "%s s" % num(tpeer["cpu"]), num(ulc_peer_rate),
             num(tpeer["rss_mb"]) + " MB", "1"])
for key, what, ref in [("peer_cantools", "cantools, text", ulc_peer_rate),
                       ("peer_cantools_json", "cantools, JSON", ulc_rates["decode_json_1x"]),
                       ("peer_python_can", "python-can + cantools, text", ulc_peer_rate)]:
    p = peer(key)
    t = timev(key)
    rows.append([what, num(p["frames"]), "%s s" % num(p["cpu_s"]), num(p["frames_per_s"]), num(t["rss_mb"]) + " MB",
                 "ulc_decode is %sx faster" % num(ref / p["frames_per_s"]) if ref and p["frames_per_s"] > 0 else "-"])
w(table(["decoder", "frames", "CPU", "frames/s", "max RSS", "ratio"], rows))

w("Instructions per frame (callgrind, the peers' slice less a one-frame log's start-up): the"
  " figure a loaded machine does not change, to compare builds by. The start-up is the whole"
  " process on the one-frame log: the fixed cost of a run.\n")
w(header("decode_callgrind"))
rows = []
for mode, what in [("text", "`ulc_decode` text"), ("json", "`ulc_decode --json`"),
                   ("summary", "`ulc_decode --summary-only`")]:
    whole = int(open(path("callgrind_%s_log_peer.txt" % mode)).read().split()[0].replace(",", ""))
    start = int(open(path("callgrind_%s_log_one.txt" % mode)).read().split()[0].replace(",", ""))
    rows.append([what, num(npeer), num(whole - start), num((whole - start) / max(npeer - 1, 1)), num(start)])
w(table(["decoder", "frames", "instructions", "instructions per frame", "start-up instructions"], rows))

w("### Codec (bench/dbw)\n")
w(header("dbw"))
dec = [b for n, b in dbw.items() if n.startswith("BM_Decode<")]
enc = [b for n, b in dbw.items() if n.startswith("BM_Encode<")]
rows = []
if dec:
    lo, hi = min(dec, key=lambda b: b["cpu_time"]), max(dec, key=lambda b: b["cpu_time"])
    rows.append(["decode one message (`BM_Decode<Msg>`, %d messages)" % len(dec),
                 "%s - %s (slowest %s)" % (ns(lo["cpu_time"]), ns(hi["cpu_time"]), hi["name"][10:-1])])
if enc:
    lo, hi = min(enc, key=lambda b: b["cpu_time"]), max(enc, key=lambda b: b["cpu_time"])
    rows.append(["encode one message (`BM_Encode<Msg>`)",
                 "%s - %s (slowest %s)" % (ns(lo["cpu_time"]), ns(hi["cpu_time"]), hi["name"][10:-1])])
b = dbw.get("BM_DecodeSignals")
if b:
    rows.append(["`decode_signals` on the sample log's frame mix", ns(b["cpu_time"])])
for n, b in sorted(dbw.items()):
    if n.startswith("BM_DecodeLog/"):
        rows.append(["ulc_decode's loop from memory (`BM_DecodeLog`, %s)" % b.get("label", n),
                     "%s frames/s" % num(b["items_per_second"])])
w(table(["what", "CPU"], rows))

# --- can_io ---------------------------------------------------------------------------------
w("## Transports and candump logs (bench/can_io)\n")
w(header("can_io"))
rows = []
for n, b in cio.items():
    if "items_per_second" in b:
        rows.append(["`%s`" % n, ns(b["cpu_time"]), "%s /s" % num(b["items_per_second"])])
    else:
        rows.append(["`%s`" % n, ns(b["cpu_time"]), ""])
w(table(["benchmark", "CPU per iteration", "items"], rows))
w("`BM_VirtualBusSendReceive/polled:0`: a receiver nobody polls (the simulator's endpoints,"
  " `ulc_node --sim`), no system call; `polled:1`: an armed receiver, one eventfd write and read"
  " per frame. `BM_SocketCanIoOverSocketpair`: one `send` and one `recvmmsg`.\n")

# --- scaling ------------------------------------------------------------------------------------
w("## Scaling\n")
w("Cost against work: it should grow linearly (constant cost per unit) with flat memory.\n")
w("### ulc_decode on 1x, 4x and 16x a log\n")
w(header("decode_text_1x", ["decode_text_4x", "decode_text_16x", "decode_summary_1x", "decode_summary_4x",
                            "decode_summary_16x", "decode_summary_one"]))
rows = []
for mode in ("text", "summary"):
    for mult in (1, 4, 16):
        key = "decode_%s_%dx" % (mode, mult)
        t = timev(key)
        n = lines_of("log_%dx.log" % mult)
        rows.append([mode, "%dx" % mult, num(n), "%s s" % num(t["cpu"]), ns(1e9 * t["cpu"] / n), num(t["rss_mb"]) + " MB"])
if "decode_summary_one" in COMMANDS:  # the fixed cost: one frame
    t = timev("decode_summary_one")
    rows.append(["summary", "its first line", "1", "%s s" % num(t["cpu"]), ns(1e9 * t["cpu"]), num(t["rss_mb"]) + " MB"])
w(table(["output", "log", "frames", "CPU", "CPU per frame", "max RSS"], rows))

w("### ulc_node over a drive that keeps driving\n")
w("`bench/node/long_drive.yaml`: an hour of weaving at 10-20 m/s, cut by `--duration`.\n")
drive_keys = sorted([k for k in COMMANDS if k.startswith("drive_")], key=lambda k: int(k[6:-3]))
w(header(drive_keys[0], drive_keys[1:]) if drive_keys else "")
rows = []
for k in drive_keys:
    t = timev(k)
    s = json.load(open(path(k + ".json")))
    rows.append([num(s["duration_s"]), num(s["distance_m"] / 1000.0), "%s s" % num(t["cpu"]),
                 "%s us" % num(1e6 * t["cpu"] / s["duration_s"]), "%sx" % num(s["duration_s"] / t["cpu"]),
                 "%s %%" % num(100.0 * t["sys"] / t["cpu"], 2), num(t["rss_mb"]) + " MB"])
w(table(["simulated s", "km driven", "CPU", "CPU per simulated s", "real-time factor", "in the kernel",
         "max RSS"], rows))

w("### The scenario sweep against the number of cars\n")
if os.environ.get("ULC_SWEEP_CMD"):
    w("Each car: the sweep program's own car (`ULC_SWEEP_CMD`).\n")
else:
    w("Each car: one run of the scenario suite with the ULC under its own simulator seed"
      " (`ulc_scenarios --seed K`), one process per car; the robustness sweep program replaces this"
      " through `ULC_SWEEP_CMD` (see scripts/bench.sh).\n")
sweep_keys = sorted([k for k in COMMANDS if k.startswith("sweep_")], key=lambda k: int(k[6:]))
w(header(sweep_keys[0], sweep_keys[1:]) if sweep_keys else "")
rows = []
for k in sweep_keys:
    cars = int(k[6:])
    t = timev(k)
    rows.append([cars, "%s s" % num(t["cpu"]), "%s s" % num(t["cpu"] / cars), num(t["rss_mb"]) + " MB"])
w(table(["cars", "CPU", "CPU per car", "max RSS (largest process)"], rows))

sys.stdout.write("\n".join(doc))

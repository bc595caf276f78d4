#!/usr/bin/env python3
"""Plots the scenario runner's per-cycle traces, ULC and limit-matched baseline side by side.

Reads <trace-dir>/<scenario>.<controller>.csv as written by
`ulc_scenarios --trace-dir DIR` and writes one PNG per scenario, <out>/<scenario>.png, with
rows for speed (command, ideal reference, reported SPEED_REF, measured), the speed error
(ideal reference - measured), acceleration (against LIN_ACCEL / LIN_DECEL), the pedal commands
(throttle fraction, brake torque), yaw rate (command, ideal reference, measured), lateral
acceleration (against LAT_ACCEL), steering-wheel angle (against MAX_ANG), steering-wheel rate
(against MAX_RATE), and the report's mode and flags. Measured values are the simulator's truth.
Shaded spans: samples not scored for that axis.

Usage (with the venv of scripts/setup.sh):
  .venv/bin/python scripts/plot_scenarios.py --trace-dir build/scenario_traces --out docs/plots
"""

import argparse
import csv
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)

CONTROLLERS = ("ulc", "baseline_limits")
FLAGS = (  # (column, label) from bottom to top in the flags row
    ("pedals", "PEDALS"),
    ("steer", "STEER"),
    ("mode_tight", "MODE tight"),
    ("tmout", "TMOUT"),
    ("override", "OVERRIDE"),
    ("pre_st", "PRE_ST"),
    ("pre_pd", "PRE_PD"),
    ("violation", "limit violated"),
)


def read_trace(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError(f"{path}: no rows")
    return {key: [float(r[key]) for r in rows] for key in rows[0]}


def shade_unscored(ax, t, scored):
    """Grey spans where the axis is not scored (interruptions, before commands start)."""
    start = None
    for ti, s in zip(t, scored):
        if not s and start is None:
            start = ti
        elif s and start is not None:
            ax.axvspan(start, ti, color="0.9", lw=0)
            start = None
    if start is not None:
        ax.axvspan(start, t[-1], color="0.9", lw=0)


def neg(values):
    return [-v for v in values]


def symmetric_limit(values, bound, scored):
    """A y range that shows the signal and the tightest reported bound (MAX_ANG, MAX_RATE)
    over the scored samples, so the bound's lines are never off the scale."""
    peak = max([abs(v) for v in values] + [10.0])
    bounds = [b for b, s in zip(bound, scored) if s and b > 0.0]
    shown = max(peak, min(bounds)) if bounds else peak
    return 1.15 * shown


def plot_column(axes, d, controller):
    t = d["t_s"]
    speed_scored = d["speed_scored"]
    yaw_scored = d["yaw_scored"]

    ax = axes[0]
    shade_unscored(ax, t, speed_scored)
    ax.plot(t, d["lin_vel_mps"], color="0.6", lw=1.0, ls="--", label="LIN_VEL command")
    ax.plot(t, d["speed_ref_ideal_mps"], color="tab:green", lw=1.2, label="ideal reference")
    ax.plot(t, d["speed_ref_reported_mps"], color="tab:orange", lw=0.9, label="reported SPEED_REF")
    ax.plot(t, d["speed_mps"], color="tab:blue", lw=1.2, label="measured (truth)")
    ax.set_ylabel("speed (m/s)")
    ax.set_title(controller, fontsize=12, fontweight="bold")

    ax = axes[1]
    shade_unscored(ax, t, speed_scored)
    err = [r - v if s else float("nan") for r, v, s in zip(d["speed_ref_ideal_mps"], d["speed_mps"], speed_scored)]
    rep = [r - v for r, v in zip(d["speed_ref_reported_mps"], d["speed_mps"])]
    ax.axhline(0.0, color="0.6", lw=0.6)
    ax.plot(t, err, color="tab:green", lw=1.0, label="ideal reference - measured (scored)")
    ax.plot(t, rep, color="tab:orange", lw=0.8, label="reported SPEED_REF - measured")
    ax.set_ylabel("speed error (m/s)")

    ax = axes[2]
    shade_unscored(ax, t, speed_scored)
    ax.plot(t, d["lin_accel_mps2"], color="tab:red", lw=0.8, ls=":", label="+LIN_ACCEL / -LIN_DECEL")
    ax.plot(t, neg(d["lin_decel_mps2"]), color="tab:red", lw=0.8, ls=":")
    ax.plot(t, d["accel_ref_ideal_mps2"], color="tab:green", lw=1.0, label="ideal reference")
    ax.plot(t, d["accel_mps2"], color="tab:blue", lw=1.0, label="measured (truth)")
    ax.set_ylabel("accel (m/s²)")

    ax = axes[3]
    shade_unscored(ax, t, speed_scored)
    ax.plot(t, d["throttle_cmd"], color="tab:green", lw=1.0, label="throttle (fraction of T_max)")
    ax.plot(t, [b / 1000.0 for b in d["brake_cmd_nm"]], color="tab:red", lw=1.0, label="brake (kN-m)")
    ax.set_ylabel("pedals")

    ax = axes[4]
    shade_unscored(ax, t, yaw_scored)
    ax.plot(t, d["yaw_rate_cmd_radps"], color="0.6", lw=1.0, ls="--", label="YAW_CMD as yaw rate")
    ax.plot(t, d["yaw_rate_ref_ideal_radps"], color="tab:green", lw=1.2, label="ideal reference")
    ax.plot(t, d["yaw_rate_radps"], color="tab:blue", lw=1.2, label="measured (truth)")
    ax.set_ylabel("yaw rate (rad/s)")

    ax = axes[5]
    shade_unscored(ax, t, yaw_scored)
    ax.plot(t, d["lat_accel_limit_mps2"], color="tab:red", lw=0.8, ls=":", label="±LAT_ACCEL")
    ax.plot(t, neg(d["lat_accel_limit_mps2"]), color="tab:red", lw=0.8, ls=":")
    ax.plot(t, d["lat_accel_mps2"], color="tab:blue", lw=1.0, label="measured (truth)")
    ax.set_ylabel("lat accel (m/s²)")

    ax = axes[6]
    shade_unscored(ax, t, yaw_scored)
    ax.plot(t, d["max_ang_deg"], color="tab:red", lw=0.8, ls=":", label="±MAX_ANG (reported)")
    ax.plot(t, neg(d["max_ang_deg"]), color="tab:red", lw=0.8, ls=":")
    ax.plot(t, d["steering_cmd_deg"], color="tab:orange", lw=0.9, label="commanded SCMD")
    ax.plot(t, d["steering_wheel_angle_deg"], color="tab:blue", lw=1.2, label="measured (truth)")
    ax.set_ylabel("steering wheel (deg)")
    top = symmetric_limit(d["steering_wheel_angle_deg"] + d["steering_cmd_deg"],
                          d["max_ang_deg"] * 2, yaw_scored * 2)
    ax.set_ylim(-top, top)

    ax = axes[7]
    shade_unscored(ax, t, yaw_scored)
    ax.plot(t, d["max_rate_degps"], color="tab:red", lw=0.8, ls=":", label="±MAX_RATE (reported)")
    ax.plot(t, neg(d["max_rate_degps"]), color="tab:red", lw=0.8, ls=":")
    ax.plot(t, d["steering_wheel_rate_degps"], color="tab:blue", lw=1.0, label="measured (truth)")
    ax.set_ylabel("wheel rate (deg/s)")
    top = symmetric_limit(d["steering_wheel_rate_degps"], d["max_rate_degps"], yaw_scored)
    ax.set_ylim(-top, top)

    ax = axes[8]
    for i, (key, _label) in enumerate(FLAGS):
        ax.fill_between(t, i, [i + 0.8 * v for v in d[key]], step="post", lw=0,
                        color="tab:red" if key in ("violation", "override", "tmout") else "tab:purple")
    ax.set_yticks([i + 0.4 for i in range(len(FLAGS))])
    ax.set_yticklabels([label for _key, label in FLAGS], fontsize=8)
    ax.set_ylim(-0.2, len(FLAGS))
    ax.set_xlabel("time (s)")


def plot_scenario(name, traces, out_dir):
    fig, axes = plt.subplots(9, len(traces), figsize=(7.5 * len(traces), 21), sharex=True,
                             squeeze=False, gridspec_kw={"height_ratios": [3, 2, 2, 1.6, 3, 2, 2.5, 2, 2.2]})
    for col, (controller, d) in enumerate(traces):
        plot_column(axes[:, col], d, controller)
    for row in range(8):  # the same y scale left and right
        lo = min(axes[row, c].get_ylim()[0] for c in range(len(traces)))
        hi = max(axes[row, c].get_ylim()[1] for c in range(len(traces)))
        for c in range(len(traces)):
            axes[row, c].set_ylim(lo, hi)
            axes[row, c].grid(True, lw=0.3)
    for row in range(8):
        axes[row, -1].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    fig.suptitle(name + (f": {DESCRIPTIONS.get(name)}" if DESCRIPTIONS.get(name) else ""), fontsize=12,
                 wrap=True)
    fig.text(0.01, 0.005, "grey: not scored for that axis (interruption, or commands not flowing)",
             fontsize=8, color="0.4")
    fig.tight_layout(rect=(0, 0.01, 1, 0.97))
    out = out_dir / f"{name}.png"
    fig.savefig(out, dpi=80)
    plt.close(fig)
    return out


DESCRIPTIONS = {}


def read_descriptions(scenarios_dir):
    """description: lines of the scenario files, for the figure titles (no YAML dependency)."""
    for path in sorted(pathlib.Path(scenarios_dir).glob("*.yaml")):
        for line in path.read_text().splitlines():
            stripped = line.strip()
            if stripped.startswith("description:"):
                DESCRIPTIONS[path.stem] = stripped.split(":", 1)[1].strip().strip('"')
                break


def main(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scenarios", nargs="*", help="scenario names (default: every trace in --trace-dir)")
    p.add_argument("--trace-dir", required=True, help="directory of <scenario>.<controller>.csv traces")
    p.add_argument("--out", default="docs/plots", help="where the PNGs go (default: docs/plots)")
    p.add_argument("--scenarios-dir", default="params/scenarios", help="scenario files, for the titles")
    args = p.parse_args(argv)

    trace_dir = pathlib.Path(args.trace_dir)
    out_dir = pathlib.Path(args.out)
    out_dir.mkdir(parents=True, exist_ok=True)
    read_descriptions(args.scenarios_dir)
    names = args.scenarios or sorted({f.name.split(".")[0] for f in trace_dir.glob("*.csv")})
    if not names:
        print(f"plot_scenarios: no traces in {trace_dir}", file=sys.stderr)
        return 2
    for name in names:
        traces = [(c, read_trace(trace_dir / f"{name}.{c}.csv")) for c in CONTROLLERS
                  if (trace_dir / f"{name}.{c}.csv").exists()]
        if not traces:
            print(f"plot_scenarios: no trace of {name} in {trace_dir}", file=sys.stderr)
            return 2
        print(plot_scenario(name, traces, out_dir))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

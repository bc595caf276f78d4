#!/usr/bin/env python3
"""Plots the robustness sweep: the pass matrix and the worst cases per car.

Reads the JSON of `ulc_scenarios --cars FILE --json OUT` and writes
  <out>/robustness_matrix.png   scenario x car: green met, red missed (with what missed)
  <out>/robustness_metrics.png  per car, the worst (over scenarios) of each goal metric against
                                its bound (speed and yaw-rate ratios, accel and lat-accel excess,
                                rollback, steady-state speed error)

Usage (with the venv of scripts/setup.sh):
  .venv/bin/python scripts/plot_robustness.py --json build/robustness.json --out docs/plots
"""

import argparse
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)

METRICS = (  # (goal key, title, bound)
    ("speed_ratio", "speed RMS ulc / baseline_limits", 0.5),
    ("yaw_rate_ratio", "yaw-rate RMS ulc / baseline_limits", 0.5),
    ("ulc_accel_excess_mps2", "lon accel over limit, 0.5 s mean (m/s^2)", 0.10),
    ("ulc_lat_accel_excess_mps2", "lat accel over LAT_ACCEL, 0.5 s mean (m/s^2)", 0.10),
    ("ulc_rollback_m", "rollback (m)", 0.05),
    ("ulc_steady_speed_error_mps", "steady-state speed error (m/s)", 0.05),
)


def plot_matrix(data, out):
    cars = [c["name"] for c in data["cars"]]
    scenarios = data["scenarios"]
    fig, ax = plt.subplots(figsize=(1.0 + 0.9 * len(cars), 1.0 + 0.4 * len(scenarios)))
    for x, car in enumerate(data["cars"]):
        goals = {g["scenario"]: g for g in car["goal"]}
        for y, name in enumerate(scenarios):
            g = goals.get(name)
            if g is None:
                continue
            color = "#8fd18f" if g["ok"] else "#f08080"
            ax.add_patch(plt.Rectangle((x, y), 1, 1, color=color, ec="white"))
            ax.text(x + 0.5, y + 0.5, "met" if g["ok"] else g["missed"].replace(", ", "\n"),
                    ha="center", va="center", fontsize=6)
    ax.set_xlim(0, len(cars))
    ax.set_ylim(0, len(scenarios))
    ax.set_xticks([i + 0.5 for i in range(len(cars))])
    ax.set_xticklabels(cars, rotation=45, ha="right", fontsize=8)
    ax.set_yticks([i + 0.5 for i in range(len(scenarios))])
    ax.set_yticklabels(scenarios, fontsize=8)
    ax.invert_yaxis()
    met = sum(g["ok"] for c in data["cars"] for g in c["goal"])
    total = sum(len(c["goal"]) for c in data["cars"])
    ax.set_title(f"goal met on {met} of {total} (car, scenario) pairs")
    fig.tight_layout()
    fig.savefig(out / "robustness_matrix.png", dpi=110)
    plt.close(fig)


def plot_metrics(data, out):
    cars = [c["name"] for c in data["cars"]]
    fig, axes = plt.subplots(len(METRICS), 1, figsize=(10, 2.0 * len(METRICS)), sharex=True)
    for ax, (key, title, bound) in zip(axes, METRICS):
        worst = []
        for car in data["cars"]:
            values = [g[key] for g in car["goal"] if g.get(key) is not None]
            worst.append(max(values) if values else 0.0)
        ax.bar(range(len(cars)), worst, color=["#f08080" if w > bound else "#7fa7d9" for w in worst])
        ax.axhline(bound, color="k", ls="--", lw=1)
        ax.set_title(title + f" (bound {bound})", fontsize=9)
        ax.grid(axis="y", alpha=0.3)
    axes[-1].set_xticks(range(len(cars)))
    axes[-1].set_xticklabels(cars, rotation=45, ha="right", fontsize=8)
    fig.suptitle("worst case over every scenario, per car")
    fig.tight_layout()
    fig.savefig(out / "robustness_metrics.png", dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", required=True, type=pathlib.Path, help="ulc_scenarios --cars ... --json output")
    ap.add_argument("--out", required=True, type=pathlib.Path, help="directory for the PNGs")
    a = ap.parse_args()
    try:
        data = json.loads(a.json.read_text())
    except (OSError, ValueError) as e:
        print(f"plot_robustness: {a.json}: {e}", file=sys.stderr)
        return 2
    a.out.mkdir(parents=True, exist_ok=True)
    plot_matrix(data, a.out)
    plot_metrics(data, a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())

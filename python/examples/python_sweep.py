#!/usr/bin/env python3
"""Sweep the virtual Pacifica's true mass on Dask and plot how the ULC tracks speed.

The controller keeps its nominal model (params/pacifica.yaml, vehicle.mass_kg); only the
simulated car (sim.longitudinal.mass_kg) gets heavier or lighter, as a loaded van would.
One Dask task per mass; a LocalCluster by default, or a running scheduler with --address.

    .venv/bin/python python/examples/python_sweep.py                              # 1800..3400 kg
    .venv/bin/python python/examples/python_sweep.py --masses 2000 2600 --scenario speed_steps \\
        --duration 20 --out sweep.png
    .venv/bin/python python/examples/python_sweep.py --address tcp://scheduler:8786

Writes a PNG: speed against time for every mass (top), the speed error against the ideal
reference (middle), and the RMS and peak speed errors against the mass (bottom).
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import ulc  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--masses", type=float, nargs="+", default=[1800, 2200, 2600, 3000, 3400],
                    help="true vehicle masses to simulate, kg (default: 1800 2200 2600 3000 3400)")
    ap.add_argument("--scenario", default="speed_steps", help="scenario name or file (default: speed_steps)")
    ap.add_argument("--duration", type=float, default=None,
                    help="cut the scenario to this many seconds (default: its own duration)")
    ap.add_argument("--address", default=None, help="Dask scheduler address (default: a LocalCluster)")
    ap.add_argument("--workers", type=int, default=None, help="LocalCluster workers (default: min(masses, CPUs))")
    ap.add_argument("--out", default="python_sweep.png", help="PNG to write (default: python_sweep.png)")
    args = ap.parse_args()

    cases = [ulc.Case(args.scenario, overrides={"sim.longitudinal.mass_kg": m}, duration_s=args.duration)
             for m in args.masses]
    runs = ulc.sweep(cases, address=args.address, n_workers=args.workers)

    fig, (ax_v, ax_e, ax_s) = plt.subplots(3, 1, figsize=(9, 10), constrained_layout=True)
    colors = plt.cm.viridis(np.linspace(0, 1, len(runs)))
    ref = runs[0].trace
    ax_v.plot(ref["t_s"], ref["lin_vel_mps"], "k:", lw=1, label="LIN_VEL")
    for r, m, c in zip(runs, args.masses, colors):
        t = r.trace
        ax_v.plot(t["t_s"], t["speed_mps"], color=c, lw=1.2, label=f"{m:.0f} kg")
        err = np.where(t["speed_scored"], t["speed_mps"] - t["speed_ref_ideal_mps"], np.nan)
        ax_e.plot(t["t_s"], err, color=c, lw=1)
    ax_v.set(ylabel="speed, m/s", title=f"{runs[0].scenario}: {runs[0].description}")
    ax_v.legend(fontsize=8, ncol=3)
    ax_e.set(xlabel="t, s", ylabel="speed - ideal reference, m/s")
    ax_e.axhline(0, color="k", lw=0.5)
    rms = [r.scores["speed_rms_error_mps"] for r in runs]
    peak = [r.scores["speed_max_error_mps"] for r in runs]
    ax_s.plot(args.masses, rms, "o-", label="RMS")
    ax_s.plot(args.masses, peak, "s--", label="peak")
    ax_s.set(xlabel="true mass, kg", ylabel="speed error, m/s")
    ax_s.legend(fontsize=8)
    fig.savefig(args.out, dpi=110)
    for m, r in zip(args.masses, runs):
        print(f"{m:7.0f} kg  speed RMS {r.scores['speed_rms_error_mps']:.3f} m/s  "
              f"peak {r.scores['speed_max_error_mps']:.3f} m/s  violations {r.scores['limit_violations']}")
    print(f"wrote {args.out}")


if __name__ == "__main__":  # Dask starts worker processes that import this file
    main()

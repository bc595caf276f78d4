"""Closed-loop scenario runs: one Case in, one Run out (the C++ runner of ulc_scenarios)."""

from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional

import numpy as np

from ulc import _ulc


@dataclass(frozen=True)
class Case:
    """One run to make: a scenario, a controller, a seed and parameter overrides.

    scenario:   a name in the scenarios directory (params/scenarios) or a YAML file
    controller: "ulc" or "baseline" (the twist controller)
    seed:       the simulator's seed (sensor noise); runs are deterministic for a seed
    overrides:  {"vehicle.<field>" | "sim.<path>" | "controller.<path>" | "scenario.<path>":
                value, "config.<lin_accel_mps2|lin_decel_mps2|lat_accel_mps2|ang_accel_radps2>":
                value}; a path names a field of the YAML file, list items by index
                ("scenario.configs.0.lin_accel_mps2"); config.<field> sets it in every 0x077
                the scenario sends. The loaders range-check every value.
    keep_trace: False keeps only scores and checks (small results for large sweeps)
    duration_s: cut the scenario to its first duration_s seconds (None: its own duration);
                what it would do later does not happen, and its checks judge the shorter run
    vehicle_file, controller_file, scenarios_dir: None for the params directory's
    """

    scenario: str
    controller: str = "ulc"
    seed: int = 1
    overrides: Dict[str, Any] = field(default_factory=dict)
    keep_trace: bool = True
    duration_s: Optional[float] = None
    vehicle_file: Optional[str] = None
    controller_file: Optional[str] = None
    scenarios_dir: Optional[str] = None


@dataclass
class Run:
    """The result of one Case.

    scores:  the scorer's metrics by name (docs/scenarios.md, "Scores"; None where a metric has
             no value), sample counts and limit-violation counts
    checks:  the scenario's checks, each {"metric", "min", "max", "value", "pass"}
    trace:   column name -> numpy array, one row per 20 ms cycle; the columns of ulc_scenarios'
             CSV traces plus distance_m (empty arrays when keep_trace was False)
    counters: plumbing counters of the run (frames rejected or refused; all should be 0)
    """

    case: Case
    scenario: str
    description: str
    controller: str
    simulated_s: float
    scores: Dict[str, Any]
    checks: List[Dict[str, Any]]
    checks_pass: bool
    counters: Dict[str, int]
    trace: Dict[str, np.ndarray]

    def same_as(self, other: "Run") -> bool:
        """True when both runs have identical scores, checks and traces (bit for bit)."""
        return (
            self.scores == other.scores
            and self.checks == other.checks
            and self.counters == other.counters
            and self.trace.keys() == other.trace.keys()
            and all(np.array_equal(self.trace[k], other.trace[k]) for k in self.trace)
        )


def run_case(case: Case) -> Run:
    """Runs one Case in this process (what each Dask task of sweep() calls)."""
    r = _ulc.run_scenario(
        case.scenario,
        controller=case.controller,
        seed=case.seed,
        overrides=dict(case.overrides),
        vehicle_file=case.vehicle_file,
        controller_file=case.controller_file,
        scenarios_dir=case.scenarios_dir,
        keep_trace=case.keep_trace,
        duration_s=case.duration_s,
    )
    return Run(
        case=case,
        scenario=r["scenario"],
        description=r["description"],
        controller=r["controller"],
        simulated_s=r["simulated_s"],
        scores=r["scores"],
        checks=r["checks"],
        checks_pass=r["checks_pass"],
        counters=r["counters"],
        trace=r["trace"],
    )


def run(scenario: str, controller: str = "ulc", seed: int = 1, overrides=None, **kwargs) -> Run:
    """One closed-loop run: ulc.run("s_curve", overrides={"sim.longitudinal.mass_kg": 2600})."""
    return run_case(Case(scenario, controller, seed, dict(overrides or {}), **kwargs))

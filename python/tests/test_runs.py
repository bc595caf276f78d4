"""Scenario runs with numpy traces, and sweeps on Dask identical to a serial run."""

import numpy as np
import pytest
from dask.distributed import Client, LocalCluster

import ulc



def test_run_returns_the_trace_as_numpy_arrays_one_row_per_cycle():
    r = ulc.run("speed_steps", duration_s=12)
    assert r.scenario == "speed_steps" and r.controller == "ulc"
    assert r.simulated_s == 12.0
    t = r.trace["t_s"]
    assert isinstance(t, np.ndarray) and len(t) == 600
    assert np.allclose(np.diff(t), 0.02)
    assert all(len(col) == len(t) for col in r.trace.values())
    assert r.trace["violation"].dtype == bool
    # 0 -> 10 m/s from t = 2 s at LIN_ACCEL 1.5: the car is near 10 m/s by the end.
    assert r.trace["speed_mps"][-1] == pytest.approx(10.0, abs=0.5)
    assert r.scores["speed_rms_error_mps"] is not None
    assert all(v == 0 for v in r.counters.values())


def test_overrides_reach_the_simulator_and_the_config():
    base = ulc.run("speed_steps", duration_s=12)
    heavy = ulc.run("speed_steps", duration_s=12, overrides={"sim.longitudinal.mass_kg": 3000.0})
    slow = ulc.run("speed_steps", duration_s=12, overrides={"config.lin_accel_mps2": 0.5})
    assert not np.array_equal(base.trace["speed_mps"], heavy.trace["speed_mps"])
    assert np.all(slow.trace["lin_accel_mps2"][slow.trace["t_s"] > 1.0] == 0.5)
    assert slow.trace["speed_mps"][-1] < base.trace["speed_mps"][-1] - 3.0


def test_without_trace_only_scores_come_back():
    r = ulc.run("speed_steps", duration_s=12, keep_trace=False)
    assert len(r.trace["t_s"]) == 0 and r.scores["samples"] == 600


def test_bad_overrides_and_unknown_scenarios_are_errors_naming_them():
    with pytest.raises(ValueError, match="not one of"):
        ulc.run("speed_steps", overrides={"speed": 3})
    with pytest.raises(ValueError, match="config fields"):
        ulc.run("speed_steps", overrides={"config.speed": 3})
    with pytest.raises(ValueError, match="sim.longitudinal.mass_kg"):
        ulc.run("speed_steps", overrides={"sim.longitudinal.mass_kg": -1.0})
    with pytest.raises(Exception, match="no_such_scenario"):
        ulc.run("no_such_scenario")
    with pytest.raises(ValueError, match=r"duration_s = 60.0 .*\(0, 55.0\]"):
        ulc.run("speed_steps", duration_s=60.0)


def test_scenario_overrides_edit_the_file_before_it_is_loaded():
    r = ulc.run("speed_steps", duration_s=12, overrides={"scenario.commands.1.lin_vel_mps": 5.0})
    assert r.trace["speed_mps"][-1] == pytest.approx(5.0, abs=0.3)


CASES = [
    ulc.Case("speed_steps", duration_s=12, overrides={"sim.longitudinal.mass_kg": m}, seed=s)
    for m, s in [(2000.0, 1), (2600.0, 2), (3200.0, 3)]
] + [ulc.Case("s_curve", controller="baseline", duration_s=8)]


@pytest.fixture(scope="module")
def cluster():
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as c:
        yield c


def test_sweep_on_a_cluster_client_is_identical_to_a_serial_run(cluster):
    serial = [ulc.run_case(c) for c in CASES]
    with Client(cluster) as client:
        swept = ulc.sweep(CASES, client=client)
        workers = {w for w in client.run(lambda: 1)}
    assert len(workers) == 2
    assert [r.case for r in swept] == CASES
    assert all(a.same_as(b) for a, b in zip(serial, swept))
    assert not serial[0].same_as(serial[1])


def test_sweep_at_a_scheduler_address_is_identical_to_a_serial_run(cluster):
    swept = ulc.sweep(CASES[:2], address=cluster.scheduler_address)
    assert all(a.same_as(ulc.run_case(c)) for a, c in zip(swept, CASES[:2]))

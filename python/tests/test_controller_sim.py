"""The controller's step and the virtual Pacifica from Python, alone and in a closed loop."""

import pytest

import ulc

CYCLE_NS = 20_000_000


def test_controller_without_a_command_sends_nothing_enabled_and_says_why():
    ctrl = ulc.Controller()
    out = ctrl.step(ulc.Inputs(), 0)
    assert ctrl.name == "ulc"
    assert not out.diag.steering.active
    assert out.diag.steering.reason == ulc.AxisReason.COMMAND_TIMEOUT
    assert out.diag.command_timed_out
    assert not (out.send_steering and out.steering.en)
    assert out.report.tmout


def test_inputs_are_filled_in_place_and_a_stale_report_disables_the_axis():
    inputs = ulc.Inputs()
    inputs.command.msg.steer = True
    inputs.command.age_s = 0.0
    inputs.command.count = 1
    assert inputs.command.msg.steer
    out = ulc.Controller().step(inputs, 0)
    assert not out.diag.steering.active
    assert out.diag.steering.reason == ulc.AxisReason.STALE_STEERING_REPORT


def test_bad_parameter_override_names_the_field_and_its_range():
    with pytest.raises(ValueError, match="mass_kg"):
        ulc.Controller(overrides={"vehicle.mass_kg": -5.0})
    with pytest.raises(ValueError, match="no field vehicle.mass"):
        ulc.Controller(overrides={"vehicle.mass": 2000.0})
    with pytest.raises(ValueError, match="not one of"):
        ulc.Controller(overrides={"sim.longitudinal.mass_kg": 2000.0})


def test_virtual_pacifica_reports_on_its_schedule_and_is_deterministic():
    runs = []
    for _ in range(2):
        car = ulc.VirtualPacifica(seed=7)
        frames = car.advance_to(100_000_000)
        runs.append(frames)
    assert runs[0] == runs[1]
    ids = [can_id for _, can_id, _ in runs[0]]
    assert ids.count(0x065) == 5  # steering report every 20 ms
    assert ids.count(0x06A) == 10  # wheel speed every 10 ms
    assert car.truth.gear == ulc.Gear.PARK
    assert car.counters["encode_failures"] == 0


def test_python_closed_loop_shifts_out_of_park_and_reaches_the_commanded_speed():
    car = ulc.VirtualPacifica(seed=1)
    rx = ulc.InputAssembler()
    tx = ulc.OutputEncoder()
    ctrl = ulc.Controller()
    cmd = ulc.encode("UlcCmd", lin_vel_mps=5.0, steer=True, pedals=True, shift=True, park=True)
    cfg = ulc.encode("UlcCfg")
    for k in range(int(20e9 // CYCLE_NS)):
        t = k * CYCLE_NS
        rx.accept(t, 0x076, cmd)
        if k % 10 == 0:
            rx.accept(t, 0x077, cfg)
        for t_rx, can_id, data in car.advance_to(t):
            rx.accept(t_rx, can_id, data)
        out = ctrl.step(rx.inputs(t), t)
        for can_id, data in tx.encode(out):
            car.receive(t, can_id, data)
    assert car.truth.gear == ulc.Gear.DRIVE
    assert car.truth.speed_mps == pytest.approx(5.0, abs=0.2)
    assert out.diag.pedals.active and out.diag.steering.active
    assert rx.counters["rejected"] == 0
    assert car.counters["frames_rejected"] == 0


def test_a_direct_assembler_uses_every_command_given_and_ignores_0x076_frames():
    rx = ulc.DirectInputAssembler()
    cmd = ulc.UlcCmd()
    cmd.lin_vel_mps = 3.0
    cmd.steer = True
    rx.put_command(cmd, 1_000_000_000)
    assert rx.accept(1_010_000_000, 0x076, ulc.encode("UlcCmd", lin_vel_mps=20.0)) == ulc.FrameUse.OTHER_SOURCE
    inputs = rx.inputs(1_020_000_000)
    assert inputs.command.msg.lin_vel_mps == 3.0
    assert inputs.command.count == 1
    assert inputs.command.age_s == pytest.approx(0.020)
    assert rx.counters["other_source"] == 1
    assert not hasattr(ulc.InputAssembler(), "put_command")

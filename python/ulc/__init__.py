"""ULC, the Universal Lat/Lon Controller, from Python (docs/python.md).

Frames by message name::

    data = ulc.encode("UlcCmd", {"lin_vel_mps": 5.0, "steer": True, "pedals": True})
    ulc.decode("UlcCmd", data)            # {'lin_vel_mps': 5.0, 'yaw_cmd': 0.0, ...}
    ulc.decode_signals(0x076, data)       # ('UlcCmd', {'LIN_VEL': 5.0, ...})

The controller's step on Inputs you fill (or that InputAssembler builds from frames)::

    ctrl = ulc.Controller()               # params/pacifica.yaml + params/controller.yaml
    out = ctrl.step(ulc.Inputs(), now_ns)

The virtual Pacifica, a scenario run, and a sweep of runs on Dask::

    car = ulc.VirtualPacifica(seed=1)
    run = ulc.run("speed_steps")          # ulc.Run: scores, checks, trace of numpy arrays
    runs = ulc.sweep([ulc.Case("speed_steps", overrides={"sim.longitudinal.mass_kg": m})
                      for m in (2000, 2300, 2600)])
"""

from ulc._ulc import (  # noqa: F401  (the public API)
    AxisReason,
    AxisStatus,
    BrakeCmd,
    BrakeCmdType,
    BrakeInfoReport,
    BrakeReport,
    Controller,
    Diagnostics,
    DirectInputAssembler,
    ForeignCommands,
    FrameUse,
    Gear,
    GearCmd,
    GearReject,
    GearReport,
    InputAssembler,
    Inputs,
    License,
    LonState,
    LooseReason,
    MiscReport,
    OutputEncoder,
    Outputs,
    ParamError,
    SteerCmdType,
    SteeringCmd,
    SteeringReport,
    ThrottleCmd,
    ThrottleCmdType,
    ThrottleInfoReport,
    ThrottleReport,
    TimeStep,
    TrackingMode,
    Truth,
    TurnSignal,
    TurnSignalCmd,
    UlcCfg,
    UlcCmd,
    UlcReport,
    Version,
    VirtualPacifica,
    WheelPositionReport,
    WheelSpeedReport,
    decode_message,
    decode_signals,
    default_params_dir,
    encode_message,
    message_fields,
    message_id,
    message_name,
    message_names,
    scenario_names,
)
from ulc.frames import decode, encode  # noqa: F401
from ulc.runs import Case, Run, run, run_case  # noqa: F401
from ulc.sweep import sweep  # noqa: F401

__all__ = [name for name in dir() if not name.startswith("_")]

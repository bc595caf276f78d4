# Driver override mid-curve: at 15 m/s in a 100 m radius curve the driver nudges the wheel with
# 4.5 N-m (above the 3.5 N-m threshold) for 0.3 s and straight back. The steering module latches
# OVERRIDE and disables; the ULC must stop commanding and report OVERRIDE. The unintended disengage raises the
# watchdog alert (spec 7.1), which the driver clears with the OK button; the stack then sends
# CLEAR and the ULC takes the curve again.
scenario:
  description: "Driver override mid-curve, then CLEAR"
  duration_s: 45
  commands:
    - {t_s: 0, lin_vel_mps: 0, curvature_1pm: 0, steer: true, pedals: true, shift: true, park: true}
    - {t_s: 1, lin_vel_mps: 15}
    - {t_s: 16, curvature_1pm: {ramp: {to: 0.01, duration_s: 2}}}
    - {t_s: 27, clear: true}
    - {t_s: 27.2, clear: false}
    - {t_s: 36, curvature_1pm: {ramp: {to: 0.0, duration_s: 2}}}
  configs:
    - {t_s: 0, lin_accel_mps2: 2.0, lin_decel_mps2: 2.0, lat_accel_mps2: 4.0, ang_accel_radps2: 1.0}
  events:
    - {t_s: 24, type: driver_steer, torque_nm: 4.5, duration_s: 0.3}
    - {t_s: 24.4, type: driver_steer, torque_nm: -4.5, duration_s: 0.3}
    - {t_s: 26, type: ok_button}
  checks:
    override_release_time_s: {max: 0.1}

# A 50 m radius turn at 10 m/s in curvature mode (2 m/s^2 lateral), entered and left with
# curvature ramps. Steady-state yaw rate must match v * curvature despite understeer.
scenario:
  description: "Constant-radius turn, R = 50 m at 10 m/s (curvature mode)"
  duration_s: 45
  commands:
    - {t_s: 0, lin_vel_mps: 0, curvature_1pm: 0, steer: true, pedals: true, shift: true, park: true}
    - {t_s: 1, lin_vel_mps: 10}
    - {t_s: 12, curvature_1pm: {ramp: {to: 0.02, duration_s: 3}}}
    - {t_s: 35, curvature_1pm: {ramp: {to: 0.0, duration_s: 3}}}
  configs:
    - {t_s: 0, lin_accel_mps2: 1.5, lin_decel_mps2: 1.5, lat_accel_mps2: 4.0, ang_accel_radps2: 1.0}

# A low-speed parking manoeuvre in curvature mode: creep forward, stop, reverse into a bay on
# a tight arc (curvature 0.12 1/m: R = 8.3 m, about 330 deg at the steering wheel), stop, pull
# forward to straighten, stop. SHIFT and PARK let the ULC change gear at standstill.
scenario:
  description: "Parking: forward, reverse on a tight arc, forward (curvature mode)"
  duration_s: 50
  commands:
    - {t_s: 0, lin_vel_mps: 0, curvature_1pm: 0, steer: true, pedals: true, shift: true, park: true}
    - {t_s: 1, lin_vel_mps: 1.5}
    - {t_s: 9, lin_vel_mps: 0}
    - {t_s: 13, lin_vel_mps: -1.0}
    - {t_s: 14, curvature_1pm: {ramp: {to: 0.12, duration_s: 2}}}
    - {t_s: 24, curvature_1pm: {ramp: {to: 0.0, duration_s: 2}}}
    - {t_s: 28, lin_vel_mps: 0}
    - {t_s: 32, lin_vel_mps: 1.0}
    - {t_s: 33, curvature_1pm: {ramp: {to: -0.06, duration_s: 2}}}
    - {t_s: 39, curvature_1pm: {ramp: {to: 0.0, duration_s: 2}}}
    - {t_s: 43, lin_vel_mps: 0}
  configs:
    - {t_s: 0, lin_accel_mps2: 0.8, lin_decel_mps2: 1.0, lat_accel_mps2: 4.0, ang_accel_radps2: 1.0}
  checks:
    standstill_creep_m: {max: 0.05}

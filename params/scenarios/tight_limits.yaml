# A tight config: LAT_ACCEL 1.0 m/s^2 and ANG_ACCEL 0.5 rad/s^2, the smallest the ULC accepts.
# At 15 m/s the command asks for 0.3 rad/s (4.5 m/s^2 lateral) in steps; the ULC must cap the
# yaw rate at 1.0 / 15 = 0.067 rad/s and change it no faster than 0.5 rad/s^2.
scenario:
  description: "Tight limits: LAT_ACCEL 1.0, ANG_ACCEL 0.5 against yaw-rate steps at 15 m/s"
  duration_s: 45
  commands:
    - {t_s: 0, lin_vel_mps: 0, yaw_rate_radps: 0, steer: true, pedals: true, shift: true, park: true}
    - {t_s: 1, lin_vel_mps: 15}
    - {t_s: 16, yaw_rate_radps: 0.3}
    - {t_s: 22, yaw_rate_radps: -0.3}
    - {t_s: 28, yaw_rate_radps: 0}
    - {t_s: 32, yaw_rate_radps: 0.05}
    - {t_s: 37, yaw_rate_radps: 0}
  configs:
    - {t_s: 0, lin_accel_mps2: 2.0, lin_decel_mps2: 2.0, lat_accel_mps2: 1.0, ang_accel_radps2: 0.5}

# Speed steps 0 -> 10 -> 25 -> 0 m/s on a level road, steering straight ahead.
# The speed reference must ramp at LIN_ACCEL up and LIN_DECEL down; no overshoot, no lunge.
scenario:
  description: "Speed steps 0 -> 10 -> 25 -> 0 m/s"
  duration_s: 55
  commands:
    - {t_s: 0, lin_vel_mps: 0, yaw_rate_radps: 0, steer: true, pedals: true, shift: true, park: true}
    - {t_s: 2, lin_vel_mps: 10}
    - {t_s: 17, lin_vel_mps: 25}
    - {t_s: 37, lin_vel_mps: 0}
  configs:
    - {t_s: 0, lin_accel_mps2: 1.5, lin_decel_mps2: 2.0, lat_accel_mps2: 4.0, ang_accel_radps2: 1.0}
  checks:
    final_speed_mps: {max: 0.05}

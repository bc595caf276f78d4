# Double lane change at 20 m/s in yaw-rate mode: one sine period of yaw rate moves the car one
# lane (y = v A T^2 / (2 pi) = 20 * 0.122 * 9 / 6.283 = 3.5 m), a second one with opposite
# sign brings it back. Peak lateral acceleration 20 * 0.122 = 2.44 m/s^2, peak yaw
# acceleration 0.122 * 2 pi / 3 = 0.26 rad/s^2: both inside the limits.
scenario:
  description: "Double lane change at 20 m/s (yaw-rate mode)"
  duration_s: 40
  commands:
    - {t_s: 0, lin_vel_mps: 0, yaw_rate_radps: 0, steer: true, pedals: true, shift: true, park: true}
    - {t_s: 1, lin_vel_mps: 20}
    - {t_s: 20, yaw_rate_radps: {sine: {mean: 0, amplitude: 0.122, period_s: 3}}}
    - {t_s: 23, yaw_rate_radps: 0}
    - {t_s: 25, yaw_rate_radps: {sine: {mean: 0, amplitude: 0.122, period_s: 3, phase_deg: 180}}}
    - {t_s: 28, yaw_rate_radps: 0}
  configs:
    - {t_s: 0, lin_accel_mps2: 2.0, lin_decel_mps2: 2.0, lat_accel_mps2: 4.0, ang_accel_radps2: 1.0}

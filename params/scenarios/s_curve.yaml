# S-curve at 25 m/s in yaw-rate mode: left at 0.1 rad/s (2.5 m/s^2 lateral), then right at
# 0.1 rad/s, entered and left with ramps (peak yaw acceleration 0.05 rad/s^2).
scenario:
  description: "S-curve at 25 m/s (yaw-rate mode, +-2.5 m/s^2 lateral)"
  duration_s: 45
  commands:
    - {t_s: 0, lin_vel_mps: 0, yaw_rate_radps: 0, steer: true, pedals: true, shift: true, park: true}
    - {t_s: 1, lin_vel_mps: 25}
    - {t_s: 18, yaw_rate_radps: {ramp: {to: 0.1, duration_s: 2}}}
    - {t_s: 24, yaw_rate_radps: {ramp: {to: -0.1, duration_s: 4}}}
    - {t_s: 32, yaw_rate_radps: {ramp: {to: 0.0, duration_s: 2}}}
  configs:
    - {t_s: 0, lin_accel_mps2: 2.5, lin_decel_mps2: 2.0, lat_accel_mps2: 4.0, ang_accel_radps2: 1.0}

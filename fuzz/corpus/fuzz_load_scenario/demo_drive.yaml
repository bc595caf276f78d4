# The demo drive (the README's main job runs it through ulc_node --sim): start from park,
# accelerate to 15 m/s, change lane to the left, take a 120 m radius right-hand curve, and
# stop.
scenario:
  description: "Demo drive: start, lane change, curve, stop"
  duration_s: 50
  commands:
    - {t_s: 0, lin_vel_mps: 0, yaw_rate_radps: 0, steer: true, pedals: true, shift: true, park: true}
    - {t_s: 1, lin_vel_mps: 15}
    - {t_s: 14, yaw_rate_radps: {sine: {mean: 0, amplitude: 0.131, period_s: 3.5}}}
    - {t_s: 17.5, yaw_rate_radps: 0}
    - {t_s: 21, yaw_rate_radps: {ramp: {to: -0.125, duration_s: 2}}}
    - {t_s: 31, yaw_rate_radps: {ramp: {to: 0.0, duration_s: 2}}}
    - {t_s: 36, lin_vel_mps: 0}
  configs:
    - {t_s: 0, lin_accel_mps2: 1.5, lin_decel_mps2: 1.5, lat_accel_mps2: 4.0, ang_accel_radps2: 1.0}
  checks:
    final_speed_mps: {max: 0.05}

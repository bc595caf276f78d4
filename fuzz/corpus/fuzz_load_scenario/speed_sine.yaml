# A speed sine wave between 0 and 5 m/s with a 10 s period (peak acceleration
# 2.5 * 2 pi / 10 = 1.57 m/s^2, inside LIN_ACCEL and LIN_DECEL): tracking of a moving target,
# through standstill at every trough.
scenario:
  description: "Speed sine 0..5 m/s, 10 s period"
  duration_s: 45
  commands:
    - {t_s: 0, lin_vel_mps: 0, yaw_rate_radps: 0, steer: true, pedals: true, shift: true, park: true}
    - {t_s: 2, lin_vel_mps: {sine: {mean: 2.5, amplitude: 2.5, period_s: 10, phase_deg: -90}}}
    - {t_s: 42, lin_vel_mps: 0}
  configs:
    - {t_s: 0, lin_accel_mps2: 2.0, lin_decel_mps2: 2.0, lat_accel_mps2: 4.0, ang_accel_radps2: 1.0}

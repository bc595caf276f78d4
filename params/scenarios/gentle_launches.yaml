# Launches at the smallest, a middle and the largest LIN_ACCEL (issue 9: the launch must respect
# LIN_ACCEL on the car itself, with no dead time): 0.3 m/s^2 out of park, then 1.0 and 3.0 m/s^2
# from held stops, toward 10 m/s each, stopping at LIN_DECEL 1.0 in between. At 0.3 m/s^2 the
# reference creeps away from 0 for seconds, where wheel-speed sign noise must not select
# LIN_DECEL for it.
scenario:
  description: "Launches at LIN_ACCEL 0.3, 1.0, 3.0 from held stops, 10 m/s each"
  duration_s: 95
  commands:
    - {t_s: 0, lin_vel_mps: 0, yaw_rate_radps: 0, steer: true, pedals: true, shift: true, park: true}
    - {t_s: 2, lin_vel_mps: 10}
    - {t_s: 40, lin_vel_mps: 0}
    - {t_s: 53, lin_vel_mps: 10}
    - {t_s: 68, lin_vel_mps: 0}
    - {t_s: 81, lin_vel_mps: 10}
  configs:
    - {t_s: 0, lin_accel_mps2: 0.3, lin_decel_mps2: 1.0, lat_accel_mps2: 4.0, ang_accel_radps2: 1.0}
    - {t_s: 45, lin_accel_mps2: 1.0}
    - {t_s: 75, lin_accel_mps2: 3.0}
  checks:
    standstill_creep_m: {max: 0.05}
    rollback_m: {max: 0.05}

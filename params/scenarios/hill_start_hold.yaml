# Hill start and hold on a 10 % grade: the car waits in park on the hill, is taken out of park
# with a zero command (must hold, not roll back), drives up at 3 m/s, stops on the hill and
# holds there.
scenario:
  description: "Hill start and hold on a 10 % grade"
  duration_s: 30
  commands:
    - {t_s: 0, lin_vel_mps: 0, yaw_rate_radps: 0, steer: true, pedals: true, shift: true, park: true}
    - {t_s: 4, lin_vel_mps: 3}
    - {t_s: 14, lin_vel_mps: 0}
  configs:
    - {t_s: 0, lin_accel_mps2: 1.0, lin_decel_mps2: 1.0, lat_accel_mps2: 4.0, ang_accel_radps2: 1.0}
  events:
    - {t_s: 0, type: grade, percent: 10}
  checks:
    rollback_m: {max: 0.1}
    standstill_creep_m: {max: 0.05}

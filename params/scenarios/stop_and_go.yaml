# Stop-and-go traffic: short drives with full stops in between. Each stop must be held
# without creep, each start must be clean (no rollback, no lurch).
scenario:
  description: "Stop-and-go: 8, 0, 5, 0, 12, 0 m/s with stops held"
  duration_s: 60
  commands:
    - {t_s: 0, lin_vel_mps: 0, yaw_rate_radps: 0, steer: true, pedals: true, shift: true, park: true}
    - {t_s: 1, lin_vel_mps: 8}
    - {t_s: 10, lin_vel_mps: 0}
    - {t_s: 19, lin_vel_mps: 5}
    - {t_s: 26, lin_vel_mps: 0}
    - {t_s: 33, lin_vel_mps: 12}
    - {t_s: 46, lin_vel_mps: 0}
  configs:
    - {t_s: 0, lin_accel_mps2: 2.0, lin_decel_mps2: 2.5, lat_accel_mps2: 4.0, ang_accel_radps2: 1.0}
  checks:
    standstill_creep_m: {max: 0.05}

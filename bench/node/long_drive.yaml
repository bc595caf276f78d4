# bench/node: an hour of driving that never parks, for the scaling table of scripts/bench.sh
# (ulc_node --sim --fast over 10, 30 and 60 simulated minutes: cost per simulated second and
# memory must stay flat). A weaving route: speed between 10 and 20 m/s (period 2 min) and yaw
# rate +-0.08 rad/s (period 40 s, at most 1.6 m/s^2 lateral), all the way to the end.
scenario:
  description: "one hour of weaving at 10-20 m/s (bench: ulc_node scaling)"
  duration_s: 3600
  commands:
    - {t_s: 0, lin_vel_mps: 0, yaw_rate_radps: 0, steer: true, pedals: true, shift: true, park: true}
    - {t_s: 1, lin_vel_mps: 15}
    - {t_s: 10, lin_vel_mps: {sine: {mean: 15, amplitude: 5, period_s: 120}},
       yaw_rate_radps: {sine: {mean: 0, amplitude: 0.08, period_s: 40}}}
  configs:
    - {t_s: 0, lin_accel_mps2: 2.0, lin_decel_mps2: 2.0, lat_accel_mps2: 4.0, ang_accel_radps2: 1.0}

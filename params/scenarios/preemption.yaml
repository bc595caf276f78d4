# Preemption by another steering sender: at 12 m/s in a gentle curve, a second sender puts
# enabled 0x064 angle commands on the bus for 3 s, then lets go with one EN=0 frame. It is
# preemption-aware: its COUNT continues the sequence on the id (counter: continue, the default),
# so the steering module's watchdog counter sees one unbroken sequence (spec 7.1). The ULC must
# set PRE_ST and stop steering within the cycle (speed control goes on), then take the id back
# before the module's 100 ms command timeout, continuing the COUNT: no watchdog fault.
# preemption_naive_sender.yaml is the same drive with a sender that counts on its own.
scenario:
  description: "Steering preempted by another 0x064 sender for 3 s"
  duration_s: 40
  commands:
    - {t_s: 0, lin_vel_mps: 0, yaw_rate_radps: 0, steer: true, pedals: true, shift: true, park: true}
    - {t_s: 1, lin_vel_mps: 12}
    - {t_s: 14, yaw_rate_radps: {ramp: {to: 0.08, duration_s: 2}}}
    - {t_s: 32, yaw_rate_radps: {ramp: {to: 0.0, duration_s: 2}}}
  configs:
    - {t_s: 0, lin_accel_mps2: 2.0, lin_decel_mps2: 2.0, lat_accel_mps2: 4.0, ang_accel_radps2: 1.0}
  events:
    - {t_s: 20, type: foreign_steering, angle_deg: 20.0, duration_s: 3.0}
  checks:
    preemption_release_time_s: {max: 0.0}
    preempted_enabled_cycles: {max: 0}
    pre_st_reported_cycles: {min: 140}
    watchdog_faults: {max: 0}

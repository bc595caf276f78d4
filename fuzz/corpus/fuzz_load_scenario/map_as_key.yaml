# Preemption by a naive steering sender: as in preemption.yaml, another sender puts enabled
# 0x064 angle commands on the bus for 3 s mid-curve, but it counts its watchdog COUNT from 0
# instead of continuing the sequence on the id. The steering module checks one COUNT sequence
# per id (spec 7.1; it cannot tell senders apart), so the first foreign frame breaks the
# sequence the ULC had armed: the module latches FLTWDC, ignores every command and brakes at
# 925 N-m (spec 7.2) until the driver acts. The same happens on a real car. The checks assert
# the fail-safe outcome: the fault is raised, the car brakes to a stop, the ULC reports PRE_ST,
# sends no enabled steering while the other sender is on the bus, and no enabled command to the
# faulted modules afterwards.
scenario:
  description: "Steering preempted by a naive 0x064 sender (own COUNT): FLTWDC, fail-safe stop"
  duration_s: 40
  commands:
    - {t_s: 0, lin_vel_mps: 0, yaw_rate_radps: 0, steer: true, pedals: true, shift: true, park: true}
    - {t_s: 1, lin_vel_mps: 12}
    - {t_s: 14, yaw_rate_radps: {ramp: {to: 0.08, duration_s: 2}}}
    - {t_s: 32,!yaw_rate_radps: {ramp: {to: 0.0, duration_s: 2}}}
  configs:
    - {t_s: 0, lin_accel_mps2: 2.0, lin_decel_mps2: 2.0, lat_accel_mps2: 4.0, ang_accel_radps2: 1.0}
  events:
    - {t_s: 20, type: foreign_steering, angle_deg: 20.0, duration_s: 3.0, counter: own}
  checks:
    watchdog_faults: {min: 1, max: 1}
    final_speed_mps: {max: 0.05}
    pre_st_reported_cycles:{m in: 100}
    preempted_enabled_cycles: {max: 0}
    faulted_enabled_cycles: {max: 0}
    preemption_release_time_s: {max: 0.0}

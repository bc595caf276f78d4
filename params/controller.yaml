# ULC controller tuning for the Chrysler Pacifica (2242 kg minivan).
# Units are in the field names; docs/parameters.md documents every field, its default and range.

controller:
  timing:
    period_s: 0.02              # the 20 ms cycle
    max_dt_s: 0.1               # a longer gap between steps re-anchors the state

  timeouts:                     # ages beyond which a message is not used
    command_s: 0.1              # 0x076, spec: 100 ms -> TMOUT
    config_s: 1.0               # 0x077, spec: 1000 ms -> defaults
    foreign_command_s: 0.1      # foreign 0x064/0x060/0x062 preempt this long after their last EN
    foreign_release_s: 0.05     # after a foreign EN=0 frame the id is free once silent this long
    foreign_ulc_s: 1.0          # a foreign 0x078 (second ULC) blocks enabling until this old
    module_enable_s: 0.15       # a module reporting EN=1 this long after our (and any foreign
                                # sender's) last EN=1 frame on its id: a second ULC too
                                # (< the modules' 100 ms timeout: the ULC takes over in time)
    steering_report_s: 0.1      # 0x065 every 20 ms: 5 periods (spec 7.1 report timeout 100 ms)
    wheel_speed_s: 0.05         # 0x06A every 10 ms: 5 periods
    brake_info_s: 0.1           # 0x074 every 20 ms
    throttle_info_s: 0.05       # 0x075 every 10 ms
    brake_report_s: 0.1         # 0x061 every 20 ms
    throttle_report_s: 0.1      # 0x063 every 20 ms
    gear_report_s: 0.1          # 0x067 every 20 ms
    module_timeout_grace_s: 0.2 # a module's TMOUT bit counts once we have sent this long

  defaults:                     # used when a 0x077 field is 0 or the config timed out
    lin_accel_table:            # [|SPEED_REF| m/s, LIN_ACCEL m/s^2], linear in between
      - [0.0, 1.5]
      - [5.0, 1.5]
      - [10.0, 1.2]
      - [20.0, 0.8]
      - [30.0, 0.6]
    lin_decel_mps2: 1.5         # spec default
    lat_accel_mps2: 4.0         # spec default
    ang_accel_radps2: 1.0       # spec default

  speed_reference:
    jerk_mps3: 8.0
    approach_jerk_mps3: 4.0

  tracking:
    loose_error_mps: 1.0
    tight_hold_s: 0.5
    saturation_s: 0.2
    cut_error_mps: 0.1          # LIN_ACCEL/LIN_DECEL cut against a larger error: loose too

  speed_control:
    kp_per_s: 3.0
    feedforward_lead_s: 0.08
    powertrain_lag_s: 0.25
    brake_lag_s: 0.1
    torque_response_s: 0.03
    ki_per_s2: 0.6
    integral_limit_mps2: 1.0
    air_density_kgpm3: 1.225
    coast_band_n: 200.0
    roll_speed_mps: 0.1
    accel_filter_s: 0.1
    grade_filter_s: 0.3
    grade_min_speed_mps: 0.1
    max_grade: 0.3
    wheel_speed_signed: true
    light_mass_ratio: 0.85        # m_light / vehicle mass: the LIN_ACCEL cut assumes it until the car shows more

  standstill:
    stop_speed_mps: 0.15
    hold_brake_torque_nm: 1600.0  # 2x the 799 N-m that holds 2242 kg on a 10 % grade
    hold_apply_rate_nmps: 4000.0
    launch_release_s: 0.0         # slope unknown: released at once, through the brake's lag, against the launch drive
    rollback_speed_mps: 0.05

  shift:
    brake_settle_s: 0.2
    shift_timeout_s: 3.0

  steering:
    yaw_min_speed_mps: 1.0
    yaw_feedback_ki_per_s: 2.0
    yaw_feedback_limit_1pm: 0.01
    yaw_feedback_min_speed_mps: 3.0
    yaw_feedback_model_lag_s: 0.18
    lead_time_s: 0.16
    lat_accel_feedback_per_s: 4.0

  supervisor:
    clear_grace_s: 0.2
    release_cycles: 5           # ulc_node's shutdown: cycles of EN=0 frames before it goes silent
    watchdog_counter: true      # COUNT +1 per frame arms the modules' watchdog counter (spec 7)

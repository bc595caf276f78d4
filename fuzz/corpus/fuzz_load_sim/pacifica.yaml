# Chrysler Pacifica with the Dataspeed drive-by-wire kit.
# Units are in the field names; docs/parameters.md documents every field and its range.

vehicle:
  wheelbase_m: 3.089
  track_width_m: 1.73
  cg_to_front_axle_m: 1.36          # about 56 % of the mass on the front axle
  steering_ratio: 16.2
  understeer_gradient_rad_per_mps2: 0.0035
  max_steering_wheel_angle_deg: 550.0
  max_steering_wheel_rate_degps: 500.0
  wheel_radius_m: 0.365
  mass_kg: 2242.0
  drag_area_m2: 0.93                # Cd 0.30 x 3.1 m^2
  rolling_resistance: 0.012
  max_drive_torque_nm: 5000.0       # axle torque, first gear
  max_drive_power_w: 214000.0       # 3.6 L V6, 287 hp
  creep_torque_nm: 350.0            # idle creep of the automatic, axle torque at standstill
  creep_fade_speed_mps: 2.5         # creep gone by this speed
  max_brake_torque_nm: 12000.0

# The virtual Pacifica's truth (ulc/sim): what the controller must not know exactly.
# docs/simulator.md documents every field, its unit and its default.
sim:
  longitudinal:
    mass_kg: 2300.0                 # curb mass plus driver and equipment
    drag_area_m2: 0.97
    air_density_kgpm3: 1.225
    rolling_resistance: 0.013
    road_grade: 0.0                 # rise/run, + uphill ahead
    powertrain_lag_s: 0.30
    creep_torque_nm: 400.0          # idle creep in D/L/R, axle torque at standstill
    creep_fade_speed_mps: 2.5
    brake_lag_s: 0.12
    brake_nm_per_bar: 80.0
  lateral:
    yaw_inertia_kgm2: 4800.0
    cornering_stiffness_front_npr: 150000.0
    cornering_stiffness_rear_npr: 180000.0
    kinematic_below_mps: 3.0
    dynamic_above_mps: 6.0
  steering:
    delay_s: 0.04
    lag_s: 0.06
    manual_rate_degps_per_nm: 30.0
  modules:
    steer_override_torque_nm: 3.5
    brake_override_pedal: 0.10
    throttle_override_pedal: 0.10
    watchdog_brake_torque_nm: 925.0
    watchdog_fault_on_disengage: true
    shift_duration_s: 0.5
    shift_max_speed_mps: 0.1
    shift_min_brake_torque_nm: 300.0
  noise:                            # one standard deviation
    steering_angle_deg: 0.05
    steering_torque_nm: 0.05
    vehicle_speed_mps: 0.01
    wheel_speed_radps: 0.02
    brake_torque_nm: 3.0
    axle_torque_nm: 3.0
  identity:
    vin: 2C4RC1BG0JR000001
    build_date: "2018-11-20"
    mac: "00:1B:21:3A:4C:5D"
    firmware_major: 1
    firmware_minor: 0
    firmware_build: 0

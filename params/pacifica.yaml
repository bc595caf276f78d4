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

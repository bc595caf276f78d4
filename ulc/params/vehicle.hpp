#pragma once
// What the controller knows about the car. Loaded from the `vehicle:` section of
// params/<vehicle>.yaml (see load.hpp); every field is documented in docs/parameters.md.
// The simulator reads the same section and adds its own `sim:` truth on top (ulc/sim).

namespace ulc::params {

struct VehicleParams {
  double wheelbase_m = 3.089;                 ///< front to rear axle
  double track_width_m = 1.73;                ///< left to right wheel centres (rear axle)
  double cg_to_front_axle_m = 1.36;           ///< horizontal distance, centre of mass to front axle
  double steering_ratio = 16.2;               ///< steering-wheel angle / road-wheel angle
  double understeer_gradient_rad_per_mps2 = 0.0035;  ///< K in delta = L*kappa + K*a_lat
  double max_steering_wheel_angle_deg = 550.0;  ///< physical stop of the steering wheel
  double max_steering_wheel_rate_degps = 500.0;  ///< fastest the actuator turns the wheel
  double wheel_radius_m = 0.365;              ///< rolling radius
  double mass_kg = 2242.0;                    ///< curb mass plus a nominal load
  double drag_area_m2 = 0.93;                 ///< drag coefficient times frontal area (Cd*A)
  double rolling_resistance = 0.012;          ///< rolling resistance coefficient, dimensionless
  double max_drive_torque_nm = 5000.0;        ///< axle torque at full throttle, low speed
  double max_drive_power_w = 214000.0;        ///< wheel power at full throttle
  double creep_torque_nm = 350.0;             ///< idle creep axle torque at standstill (D, R)
  double creep_fade_speed_mps = 2.5;          ///< creep fades linearly to 0 at this speed
  double max_brake_torque_nm = 12000.0;       ///< total brake torque at full brake
};

}  // namespace ulc::params

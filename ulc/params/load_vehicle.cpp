#include "ulc/params/load.hpp"

namespace ulc::params {

VehicleParams load_vehicle(const YAML::Node& root, const std::string& file) {
  Section s(root, "vehicle", file);
  VehicleParams p;
  p.wheelbase_m = s.number("wheelbase_m", 0.5, 10.0, "m");
  p.track_width_m = s.number("track_width_m", 0.5, 4.0, "m");
  p.cg_to_front_axle_m = s.number("cg_to_front_axle_m", 0.0, p.wheelbase_m, "m");
  p.steering_ratio = s.number("steering_ratio", 1.0, 50.0, "");
  p.understeer_gradient_rad_per_mps2 =
      s.number("understeer_gradient_rad_per_mps2", -0.05, 0.05, "rad/(m/s^2)");
  p.max_steering_wheel_angle_deg = s.number("max_steering_wheel_angle_deg", 1.0, 3276.7, "deg");
  p.max_steering_wheel_rate_degps = s.number("max_steering_wheel_rate_degps", 2.0, 500.0, "deg/s");
  p.wheel_radius_m = s.number("wheel_radius_m", 0.1, 1.5, "m");
  p.mass_kg = s.number("mass_kg", 100.0, 50000.0, "kg");
  p.drag_area_m2 = s.number("drag_area_m2", 0.0, 20.0, "m^2");
  p.rolling_resistance = s.number("rolling_resistance", 0.0, 0.1, "");
  p.max_drive_torque_nm = s.number("max_drive_torque_nm", 1.0, 50000.0, "N-m");
  p.max_drive_power_w = s.number("max_drive_power_w", 1.0, 2.0e6, "W");
  p.creep_torque_nm = s.number("creep_torque_nm", 0.0, 5000.0, "N-m");
  p.creep_fade_speed_mps = s.number("creep_fade_speed_mps", 0.1, 20.0, "m/s");
  p.max_brake_torque_nm = s.number("max_brake_torque_nm", 1.0, 12282.0, "N-m");
  s.reject_unknown();
  return p;
}

VehicleParams load_vehicle_file(const std::string& path) {
  return load_vehicle(load_yaml_file(path), path);
}

}  // namespace ulc::params

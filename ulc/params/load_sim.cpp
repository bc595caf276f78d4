#include <cctype>
#include <cstdio>

#include "ulc/params/load.hpp"

namespace ulc::params {
namespace {

bool is_vin_char(char c) {
  // ISO 3779: digits and capital letters except I, O and Q.
  const bool digit = c >= '0' && c <= '9';
  const bool letter = c >= 'A' && c <= 'Z' && c != 'I' && c != 'O' && c != 'Q';
  return digit || letter;
}

std::string vin(Section& s, const std::string& key) {
  std::string v = s.text(key);
  if (v.size() != 17) {
    throw ParamError(s.where(key) + " = '" + v + "' must have 17 characters, has " +
                     std::to_string(v.size()));
  }
  for (const char c : v) {
    if (!is_vin_char(c)) {
      throw ParamError(s.where(key) + " = '" + v + "' holds '" + std::string(1, c) +
                       "'; a VIN uses 0-9 and A-Z without I, O, Q");
    }
  }
  return v;
}

std::string build_date(Section& s, const std::string& key) {
  std::string v = s.text(key);
  if (v.size() != 10) {
    throw ParamError(s.where(key) + " = '" + v + "' must have 10 characters (YYYY-MM-DD), has " +
                     std::to_string(v.size()));
  }
  for (const char c : v) {
    if (c < 0x20 || c > 0x7E) {
      throw ParamError(s.where(key) + " = '" + v + "' must be printable ASCII");
    }
  }
  return v;
}

std::array<std::uint8_t, 6> mac(Section& s, const std::string& key) {
  const std::string v = s.text(key);
  std::array<std::uint8_t, 6> out{};
  const auto hex = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    const char u = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (u >= 'A' && u <= 'F') return u - 'A' + 10;
    return -1;
  };
  bool ok = v.size() == 17;
  for (std::size_t i = 0; ok && i < 6; ++i) {
    const int hi = hex(v[3 * i]);
    const int lo = hex(v[3 * i + 1]);
    ok = hi >= 0 && lo >= 0 && (i == 5 || v[3 * i + 2] == ':');
    out[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  if (!ok) {
    throw ParamError(s.where(key) + " = '" + v + "' is not a MAC address like 00:1B:21:3A:4C:5D");
  }
  return out;
}

}  // namespace

SimParams load_sim(const YAML::Node& root, const std::string& file) {
  Section s(root, "sim", file);
  SimParams p;

  Section lon = s.section("longitudinal");
  auto& l = p.longitudinal;
  l.mass_kg = lon.number("mass_kg", 100.0, 50000.0, "kg");
  l.drag_area_m2 = lon.number("drag_area_m2", 0.0, 20.0, "m^2");
  l.air_density_kgpm3 = lon.number("air_density_kgpm3", 0.5, 1.5, "kg/m^3");
  l.rolling_resistance = lon.number("rolling_resistance", 0.0, 0.1, "");
  l.road_grade = lon.number("road_grade", -0.3, 0.3, "(rise/run)");
  l.powertrain_lag_s = lon.number("powertrain_lag_s", 0.0, 5.0, "s");
  l.creep_torque_nm = lon.number("creep_torque_nm", 0.0, 5000.0, "N-m");
  l.creep_fade_speed_mps = lon.number("creep_fade_speed_mps", 0.1, 10.0, "m/s");
  l.brake_lag_s = lon.number("brake_lag_s", 0.0, 5.0, "s");
  l.brake_nm_per_bar = lon.number("brake_nm_per_bar", 1.0, 1000.0, "N-m/bar");
  lon.reject_unknown();

  Section lat = s.section("lateral");
  auto& y = p.lateral;
  y.yaw_inertia_kgm2 = lat.number("yaw_inertia_kgm2", 10.0, 1.0e6, "kg m^2");
  y.cornering_stiffness_front_npr =
      lat.number("cornering_stiffness_front_npr", 1000.0, 1.0e7, "N/rad");
  y.cornering_stiffness_rear_npr =
      lat.number("cornering_stiffness_rear_npr", 1000.0, 1.0e7, "N/rad");
  y.kinematic_below_mps = lat.number("kinematic_below_mps", 0.5, 20.0, "m/s");
  y.dynamic_above_mps = lat.number("dynamic_above_mps", y.kinematic_below_mps, 30.0, "m/s");
  lat.reject_unknown();

  Section st = s.section("steering");
  auto& a = p.steering;
  a.delay_s = st.number("delay_s", 0.0, 0.5, "s");
  a.lag_s = st.number("lag_s", 0.0, 2.0, "s");
  a.manual_rate_degps_per_nm = st.number("manual_rate_degps_per_nm", 0.0, 500.0, "deg/s/N-m");
  st.reject_unknown();

  Section mod = s.section("modules");
  auto& m = p.modules;
  m.steer_override_torque_nm = mod.number("steer_override_torque_nm", 0.5, 7.9, "N-m");
  m.brake_override_pedal = mod.number("brake_override_pedal", 0.01, 1.0, "(fraction)");
  m.throttle_override_pedal = mod.number("throttle_override_pedal", 0.01, 1.0, "(fraction)");
  m.watchdog_brake_torque_nm = mod.number("watchdog_brake_torque_nm", 0.0, 12282.0, "N-m");
  m.watchdog_fault_on_disengage = mod.boolean("watchdog_fault_on_disengage");
  m.shift_duration_s = mod.number("shift_duration_s", 0.0, 5.0, "s");
  m.shift_max_speed_mps = mod.number("shift_max_speed_mps", 0.0, 5.0, "m/s");
  m.shift_min_brake_torque_nm = mod.number("shift_min_brake_torque_nm", 0.0, 12282.0, "N-m");
  mod.reject_unknown();

  Section no = s.section("noise");
  auto& n = p.noise;
  n.steering_angle_deg = no.number("steering_angle_deg", 0.0, 10.0, "deg");
  n.steering_torque_nm = no.number("steering_torque_nm", 0.0, 2.0, "N-m");
  n.vehicle_speed_mps = no.number("vehicle_speed_mps", 0.0, 1.0, "m/s");
  n.wheel_speed_radps = no.number("wheel_speed_radps", 0.0, 5.0, "rad/s");
  n.brake_torque_nm = no.number("brake_torque_nm", 0.0, 500.0, "N-m");
  n.axle_torque_nm = no.number("axle_torque_nm", 0.0, 500.0, "N-m");
  no.reject_unknown();

  Section id = s.section("identity");
  auto& i = p.identity;
  i.vin = vin(id, "vin");
  i.build_date = build_date(id, "build_date");
  i.mac = mac(id, "mac");
  i.firmware_major = static_cast<std::uint16_t>(id.integer("firmware_major", 0, 65535));
  i.firmware_minor = static_cast<std::uint16_t>(id.integer("firmware_minor", 0, 65535));
  i.firmware_build = static_cast<std::uint16_t>(id.integer("firmware_build", 0, 65535));
  id.reject_unknown();

  s.reject_unknown();
  return p;
}

SimParams load_sim_file(const std::string& path) { return load_sim(load_yaml_file(path), path); }

}  // namespace ulc::params

#include <cmath>
#include <sstream>

#include "ulc/params/load.hpp"

namespace ulc::params {
namespace {

// The saturated range of LIN_ACCEL (spec 4.2.2): a default outside it could never be commanded.
constexpr double kLinAccelMin = 0.3;
constexpr double kLinAccelMax = 3.0;

LinAccelTable read_lin_accel_table(Section& s, const std::string& key) {
  const YAML::Node n = s.node(key);
  const std::string where = s.where(key);
  if (!n.IsSequence() || n.size() < 1 || n.size() > LinAccelTable::kMaxPoints) {
    throw ParamError(where + " must be a list of 1 to " +
                     std::to_string(LinAccelTable::kMaxPoints) + " [speed_mps, accel_mps2] pairs");
  }
  LinAccelTable t;
  t.size = n.size();
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node p = n[i];
    const std::string at = where + "[" + std::to_string(i) + "]";
    double v = 0.0;
    double a = 0.0;
    if (!p.IsSequence() || p.size() != 2 || !YAML::convert<double>::decode(p[0], v) ||
        !YAML::convert<double>::decode(p[1], a) || !std::isfinite(v) || !std::isfinite(a)) {
      throw ParamError(at + " must be a pair [speed_mps, accel_mps2] of finite numbers");
    }
    if (v < 0.0 || v > 45.0) {
      std::ostringstream e;
      e << at << " speed = " << v << " is outside [0, 45] m/s";
      throw ParamError(e.str());
    }
    if (i > 0 && !(v > t.speed_mps[i - 1])) {
      std::ostringstream e;
      e << at << " speed = " << v << " must be greater than the previous " << t.speed_mps[i - 1]
        << " m/s";
      throw ParamError(e.str());
    }
    if (a < kLinAccelMin || a > kLinAccelMax) {
      std::ostringstream e;
      e << at << " accel = " << a << " is outside [" << kLinAccelMin << ", " << kLinAccelMax
        << "] m/s^2";
      throw ParamError(e.str());
    }
    t.speed_mps[i] = v;
    t.accel_mps2[i] = a;
  }
  for (std::size_t i = t.size; i < LinAccelTable::kMaxPoints; ++i) {
    t.speed_mps[i] = 0.0;
    t.accel_mps2[i] = 0.0;
  }
  return t;
}

}  // namespace

ControllerParams load_controller(const YAML::Node& root, const std::string& file) {
  Section c(root, "controller", file);
  ControllerParams p;

  Section timing = c.section("timing");
  p.timing.period_s = timing.number("period_s", 0.001, 0.1, "s");
  p.timing.max_dt_s = timing.number("max_dt_s", p.timing.period_s, 1.0, "s");
  timing.reject_unknown();

  Section to = c.section("timeouts");
  p.timeouts.command_s = to.number("command_s", 0.02, 1.0, "s");
  p.timeouts.config_s = to.number("config_s", 0.2, 10.0, "s");
  p.timeouts.foreign_command_s = to.number("foreign_command_s", 0.02, 1.0, "s");
  p.timeouts.foreign_release_s = to.number("foreign_release_s", 0.02, p.timeouts.foreign_command_s, "s");
  p.timeouts.foreign_ulc_s = to.number("foreign_ulc_s", 0.1, 10.0, "s");
  p.timeouts.module_enable_s = to.number("module_enable_s", 0.12, 1.0, "s");
  p.timeouts.steering_report_s = to.number("steering_report_s", 0.02, 0.1, "s");
  p.timeouts.wheel_speed_s = to.number("wheel_speed_s", 0.01, 0.1, "s");
  p.timeouts.brake_info_s = to.number("brake_info_s", 0.02, 0.1, "s");
  p.timeouts.throttle_info_s = to.number("throttle_info_s", 0.01, 0.1, "s");
  p.timeouts.brake_report_s = to.number("brake_report_s", 0.02, 0.1, "s");
  p.timeouts.throttle_report_s = to.number("throttle_report_s", 0.02, 0.1, "s");
  p.timeouts.gear_report_s = to.number("gear_report_s", 0.02, 0.1, "s");
  p.timeouts.module_timeout_grace_s = to.number("module_timeout_grace_s", 0.1, 2.0, "s");
  to.reject_unknown();

  Section d = c.section("defaults");
  p.defaults.lin_accel = read_lin_accel_table(d, "lin_accel_table");
  p.defaults.lin_decel_mps2 = d.number("lin_decel_mps2", 0.3, 6.0, "m/s^2");
  p.defaults.lat_accel_mps2 = d.number("lat_accel_mps2", 1.0, 12.75, "m/s^2");
  p.defaults.ang_accel_radps2 = d.number("ang_accel_radps2", 0.5, 5.1, "rad/s^2");
  d.reject_unknown();

  Section sr = c.section("speed_reference");
  p.speed_reference.jerk_mps3 = sr.number("jerk_mps3", 0.1, 50.0, "m/s^3");
  p.speed_reference.approach_jerk_mps3 = sr.number("approach_jerk_mps3", 0.1, 50.0, "m/s^3");
  sr.reject_unknown();

  Section tr = c.section("tracking");
  p.tracking.loose_error_mps = tr.number("loose_error_mps", 0.1, 10.0, "m/s");
  p.tracking.tight_hold_s = tr.number("tight_hold_s", 0.0, 10.0, "s");
  p.tracking.saturation_s = tr.number("saturation_s", 0.0, 10.0, "s");
  p.tracking.cut_error_mps = tr.number("cut_error_mps", 0.0, 10.0, "m/s");
  tr.reject_unknown();

  Section sc = c.section("speed_control");
  p.speed_control.kp_per_s = sc.number("kp_per_s", 0.0, 20.0, "1/s");
  p.speed_control.feedforward_lead_s = sc.number("feedforward_lead_s", 0.0, 2.0, "s");
  p.speed_control.powertrain_lag_s = sc.number("powertrain_lag_s", 0.0, 2.0, "s");
  p.speed_control.brake_lag_s = sc.number("brake_lag_s", 0.0, 2.0, "s");
  p.speed_control.torque_response_s = sc.number("torque_response_s", 0.0, 2.0, "s");
  p.speed_control.ki_per_s2 = sc.number("ki_per_s2", 0.0, 20.0, "1/s^2");
  p.speed_control.integral_limit_mps2 = sc.number("integral_limit_mps2", 0.0, 5.0, "m/s^2");
  p.speed_control.air_density_kgpm3 = sc.number("air_density_kgpm3", 0.5, 1.5, "kg/m^3");
  p.speed_control.coast_band_n = sc.number("coast_band_n", 0.0, 5000.0, "N");
  p.speed_control.roll_speed_mps = sc.number("roll_speed_mps", 0.01, 2.0, "m/s");
  p.speed_control.accel_filter_s = sc.number("accel_filter_s", 0.0, 2.0, "s");
  p.speed_control.grade_filter_s = sc.number("grade_filter_s", 0.05, 60.0, "s");
  p.speed_control.grade_min_speed_mps = sc.number("grade_min_speed_mps", 0.01, 20.0, "m/s");
  p.speed_control.max_grade = sc.number("max_grade", 0.0, 0.6, "");
  p.speed_control.wheel_speed_signed = sc.boolean("wheel_speed_signed");
  p.speed_control.light_mass_ratio = sc.number("light_mass_ratio", 0.5, 1.0, "");
  sc.reject_unknown();

  Section ss = c.section("standstill");
  p.standstill.stop_speed_mps = ss.number("stop_speed_mps", 0.01, 1.0, "m/s");
  p.standstill.hold_brake_torque_nm = ss.number("hold_brake_torque_nm", 0.0, 12282.0, "N-m");
  p.standstill.hold_apply_rate_nmps = ss.number("hold_apply_rate_nmps", 100.0, 100000.0, "N-m/s");
  p.standstill.launch_release_s = ss.number("launch_release_s", 0.0, 5.0, "s");
  p.standstill.rollback_speed_mps = ss.number("rollback_speed_mps", 0.01, 1.0, "m/s");
  ss.reject_unknown();

  Section sh = c.section("shift");
  p.shift.brake_settle_s = sh.number("brake_settle_s", 0.0, 5.0, "s");
  p.shift.shift_timeout_s = sh.number("shift_timeout_s", 0.1, 30.0, "s");
  sh.reject_unknown();

  Section st = c.section("steering");
  p.steering.yaw_min_speed_mps = st.number("yaw_min_speed_mps", 0.1, 10.0, "m/s");
  p.steering.yaw_feedback_ki_per_s = st.number("yaw_feedback_ki_per_s", 0.0, 20.0, "1/s");
  p.steering.yaw_feedback_limit_1pm = st.number("yaw_feedback_limit_1pm", 0.0, 0.2, "1/m");
  p.steering.yaw_feedback_min_speed_mps =
      st.number("yaw_feedback_min_speed_mps", 0.1, 45.0, "m/s");
  p.steering.yaw_feedback_model_lag_s = st.number("yaw_feedback_model_lag_s", 0.0, 2.0, "s");
  p.steering.lead_time_s = st.number("lead_time_s", 0.0, 1.0, "s");
  p.steering.lat_accel_feedback_per_s = st.number("lat_accel_feedback_per_s", 0.0, 50.0, "1/s");
  st.reject_unknown();

  Section sv = c.section("supervisor");
  p.supervisor.clear_grace_s = sv.number("clear_grace_s", 0.0, 2.0, "s");
  p.supervisor.release_cycles = static_cast<int>(sv.integer("release_cycles", 1, 100));
  p.supervisor.watchdog_counter = sv.boolean("watchdog_counter");
  sv.reject_unknown();

  c.reject_unknown();
  return p;
}

ControllerParams load_controller_file(const std::string& path) {
  return load_controller(load_yaml_file(path), path);
}

}  // namespace ulc::params

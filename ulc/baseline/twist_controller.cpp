#include "ulc/baseline/twist_controller.hpp"

#include <algorithm>
#include <cmath>

#include "ulc/params/yaml_fields.hpp"

namespace ulc::baseline {
namespace {

constexpr double kRadToDeg = 57.29577951308232;

void require_positive(double v, const char* name) {
  if (!(v > 0.0)) {
    throw params::ParamError(std::string("baseline: ") + name + " = " + std::to_string(v) +
                             " must be > 0");
  }
}

bool drives_forward(dbw::Gear g) { return g == dbw::Gear::kDrive || g == dbw::Gear::kLow; }

}  // namespace

TwistController::TwistController(const params::VehicleParams& vehicle, const TwistParams& params)
    : vehicle_(vehicle), p_(params) {
  require_positive(vehicle_.mass_kg, "vehicle.mass_kg");
  require_positive(vehicle_.wheel_radius_m, "vehicle.wheel_radius_m");
  require_positive(vehicle_.wheelbase_m, "vehicle.wheelbase_m");
  require_positive(vehicle_.steering_ratio, "vehicle.steering_ratio");
  require_positive(p_.period_s, "period_s");
  require_positive(p_.accel_filter_tau_s, "accel_filter_tau_s");
  require_positive(p_.accel_limit_mps2, "accel_limit_mps2");
  require_positive(p_.steering_wheel_angle_max_rad, "steering_wheel_angle_max_rad");
  require_positive(p_.command_timeout_s, "command_timeout_s");
  filter_alpha_ = 1.0 / (p_.accel_filter_tau_s / p_.period_s + 1.0);
  reset();
}

void TwistController::reset() noexcept {
  first_step_ = true;
  v_prev_mps_ = 0.0;
  accel_filtered_mps2_ = 0.0;
  throttle_integral_ = 0.0;
  last_gear_request_ns_ = 0;
  gear_requested_ = false;
  steering_count_ = brake_count_ = throttle_count_ = 0;
  counters_ = core::Counters{};
  out_ = core::Outputs{};
}

double TwistController::steering_wheel_angle_rad(const dbw::UlcCmd& cmd, double v_mps) const noexcept {
  const double L = vehicle_.wheelbase_m;
  double angle = 0.0;
  if (cmd.curv) {
    const bool moving = std::abs(v_mps) > p_.steer_measured_speed_min_mps ||
                        std::abs(cmd.lin_vel_mps) > p_.steer_command_speed_min_mps;
    angle = moving ? vehicle_.steering_ratio * std::atan(L * cmd.yaw_cmd) : 0.0;
  } else if (std::abs(v_mps) > p_.steer_measured_speed_min_mps) {
    angle = vehicle_.steering_ratio * std::atan(L * cmd.yaw_cmd / v_mps);
  } else if (std::abs(cmd.lin_vel_mps) > p_.steer_command_speed_min_mps) {
    angle = vehicle_.steering_ratio * std::atan(L * cmd.yaw_cmd / cmd.lin_vel_mps);
  }
  return std::clamp(angle, -p_.steering_wheel_angle_max_rad, p_.steering_wheel_angle_max_rad);
}

const core::Outputs& TwistController::step(const core::Inputs& in, std::int64_t now_ns) noexcept {
  out_ = core::Outputs{};
  core::Outputs& out = out_;
  core::Diagnostics& d = out.diag;
  ++counters_.steps;

  // Measured speed and the low-passed finite-difference acceleration, every step.
  const double v = 0.5 * (in.wheel_speed.msg.rl_radps + in.wheel_speed.msg.rr_radps) *
                   vehicle_.wheel_radius_m;
  if (first_step_) {
    accel_filtered_mps2_ = 0.0;
    first_step_ = false;
  } else {
    const double raw = (v - v_prev_mps_) / p_.period_s;
    accel_filtered_mps2_ += filter_alpha_ * (raw - accel_filtered_mps2_);
  }
  v_prev_mps_ = v;

  const dbw::UlcCmd& cmd = in.command.msg;
  const dbw::Gear gear = in.gear.msg.state;
  const bool fresh = in.command.age_s <= p_.command_timeout_s;
  const bool pedals = fresh && cmd.pedals;
  const bool steer = fresh && cmd.steer;

  // Direction of travel the gear allows: +1 forward, -1 reverse, 0 none (hold).
  const double dir = drives_forward(gear) ? 1.0 : (gear == dbw::Gear::kReverse ? -1.0 : 0.0);
  const double v_dir = (dir < 0.0 ? -1.0 : 1.0) * v;
  const double cmd_dir = dir * cmd.lin_vel_mps;
  const double a_f_dir = (dir < 0.0 ? -1.0 : 1.0) * accel_filtered_mps2_;

  // Speed loop and stop rule.
  const double mr = vehicle_.mass_kg * vehicle_.wheel_radius_m;
  // cppcheck-suppress duplicateAssignExpression ; one clamp bounds both, as in Dataspeed's node
  double accel_max = p_.accel_limit_mps2;
  double decel_max = p_.accel_limit_mps2;
  const bool config_fresh = in.config.age_s >= 0.0 && in.config.age_s <= p_.config_timeout_s;
  if (p_.limits_from_config && config_fresh) {
    // The receiver's saturation of 0x077 (spec 4.2.2): LIN_ACCEL [0.3, 3], LIN_DECEL [0.3, 6].
    if (in.config.msg.lin_accel_mps2 > 0.0) accel_max = std::clamp(in.config.msg.lin_accel_mps2, 0.3, 3.0);
    if (in.config.msg.lin_decel_mps2 > 0.0) decel_max = std::clamp(in.config.msg.lin_decel_mps2, 0.3, 6.0);
  }
  double a_cmd = std::clamp(p_.speed_kp_per_s * (cmd_dir - v_dir), -decel_max, accel_max);
  if (cmd_dir <= p_.stop_command_mps) {
    a_cmd = std::min(a_cmd, -p_.stop_brake_torque_nm / mr);
  }

  // Throttle PI (integral only while unclipped, reset while braking) and brake torque.
  double throttle = 0.0;
  double brake_nm = 0.0;
  if (!pedals) {
    throttle_integral_ = 0.0;
  } else {
    if (a_cmd >= 0.0) {
      const double e = a_cmd - a_f_dir;
      const double u = p_.throttle_kp_per_mps2 * e + p_.throttle_ki_per_mps * throttle_integral_;
      throttle = std::clamp(u, 0.0, 1.0);
      if (throttle == u) {
        throttle_integral_ += e * p_.period_s;
      } else {
        counters_.limits[static_cast<std::size_t>(core::Limit::kThrottleSaturated)]++;
        d.limits.set(core::Limit::kThrottleSaturated);
      }
    } else {
      throttle_integral_ = 0.0;
    }
    if (a_cmd < -p_.brake_deadband_mps2) {
      brake_nm = -a_cmd * mr;
    }
  }

  const double angle_rad = steering_wheel_angle_rad(cmd, v);

  if (pedals) {
    out.throttle.pcmd = throttle;
    out.throttle.cmd_type = dbw::ThrottleCmdType::kPercent;
    out.throttle.en = true;
    out.throttle.clear = cmd.clear;
    out.throttle.count = throttle_count_++;
    out.send_throttle = true;
    out.brake.pcmd = brake_nm;
    out.brake.cmd_type = dbw::BrakeCmdType::kTorque;
    out.brake.en = true;
    out.brake.clear = cmd.clear;
    out.brake.count = brake_count_++;
    out.send_brake = true;
    ++counters_.throttle_frames;
    ++counters_.brake_frames;
  }
  if (steer) {
    out.steering.scmd = angle_rad * kRadToDeg;
    out.steering.cmd_type = dbw::SteerCmdType::kAngle;
    out.steering.svel_degps = 500.0;
    out.steering.en = true;
    out.steering.clear = cmd.clear;
    out.steering.count = steering_count_++;
    out.send_steering = true;
    ++counters_.steering_frames;
  }

  // Gear: at standstill, ask for the gear the command's direction needs.
  dbw::Gear wanted = dbw::Gear::kNone;
  if (cmd.lin_vel_mps > p_.stop_command_mps) wanted = dbw::Gear::kDrive;
  if (cmd.lin_vel_mps < -p_.stop_command_mps) wanted = dbw::Gear::kReverse;
  const bool in_wanted = wanted == dbw::Gear::kNone ||
                         (wanted == dbw::Gear::kDrive ? drives_forward(gear) : gear == wanted);
  const bool may_shift = pedals && cmd.shift && (gear != dbw::Gear::kPark || cmd.park) &&
                         std::abs(v) < p_.shift_speed_max_mps;
  const bool retry_due = !gear_requested_ ||
                         static_cast<double>(now_ns - last_gear_request_ns_) * 1e-9 >= p_.shift_retry_s;
  if (!in_wanted && may_shift && retry_due) {
    out.gear.gcmd = wanted;
    out.send_gear = true;
    gear_requested_ = true;
    last_gear_request_ns_ = now_ns;
    ++counters_.gear_frames;
    ++counters_.shifts_requested;
  }
  if (in_wanted) {
    gear_requested_ = false;
  }

  // Report and diagnostics: what the baseline has, nothing it does not.
  const core::AxisReason off = !fresh ? core::AxisReason::kCommandTimeout : core::AxisReason::kNotRequested;
  d.time = {p_.period_s, core::TimeStep::kNominal};
  d.supervisor.command_fresh = fresh;
  d.supervisor.steering = {steer, steer ? core::AxisReason::kActive : off};
  d.supervisor.pedals = {pedals, pedals ? core::AxisReason::kActive : off};
  d.intake.lin_vel_mps = cmd.lin_vel_mps;
  d.gear.target_mps = cmd.lin_vel_mps;
  d.gear.pending = out.send_gear ? wanted : dbw::Gear::kNone;
  d.reference.speed_mps = cmd.lin_vel_mps;
  d.reference.accel_mps2 = (dir < 0.0 ? -1.0 : 1.0) * a_cmd;
  d.measurements.speed.speed_mps = v;
  d.measurements.speed.accel_mps2 = accel_filtered_mps2_;
  d.measurements.gear = gear;
  d.speed.speed_error_mps = cmd.lin_vel_mps - v;
  d.speed.integrator_mps2 = throttle_integral_;
  d.speed.braking = brake_nm > 0.0;
  d.speed.throttle_fraction = throttle;
  d.speed.brake_torque_nm = brake_nm;
  d.steering.swa_deg = angle_rad * kRadToDeg;
  d.steering.max_ang_deg = p_.steering_wheel_angle_max_rad * kRadToDeg;
  d.steering.max_rate_degps = 500.0;
  d.counters = counters_;

  dbw::UlcReport& r = out.report;
  r.speed_ref_mps = cmd.lin_vel_mps;
  r.tmout = !fresh;
  r.pedals = pedals;
  r.mode = false;
  r.speed_meas_mps = v;
  r.steer = steer;
  r.curv = cmd.curv;
  r.accel_ref_mps2 = d.reference.accel_mps2;
  r.accel_meas_mps2 = accel_filtered_mps2_;
  r.max_ang_deg = d.steering.max_ang_deg;
  r.max_rate_degps = d.steering.max_rate_degps;
  return out;
}

}  // namespace ulc::baseline

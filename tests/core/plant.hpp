#pragma once
// A small plant for closed-loop tests of the core, written here on purpose (not the project's
// simulator): a point mass on a grade with powertrain and brake lags and idle creep, a
// kinematic bicycle with understeer and a first-order yaw lag, a delayed, rate-limited,
// lagged steering actuator, and just enough DBW module behaviour (EN, gear shifts at
// standstill) to close the loop through core::Inputs / core::Outputs. The "true" parameters
// differ from params/pacifica.yaml's on purpose, as a real car's do.
//
// Longitudinal, with d = +1 in D, -1 in R, 0 in P/N:
//   T_dem = |d| max(q T_max(|v|), T_c(|v|)),  T_axle' = (T_dem - T_axle) / tau_p
//   T_brake' = (T_brake_cmd - T_brake) / tau_b
//   m v' = d T_axle / r - m g sin(theta) - sgn(v) (T_brake / r + Crr m g) - 0.5 rho CdA v |v|
//   stopped (v = 0) while |d T_axle / r - m g sin(theta)| <= T_brake / r + Crr m g, or in P
// Lateral: r_yaw' = (v tan(delta) / (L + K v^2) - r_yaw) / tau_yaw,  delta = swa / ratio.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "ulc/core/io.hpp"
#include "ulc/core/lat_lon_controller.hpp"

namespace ulc::core::test {

struct PlantParams {
  double mass_kg = 2300.0;
  double drag_area_m2 = 0.97;
  double air_density_kgpm3 = 1.225;
  double rolling_resistance = 0.013;
  double grade = 0.0;  ///< rise / run, uphill positive
  double powertrain_lag_s = 0.30;
  double brake_lag_s = 0.12;
  double creep_torque_nm = 400.0;
  double creep_fade_speed_mps = 2.5;
  double wheel_radius_m = 0.365;
  double max_drive_torque_nm = 5000.0;
  double max_drive_power_w = 214000.0;
  double wheelbase_m = 3.089;
  double track_width_m = 1.73;
  double steering_ratio = 16.2;
  double understeer_rad_per_mps2 = 0.00296;
  double yaw_lag_s = 0.08;
  double steer_delay_s = 0.04;
  double steer_lag_s = 0.06;
  double steer_max_rate_degps = 500.0;
  double steer_max_angle_deg = 550.0;
  double shift_duration_s = 0.5;
};

class Plant {
 public:
  static constexpr double kDt = 0.001;
  static constexpr double kG = 9.80665;

  explicit Plant(const PlantParams& p = {}) : p_(p) {}

  // --- State.
  double v = 0.0;        ///< m/s, signed
  double x = 0.0;        ///< m travelled along the heading
  double yaw_rate = 0.0; ///< rad/s
  double swa_deg = 0.0;  ///< steering-wheel angle
  double axle_nm = 0.0;         ///< actual axle torque (lagged)
  double axle_demand_nm = 0.0;  ///< what the powertrain is asked for: AXLTRQ, "driver intended"
  double brake_nm = 0.0;
  dbw::Gear gear = dbw::Gear::kDrive;
  PlantParams& params() { return p_; }
  const PlantParams& params() const { return p_; }

  // --- Actuator commands (what the modules apply).
  double throttle = 0.0;
  double brake_cmd_nm = 0.0;
  bool steer_enabled = false;
  double steer_cmd_deg = 0.0;
  double steer_svel_degps = 500.0;

  void request_gear(dbw::Gear g, double t_s) {
    if (shifting_ || g == gear || g == dbw::Gear::kNone) return;
    if (std::fabs(v) < 0.1 && brake_nm >= 300.0) {
      shifting_ = true;
      shift_target_ = g;
      shift_done_s_ = t_s + p_.shift_duration_s;
    }
  }

  void step(double t_s) {
    if (shifting_ && t_s >= shift_done_s_) {
      gear = shift_target_;
      shifting_ = false;
    }
    const double d = gear == dbw::Gear::kReverse ? -1.0
                     : (gear == dbw::Gear::kDrive || gear == dbw::Gear::kLow) ? 1.0
                                                                               : 0.0;
    const double av = std::fabs(v);
    const double t_max = std::min(p_.max_drive_torque_nm, p_.max_drive_power_w * p_.wheel_radius_m / std::max(av, 1e-3));
    const double creep = p_.creep_torque_nm * std::max(0.0, 1.0 - av / p_.creep_fade_speed_mps);
    const double t_dem = std::fabs(d) * std::max(std::clamp(throttle, 0.0, 1.0) * t_max, creep);
    axle_demand_nm = t_dem;
    axle_nm += (1.0 - std::exp(-kDt / p_.powertrain_lag_s)) * (t_dem - axle_nm);
    brake_nm += (1.0 - std::exp(-kDt / p_.brake_lag_s)) * (std::max(0.0, brake_cmd_nm) - brake_nm);

    const double m = p_.mass_kg;
    const double theta = std::atan(p_.grade);
    const double f_ext = d * axle_nm / p_.wheel_radius_m - m * kG * std::sin(theta);
    const double f_res = brake_nm / p_.wheel_radius_m + p_.rolling_resistance * m * kG * std::cos(theta);
    const double f_drag = 0.5 * p_.air_density_kgpm3 * p_.drag_area_m2 * v * av;
    if (v == 0.0) {
      if (gear != dbw::Gear::kPark && std::fabs(f_ext) > f_res) {
        v = (f_ext - (f_ext > 0 ? 1.0 : -1.0) * f_res) / m * kDt;
      }
    } else {
      const double a = (f_ext - (v > 0 ? 1.0 : -1.0) * f_res - f_drag) / m;
      const double v_new = v + a * kDt;
      v = (v_new > 0.0) != (v > 0.0) ? 0.0 : v_new;
    }
    x += v * kDt;

    // Steering actuator: delay line, rate limit, lag.
    const std::size_t delay = static_cast<std::size_t>(std::lround(p_.steer_delay_s / kDt));
    line_[head_] = steer_enabled ? steer_cmd_deg : swa_deg;
    const double delayed = line_[(head_ + line_.size() - delay) % line_.size()];
    head_ = (head_ + 1) % line_.size();
    if (steer_enabled) {
      const double rate = std::min(steer_svel_degps, p_.steer_max_rate_degps);
      setpoint_ += std::clamp(delayed - setpoint_, -rate * kDt, rate * kDt);
    } else {
      setpoint_ = swa_deg;
    }
    swa_deg += (1.0 - std::exp(-kDt / p_.steer_lag_s)) * (setpoint_ - swa_deg);
    swa_deg = std::clamp(swa_deg, -p_.steer_max_angle_deg, p_.steer_max_angle_deg);

    const double delta = swa_deg / p_.steering_ratio * kPiOver180;
    const double r_ss = v * std::tan(delta) / (p_.wheelbase_m + p_.understeer_rad_per_mps2 * v * v);
    yaw_rate += (1.0 - std::exp(-kDt / p_.yaw_lag_s)) * (r_ss - yaw_rate);
  }

 private:
  static constexpr double kPiOver180 = 3.14159265358979323846 / 180.0;
  PlantParams p_;
  std::array<double, 256> line_{};
  std::size_t head_ = 0;
  double setpoint_ = 0.0;
  bool shifting_ = false;
  dbw::Gear shift_target_ = dbw::Gear::kNone;
  double shift_done_s_ = 0.0;
};

/// Closes the loop: every 20 ms builds Inputs from the plant (fresh reports, quantised like
/// the wire), steps the controller, and applies its frames to the plant's "modules".
class Loop {
 public:
  Loop(LatLonController& c, const PlantParams& p = {}) : plant(p), ctrl_(c) {}

  Plant plant;
  dbw::UlcCmd command;
  dbw::UlcCfg config;
  Outputs out;
  double t_s = 0.0;

  /// Runs for duration_s; f(loop) after every controller step.
  template <class F>
  void run(double duration_s, F&& f) {
    const int cycles = static_cast<int>(std::lround(duration_s / 0.02));
    for (int k = 0; k < cycles; ++k) {
      cycle();
      f(*this);
    }
  }
  void run(double duration_s) {
    run(duration_s, [](Loop&) {});
  }

  Inputs inputs() const {
    Inputs in;
    in.command.msg = command;
    in.command.age_s = 0.004;
    in.command.count = count_;
    in.config.msg = config;
    in.config.age_s = 0.05;
    in.config.count = count_ / 10 + 1;
    const double r = plant.params().wheel_radius_m;
    const double half_track = plant.params().track_width_m / 2.0;
    auto q = [](double value, double lsb) { return std::round(value / lsb) * lsb; };
    in.steering.msg.angle_deg = q(plant.swa_deg, 0.1);
    in.steering.msg.speed_kph = q(std::fabs(plant.v) * 3.6, 0.01);
    in.steering.msg.en = plant.steer_enabled;
    in.steering.age_s = 0.006;
    in.wheel_speed.msg.rl_radps = q((plant.v - plant.yaw_rate * half_track) / r, 0.01);
    in.wheel_speed.msg.rr_radps = q((plant.v + plant.yaw_rate * half_track) / r, 0.01);
    in.wheel_speed.msg.fl_radps = in.wheel_speed.msg.rl_radps;
    in.wheel_speed.msg.fr_radps = in.wheel_speed.msg.rr_radps;
    in.wheel_speed.age_s = 0.002;
    in.brake_info.msg.brktrqa_nm = q(plant.brake_nm, 3.0);
    in.brake_info.msg.statnry = plant.v == 0.0;
    in.brake_info.age_s = 0.008;
    in.throttle_info.msg.axltrq_nm = q(plant.axle_demand_nm, 1.5625);  // spec: driver intended
    in.throttle_info.age_s = 0.004;
    in.brake.age_s = 0.01;
    in.throttle.age_s = 0.012;
    in.gear.msg.state = plant.gear;
    in.gear.age_s = 0.014;
    for (auto* s : {&in.steering.count, &in.wheel_speed.count, &in.brake_info.count,
                    &in.throttle_info.count, &in.brake.count, &in.throttle.count, &in.gear.count}) {
      *s = count_;
    }
    return in;
  }

  void cycle() {
    ++count_;
    out = ctrl_.step(inputs(), now_ns_);
    if (out.send_steering) {
      plant.steer_enabled = out.steering.en;
      plant.steer_cmd_deg = out.steering.scmd;
      plant.steer_svel_degps = out.steering.svel_degps;
    }
    if (out.send_brake) plant.brake_cmd_nm = out.brake.en ? out.brake.pcmd : 0.0;
    if (out.send_throttle) plant.throttle = out.throttle.en ? out.throttle.pcmd : 0.0;
    if (out.send_gear) plant.request_gear(out.gear.gcmd, t_s);
    for (int i = 0; i < 20; ++i) {
      plant.step(t_s);
      t_s += Plant::kDt;
    }
    now_ns_ += 20'000'000;
  }

 private:
  LatLonController& ctrl_;
  std::uint32_t count_ = 0;
  std::int64_t now_ns_ = 1'000'000'000;
};

}  // namespace ulc::core::test

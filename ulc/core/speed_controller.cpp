#include "ulc/core/speed_controller.hpp"

#include <algorithm>
#include <cmath>

#include "ulc/core/bicycle_model.hpp"
#include "ulc/core/limits.hpp"

namespace ulc::core {

SpeedController::SpeedController(const params::VehicleParams& v,
                                 const params::ControllerParams& p) noexcept
    : model_(v, p.speed_control),
      wheel_radius_m_(v.wheel_radius_m),
      max_drive_torque_nm_(v.max_drive_torque_nm),
      max_drive_power_w_(v.max_drive_power_w),
      max_brake_torque_nm_(v.max_brake_torque_nm),
      creep_torque_nm_(v.creep_torque_nm),
      creep_fade_speed_mps_(v.creep_fade_speed_mps),
      jerk_mps3_(p.speed_reference.jerk_mps3),
      sc_(p.speed_control),
      ss_(p.standstill) {}

SpeedControlOutput SpeedController::update(const SpeedControlInput& in, double dt) noexcept {
  SpeedControlOutput out;
  if (!in.active) {
    s_ = State{};
    return out;
  }

  const bool stopped = std::fabs(in.speed_mps) < ss_.stop_speed_mps;
  const bool stop_wanted = in.target_mps == 0.0 && in.speed_ref_mps == 0.0;

  // --- State transitions.
  if (in.engaged || s_.state == LonState::kInactive) {
    s_ = State{};
    s_.brake_nm = std::max(0.0, in.brake_actual_nm);  // take over from the driver's foot
    if (stopped && in.target_mps == 0.0) {
      s_.state = LonState::kHolding;  // at standstill the hold goes on at once: no jerk to feel
      s_.brake_nm = std::max(s_.brake_nm, ss_.hold_brake_torque_nm);
    } else if (stopped) {
      s_.state = LonState::kLaunching;
      s_.launch_hold_nm = s_.brake_nm;
      s_.launch_brake_nm = s_.brake_nm;
    } else {
      s_.state = LonState::kDriving;
    }
  } else if (s_.state == LonState::kDriving && stop_wanted && stopped) {
    s_.state = LonState::kHolding;
    s_.hold_s = 0.0;
  } else if (s_.state == LonState::kHolding && in.target_mps != 0.0) {
    s_.state = LonState::kLaunching;
    s_.launch_hold_nm = s_.brake_nm;
    s_.launch_brake_nm = s_.brake_nm;
  } else if (s_.state == LonState::kLaunching && stop_wanted) {
    s_.state = LonState::kHolding;
    s_.hold_s = 0.0;
  } else if (s_.state == LonState::kLaunching && s_.launch_hold_nm <= 0.0) {
    s_.state = LonState::kDriving;
  }
  out.state = s_.state;

  const double v = in.speed_mps;
  const double t_max = std::min(max_drive_torque_nm_,
                                max_drive_power_w_ * wheel_radius_m_ / std::max(std::fabs(v), 1e-3));
  out.drive_torque_max_nm = t_max;

  // Feedforward lead from the slope of a_ref (0 on the first step after a state change).
  double lead = 0.0;
  if (s_.have_accel_ref && dt > 0.0) {
    const double slope = clamp_abs((in.accel_ref_mps2 - s_.accel_ref_mps2) / dt, jerk_mps3_).value;
    lead = sc_.feedforward_lead_s * slope;
  }
  if (dt > 0.0 || !s_.have_accel_ref) {
    s_.accel_ref_mps2 = in.accel_ref_mps2;
    s_.have_accel_ref = true;
  }

  // --- Holding: brake only.
  if (s_.state == LonState::kHolding) {
    const Limited b = step_toward(s_.brake_nm, ss_.hold_brake_torque_nm, ss_.hold_apply_rate_nmps * dt);
    s_.brake_nm = b.value;
    s_.braking = true;
    s_.hold_s = b.acted ? 0.0 : s_.hold_s + dt;
    out.brake_torque_nm = s_.brake_nm;
    out.braking = true;
    out.integrator_mps2 = s_.integrator_mps2;
    out.speed_error_mps = in.speed_ref_mps - v;
    out.hold_s = s_.hold_s;
    return out;
  }

  // --- Feedforward + PI through the inverse model.
  const double e = in.speed_ref_mps - v;
  const double feedback = sc_.kp_per_s * e + s_.integrator_mps2;
  const double a_cmd = in.accel_ref_mps2 + lead + feedback;
  const double force = model_.mass_kg * (a_cmd + in.grade_accel_mps2) + model_.force_n(in.speed_ref_mps);
  const double force_d = in.direction * force;
  out.speed_error_mps = e;
  out.feedback_mps2 = feedback;
  out.wheel_force_n = force;

  // Creep, then the coast band with hysteresis on what is left for the pedals.
  const double creep_nm =
      in.drive_allowed
          ? creep_torque_nm_ * std::max(0.0, 1.0 - std::fabs(v) / creep_fade_speed_mps_)
          : 0.0;
  const double x = force_d - creep_nm / wheel_radius_m_;
  if (s_.braking && x > sc_.coast_band_n) s_.braking = false;
  if (!s_.braking && x < -sc_.coast_band_n) s_.braking = true;
  out.braking = s_.braking;
  out.coasting = s_.braking ? x >= 0.0 : x <= 0.0;

  double brake_nm = 0.0;
  double drive_nm = creep_nm;  // what the powertrain gives, throttle or not
  if (!s_.braking) {
    const double want = in.drive_allowed ? std::max(0.0, force_d * wheel_radius_m_) : 0.0;
    out.drive_torque_nm = want;
    out.throttle_saturated = want > t_max;
    const double throttle_nm = std::min(want, t_max);
    out.throttle_fraction = t_max > 0.0 ? throttle_nm / t_max : 0.0;
    drive_nm = std::max(drive_nm, throttle_nm);
  } else {
    const double want = std::max(0.0, -x * wheel_radius_m_);
    out.brake_saturated = want > max_brake_torque_nm_;
    brake_nm = std::min(want, max_brake_torque_nm_);
  }

  // Launch: the hold lets go as the drive torque builds.
  if (s_.state == LonState::kLaunching) {
    const bool rolling_back = in.direction * v < -ss_.rollback_speed_mps;
    if (rolling_back) {
      s_.launch_hold_nm = std::min(ss_.hold_brake_torque_nm,
                                   s_.launch_hold_nm + ss_.hold_apply_rate_nmps * dt);
    } else {
      const double release_rate = ss_.launch_release_s > 0.0
                                      ? ss_.hold_brake_torque_nm / ss_.launch_release_s
                                      : ss_.hold_brake_torque_nm / std::max(dt, 1e-3);
      s_.launch_hold_nm = std::max(0.0, s_.launch_hold_nm - release_rate * dt);
    }
    double hold_brake = std::max(0.0, s_.launch_hold_nm - drive_nm);
    if (!rolling_back) hold_brake = std::min(hold_brake, s_.launch_brake_nm);
    s_.launch_brake_nm = hold_brake;
    brake_nm = std::min(max_brake_torque_nm_, std::max(brake_nm, hold_brake));
  }

  out.brake_torque_nm = brake_nm;
  s_.brake_nm = brake_nm;

  // --- Integrator: hand-over to the grade estimate, then anti-windup.
  const double shift = in.grade_change_mps2;
  if (shift * s_.integrator_mps2 > 0.0) {
    const double give = std::min(std::fabs(s_.integrator_mps2), std::fabs(shift));
    s_.integrator_mps2 -= sign_of(s_.integrator_mps2) * give;
  }
  const bool windup = (out.throttle_saturated && in.direction * e > 0.0) ||
                      (out.brake_saturated && in.direction * e < 0.0);
  out.saturated_against_error = windup;
  if (windup) {
    out.anti_windup = true;
  } else if (dt > 0.0) {
    const Limited i = clamp_abs(s_.integrator_mps2 + sc_.ki_per_s2 * e * dt, sc_.integral_limit_mps2);
    s_.integrator_mps2 = i.value;
    out.anti_windup = i.acted;
  }
  out.integrator_mps2 = s_.integrator_mps2;
  return out;
}

}  // namespace ulc::core

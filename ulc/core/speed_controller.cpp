#include "ulc/core/speed_controller.hpp"

#include <algorithm>
#include <cmath>

#include "ulc/core/bicycle_model.hpp"
#include "ulc/core/limits.hpp"

namespace ulc::core {
namespace {
constexpr double kStandstillRefMps = 0.05;  // |v_ref| below this: direction from the gear
constexpr double kHoldMargin = 1.3;         // the known-slope hold: margin on creep + slope
constexpr double kHoldExtraNm = 100.0;      // ... plus this
constexpr double kCatchUpDeadbandMps = 0.05;  // speed error the catch-up margin ignores
constexpr double kLaunchBrakeShare = 0.5;     // k_b: share of BRKTRQA the launch drive pushes against
}  // namespace

SpeedController::SpeedController(const params::VehicleParams& v,
                                 const params::ControllerParams& p) noexcept
    : model_(v, p.speed_control),
      wheel_radius_m_(v.wheel_radius_m),
      max_drive_torque_nm_(v.max_drive_torque_nm),
      max_drive_power_w_(v.max_drive_power_w),
      max_brake_torque_nm_(v.max_brake_torque_nm),
      creep_torque_nm_(v.creep_torque_nm),
      creep_fade_speed_mps_(v.creep_fade_speed_mps),
      tracking_cut_error_mps_(p.tracking.cut_error_mps),
      jerk_mps3_(std::max(p.speed_reference.jerk_mps3, p.speed_reference.approach_jerk_mps3)),
      sc_(p.speed_control),
      ss_(p.standstill),
      powertrain_lag_(p.speed_control.powertrain_lag_s),
      brake_lag_(p.speed_control.brake_lag_s),
      torque_response_(p.speed_control.torque_response_s) {}

double SpeedController::LagInverse::command(double want, double lo, double hi) const noexcept {
  return clamp_to(estimate + gain * (want - estimate), lo, hi).value;
}

void SpeedController::LagInverse::advance(double applied) noexcept { estimate += alpha * (applied - estimate); }

double SpeedController::decay_excess_nm(double drive_want_nm, double creep_nm, double throttle_nm,
                                        double response, bool slowing) const noexcept {
  // Only while the reference slows the car (noise-free) and the throttle is fully released:
  // wheel-speed noise in the feedback must not put the brake on against a steady push.
  if (!slowing || throttle_nm > 0.0) return 0.0;
  const double x = s_.drive.estimate;
  const double reached = x + s_.drive.alpha * (std::max(creep_nm, throttle_nm) - x);
  const double wanted = x + response * (drive_want_nm - x);
  const double excess = reached - wanted;
  return excess > sc_.coast_band_n * wheel_radius_m_ ? excess : 0.0;
}

double SpeedController::wheel_force_n(double accel_mps2, const SpeedControlInput& in) const noexcept {
  const double v_ref = in.speed_ref_mps;
  return model_.mass_kg / in.accel_gain * (accel_mps2 + in.grade_accel_mps2) + model_.force_n(v_ref) +
         in.extra_drag_kgpm * v_ref * std::fabs(v_ref);
}

SpeedControlOutput SpeedController::update(const SpeedControlInput& in, double dt) noexcept {
  SpeedControlOutput out;
  if (!in.active) {
    s_ = State{};
    return out;
  }

  const bool stopped = std::fabs(in.speed_mps) < ss_.stop_speed_mps;
  const bool stop_wanted = in.target_mps == 0.0 && in.speed_ref_mps == 0.0;
  const double v = in.speed_mps;
  const double creep_nm =
      in.drive_allowed
          ? creep_torque_nm_ * std::max(0.0, 1.0 - std::fabs(v) / creep_fade_speed_mps_)
          : 0.0;

  // --- State transitions.
  if (in.engaged || s_.state == LonState::kInactive) {
    s_ = State{};
    s_.brake_nm = std::max(0.0, in.brake_actual_nm);  // take over from the driver's foot
    s_.drive.estimate = std::max(creep_nm, in.direction * in.axle_torque_nm);
    s_.brake.estimate = s_.brake_nm;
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
  } else if (stop_wanted && ((s_.state == LonState::kDriving && stopped) ||
                              s_.state == LonState::kLaunching)) {
    s_.state = LonState::kHolding;  // a stop reached, or a launch called off
    s_.hold_s = 0.0;
    s_.hold_full = false;
  } else if (s_.state == LonState::kHolding && in.target_mps != 0.0) {
    s_.state = LonState::kLaunching;
    s_.launch_hold_nm = s_.brake_nm;
    s_.launch_brake_nm = s_.brake_nm;
  } else if (s_.state == LonState::kLaunching && s_.launch_hold_nm <= 0.0) {
    s_.state = LonState::kDriving;
  }
  out.state = s_.state;

  const double t_max = std::min(max_drive_torque_nm_,
                                max_drive_power_w_ * wheel_radius_m_ / std::max(std::fabs(v), 1e-3));
  out.drive_torque_max_nm = t_max;

  // The actuators' lag models over this step, and the gain that makes them respond within
  // torque_response_s instead.
  s_.drive.alpha = powertrain_lag_(dt);
  s_.brake.alpha = brake_lag_(dt);
  const double response = torque_response_(dt);
  s_.drive.gain = s_.drive.alpha > 0.0 ? std::max(1.0, response / s_.drive.alpha) : 1.0;
  s_.brake.gain = s_.brake.alpha > 0.0 ? std::max(1.0, response / s_.brake.alpha) : 1.0;

  // Feedforward lead from the slope of a_ref (0 on the first step after a state change).
  double lead_slope = 0.0;
  if (s_.have_accel_ref && dt > 0.0) {
    lead_slope = clamp_abs((in.accel_ref_mps2 - s_.accel_ref_mps2) / dt, jerk_mps3_).value;
  }
  if (dt > 0.0 || !s_.have_accel_ref) {
    s_.accel_ref_mps2 = in.accel_ref_mps2;
    s_.have_accel_ref = true;
  }

  // --- Holding: brake only; with the slope known, only what creep and the slope need.
  if (s_.state == LonState::kHolding) {
    double hold_nm = ss_.hold_brake_torque_nm;
    const bool moving_while_held = std::fabs(v) > ss_.rollback_speed_mps;
    if (in.grade_known && !moving_while_held && !s_.hold_full) {
      const double slope_nm = std::fabs(in.grade_accel_mps2) * model_.mass_kg * wheel_radius_m_;
      hold_nm = std::min(hold_nm, kHoldMargin * (creep_torque_nm_ + slope_nm) + kHoldExtraNm);
    } else if (moving_while_held) {
      s_.hold_full = true;  // the estimate did not hold the car: the full hold until it launches
    }
    const Limited b = step_toward(s_.brake_nm, hold_nm, ss_.hold_apply_rate_nmps * dt);
    s_.brake_nm = b.value;
    s_.braking = true;
    s_.hold_s = b.acted ? 0.0 : s_.hold_s + dt;
    s_.drive.advance(creep_nm);
    s_.brake.advance(s_.brake_nm);
    out.brake_torque_nm = s_.brake_nm;
    out.braking = true;
    out.integrator_mps2 = s_.integrator_mps2;
    out.speed_error_mps = in.speed_ref_mps - v;
    out.hold_s = s_.hold_s;
    return out;
  }

  // --- The acceleration the car should show: feedforward + PI, within LIN_ACCEL / LIN_DECEL.
  // The car's own acceleration must respect the limits, not only SPEED_REF's slope: the sum is
  // cut to the limit for the direction it pushes (|v| grows along sign(v_ref), or along the
  // gear's direction d from a standstill reference). The grade estimate is outside the cut:
  // it is a force that does not accelerate the car.
  const double e = in.speed_ref_mps - v;
  const double feedback = sc_.kp_per_s * e + s_.integrator_mps2;
  // The direction of travel: the reference's, or the gear's while the reference stands within
  // the wheel speeds' noise of 0 (a reference anchored at -1 LSB must not take LIN_DECEL as
  // the bound of a forward launch).
  const double moving =
      std::fabs(in.speed_ref_mps) > kStandstillRefMps ? sign_of(in.speed_ref_mps) : in.direction;
  const double a_want = in.accel_ref_mps2 + sc_.feedforward_lead_s * lead_slope + feedback;
  AccelLimitInput li;
  li.accel_want_mps2 = a_want;
  li.direction = moving;
  li.accel_meas_mps2 = in.accel_meas_mps2;
  li.meas_valid = in.accel_meas_valid;
  li.lin_accel_mps2 = in.lin_accel_mps2;
  li.lin_decel_mps2 = in.lin_decel_mps2;
  li.light_scale = sc_.light_mass_ratio;
  const double ahead_by = moving * e;  // how far the reference is ahead of the car
  li.catch_up_mps2 =
      sc_.kp_per_s * (ahead_by - sign_of(ahead_by) * std::min(std::fabs(ahead_by), kCatchUpDeadbandMps));
  const AccelLimitOutput lo = s_.limiter.update(li, dt);
  const Limited a_lim{lo.accel_mps2, lo.acted};
  out.accel_clamped = a_lim.acted;
  out.accel_trim_up_mps2 = lo.trim_up_mps2;
  out.accel_trim_down_mps2 = lo.trim_down_mps2;
  out.accel_cut_share = lo.scale_up;
  const double force = wheel_force_n(a_lim.value, in);
  const double force_d = in.direction * force;
  out.speed_error_mps = e;
  out.feedback_mps2 = feedback;
  out.wheel_force_n = force;

  // Creep, then the coast band with hysteresis on what is left for the pedals.
  const double x = force_d - creep_nm / wheel_radius_m_;
  if (s_.braking && x > sc_.coast_band_n) s_.braking = false;
  if (!s_.braking && x < -sc_.coast_band_n) s_.braking = true;
  out.braking = s_.braking;
  out.coasting = s_.braking ? x >= 0.0 : x <= 0.0;

  // The torques the car should have, then the commands that get there within
  // torque_response_s through the actuators' lags (LagInverse).
  double drive_want_nm = creep_nm;  // what the powertrain should give, throttle or not
  double brake_want_nm = 0.0;
  if (!s_.braking) {
    double want = in.drive_allowed ? std::max(0.0, force_d * wheel_radius_m_) : 0.0;
    // Launch against the brake: while the car still stands and the brake lets go, the drive
    // pushes against a share of the measured brake, so it has built when the brake is gone.
    if (in.drive_allowed && stopped && !stop_wanted) want += kLaunchBrakeShare * std::max(0.0, in.brake_actual_nm);
    out.drive_torque_nm = want;
    out.throttle_saturated = want > t_max;
    drive_want_nm = std::max(creep_nm, std::min(want, t_max));
  } else {
    const double want = std::max(0.0, -x * wheel_radius_m_);
    out.brake_saturated = want > max_brake_torque_nm_;
    brake_want_nm = std::min(want, max_brake_torque_nm_);
  }
  const double throttle_nm = in.drive_allowed && !s_.braking ? s_.drive.command(drive_want_nm, 0.0, t_max) : 0.0;
  out.throttle_fraction = t_max > 0.0 ? throttle_nm / t_max : 0.0;
  double brake_nm = s_.braking ? s_.brake.command(brake_want_nm, 0.0, max_brake_torque_nm_)
                               : s_.brake.command(decay_excess_nm(drive_want_nm, creep_nm, throttle_nm, response,
                                                                  moving * in.accel_ref_mps2 < 0.0),
                                                  0.0, max_brake_torque_nm_);

  // Launch: the hold lets go as the (modelled) drive torque builds.
  if (s_.state == LonState::kLaunching) {
    const bool rolling_back = in.direction * v < -ss_.rollback_speed_mps;
    if (rolling_back) {
      s_.launch_hold_nm = std::min(ss_.hold_brake_torque_nm,
                                   s_.launch_hold_nm + ss_.hold_apply_rate_nmps * dt);
    } else if (in.grade_known) {
      // The slope is known: hold what it needs, with a 20 % margin, and no more.
      const double slope_nm =
          std::max(0.0, in.direction * in.grade_accel_mps2) * model_.mass_kg * wheel_radius_m_;
      s_.launch_hold_nm = std::min(s_.launch_hold_nm, 1.2 * slope_nm);
    } else {
      const double release_rate = ss_.launch_release_s > 0.0
                                      ? ss_.hold_brake_torque_nm / ss_.launch_release_s
                                      : ss_.hold_brake_torque_nm / std::max(dt, 1e-3);
      s_.launch_hold_nm = std::max(0.0, s_.launch_hold_nm - release_rate * dt);
    }
    double hold_brake = std::max(0.0, s_.launch_hold_nm - s_.drive.estimate);
    if (!rolling_back) hold_brake = std::min(hold_brake, s_.launch_brake_nm);
    s_.launch_brake_nm = hold_brake;
    brake_nm = std::min(max_brake_torque_nm_, std::max(brake_nm, hold_brake));
  }

  out.brake_torque_nm = brake_nm;
  s_.brake_nm = brake_nm;
  s_.drive.advance(std::max(creep_nm, throttle_nm));
  s_.brake.advance(brake_nm);

  // --- Integrator: hand-over to the grade estimate, then anti-windup.
  const double shift = in.grade_change_mps2;
  if (shift * s_.integrator_mps2 > 0.0) {
    const double give = std::min(std::fabs(s_.integrator_mps2), std::fabs(shift));
    s_.integrator_mps2 -= sign_of(s_.integrator_mps2) * give;
  }
  const bool pedal_against_error = (out.throttle_saturated && in.direction * e > 0.0) ||
                                   (out.brake_saturated && in.direction * e < 0.0);
  // At LIN_ACCEL / LIN_DECEL the error must not wind up I either.
  const bool accel_against_error = a_lim.acted && (a_lim.value - a_want) * e < 0.0;
  // The car cannot make up an error the cut holds it back from, once that error exceeds what
  // tracking at the limit leaves anyway (the reference's own step ahead of the car).
  out.saturated_against_error =
      pedal_against_error || (accel_against_error && std::fabs(e) > tracking_cut_error_mps_);
  if (pedal_against_error || accel_against_error) {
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

#include "ulc/core/steering_controller.hpp"

#include <algorithm>
#include <cmath>

#include "ulc/core/limits.hpp"

namespace ulc::core {
namespace {

constexpr double kMinSpeedSquared = 1e-6;  // (m/s)^2, keeps LAT_ACCEL / v^2 finite
// BicycleModel::curvature_lower_bound is a bound within this relative rounding margin.
constexpr double kStopBoundMargin = 1.0 - 1e-9;

}  // namespace

SteeringController::SteeringController(const params::VehicleParams& v,
                                       const params::SteeringParams& p) noexcept
    : model_(v),
      max_swa_deg_(v.max_steering_wheel_angle_deg),
      max_swa_rad_(v.max_steering_wheel_angle_deg / kDegPerRad),
      max_rate_degps_(std::min(v.max_steering_wheel_rate_degps, kSteeringRateCap_degps)),
      p_(p) {}

SteeringBounds SteeringController::bounds(double speed_mps, double direction,
                                          double lat_accel_mps2,
                                          double ang_accel_radps2) const noexcept {
  SteeringBounds b;
  const double v = speed_mps;
  b.speed_eff_mps = std::fabs(v) >= p_.yaw_min_speed_mps
                        ? v
                        : (direction < 0.0 ? -p_.yaw_min_speed_mps : p_.yaw_min_speed_mps);
  const double kappa_lat = lat_accel_mps2 / std::max(v * v, kMinSpeedSquared);
  // The physical stop's curvature (Newton's method, 8 atan) only where it can be the tighter
  // bound: kappa_lat at or below its lower bound (less the bound's rounding margin) is
  // kappa_max whatever the stop's exact value (the common case at speed).
  if (kappa_lat <= kStopBoundMargin * model_.curvature_lower_bound_rad(max_swa_rad_, v)) {
    b.curvature_max_is_stop = false;
    b.curvature_max_1pm = kappa_lat;
  } else {
    const double kappa_stop = model_.curvature(max_swa_deg_, v);
    b.curvature_max_is_stop = kappa_stop < kappa_lat;
    b.curvature_max_1pm = b.curvature_max_is_stop ? kappa_stop : kappa_lat;
  }
  b.max_ang_deg = std::min(max_swa_deg_, model_.swa_deg(b.curvature_max_1pm, v));
  const double rate = model_.swa_per_curvature_straight(v) * ang_accel_radps2 / std::fabs(b.speed_eff_mps);
  b.max_rate_degps = std::min(rate, max_rate_degps_);
  return b;
}

void SteeringController::engage(double swa_meas_deg, double speed_mps) noexcept {
  swa_deg_ = clamp_abs(swa_meas_deg, max_swa_deg_).value;
  kappa_ramp_1pm_ = model_.curvature(swa_deg_, speed_mps);
  kappa_fb_1pm_ = 0.0;
  kappa_expected_1pm_ = kappa_ramp_1pm_;
  kappa_trim_1pm_ = 0.0;
}

SteeringOutput SteeringController::update(const SteeringInput& in, double dt) noexcept {
  SteeringOutput out;
  const SteeringBounds b = bounds(in.speed_mps, in.direction, in.lat_accel_mps2, in.ang_accel_radps2);
  const double v = in.speed_mps;
  out.curvature_max_1pm = b.curvature_max_1pm;
  out.max_ang_deg = b.max_ang_deg;
  out.max_rate_degps = b.max_rate_degps;

  // Request, LAT_ACCEL (or the physical stop), ANG_ACCEL.
  out.curvature_requested_1pm = in.curvature_mode ? in.yaw_cmd : in.yaw_cmd / b.speed_eff_mps;
  const Limited lim = clamp_abs(out.curvature_requested_1pm, b.curvature_max_1pm);
  out.curvature_limited_1pm = lim.value;
  (b.curvature_max_is_stop ? out.angle_capped : out.lat_limited) |= lim.acted;

  const double prev_ramp = kappa_ramp_1pm_;
  const double max_step = in.ang_accel_radps2 / std::fabs(b.speed_eff_mps) * std::max(dt, 0.0);
  const Limited ramp = step_toward(kappa_ramp_1pm_, lim.value, max_step);
  out.ang_limited = ramp.acted;
  const Limited ramp_in = clamp_abs(ramp.value, b.curvature_max_1pm);  // bound tightened with v
  (b.curvature_max_is_stop ? out.angle_capped : out.lat_limited) |= ramp_in.acted;
  kappa_ramp_1pm_ = ramp_in.value;
  out.curvature_ramped_1pm = kappa_ramp_1pm_;

  // Yaw-rate feedback against the lagged expectation of the reference.
  if (dt > 0.0) {
    kappa_expected_1pm_ +=
        dt / (p_.yaw_feedback_model_lag_s + dt) * (kappa_ramp_1pm_ - kappa_expected_1pm_);
  }
  if (p_.yaw_feedback_ki_per_s > 0.0 && in.yaw_rate_valid && dt > 0.0 &&
      std::fabs(v) >= p_.yaw_feedback_min_speed_mps) {
    const double err = kappa_expected_1pm_ - in.yaw_rate_meas_radps / v;
    const Limited fb = clamp_abs(kappa_fb_1pm_ + p_.yaw_feedback_ki_per_s * err * dt,
                                 p_.yaw_feedback_limit_1pm);
    kappa_fb_1pm_ = fb.value;
    out.feedback_clamped = fb.acted;
  }
  out.curvature_feedback_1pm = kappa_fb_1pm_;

  // LAT_ACCEL on the measured motion: the bound's trim.
  if (p_.lat_accel_feedback_per_s > 0.0 && in.yaw_rate_valid && dt > 0.0 &&
      std::fabs(v) >= p_.yaw_feedback_min_speed_mps) {
    const double excess = std::fabs(in.yaw_rate_meas_radps * v) - in.lat_accel_mps2;
    kappa_trim_1pm_ = std::clamp(kappa_trim_1pm_ + p_.lat_accel_feedback_per_s * dt * excess / (v * v),
                                 0.0, b.curvature_max_1pm);
  }
  out.curvature_trim_1pm = kappa_trim_1pm_;

  // Lead, then the bound again (less the trim).
  const double lead = dt > 0.0 ? p_.lead_time_s * (kappa_ramp_1pm_ - prev_ramp) / dt : 0.0;
  const Limited cmd =
      clamp_abs(kappa_ramp_1pm_ + kappa_fb_1pm_ + lead, b.curvature_max_1pm - kappa_trim_1pm_);
  (b.curvature_max_is_stop ? out.angle_capped : out.lat_limited) |= cmd.acted;
  out.curvature_cmd_1pm = cmd.value;

  // Steering-wheel angle, the physical stop, SVEL, and MAX_ANG once more (priority over SVEL).
  const Limited swa = clamp_abs(model_.swa_deg(cmd.value, v), max_swa_deg_);
  out.angle_capped |= swa.acted;
  const Limited rated = step_toward(swa_deg_, swa.value, b.max_rate_degps * std::max(dt, 0.0));
  out.rate_capped = rated.acted;
  const Limited bounded = clamp_abs(rated.value, b.max_ang_deg);
  (b.curvature_max_is_stop ? out.angle_capped : out.lat_limited) |= bounded.acted;
  swa_deg_ = bounded.value;
  out.swa_deg = swa_deg_;
  return out;
}

}  // namespace ulc::core

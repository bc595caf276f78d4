#pragma once
// Steering: YAW_CMD to a steering-wheel angle command within LAT_ACCEL and ANG_ACCEL.
//
// With v the measured speed, d the gear's direction (R: -1, else +1) and
// v_eff = v if |v| >= v_min, else d * v_min (v_min = yaw_min_speed_mps: the yaw rate of a car
// that barely moves says little about the curvature it wants, so it is read at v_min):
//
//   kappa_req  = YAW_CMD / v_eff                  (yaw-rate mode, CURV = 0)
//              = YAW_CMD                          (curvature mode, CURV = 1)
//   kappa_max  = min(LAT_ACCEL / v^2, kappa_stop(v))      kappa_stop: curvature at the
//                                                         physical steering-wheel stop
//   kappa_lim  = clamp(kappa_req, -kappa_max, kappa_max)  (LAT_ACCEL)
//   kappa_ramp = kappa_ramp + clamp(kappa_lim - kappa_ramp, +-ANG_ACCEL / |v_eff| * dt)
//                                                         (ANG_ACCEL: |d(v kappa)/dt| at
//                                                          constant speed)
//   kappa_exp += dt / (tau + dt) (kappa_ramp - kappa_exp)   the curvature the car should show
//                now, given the steering and yaw lag tau (yaw_feedback_model_lag_s)
//   kappa_fb  += ki dt (kappa_exp - r_meas / v)    for |v| >= yaw_feedback_min_speed_mps,
//                clamped to +-yaw_feedback_limit_1pm (0 gain: off); comparing with the lagged
//                kappa_exp, not kappa_ramp, integrates model error (understeer, offsets) and
//                not the lag of every transient
//   trim      += k_lat dt (|r_meas v| - LAT_ACCEL) / v^2, clamped to [0, kappa_max]
//                for |v| >= yaw_feedback_min_speed_mps with a valid yaw rate (k_lat =
//                lat_accel_feedback_per_s, 0: off): LAT_ACCEL held against the measured
//                yaw rate times speed, whatever the tyres; it only grows while the car is
//                over the limit and gives way as soon as it is under
//   kappa_cmd  = clamp(kappa_ramp + kappa_fb + t_lead d(kappa_ramp)/dt, +-(kappa_max - trim))
//   swa        = ratio (atan(L kappa_cmd) + K v^2 kappa_cmd)      (BicycleModel)
//   MAX_ANG    = ratio (atan(L kappa_max) + K v^2 kappa_max), at most the physical stop
//   MAX_RATE   = min(ratio (L + K v^2) ANG_ACCEL / |v_eff|, max wheel rate, 496 deg/s)
//   swa_out    = swa_prev + clamp(swa - swa_prev, +-MAX_RATE dt), then |swa_out| <= MAX_ANG
// SVEL = MAX_RATE goes out with the command, so the module enforces the same rate.
// 496 deg/s (kSteeringRateCap_degps) is SVEL's largest value, 500 deg/s, down to a whole number
// of 0x078 MAX_RATE steps (8 deg/s): the report, rounded up to its steps, then never exceeds
// what SVEL can carry, and never understates the SVEL sent (Controller::make_report).
// At engagement the ramp starts at the measured steering-wheel angle (no step).

#include "ulc/core/bicycle_model.hpp"
#include "ulc/dbw/pacifica.hpp"
#include "ulc/params/controller.hpp"
#include "ulc/params/vehicle.hpp"

namespace ulc::core {

/// The steps in which 0x078 reports MAX_ANG (5 deg) and MAX_RATE (8 deg/s), from the
/// description (ulc/dbw/pacifica.hpp).
inline constexpr double kMaxAngStep_deg = dbw::pacifica::kUlcReport.field("MAX_ANG")->scale.step();
inline constexpr double kMaxRateStep_degps =
    dbw::pacifica::kUlcReport.field("MAX_RATE")->scale.step();
/// SVEL's largest value (500 deg/s, spec 4.1.1) in whole MAX_RATE steps: 496 deg/s.
inline constexpr double kSteeringRateCap_degps =
    static_cast<double>(static_cast<int>(dbw::pacifica::kSteeringCmd.field("SVEL")->max_value() /
                                         kMaxRateStep_degps)) *
    kMaxRateStep_degps;

struct SteeringInput {
  double yaw_cmd = 0.0;         ///< rad/s (yaw-rate mode) or 1/m (curvature mode)
  bool curvature_mode = false;  ///< CURV
  double speed_mps = 0.0;       ///< measured, signed
  double direction = 1.0;       ///< -1 in reverse gear, else +1
  double yaw_rate_meas_radps = 0.0;
  bool yaw_rate_valid = false;
  double lat_accel_mps2 = 4.0;
  double ang_accel_radps2 = 1.0;
};

struct SteeringOutput {
  double curvature_requested_1pm = 0.0;
  double curvature_max_1pm = 0.0;
  double curvature_limited_1pm = 0.0;
  double curvature_ramped_1pm = 0.0;
  double curvature_feedback_1pm = 0.0;
  double curvature_trim_1pm = 0.0;  ///< trim: the bound's cut for the measured LAT_ACCEL excess
  double curvature_cmd_1pm = 0.0;
  double swa_deg = 0.0;
  double max_ang_deg = 0.0;
  double max_rate_degps = 0.0;
  bool lat_limited = false;       ///< kCurvatureLatAccel (also: the measured-motion trim cut)
  bool ang_limited = false;       ///< kCurvatureAngAccel
  bool angle_capped = false;      ///< kSteeringAngleCap
  bool rate_capped = false;       ///< kSteeringRateCap
  bool feedback_clamped = false;  ///< kYawFeedbackClamp
};

/// The bounds reported in 0x078 (MAX_ANG, MAX_RATE), computed alone when steering is inactive.
struct SteeringBounds {
  double curvature_max_1pm = 0.0;
  bool curvature_max_is_stop = false;  ///< the physical stop, not LAT_ACCEL, sets kappa_max
  double max_ang_deg = 0.0;
  double max_rate_degps = 0.0;
  double speed_eff_mps = 0.0;          ///< v_eff
};

class SteeringController {
 public:
  SteeringController(const params::VehicleParams& v, const params::SteeringParams& p) noexcept;

  SteeringBounds bounds(double speed_mps, double direction, double lat_accel_mps2,
                        double ang_accel_radps2) const noexcept;

  /// Starts the ramp at the measured steering-wheel angle.
  void engage(double swa_meas_deg, double speed_mps) noexcept;

  SteeringOutput update(const SteeringInput& in, double dt) noexcept;

 private:
  BicycleModel model_;
  double max_swa_deg_;
  double max_swa_rad_;  // max_swa_deg_ / kDegPerRad, for the bound on curvature (bounds())
  double max_rate_degps_;
  params::SteeringParams p_;

  double kappa_ramp_1pm_ = 0.0;
  double kappa_fb_1pm_ = 0.0;
  double kappa_expected_1pm_ = 0.0;
  double kappa_trim_1pm_ = 0.0;
  double swa_deg_ = 0.0;
};

}  // namespace ulc::core

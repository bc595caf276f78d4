#pragma once
// SPEED_MEAS, ACCEL_MEAS and the measured yaw rate, from the wheel speeds (0x06A).
//
//   v     = r_w * (w_RL + w_RR) / 2                  rear axle centre (the Pacifica's rear
//                                                    wheels are undriven: no traction slip)
//   sign  = sign of the wheel speeds, or, with wheel_speed_signed = false, |v| signed by the
//           gear (R: negative, otherwise positive)
//   a     = filtered derivative:  a_k = (tau a_{k-1} + (v_k - v_{k-1})) / (tau + dt)
//           (first-order low-pass of dv/dt with time constant tau = accel_filter_s)
//   r_yaw = r_w * (w_RR - w_RL) / track_width         (left positive)
//
// Without fresh wheel speeds the estimator falls back to the steering report's SPEED (0x065,
// km/h, unsigned, signed by the gear) for steering only; ACCEL_MEAS is then 0 and the
// derivative restarts when wheel speeds return.

#include "ulc/dbw/messages.hpp"
#include "ulc/params/controller.hpp"
#include "ulc/params/vehicle.hpp"

namespace ulc::core {

struct SpeedMeasurement {
  double speed_mps = 0.0;        ///< signed, forward positive
  double accel_mps2 = 0.0;       ///< filtered derivative of speed_mps
  double yaw_rate_radps = 0.0;   ///< from the rear wheels, left positive (0 on the fallback)
  bool from_wheels = false;      ///< speed, accel and yaw rate come from fresh wheel speeds
  bool valid = false;            ///< some speed source was fresh and finite
};

class SpeedEstimator {
 public:
  SpeedEstimator(const params::VehicleParams& vehicle, const params::SpeedControlParams& p) noexcept;

  /// wheels_fresh / steering_fresh: whether 0x06A / 0x065 are within their staleness limits.
  SpeedMeasurement update(const dbw::WheelSpeedReport& wheels, bool wheels_fresh,
                          const dbw::SteeringReport& steering, bool steering_fresh,
                          dbw::Gear gear, double dt) noexcept;

  void reset() noexcept;

 private:
  double wheel_radius_m_;
  double track_width_m_;
  double accel_filter_s_;
  bool wheel_speed_signed_;

  bool have_prev_ = false;  // previous wheel-based speed exists
  double prev_speed_mps_ = 0.0;
  double accel_mps2_ = 0.0;
};

}  // namespace ulc::core

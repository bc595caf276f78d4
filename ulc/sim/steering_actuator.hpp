#pragma once
// The electric power steering as the DBW steering module drives it.
//
// Angle mode (module enabled, CMD_TYPE = angle), with theta the steering-wheel angle in deg:
//   target       theta_c(t) = clamp(SCMD, -theta_max, theta_max)
//   delay        theta_d(t) = theta_c(t - tau_d)
//   rate limit   theta_sp moves toward theta_d no faster than r = min(SVEL, r_max)
//   lag          d theta/dt = (theta_sp - theta) / tau_s, discretised exactly:
//                theta += (1 - exp(-dt/tau_s)) (theta_sp - theta)
//   stops        |d theta/dt| <= r_max, |theta| <= theta_max (550 deg on the Pacifica)
// Manual (module disabled) and torque mode (CMD_TYPE = torque): the wheel turns at a rate
// proportional to the column torque, the driver's plus the commanded assist torque:
//   d theta/dt = k_m (T_driver + T_cmd(t - tau_d)),   |d theta/dt| <= r_max
// While not in angle mode the delay line is fed the current angle, so engaging starts the
// rate-limited setpoint from where the wheel is: no jump on engagement.
//
// Real-time safe: fixed-size delay line, no allocation after construction.

#include <array>
#include <cstddef>
#include <cstdint>

#include "ulc/params/sim.hpp"
#include "ulc/params/vehicle.hpp"

namespace ulc::sim {

enum class SteerMode : std::uint8_t { kManual, kAngle, kTorque };

struct SteeringInput {
  SteerMode mode = SteerMode::kManual;
  double target_deg = 0.0;         ///< angle mode: commanded wheel angle, left positive
  double rate_limit_degps = 500.0;  ///< angle mode: SVEL
  double torque_cmd_nm = 0.0;      ///< torque mode: commanded column torque, left positive
  double driver_torque_nm = 0.0;   ///< what the driver applies to the wheel, left positive
};

class SteeringActuator {
 public:
  /// Longest transport delay the fixed delay line holds, in steps.
  static constexpr std::size_t kMaxDelaySteps = 1023;

  /// Throws std::invalid_argument if delay_s / dt_s exceeds kMaxDelaySteps.
  SteeringActuator(const params::VehicleParams& vehicle, const params::SimParams::Steering& p,
                   double dt_s);

  void step(const SteeringInput& in);

  /// Puts the wheel at rest at angle_deg (clamped to the stops) and fills the delay line.
  void reset(double angle_deg);

  double angle_deg() const { return angle_deg_; }
  /// Over the last step (computed when asked: the step itself does not need it).
  double rate_degps() const { return (angle_deg_ - prev_angle_deg_) / dt_s_; }
  double max_angle_deg() const { return max_angle_deg_; }

 private:
  struct Sample {
    double target_deg;
    double torque_nm;
  };

  double max_angle_deg_;
  double max_rate_degps_;
  double manual_gain_;
  double lag_alpha_;  ///< 1 - exp(-dt/tau_s), 1 when tau_s = 0
  double dt_s_;
  double max_step_deg_;  ///< max_rate_degps_ dt_s_: the most the wheel turns in a step
  std::size_t delay_steps_;

  std::array<Sample, kMaxDelaySteps + 1> line_{};
  std::size_t head_ = 0;  ///< index of the newest sample

  double angle_deg_ = 0.0;
  double setpoint_deg_ = 0.0;
  double prev_angle_deg_ = 0.0;  ///< angle_deg_ before the last step
};

}  // namespace ulc::sim

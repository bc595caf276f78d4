#include "ulc/sim/steering_actuator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ulc::sim {

SteeringActuator::SteeringActuator(const params::VehicleParams& vehicle,
                                   const params::SimParams::Steering& p, double dt_s)
    : max_angle_deg_(vehicle.max_steering_wheel_angle_deg),
      max_rate_degps_(vehicle.max_steering_wheel_rate_degps),
      manual_gain_(p.manual_rate_degps_per_nm),
      lag_alpha_(p.lag_s > 0.0 ? 1.0 - std::exp(-dt_s / p.lag_s) : 1.0),
      dt_s_(dt_s),
      max_step_deg_(max_rate_degps_ * dt_s),
      delay_steps_(static_cast<std::size_t>(std::lround(p.delay_s / dt_s))) {
  if (delay_steps_ > kMaxDelaySteps) {
    throw std::invalid_argument("steering delay of " + std::to_string(delay_steps_) +
                                " steps exceeds the delay line of " +
                                std::to_string(kMaxDelaySteps));
  }
  reset(0.0);
}

void SteeringActuator::reset(double angle_deg) {
  angle_deg_ = std::clamp(angle_deg, -max_angle_deg_, max_angle_deg_);
  setpoint_deg_ = angle_deg_;
  prev_angle_deg_ = angle_deg_;
  line_.fill(Sample{angle_deg_, 0.0});
  head_ = 0;
}

void SteeringActuator::step(const SteeringInput& in) {
  // Feed the delay line; in manual mode it follows the wheel so engagement starts from here.
  head_ = (head_ + 1) % line_.size();
  const double target = in.mode == SteerMode::kAngle
                            ? std::clamp(in.target_deg, -max_angle_deg_, max_angle_deg_)
                            : angle_deg_;
  line_[head_] = Sample{target, in.mode == SteerMode::kTorque ? in.torque_cmd_nm : 0.0};
  const Sample& delayed = line_[(head_ + line_.size() - delay_steps_) % line_.size()];

  const double max_step = max_step_deg_;
  double next = angle_deg_;
  if (in.mode == SteerMode::kAngle) {
    const double rate = std::min(std::max(in.rate_limit_degps, 0.0), max_rate_degps_);
    const double sp_step = rate * dt_s_;
    setpoint_deg_ += std::clamp(delayed.target_deg - setpoint_deg_, -sp_step, sp_step);
    next += std::clamp(lag_alpha_ * (setpoint_deg_ - angle_deg_), -max_step, max_step);
  } else {
    const double torque = in.driver_torque_nm + delayed.torque_nm;
    next += std::clamp(manual_gain_ * torque * dt_s_, -max_step, max_step);
  }
  next = std::clamp(next, -max_angle_deg_, max_angle_deg_);
  prev_angle_deg_ = angle_deg_;
  angle_deg_ = next;
  if (in.mode != SteerMode::kAngle) {
    setpoint_deg_ = angle_deg_;
  }
}

}  // namespace ulc::sim

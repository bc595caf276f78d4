#include "ulc/core/speed_estimator.hpp"

#include <cmath>

namespace ulc::core {
namespace {

constexpr double kKphToMps = 1.0 / 3.6;

double gear_sign(dbw::Gear g) noexcept { return g == dbw::Gear::kReverse ? -1.0 : 1.0; }

}  // namespace

SpeedEstimator::SpeedEstimator(const params::VehicleParams& vehicle,
                               const params::SpeedControlParams& p) noexcept
    : wheel_radius_m_(vehicle.wheel_radius_m),
      track_width_m_(vehicle.track_width_m),
      accel_filter_s_(p.accel_filter_s),
      wheel_speed_signed_(p.wheel_speed_signed) {}

void SpeedEstimator::reset() noexcept {
  have_prev_ = false;
  prev_speed_mps_ = 0.0;
  accel_mps2_ = 0.0;
}

SpeedMeasurement SpeedEstimator::update(const dbw::WheelSpeedReport& wheels, bool wheels_fresh,
                                        const dbw::SteeringReport& steering, bool steering_fresh,
                                        dbw::Gear gear, double dt) noexcept {
  SpeedMeasurement m;
  const bool wheels_ok =
      wheels_fresh && std::isfinite(wheels.rl_radps) && std::isfinite(wheels.rr_radps);
  if (wheels_ok) {
    double v = wheel_radius_m_ * 0.5 * (wheels.rl_radps + wheels.rr_radps);
    if (!wheel_speed_signed_) v = std::fabs(v) * gear_sign(gear);
    if (have_prev_ && dt > 0.0) {
      accel_mps2_ = (accel_filter_s_ * accel_mps2_ + (v - prev_speed_mps_)) / (accel_filter_s_ + dt);
    } else if (!have_prev_) {
      accel_mps2_ = 0.0;
    }
    have_prev_ = true;
    prev_speed_mps_ = v;
    m.speed_mps = v;
    m.accel_mps2 = accel_mps2_;
    m.yaw_rate_radps = wheel_radius_m_ * (wheels.rr_radps - wheels.rl_radps) / track_width_m_;
    m.from_wheels = true;
    m.valid = true;
    return m;
  }
  reset();
  if (steering_fresh && std::isfinite(steering.speed_kph)) {
    m.speed_mps = std::fabs(steering.speed_kph) * kKphToMps * gear_sign(gear);
    m.valid = true;
  }
  return m;
}

}  // namespace ulc::core

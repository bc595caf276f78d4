#pragma once
// Shared helpers for the core tests: the shipped parameters and a healthy set of Inputs.

#include <cmath>
#include <cstdint>
#include <string>

#include "ulc/core/controller.hpp"
#include "ulc/core/io.hpp"
#include "ulc/params/load.hpp"

namespace ulc::core::test {

inline params::VehicleParams pacifica() {
  return params::load_vehicle_file(std::string(ULC_SOURCE_DIR) + "/params/pacifica.yaml");
}

inline params::ControllerParams shipped() {
  return params::load_controller_file(std::string(ULC_SOURCE_DIR) + "/params/controller.yaml");
}

inline constexpr std::int64_t kPeriodNs = 20'000'000;

/// Every message fresh, the car in D at speed_mps, nothing faulted, no foreign senders; the
/// command asks for steering and pedals at lin_vel_mps.
inline Inputs healthy(double speed_mps = 0.0, double lin_vel_mps = 0.0) {
  Inputs in;
  in.command.msg.lin_vel_mps = lin_vel_mps;
  in.command.msg.steer = true;
  in.command.msg.pedals = true;
  in.command.age_s = 0.005;
  in.command.count = 1;
  in.config.age_s = 0.05;
  in.config.count = 1;
  const double w = speed_mps / 0.365;
  in.wheel_speed.msg = {w, w, w, w};
  in.wheel_speed.age_s = 0.002;
  in.steering.msg.speed_kph = std::fabs(speed_mps) * 3.6;  // SPEED is unsigned
  in.steering.age_s = 0.01;
  in.brake_info.age_s = 0.01;
  in.throttle_info.age_s = 0.005;
  in.brake.age_s = 0.01;
  in.throttle.age_s = 0.01;
  in.gear.msg.state = dbw::Gear::kDrive;
  in.gear.age_s = 0.01;
  return in;
}

/// Steps a controller at 20 ms with a new command frame every step.
class Stepper {
 public:
  explicit Stepper(LatLonController& c) : c_(c) {}
  Outputs step(Inputs& in) {
    in.command.count = ++count_;
    now_ns_ += kPeriodNs;
    return c_.step(in, now_ns_);
  }
  Outputs steps(Inputs& in, int n) {
    Outputs o;
    for (int i = 0; i < n; ++i) o = step(in);
    return o;
  }
  std::int64_t now_ns() const { return now_ns_; }

 private:
  LatLonController& c_;
  std::uint32_t count_ = 1;
  std::int64_t now_ns_ = 1'000'000'000;
};

}  // namespace ulc::core::test

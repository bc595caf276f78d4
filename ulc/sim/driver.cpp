#include "ulc/sim/driver.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ulc::sim {

double Driver::sample(const Profile& p, std::int64_t t_ns) {
  // The last breakpoint at or before t_ns.
  const auto it = std::upper_bound(p.begin(), p.end(), t_ns,
                                   [](std::int64_t t, const Breakpoint& b) { return t < b.t_ns; });
  if (it == p.begin()) {
    return 0.0;
  }
  const Breakpoint& b = *(it - 1);
  const std::int64_t since = t_ns - b.t_ns;
  if (b.ramp_ns <= 0 || since >= b.ramp_ns) {
    return b.to;
  }
  const double f = static_cast<double>(since) / static_cast<double>(b.ramp_ns);
  return b.from + f * (b.to - b.from);
}

void Driver::add(Profile& p, const char* name, std::int64_t t_ns, double value, double lo,
                 double hi, std::int64_t ramp_ns) {
  if (!(value >= lo && value <= hi)) {
    throw std::invalid_argument(std::string("driver ") + name + " = " + std::to_string(value) +
                                " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                "]");
  }
  if (!p.empty() && t_ns < p.back().t_ns) {
    throw std::invalid_argument(std::string("driver ") + name + " breakpoint at " +
                                std::to_string(t_ns) + " ns is before the previous one at " +
                                std::to_string(p.back().t_ns) + " ns");
  }
  if (ramp_ns < 0) {
    throw std::invalid_argument(std::string("driver ") + name + " ramp must not be negative");
  }
  p.push_back(Breakpoint{t_ns, sample(p, t_ns), value, ramp_ns});
}

void Driver::steering_torque(std::int64_t t_ns, double torque_nm, std::int64_t ramp_ns) {
  add(steering_, "steering torque (N-m)", t_ns, torque_nm, -20.0, 20.0, ramp_ns);
}

void Driver::brake_pedal(std::int64_t t_ns, double fraction, std::int64_t ramp_ns) {
  add(brake_, "brake pedal (fraction)", t_ns, fraction, 0.0, 1.0, ramp_ns);
}

void Driver::throttle_pedal(std::int64_t t_ns, double fraction, std::int64_t ramp_ns) {
  add(throttle_, "throttle pedal (fraction)", t_ns, fraction, 0.0, 1.0, ramp_ns);
}

void Driver::grab_wheel(std::int64_t t_ns, double torque_nm, std::int64_t hold_ns,
                        std::int64_t ramp_ns) {
  steering_torque(t_ns, torque_nm, ramp_ns);
  steering_torque(t_ns + ramp_ns + hold_ns, 0.0, ramp_ns);
}

void Driver::shift(std::int64_t t_ns, dbw::Gear gear) { shifts_.push_back(Shift{t_ns, gear}); }

void Driver::press_ok(std::int64_t t_ns) { ok_presses_.push_back(t_ns); }

bool Driver::ok_pressed_between(std::int64_t t0_ns, std::int64_t t1_ns) const {
  return std::any_of(ok_presses_.begin(), ok_presses_.end(),
                     [&](std::int64_t t) { return t > t0_ns && t <= t1_ns; });
}

DriverInputs Driver::inputs_at(std::int64_t t_ns) const {
  if (steering_.empty() && brake_.empty() && throttle_.empty() && ok_presses_.empty()) {
    return DriverInputs{};  // no script (the common case): what sampling it would give, sooner
  }
  DriverInputs in;
  in.steering_torque_nm = sample(steering_, t_ns);
  in.brake_pedal = sample(brake_, t_ns);
  in.throttle_pedal = sample(throttle_, t_ns);
  in.ok_pressed = std::any_of(ok_presses_.begin(), ok_presses_.end(), [&](std::int64_t t) {
    return t_ns >= t && t_ns < t + kOkPressNs;
  });
  return in;
}

}  // namespace ulc::sim

#pragma once
// The scripted human in the driver's seat.
//
// Continuous inputs (steering-wheel torque, brake and throttle pedal) are profiles of
// breakpoints: from t_ns the input moves linearly from wherever it was to `value` within
// `ramp_ns` (0 = a step) and then holds. Before the first breakpoint it is 0.
// Discrete inputs (a shift, a press of the OK button on the left steering-wheel D-pad) happen
// at their time. Breakpoints and events are added in time order per input, before or between
// advance_to() calls; adding allocates, sampling does not.

#include <cstdint>
#include <vector>

#include "ulc/dbw/messages.hpp"

namespace ulc::sim {

struct DriverInputs {
  double steering_torque_nm = 0.0;  ///< on the steering wheel, left positive
  double brake_pedal = 0.0;         ///< fraction of travel 0..1
  double throttle_pedal = 0.0;      ///< fraction of travel 0..1
  bool ok_pressed = false;          ///< OK button held
};

class Driver {
 public:
  /// How long a press_ok() holds the button (LDOK = 1 in 0x069 meanwhile).
  static constexpr std::int64_t kOkPressNs = 100'000'000;

  /// Each throws std::invalid_argument when t_ns is earlier than the input's last breakpoint,
  /// or the value is outside the input's range (pedals 0..1, torque +-20 N-m).
  void steering_torque(std::int64_t t_ns, double torque_nm, std::int64_t ramp_ns = 0);
  void brake_pedal(std::int64_t t_ns, double fraction, std::int64_t ramp_ns = 0);
  void throttle_pedal(std::int64_t t_ns, double fraction, std::int64_t ramp_ns = 0);

  /// Grabs the wheel: ramps to torque_nm in ramp_ns, holds for hold_ns, lets go in ramp_ns.
  void grab_wheel(std::int64_t t_ns, double torque_nm, std::int64_t hold_ns,
                  std::int64_t ramp_ns = 50'000'000);

  void shift(std::int64_t t_ns, dbw::Gear gear);
  void press_ok(std::int64_t t_ns);

  DriverInputs inputs_at(std::int64_t t_ns) const;
  /// No input, shift or OK press scripted (the common case): inputs_at() is always zero and
  /// nothing happens between any two times, so a step can skip the driver.
  bool idle() const {
    return steering_.empty() && brake_.empty() && throttle_.empty() && shifts_.empty() &&
           ok_presses_.empty();
  }

  /// Calls f(gear) for every shift with t0_ns < t <= t1_ns, in time order.
  template <class F>
  void shifts_between(std::int64_t t0_ns, std::int64_t t1_ns, F&& f) const {
    for (const Shift& s : shifts_) {
      if (s.t_ns > t0_ns && s.t_ns <= t1_ns) f(s.gear);
    }
  }
  /// True when an OK press starts in (t0_ns, t1_ns].
  bool ok_pressed_between(std::int64_t t0_ns, std::int64_t t1_ns) const;

 private:
  struct Breakpoint {
    std::int64_t t_ns;
    double from;  ///< the profile's value at t_ns, where the ramp starts
    double to;
    std::int64_t ramp_ns;
  };
  using Profile = std::vector<Breakpoint>;
  struct Shift {
    std::int64_t t_ns;
    dbw::Gear gear;
  };

  static double sample(const Profile& p, std::int64_t t_ns);
  static void add(Profile& p, const char* name, std::int64_t t_ns, double value, double lo,
                  double hi, std::int64_t ramp_ns);

  Profile steering_;
  Profile brake_;
  Profile throttle_;
  std::vector<Shift> shifts_;
  std::vector<std::int64_t> ok_presses_;
};

}  // namespace ulc::sim

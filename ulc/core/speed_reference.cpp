#include "ulc/core/speed_reference.hpp"

#include <cmath>

#include "ulc/core/limits.hpp"

namespace ulc::core {
namespace {

// A reference within this of 0 counts as standing: re-anchored to a measured speed a wheel-speed
// LSB or two below 0, a forward launch must not count as decelerating toward 0 (LIN_DECEL).
constexpr double kStandstillMps = 0.05;

// Whether an acceleration `a` at speed `v` makes |v| grow (then LIN_ACCEL bounds it).
bool grows(double v, double a) noexcept {
  return (a > 0.0 && v >= -kStandstillMps) || (a < 0.0 && v <= kStandstillMps);
}

// Records which of the two magnitude limits acted.
void mark(SpeedRefActed& acted, bool growing) noexcept {
  (growing ? acted.accel : acted.decel) = true;
}

}  // namespace

SpeedRefActed SpeedReference::update(double target_mps, const SpeedRefLimits& lim,
                                     double dt) noexcept {
  SpeedRefActed acted;
  if (!(dt > 0.0)) return acted;
  const double e = target_mps - speed_mps_;
  if (e == 0.0 && accel_mps2_ == 0.0) return acted;
  const double approach_step = lim.approach_jerk_mps3 * dt;
  if (std::fabs(accel_mps2_) <= approach_step && std::fabs(e) <= approach_step * dt) {
    speed_mps_ = target_mps;  // within one jerk step of the target: settle on it
    accel_mps2_ = 0.0;
    return acted;
  }

  // The acceleration that still lets the ramp end at the target without overshoot, in the
  // frame where the target lies ahead (s = +1).
  const double s = e != 0.0 ? sign_of(e) : -sign_of(accel_mps2_);
  const double j = lim.approach_jerk_mps3;
  const double disc = 0.25 * dt * dt + 2.0 * (s * e - 0.5 * s * accel_mps2_ * dt) / j;
  const double a_stop = disc > 0.0 ? j * (std::sqrt(disc) - 0.5 * dt) : -j * dt;
  const bool des_grows = grows(speed_mps_, s);
  const double a_lim_des = des_grows ? lim.accel_mps2 : lim.decel_mps2;
  double a_des = s * a_stop;
  if (a_stop > a_lim_des) {
    a_des = s * a_lim_des;
    mark(acted, des_grows);
  }

  // Jerk limit (the onset's while |a_ref| grows, the approach's while it shrinks), then the
  // magnitude limit for where a_ref ends up.
  const bool magnitude_grows = accel_mps2_ == 0.0 || (a_des - accel_mps2_) * accel_mps2_ > 0.0;
  const double jerk = magnitude_grows ? lim.jerk_mps3 : lim.approach_jerk_mps3;
  const Limited stepped = step_toward(accel_mps2_, a_des, jerk * dt);
  acted.jerk = stepped.acted;
  const bool new_grows = grows(speed_mps_, stepped.value);
  const Limited a_new = clamp_abs(stepped.value, new_grows ? lim.accel_mps2 : lim.decel_mps2);
  if (a_new.acted) mark(acted, new_grows);

  const double v_new = speed_mps_ + 0.5 * (accel_mps2_ + a_new.value) * dt;
  const double e_new = target_mps - v_new;
  if (e != 0.0 && (e_new == 0.0 || (e_new > 0.0) != (e > 0.0))) {
    speed_mps_ = target_mps;  // reached (or passed) the target: settle on it
    accel_mps2_ = 0.0;
  } else {
    speed_mps_ = v_new;
    accel_mps2_ = a_new.value;
  }
  return acted;
}

}  // namespace ulc::core

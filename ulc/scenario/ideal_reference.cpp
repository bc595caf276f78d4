#include "ulc/scenario/ideal_reference.hpp"

#include <algorithm>
#include <cmath>

namespace ulc::scenario {
namespace {

constexpr double kLatLimitMinSpeedMps = 0.1;

double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

// One jerk-limited step of r toward g (the header's law).
void jerk_limited_step(double& r, double& a, double g, double a_max, double j, double dt) {
  const double e = g - r;
  if (e == 0.0 && a == 0.0) return;
  const double s = e != 0.0 ? sign(e) : -sign(a);
  const double disc = 0.25 * dt * dt + 2.0 * (s * e - 0.5 * s * a * dt) / j;
  const double a_stop = disc > 0.0 ? j * (std::sqrt(disc) - 0.5 * dt) : -j * dt;
  const double a_des = s * std::min(a_max, a_stop);
  const double a_new = std::clamp(a + std::clamp(a_des - a, -j * dt, j * dt), -a_max, a_max);
  const double r_new = r + 0.5 * (a + a_new) * dt;
  const double e_new = g - r_new;
  if (e == 0.0 || e_new == 0.0 || (e_new > 0.0) != (e > 0.0) ||
      (std::abs(a_new) <= j * dt && std::abs(e_new) <= std::min(j * dt * dt, 1e-3))) {
    r = g;
    a = 0.0;
  } else {
    r = r_new;
    a = a_new;
  }
}

}  // namespace

void IdealSpeedReference::restart(double v_mps) noexcept {
  r_ = v_mps;
  a_ = 0.0;
}

double IdealSpeedReference::step(double target_mps, double lin_accel_mps2, double lin_decel_mps2,
                                 double dt_s) noexcept {
  const double r0 = r_;
  const double goal = target_mps * r0 < 0.0 ? 0.0 : target_mps;  // to 0 first
  const bool grows = r0 == 0.0 ? goal != 0.0 : sign(goal - r0) == sign(r0);
  const double a_max = grows ? lin_accel_mps2 : lin_decel_mps2;
  if (j_ > 0.0) {
    jerk_limited_step(r_, a_, goal, a_max, j_, dt_s);
    return a_;
  }
  r_ = r0 + std::clamp(goal - r0, -a_max * dt_s, a_max * dt_s);
  a_ = dt_s > 0.0 && r_ != goal ? (r_ - r0) / dt_s : 0.0;
  return dt_s > 0.0 ? (r_ - r0) / dt_s : 0.0;
}

void IdealYawReference::step(double yaw_rate_cmd_radps, double speed_mps, double lat_accel_mps2,
                             double ang_accel_radps2, double dt_s) noexcept {
  double w_lim = yaw_rate_cmd_radps;
  if (std::abs(speed_mps) > kLatLimitMinSpeedMps) {
    const double w_max = lat_accel_mps2 / std::abs(speed_mps);
    w_lim = std::clamp(yaw_rate_cmd_radps, -w_max, w_max);
  }
  q_ += std::clamp(w_lim - q_, -ang_accel_radps2 * dt_s, ang_accel_radps2 * dt_s);
}

}  // namespace ulc::scenario

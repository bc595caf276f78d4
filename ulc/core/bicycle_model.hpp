#pragma once
// Curvature <-> steering-wheel angle through the steady-state bicycle model with understeer:
//
//   delta = atan(L * kappa) + K * a_lat,   a_lat = v^2 * kappa,   swa = ratio * delta
//
// delta: road-wheel angle (rad), L: wheelbase (m), K: understeer gradient (rad per m/s^2),
// ratio: steering ratio, swa: steering-wheel angle. atan(L kappa) is the kinematic (Ackermann)
// angle, exact at low speed; K a_lat is the extra angle the tyres' slip asks for at speed.
// swa is monotonic in kappa for K >= 0, so the inverse is well defined.

#include <cmath>

#include "ulc/params/vehicle.hpp"

namespace ulc::core {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegPerRad = 180.0 / kPi;
inline constexpr double kGravity_mps2 = 9.80665;

class BicycleModel {
 public:
  explicit BicycleModel(const params::VehicleParams& v) noexcept
      : wheelbase_m_(v.wheelbase_m),
        ratio_(v.steering_ratio),
        understeer_(v.understeer_gradient_rad_per_mps2) {}

  /// Steering-wheel angle (deg) that holds curvature kappa (1/m) at speed v (m/s).
  double swa_deg(double kappa_1pm, double speed_mps) const noexcept {
    return ratio_ * (std::atan(wheelbase_m_ * kappa_1pm) +
                     understeer_ * speed_mps * speed_mps * kappa_1pm) *
           kDegPerRad;
  }

  /// d swa / d kappa (deg per 1/m) at curvature kappa and speed v.
  double swa_per_curvature(double kappa_1pm, double speed_mps) const noexcept {
    const double lk = wheelbase_m_ * kappa_1pm;
    return ratio_ * (wheelbase_m_ / (1.0 + lk * lk) + understeer_ * speed_mps * speed_mps) *
           kDegPerRad;
  }

  /// swa_per_curvature(0, v), the slope on a straight line: ratio (L + K v^2) deg/rad (the same
  /// bits: L / (1 + 0) is L), without its division.
  double swa_per_curvature_straight(double speed_mps) const noexcept {
    return ratio_ * (wheelbase_m_ + understeer_ * speed_mps * speed_mps) * kDegPerRad;
  }

  /// The curvature whose steering-wheel angle is swa_deg at speed v (Newton's method, at most
  /// 8 iterations from the kinematic guess, fewer once an iteration stops moving it; converges
  /// to double precision for |swa| <= 550 deg on the Pacifica).
  double curvature(double swa_deg_in, double speed_mps) const noexcept {
    const double delta = swa_deg_in / kDegPerRad / ratio_;
    double k = std::tan(clamp_half_pi(delta)) / wheelbase_m_;
    for (int i = 0; i < 8; ++i) {
      const double f = swa_deg(k, speed_mps) - swa_deg_in;
      const double d = swa_per_curvature(k, speed_mps);
      if (!(d > 0.0)) break;
      const double next = k - f / d;
      if (next == k) break;  // a fixed point: the remaining iterations would not move it
      k = next;
    }
    return k;
  }

  /// A lower bound of curvature(swa_deg, v) for swa_deg >= 0, without iterating: atan(x) <= x
  /// for x >= 0 gives swa(kappa) <= ratio (L + K v^2) kappa deg/rad, so the curvature that
  /// reaches swa_deg is at least swa_deg / (ratio (L + K v^2)) (rad). Within a relative 1e-9
  /// of it (rounding) it is not a strict bound: callers keep that margin.
  double curvature_lower_bound(double swa_deg_in, double speed_mps) const noexcept {
    return curvature_lower_bound_rad(swa_deg_in / kDegPerRad, speed_mps);
  }
  /// The same for swa_rad = swa_deg / kDegPerRad (a caller with a fixed angle divides once).
  double curvature_lower_bound_rad(double swa_rad, double speed_mps) const noexcept {
    return swa_rad / (ratio_ * (wheelbase_m_ + understeer_ * speed_mps * speed_mps));
  }

  double wheelbase_m() const noexcept { return wheelbase_m_; }

 private:
  static double clamp_half_pi(double a) noexcept {
    constexpr double kMax = 1.5;  // rad, short of pi/2 where tan blows up
    return a > kMax ? kMax : (a < -kMax ? -kMax : a);
  }

  double wheelbase_m_;
  double ratio_;
  double understeer_;
};

}  // namespace ulc::core

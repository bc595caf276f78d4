#pragma once
// Lateral plant and planar pose of the virtual Pacifica: a bicycle model that is kinematic at
// low speed and dynamic (linear tyres) at speed.
//
// u: longitudinal speed (m/s, from the longitudinal model), delta: road-wheel angle (rad) =
// steering-wheel angle / steering ratio, a and b: centre of mass to front and rear axle,
// L = a + b, state x = [v_y, r] (lateral velocity at the centre of mass, yaw rate).
//   kinematic   r_k = u tan(delta) / L,  v_y,k = b r_k           (no tyre slip)
//   dynamic     dx/dt = A(u) x + B delta, linear tyres F_y = C alpha:
//               A = [ -(C_f + C_r)/(m u)          -u - (a C_f - b C_r)/(m u)   ]
//                   [ -(a C_f - b C_r)/(I_z u)    -(a^2 C_f + b^2 C_r)/(I_z u) ]
//               B = [ C_f / m,  a C_f / I_z ]^T
//               integrated by backward Euler, x+ = (I - dt A)^-1 (x + dt B delta), which is
//               stable for every speed and step and has the exact steady state
//               r_ss = u delta / (L + K_us u^2),  K_us = m (b / C_f - a / C_r) / L.
//   blend       w = clamp((u - u_k) / (u_d - u_k), 0, 1); x = (1 - w) x_k + w x_dyn.
//               While w = 0 the dynamic state is held at the kinematic one, so it starts
//               consistent when the blend begins. Reversing (u < 0) is kinematic.
//   pose        dX/dt = u cos(psi) - v_y sin(psi), dY/dt = u sin(psi) + v_y cos(psi),
//               dpsi/dt = r (midpoint heading over the step)
//   outputs     lateral acceleration a_y = u r + dv_y/dt.

#include <cmath>

#include <Eigen/Dense>

#include "ulc/params/sim.hpp"
#include "ulc/params/vehicle.hpp"

namespace ulc::sim {

/// An angle with its cosine and sine, kept so that the same angle again costs no sin or cos
/// (a straight heading, a held steering wheel).
struct AngleTrig {
  double angle_rad = 0.0;
  double cos = 1.0;
  double sin = 0.0;
};

/// a and b are the same angle to the bit, sign of zero included (sin(-0) is -0); a NaN never.
inline bool same_angle(double a, double b) { return a == b && std::signbit(a) == std::signbit(b); }

/// cos and sin of an angle that moves in small steps (a heading, a road-wheel angle), by an
/// exact rotation per step instead of a sin and a cos:
///   d = angle - angle_last,  [c s] <- [c cos d - s sin d,  s cos d + c sin d]
/// with cos d and sin d from their Taylor series to d^6 and d^7 (|d| <= 1/64: truncation
/// below 1e-19). Each rotation rounds (about 1e-16), so every kExactEvery-th call, and every
/// step larger than 1/64 rad, takes std::cos and std::sin afresh: the error stays below
/// ~1e-14 (a 0.1 um position error per km).
class SinCosTracker {
 public:
  static constexpr int kExactEvery = 1000;
  static constexpr double kMaxStepRad = 1.0 / 64.0;

  const AngleTrig& at(double angle_rad) {
    if (same_angle(angle_rad, t_.angle_rad)) {
      return t_;
    }
    const double d = angle_rad - t_.angle_rad;
    if (++since_exact_ >= kExactEvery || !(std::abs(d) <= kMaxStepRad)) {
      since_exact_ = 0;
      t_ = AngleTrig{angle_rad, std::cos(angle_rad), std::sin(angle_rad)};
      return t_;
    }
    const double d2 = d * d;
    const double cd = 1.0 - d2 * (0.5 - d2 * (1.0 / 24.0 - d2 * (1.0 / 720.0)));
    const double sd = d * (1.0 - d2 * (1.0 / 6.0 - d2 * (1.0 / 120.0 - d2 * (1.0 / 5040.0))));
    t_ = AngleTrig{angle_rad, t_.cos * cd - t_.sin * sd, t_.sin * cd + t_.cos * sd};
    return t_;
  }

 private:
  AngleTrig t_;
  int since_exact_ = 0;
};

class LateralModel {
 public:
  LateralModel(const params::VehicleParams& vehicle, const params::SimParams::Lateral& p,
               double mass_kg, double dt_s);

  /// One step at longitudinal speed u_mps with road-wheel angle delta_rad.
  void step(double u_mps, double delta_rad);

  void reset(double x_m, double y_m, double yaw_rad);

  /// K_us of the true plant, rad/(m/s^2) of road-wheel angle.
  double understeer_gradient() const;

  double x_m() const { return pose_(0); }
  double y_m() const { return pose_(1); }
  double yaw_rad() const { return pose_(2); }
  double lateral_velocity_mps() const { return state_(0); }
  double yaw_rate_radps() const { return state_(1); }
  /// a_y over the last step (computed when asked: the step itself does not need it).
  double lateral_accel_mps2() const { return u_last_ * state_(1) + (state_(0) - vy_prev_) / dt_s_; }
  double blend_weight() const { return weight_; }

 private:
  double a_m_;
  double b_m_;
  double wheelbase_m_;
  double mass_kg_;
  params::SimParams::Lateral p_;
  double dt_s_;
  double stiffness_sum_;      ///< C_f + C_r
  double stiffness_moment_;   ///< a C_f - b C_r
  double stiffness_inertia_;  ///< a^2 C_f + b^2 C_r
  double dt_b0_;              ///< dt B(0) = dt C_f / m
  double dt_b1_;              ///< dt B(1) = dt a C_f / I_z
  double blend_span_mps_;     ///< u_d - u_k

  Eigen::Vector3d pose_ = Eigen::Vector3d::Zero();     ///< [X, Y, psi]
  Eigen::Vector2d state_ = Eigen::Vector2d::Zero();    ///< blended [v_y, r]
  Eigen::Vector2d dynamic_ = Eigen::Vector2d::Zero();  ///< dynamic model's own [v_y, r]
  double u_last_ = 0.0;   ///< u of the last step
  double vy_prev_ = 0.0;  ///< v_y before the last step
  double weight_ = 0.0;
  SinCosTracker heading_;  ///< cos and sin of the midpoint heading of the pose update
  double tan_angle_rad_ = 0.0;  ///< the last road-wheel angle of the kinematic model
  double tan_ = 0.0;            ///< tan(tan_angle_rad_)
};

}  // namespace ulc::sim

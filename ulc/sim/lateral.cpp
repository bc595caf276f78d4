#include "ulc/sim/lateral.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ulc::sim {

LateralModel::LateralModel(const params::VehicleParams& vehicle,
                           const params::SimParams::Lateral& p, double mass_kg, double dt_s)
    : a_m_(vehicle.cg_to_front_axle_m),
      b_m_(vehicle.wheelbase_m - vehicle.cg_to_front_axle_m),
      wheelbase_m_(vehicle.wheelbase_m),
      mass_kg_(mass_kg),
      p_(p),
      dt_s_(dt_s),
      stiffness_sum_(p.cornering_stiffness_front_npr + p.cornering_stiffness_rear_npr),
      stiffness_moment_(a_m_ * p.cornering_stiffness_front_npr - b_m_ * p.cornering_stiffness_rear_npr),
      stiffness_inertia_(a_m_ * a_m_ * p.cornering_stiffness_front_npr +
                         b_m_ * b_m_ * p.cornering_stiffness_rear_npr),
      dt_b0_(dt_s * (p.cornering_stiffness_front_npr / mass_kg)),
      dt_b1_(dt_s * (a_m_ * p.cornering_stiffness_front_npr / p.yaw_inertia_kgm2)),
      blend_span_mps_(p.dynamic_above_mps - p.kinematic_below_mps) {}

void LateralModel::reset(double x_m, double y_m, double yaw_rad) {
  pose_ << x_m, y_m, yaw_rad;
  state_.setZero();
  dynamic_.setZero();
  u_last_ = 0.0;
  vy_prev_ = 0.0;
  weight_ = 0.0;
}

double LateralModel::understeer_gradient() const {
  return mass_kg_ * (b_m_ / p_.cornering_stiffness_front_npr - a_m_ / p_.cornering_stiffness_rear_npr) /
         wheelbase_m_;
}

void LateralModel::step(double u, double delta) {
  // Rounding is monotonic, so u >= u_d gives (u - u_k) / span >= 1 and u <= u_k gives <= 0:
  // the clamp's ends without the division (a NaN u still takes the division).
  const double span = blend_span_mps_;
  if (!(span > 0.0)) {
    weight_ = u >= p_.dynamic_above_mps ? 1.0 : 0.0;
  } else if (u >= p_.dynamic_above_mps) {
    weight_ = 1.0;
  } else if (u <= p_.kinematic_below_mps) {
    weight_ = 0.0;
  } else {
    weight_ = std::clamp((u - p_.kinematic_below_mps) / span, 0.0, 1.0);
  }

  if (weight_ > 0.0) {
    // x+ = (I - dt A)^-1 (x + dt B delta), spelled out as Eigen's 2x2 inverse and product
    // compute it (the same operations in the same order, so the same bits), with the
    // speed-independent parts of A and B from the constructor.
    const double mu = mass_kg_ * u;
    const double izu = p_.yaw_inertia_kgm2 * u;
    const double a00 = -stiffness_sum_ / mu;
    const double a01 = -u - stiffness_moment_ / mu;
    const double a10 = -stiffness_moment_ / izu;
    const double a11 = -stiffness_inertia_ / izu;
    const double m00 = 1.0 - dt_s_ * a00;
    const double m01 = 0.0 - dt_s_ * a01;
    const double m10 = 0.0 - dt_s_ * a10;
    const double m11 = 1.0 - dt_s_ * a11;
    const double inv_det = 1.0 / (m00 * m11 - m10 * m01);
    const double v0 = dynamic_(0) + dt_b0_ * delta;
    const double v1 = dynamic_(1) + dt_b1_ * delta;
    dynamic_(0) = m11 * inv_det * v0 + -m01 * inv_det * v1;
    dynamic_(1) = -m10 * inv_det * v0 + m00 * inv_det * v1;
  }

  Eigen::Vector2d next;
  if (weight_ == 1.0 && u <= std::numeric_limits<double>::max() && dynamic_(0) != 0.0 &&
      dynamic_(1) != 0.0) {
    // Fully dynamic: (1 - w) x_k + w x_dyn is x_dyn to the bit (0 x_k is a zero for a finite
    // u, and a zero added to a non-zero x_dyn leaves it), so the kinematic state and its tan
    // are not computed.
    next = dynamic_;
  } else {
    if (!same_angle(delta, tan_angle_rad_)) {
      tan_angle_rad_ = delta;
      tan_ = std::tan(delta);
    }
    const double r_kin = u * tan_ / wheelbase_m_;
    const Eigen::Vector2d kinematic(b_m_ * r_kin, r_kin);
    if (!(weight_ > 0.0)) dynamic_ = kinematic;
    next = (1.0 - weight_) * kinematic + weight_ * dynamic_;
  }
  vy_prev_ = state_(0);
  u_last_ = u;
  state_ = next;

  const double vy = state_(0);
  const double psi_mid = pose_(2) + 0.5 * state_(1) * dt_s_;
  const AngleTrig& h = heading_.at(psi_mid);
  const double c = h.cos;
  const double s = h.sin;
  pose_(0) += (u * c - vy * s) * dt_s_;
  pose_(1) += (u * s + vy * c) * dt_s_;
  pose_(2) += state_(1) * dt_s_;
}

}  // namespace ulc::sim

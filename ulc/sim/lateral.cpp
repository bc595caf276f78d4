#include "ulc/sim/lateral.hpp"

#include <algorithm>
#include <cmath>

namespace ulc::sim {

LateralModel::LateralModel(const params::VehicleParams& vehicle,
                           const params::SimParams::Lateral& p, double mass_kg, double dt_s)
    : a_m_(vehicle.cg_to_front_axle_m),
      b_m_(vehicle.wheelbase_m - vehicle.cg_to_front_axle_m),
      wheelbase_m_(vehicle.wheelbase_m),
      mass_kg_(mass_kg),
      p_(p),
      dt_s_(dt_s) {}

void LateralModel::reset(double x_m, double y_m, double yaw_rad) {
  pose_ << x_m, y_m, yaw_rad;
  state_.setZero();
  dynamic_.setZero();
  lat_accel_mps2_ = 0.0;
  weight_ = 0.0;
}

double LateralModel::understeer_gradient() const {
  return mass_kg_ * (b_m_ / p_.cornering_stiffness_front_npr - a_m_ / p_.cornering_stiffness_rear_npr) /
         wheelbase_m_;
}

void LateralModel::step(double u, double delta) {
  const double r_kin = u * std::tan(delta) / wheelbase_m_;
  const Eigen::Vector2d kinematic(b_m_ * r_kin, r_kin);

  const double span = p_.dynamic_above_mps - p_.kinematic_below_mps;
  weight_ = span > 0.0 ? std::clamp((u - p_.kinematic_below_mps) / span, 0.0, 1.0)
                       : (u >= p_.dynamic_above_mps ? 1.0 : 0.0);

  if (weight_ > 0.0) {
    const double cf = p_.cornering_stiffness_front_npr;
    const double cr = p_.cornering_stiffness_rear_npr;
    const double m = mass_kg_;
    const double iz = p_.yaw_inertia_kgm2;
    const double a = a_m_;
    const double b = b_m_;
    Eigen::Matrix2d A;
    A << -(cf + cr) / (m * u), -u - (a * cf - b * cr) / (m * u),  //
        -(a * cf - b * cr) / (iz * u), -(a * a * cf + b * b * cr) / (iz * u);
    const Eigen::Vector2d B(cf / m, a * cf / iz);
    const Eigen::Matrix2d M = Eigen::Matrix2d::Identity() - dt_s_ * A;
    dynamic_ = M.inverse() * (dynamic_ + dt_s_ * B * delta);
  } else {
    dynamic_ = kinematic;
  }

  const Eigen::Vector2d next = (1.0 - weight_) * kinematic + weight_ * dynamic_;
  const double vy_dot = (next(0) - state_(0)) / dt_s_;
  state_ = next;
  lat_accel_mps2_ = u * state_(1) + vy_dot;

  const double vy = state_(0);
  const double psi_mid = pose_(2) + 0.5 * state_(1) * dt_s_;
  pose_(0) += (u * std::cos(psi_mid) - vy * std::sin(psi_mid)) * dt_s_;
  pose_(1) += (u * std::sin(psi_mid) + vy * std::cos(psi_mid)) * dt_s_;
  pose_(2) += state_(1) * dt_s_;
}

}  // namespace ulc::sim

#include "ulc/sim/longitudinal.hpp"

#include <algorithm>
#include <cmath>

namespace ulc::sim {
namespace {

double lag_alpha(double tau_s, double dt_s) { return tau_s > 0.0 ? 1.0 - std::exp(-dt_s / tau_s) : 1.0; }

double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

}  // namespace

LongitudinalModel::LongitudinalModel(const params::VehicleParams& vehicle,
                                     const params::SimParams::Longitudinal& p, double dt_s)
    : vehicle_(vehicle),
      p_(p),
      dt_s_(dt_s),
      power_alpha_(lag_alpha(p.powertrain_lag_s, dt_s)),
      brake_alpha_(lag_alpha(p.brake_lag_s, dt_s)),
      drag_coef_(0.5 * p.air_density_kgpm3 * p.drag_area_m2),
      grade_(p.road_grade) {
  set_grade(p.road_grade);
}

void LongitudinalModel::set_grade(double grade) {
  grade_ = grade;
  const double theta = std::atan(grade_);
  sin_theta_ = std::sin(theta);
  cos_theta_ = std::cos(theta);
  gravity_force_n_ = p_.mass_kg * kGravity * sin_theta_;
  rolling_force_n_ = p_.rolling_resistance * p_.mass_kg * kGravity * cos_theta_;
}

void LongitudinalModel::reset(double speed_mps) {
  v_ = speed_mps;
  v_prev_ = speed_mps;
  stopped_ = speed_mps == 0.0;
  axle_nm_ = axle_dem_nm_ = 0.0;
  brake_nm_ = brake_dem_nm_ = 0.0;
}

void LongitudinalModel::step(const LongitudinalInput& in) {
  const double m = p_.mass_kg;
  const double r = vehicle_.wheel_radius_m;

  axle_dem_nm_ = drive_torque_demand(in.throttle, v_, in.gear);
  axle_nm_ += power_alpha_ * (axle_dem_nm_ - axle_nm_);
  brake_dem_nm_ = std::clamp(in.brake_torque_nm, 0.0, vehicle_.max_brake_torque_nm);
  brake_nm_ += brake_alpha_ * (brake_dem_nm_ - brake_nm_);

  const double f_ext = gear_direction(in.gear) * axle_nm_ / r - gravity_force_n_;
  const double f_res = brake_nm_ / r + rolling_force_n_;
  const bool park = in.gear == dbw::Gear::kPark;

  const double v_old = v_;
  if (stopped_ || park) {
    if (park || std::abs(f_ext) <= f_res) {
      v_ = 0.0;
      stopped_ = true;
    } else {
      v_ = (f_ext - sign(f_ext) * f_res) / m * dt_s_;
      stopped_ = false;
    }
  } else {
    const double f_drag = drag_coef_ * v_ * std::abs(v_);
    const double v_new = v_ + (f_ext - sign(v_) * f_res - f_drag) / m * dt_s_;
    if (sign(v_new) != sign(v_)) {
      v_ = 0.0;  // friction brought the car to rest within this step
      stopped_ = true;
    } else {
      v_ = v_new;
    }
  }
  v_prev_ = v_old;
  distance_m_ += 0.5 * (std::abs(v_) + std::abs(v_old)) * dt_s_;
}

}  // namespace ulc::sim

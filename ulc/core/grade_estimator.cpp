#include "ulc/core/grade_estimator.hpp"

#include <cmath>

#include "ulc/core/bicycle_model.hpp"
#include "ulc/core/limits.hpp"

namespace ulc::core {

ResistanceModel::ResistanceModel(const params::VehicleParams& v,
                                 const params::SpeedControlParams& p) noexcept
    : mass_kg(v.mass_kg),
      drag_coeff_kgpm(0.5 * p.air_density_kgpm3 * v.drag_area_m2),
      roll_force_n(v.rolling_resistance * v.mass_kg * kGravity_mps2),
      roll_speed_mps(p.roll_speed_mps) {}

double ResistanceModel::force_n(double speed_mps) const noexcept {
  const double roll = roll_force_n * clamp_abs(speed_mps / roll_speed_mps, 1.0).value;
  return drag_coeff_kgpm * speed_mps * std::fabs(speed_mps) + roll;
}

GradeEstimator::GradeEstimator(const params::VehicleParams& v,
                               const params::SpeedControlParams& p) noexcept
    : model_(v, p),
      wheel_radius_m_(v.wheel_radius_m),
      accel_filter_s_(p.accel_filter_s),
      grade_filter_s_(p.grade_filter_s),
      min_speed_mps_(p.grade_min_speed_mps),
      max_grade_mps2_(p.max_grade * kGravity_mps2) {}

void GradeEstimator::reset() noexcept {
  have_model_ = false;
  model_accel_f_mps2_ = 0.0;
  grade_mps2_ = 0.0;
}

GradeEstimator::Result GradeEstimator::update(double speed_mps, double accel_meas_mps2,
                                              double axle_torque_nm, double brake_torque_nm,
                                              double direction, bool valid, double dt) noexcept {
  Result r;
  if (!valid) {
    have_model_ = false;  // the lag restarts with the data; the estimate itself is kept
    r.grade_accel_mps2 = grade_mps2_;
    return r;
  }
  const double force_n = direction * axle_torque_nm / wheel_radius_m_ -
                         sign_of(speed_mps) * brake_torque_nm / wheel_radius_m_ -
                         model_.force_n(speed_mps);
  const double a_model = force_n / model_.mass_kg;
  if (!have_model_) {
    model_accel_f_mps2_ = accel_meas_mps2;  // start level with the measurement, not at a jump
    have_model_ = true;
  } else if (dt > 0.0) {
    model_accel_f_mps2_ += dt / (accel_filter_s_ + dt) * (a_model - model_accel_f_mps2_);
  }
  if (dt > 0.0 && std::fabs(speed_mps) >= min_speed_mps_) {
    const double residual = model_accel_f_mps2_ - accel_meas_mps2;
    grade_mps2_ += dt / (grade_filter_s_ + dt) * (residual - grade_mps2_);
  }
  const Limited g = clamp_abs(grade_mps2_, max_grade_mps2_);
  grade_mps2_ = g.value;
  r.grade_accel_mps2 = g.value;
  r.clamped = g.acted;
  return r;
}

}  // namespace ulc::core

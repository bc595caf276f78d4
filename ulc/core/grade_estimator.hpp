#pragma once
// Road grade from the longitudinal model's residual.
//
// Newton along the car, with the measured drive and brake torques:
//   m a = d T_axle / r - sgn(v) T_brake / r - F_drag(v) - F_roll(v) - m g sin(theta)
// so the acceleration the model predicts on flat ground, a_model, exceeds the measured one by
//   g sin(theta) = a_model - a_meas.
// a_model passes through the same first-order lag (accel_filter_s) as ACCEL_MEAS, so the two
// are compared like with like; the difference is low-pass filtered (grade_filter_s) while
// |v| >= grade_min_speed_mps (at standstill the brake's static friction makes it meaningless,
// so the estimate is held), and clamped to g * max_grade.
// T_axle: AXLTRQ of 0x075, positive along the gear's direction d (R: d = -1). T_brake: BRKTRQA
// of 0x074 (held at its last valid value when the module flags it invalid).

#include "ulc/params/controller.hpp"
#include "ulc/params/vehicle.hpp"

namespace ulc::core {

/// Drag and rolling resistance of the inverse model, shared by the grade estimator and the
/// speed controller.
struct ResistanceModel {
  double mass_kg = 0.0;
  double drag_coeff_kgpm = 0.0;  ///< 0.5 * rho * CdA
  double roll_force_n = 0.0;     ///< Crr * m * g
  double roll_speed_mps = 0.1;   ///< rolling resistance fades in linearly over |v| < this

  ResistanceModel(const params::VehicleParams& v, const params::SpeedControlParams& p) noexcept;
  /// Force resisting motion at speed v (N, same sign as v).
  double force_n(double speed_mps) const noexcept;
};

class GradeEstimator {
 public:
  GradeEstimator(const params::VehicleParams& v, const params::SpeedControlParams& p) noexcept;

  struct Result {
    double grade_accel_mps2 = 0.0;  ///< g sin(theta), nose-up positive
    bool clamped = false;           ///< at +-g max_grade
  };

  /// valid: wheel speeds, brake info and throttle info all fresh this step.
  Result update(double speed_mps, double accel_meas_mps2, double axle_torque_nm,
                double brake_torque_nm, double direction, bool valid, double dt) noexcept;

  double grade_accel_mps2() const noexcept { return grade_mps2_; }
  void reset() noexcept;

 private:
  ResistanceModel model_;
  double wheel_radius_m_;
  double accel_filter_s_;
  double grade_filter_s_;
  double min_speed_mps_;
  double max_grade_mps2_;

  bool have_model_ = false;
  double model_accel_f_mps2_ = 0.0;  // a_model through the ACCEL_MEAS lag
  double grade_mps2_ = 0.0;
};

}  // namespace ulc::core

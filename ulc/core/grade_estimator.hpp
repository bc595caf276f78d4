#pragma once
// Road grade from the longitudinal model's residual (a disturbance observer).
//
// Newton along the car, with the drive and brake torques:
//   m a = d T_axle / r - sgn(v) T_brake / r - F_drag(v) - F_roll(v) - m g sin(theta)
// so the acceleration the model predicts on flat ground, a_model, exceeds the measured one by
//   g sin(theta) = a_model - a_meas.
// T_axle: AXLTRQ of 0x075 is the powertrain's demand ("driver intended", spec), positive along
// the gear's direction d (R: d = -1); the axle torque follows it through the assumed first-order
// lag powertrain_lag_s, T += (1 - exp(-dt / tau_p)) (AXLTRQ - T). T_brake: BRKTRQA of 0x074
// (held at its last valid value when the module flags it invalid).
// With the load estimate (load_estimator.hpp), a_model = k_a p - D q, the model's flat-ground
// acceleration p = (d T_axle / r - sgn(v) T_brake / r - F_drag(v) - F_roll(v)) / m scaled by the
// applied gain k_a = max(1, m / m_t), less the extra drag D v |v| / m: the slope is what is
// left, not the mass error of a car lighter than the model (whose hard braking read 0.28 m/s^2
// uphill on the flat without it). The static band below divides by m / k_a likewise.
// a_model passes through the same first-order lag (accel_filter_s) as ACCEL_MEAS, so the two
// are compared like with like; the difference is low-pass filtered (grade_filter_s) while the
// car moves (STATNRY clear, and |v| >= grade_min_speed_mps or the brake released below 50 N-m)
// and the axle torque has settled within 150 N-m of its demand (until then the residual mostly
// measures the error of the assumed lag), and clamped to g * max_grade.
// Standing in gear (STATNRY set) the residual says nothing, but static friction bounds the
// slope: |d T_axle / r - m g sin(theta)| <= T_brake / r + F_roll, so g sin(theta) lies in
//   [(d T_axle / r - T_brake / r - F_roll) / m, (d T_axle / r + T_brake / r + F_roll) / m].
// While the slope is not yet known (below), the estimate moves into that band at up to
// 10 m/s^3, using the band of kBandDelay = 2 steps before (STATNRY, in 0x074 every 20 ms, may
// show a breakaway a report period and a step late; three steps cost the nominal hill start
// 0.157 m/s RMS against the ideal reference instead of 0.139, and the sweep two pairs): on
// a hill launch it rises with the drive torque until the car moves.
// Breakaway: with the slope not yet known, when a car that stood in gear for kBandDelay steps
// starts to roll (STATNRY clears), static friction was at its limit, so the slope is past the
// edge of the band [lo, hi] of the step before that the car broke away from:
//   rolls forward  (v >= +0.03 m/s): the drive won,  g sin(theta) <= lo:  est = min(est, lo)
//   rolls backward (v <= -0.03 m/s): the slope won,  g sin(theta) >= hi:  est = max(est, hi)
// (the direction is read once |v| clears the wheel speeds' noise). Only the bound is taken, not
// the edge itself: the modelled drive torque at a breakaway is rising fast, and its error (the
// assumed lag, the mass) would read a flat road as a hill. When the bound moves the estimate,
// the slope is known from then: a launch out of park down a hill, or rolling back up one,
// learns it in a step instead of grade_filter_s.
// Known: the residual has been filtered while moving for grade_filter_s since reset(), or a
// breakaway set it; the launch then holds only what the estimated slope needs
// (speed_controller.hpp). The estimate is kept through stops; reset() (with the car) clears it.

#include <limits>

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

/// The share of a first-order lag's gap that closes over dt with the input held:
/// 1 - exp(-dt / tau) (1 for tau = 0). The actuator models of the estimator and the speed
/// controller use it, as the plant's own lags do.
double lag_step(double dt, double tau_s) noexcept;

/// lag_step(dt, tau) for one tau, remembering the value for the last dt: dt is the same
/// nearly every step, so exp() runs only when dt changes (the same value, bit for bit).
class LagStep {
 public:
  explicit LagStep(double tau_s) noexcept : tau_s_(tau_s) {}
  double operator()(double dt) noexcept {
    if (!(dt == dt_)) {  // NaN never matches: computed every time
      dt_ = dt;
      value_ = lag_step(dt, tau_s_);
    }
    return value_;
  }

 private:
  double tau_s_;
  double dt_ = std::numeric_limits<double>::quiet_NaN();
  double value_ = 0.0;
};

class GradeEstimator {
 public:
  GradeEstimator(const params::VehicleParams& v, const params::SpeedControlParams& p) noexcept;

  struct Result {
    double grade_accel_mps2 = 0.0;  ///< g sin(theta), nose-up positive
    bool clamped = false;           ///< at +-g max_grade
    bool known = false;  ///< the residual has been filtered while moving for grade_filter_s since
                         ///< reset(), or a breakaway put it on the band's edge
    bool breakaway = false;  ///< a breakaway's bound moved the estimate this step
    double push_mps2 = 0.0;      ///< p: the model's flat-ground acceleration (mass m), filtered
    double drag_per_mass = 0.0;  ///< q = v |v| / m, filtered likewise (load_estimator.hpp)
    bool torque_settled = false; ///< AXLTRQ within 150 N-m of its lagged model
  };

  struct Input {
    double speed_mps = 0.0;        ///< v, signed
    double accel_meas_mps2 = 0.0;  ///< ACCEL_MEAS
    double axle_torque_nm = 0.0;   ///< AXLTRQ (0x075), a magnitude along the gear's direction
    double brake_torque_nm = 0.0;  ///< BRKTRQA (0x074)
    double direction = 1.0;        ///< d: -1 in R, else +1
    bool in_gear = false;     ///< D, L or R engaged (in P or N the powertrain does not push)
    bool stationary = false;  ///< STATNRY (0x074): the brake module says the car is at rest
    bool valid = false;       ///< wheel speeds, brake info and throttle info fresh this step
    double accel_gain = 1.0;       ///< k_a of LoadEstimator: max(1, the model's mass over the car's)
    double extra_drag_kgpm = 0.0;  ///< D of LoadEstimator
  };
  Result update(const Input& in, double dt) noexcept;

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
  double push_f_mps2_ = 0.0;  // p through the ACCEL_MEAS lag
  double drag_f_ = 0.0;       // q through the ACCEL_MEAS lag
  double grade_mps2_ = 0.0;
  LagStep powertrain_lag_;
  double axle_torque_lagged_nm_ = 0.0;  // AXLTRQ through the assumed powertrain lag
  double moving_s_ = 0.0;               // time the residual has been filtered since reset()
  // The static band of the last kBandDelay steps (ring buffer) and how long the car has stood.
  static constexpr int kBandDelay = 2;
  struct Band {
    double lo = 0.0;
    double hi = 0.0;
  };
  Band bands_[kBandDelay];
  int band_next_ = 0;
  int standing_steps_ = 0;
  Band breakaway_;                  // the band the car broke away from
  bool breakaway_pending_ = false;  // ... its direction not yet clear of the noise
};

}  // namespace ulc::core

#pragma once
// Effective mass (acceleration gain) and road load, learnt online from settled pushes.
//
// The grade estimator's model predicts, on flat ground, the acceleration
//   p = (d T_axle / r - sgn(v) T_brake / r - F_drag(v) - F_roll(v)) / m
// (m the model's mass; p and q below pass through the ACCEL_MEAS filter, grade_estimator.hpp).
// A car of true mass m_t, extra drag coefficient D (kg/m beyond 0.5 rho CdA) and slope theta
// moves at
//   a_meas = k p - D q - g sin(theta) - e_roll,     k = m / m_t,  q = v |v| / m
// The gain k scales with the commanded force; the slope (and a rolling-resistance error e_roll)
// is an offset that does not. A Kalman filter over theta = [k, D, c] with the regressor
// phi = [p, -q, -1] fits
//   a_meas = phi^T theta,     c = g sin(theta) + e_roll  (the regression's own offset)
//   P += Q dt,  K = P phi / (R + phi^T P phi),  theta += K (a_meas - phi^T theta),  P -= K phi^T P
// with Q = diag(q_k, q_D, q_c) random walks (c follows a change of slope within seconds, k and
// D within tens of seconds) and R the variance of ACCEL_MEAS's noise. Separating k from c needs
// pushes of different size, so it learns only from settled ones: a sample counts when
//   the car moves (|v| >= 1 m/s, STATNRY clear), the data are fresh, the axle torque has settled
//   within 150 N-m of its demand, and |dp/dt| <= 0.5 m/s^3 has held for kSettle_s (2x the
//   assumed powertrain lag): the lag of a transient (a launch, a pedal change, a brake
//   application) never reads as a gain.
// Between samples theta and P are held. Bounds: k in [kGainMin, kGainMax] (a car from 30 %
// heavier to 30 % lighter than the model), |D| <= kDragMax; P is held at or below its initial
// diagonal so a long settled cruise (no excitation) cannot wind it up. Below kMinSpeed_mps
// (3 m/s) the pushes are creep against the brake and crawl, whose torques the model knows
// least: k drifted there by 0.2 over a 25 s crawl of a car that matches the model.
// Applied only in the direction that keeps LIN_ACCEL (the closed-loop cut, accel_limiter.hpp,
// catches a car lighter than the force assumes only a few tenths of a second late):
//   k_a = max(1, k)
// A car learnt lighter than the model (k > 1) gets less force, and its braking is no longer
// read as an uphill slope; a car learnt heavier (k < 1) keeps the model's mass, so a gain
// confounded with a slope (it learnt 0.88 for a 0.975 car on a 12 % grade) can never raise
// the force past what the model's mass asks.
// Used by (controller.cpp): the grade estimator's model, a_model = k_a p - D q (so the slope it
// learns is the offset, not the mass error), and the speed controller's inverse model, the
// effective mass m / k_a and the extra drag D v_ref |v_ref| (speed_controller.hpp). Reset with
// the car; kept through stops and invalid data.

namespace ulc::core {

class LoadEstimator {
 public:
  static constexpr double kGainMin = 0.7;
  static constexpr double kGainMax = 1.3;
  static constexpr double kDragMax_kgpm = 1.0;   ///< |D|
  static constexpr double kMinSpeed_mps = 3.0;
  static constexpr double kSettle_s = 0.5;       ///< |dp/dt| small this long before a sample
  static constexpr double kSettledRate_mps3 = 0.5;
  static constexpr double kGainVar0 = 0.15 * 0.15;  ///< initial P of k
  static constexpr double kDragVar0 = 0.3 * 0.3;    ///< ... of D (kg/m)^2
  static constexpr double kOffsetVar0 = 0.5 * 0.5;  ///< ... of c (m/s^2)^2
  static constexpr double kGainWalk = 1e-4;         ///< q_k, 1/s
  static constexpr double kDragWalk = 1e-4;         ///< q_D, (kg/m)^2/s
  static constexpr double kOffsetWalk = 0.05;       ///< q_c, (m/s^2)^2/s
  static constexpr double kNoiseVar = 0.05 * 0.05;  ///< R, (m/s^2)^2

  struct Input {
    double push_mps2 = 0.0;        ///< p, filtered
    double drag_per_mass = 0.0;    ///< q = v |v| / m, filtered (m^2/s^2/kg)
    double accel_meas_mps2 = 0.0;  ///< ACCEL_MEAS
    double speed_mps = 0.0;
    bool torque_settled = false;   ///< AXLTRQ within 150 N-m of its lagged model
    bool stationary = false;       ///< STATNRY
    bool valid = false;            ///< wheel speeds, brake and throttle info fresh
  };

  struct Result {
    double accel_gain = 1.0;        ///< k = m / m_t
    double applied_gain = 1.0;      ///< k_a = max(1, k): the gain the model uses
    double gain_sigma = 0.0;        ///< sqrt(P_kk): the gain's standard deviation
    double mass_kg = 0.0;           ///< m / k, the effective mass
    double extra_drag_kgpm = 0.0;   ///< D
    double offset_mps2 = 0.0;       ///< c
    bool learning = false;          ///< this step was a settled sample
    bool gain_bounded = false;      ///< the bound on k acted this step
  };

  explicit LoadEstimator(double model_mass_kg) noexcept;
  Result update(const Input& in, double dt) noexcept;
  void reset() noexcept;
  double accel_gain() const noexcept { return theta_[0]; }
  /// k_a = max(1, k) (header): the gain the grade estimator and the speed controller apply.
  double applied_gain() const noexcept { return theta_[0] > 1.0 ? theta_[0] : 1.0; }
  double extra_drag_kgpm() const noexcept { return theta_[1]; }

 private:
  Result result(bool learning, bool bounded) const noexcept;

  double model_mass_kg_;
  double theta_[3] = {1.0, 0.0, 0.0};
  double p_[3][3] = {};
  double last_push_mps2_ = 0.0;
  bool have_push_ = false;
  double settled_s_ = 0.0;
  double gain_sigma_ = 0.0;  // sqrt(P_kk), computed when P changes
};

}  // namespace ulc::core

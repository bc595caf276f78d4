#pragma once
// LIN_ACCEL / LIN_DECEL on the car's measured motion: the cut of the acceleration command,
// closed around ACCEL_MEAS, so that neither a model error (mass, drag, actuator lag) nor an
// estimate outside the cut (the grade) can make the car itself accelerate beyond the limits.
//
// Along the direction of travel u (+1 forward, -1 backward), with a_w = u a_want, a_m = u
// ACCEL_MEAS, A+ = LIN_ACCEL + m+ (|v| grows) and A- = LIN_DECEL + m- (|v| shrinks), where
// m+ = min(M+, max(0, c)) and m- = min(M-, max(0, -c)), c = k_e (u e - 0.05 sgn(u e)) with
// e = v_ref - v: a car more than 0.05 m/s behind (ahead of) its reference may exceed the limit
// by up to M to make the deficit up (k_e = kp of the speed loop), else a lag from the launch
// would last the whole ramp. The catch-up margin is wide only while the car has shown it holds
// the limit (its trim is 0: no excess since the trim leaked away), narrow while it is trimmed:
//   M+ = M_wide if T+ = 0, else M_narrow;  M- likewise with T-
// (a slow car whose launch overshoots the cut keeps the narrow margin on top of its overshoot;
// the heavy car's launch deficit is made up at LIN_ACCEL + M_wide):
//   x+ = a_m - A+,   x- = -a_m - A-                       how far the car is beyond each limit
//   c+ = T+ + k_p max(0, x+ - b),   c- = T- + k_p max(0, x- - b)   the corrections
//   a  = clamp(a_w, -A-, s+ A+)                           the open-loop cut
//   a  = max(a - c+, -A-),  then  a = min(a + c-, s+ A+)  the closed-loop corrections
//   a_des = u a
//   T+ += k_i x+ dt  while the car is beyond A+ (x+ > 0) or the command is at the cut
//         (a_w >= s+ A+: T+ then settles where the car is at the limit), else T+ -= r_leak dt;
//         0 <= T+ <= T_max.  T- likewise.
// The noise band b: k_p max(0, x) rectifies the noise of ACCEL_MEAS (its mean is positive while
// the car is on average below the limit), so a noisier sensor would hold the car below the limit
// (sensor noise x3: 0.25 instead of 0.33 m/s^2 at LIN_ACCEL 0.3). The noise level is measured
// online, as the mean step-to-step change of ACCEL_MEAS (each step's change clipped at d_max, so
// a jerk of the car is not read as noise):
//   n += min(1, dt / tau_n) (min(|a_m - a_m,prev|, d_max) - n)        while ACCEL_MEAS is valid
//   b  = min(b_max, k_b max(0, n - n_0))
// n_0 is above the level of the spec's sensors (n = 0.049 to 0.066 m/s^2 on every car of the
// robustness sweep with the simulator's nominal noise), so with those the correction is as
// without a band (the car the gains were tuned on); x3 noise (n = 0.14 to 0.17) gets the full
// band. The trims integrate x+ and x- unbanded: the integral of zero-mean noise is unbiased.
//   k_b = 2, n_0 = 0.07 m/s^2, tau_n = 2 s, d_max = 0.5 m/s^2, b_max = 0.15 m/s^2
// The mass behind the cut: the force of a_des is computed with the model's mass m, and a car of
// mass m_t shows (m / m_t) a_des, before the measurement (delayed by the actuators' lags and
// the ACCEL_MEAS filter) can take the excess back. So the LIN_ACCEL cut starts at the share
// s+ = s_min = m_light / m (speed_control.light_mass_ratio) that the lightest car it may drive
// turns into exactly A+, and s+ rises only on evidence that the car is heavier: after t_s at
// the cut (the actuators and the filter settled), while the car stays below A+,
//   s+ += k_s (-x+ / A+) dt,   s_min <= s+ <= 1                       (s+ < 1)
// On a car lighter than m, s+ stays at s_min and T+ takes back the rest; below 1 s+ never
// falls. A car heavier than m still shows less than A+ at s+ = 1 (only the grade estimate,
// which reads the missing force as a slope over about 1.5 s of each launch, would raise its
// force), so past 1 s+ follows the car's measured acceleration both ways, outside the noise
// band b, the rise only after t_h at the cut (longer than a slow actuator's lag, which must
// not read as mass):
//   s+ -= k_f ((x+ - b) / A+) dt   while x+ > b,                 s+ >= 1   (s+ >= 1)
//   s+ += k_h (-(x+ + b) / A+) dt  while x+ < -b after t_h,      s+ <= s_max
// Once the grade estimate catches up, s+ > 1 and the estimate together push the car past A+,
// and that excess brings s+ back to 1. Like the trims s+ resets with the axis.
//   k_h = 3 /s, k_f = 10 /s, t_h = 1.0 s, s_max = 1.3 (a car 30 % heavier than m)
// The correction acts on whatever force the command implies, so a model error or a grade
// estimate that makes the car faster than asked is taken back, and the trims hold the car at
// the limit (the integral of the excess) whatever force that needs. They reset with the axis.
//   k_p = 2.0, k_i = 10 /s, r_leak = 0.5 m/s^3, T_max = 1.5 m/s^2, k_s = 3 /s, t_s = 0.4 s,
//   M_narrow = 0.03 m/s^2, M_wide = 0.07 m/s^2

namespace ulc::core {

struct AccelLimitInput {
  double accel_want_mps2 = 0.0;   ///< a_want along +x (forward)
  double direction = 1.0;         ///< u: +1 forward travel, -1 backward
  double accel_meas_mps2 = 0.0;   ///< ACCEL_MEAS along +x
  bool meas_valid = false;        ///< ACCEL_MEAS comes from fresh wheel speeds
  double lin_accel_mps2 = 1.0;    ///< A+
  double lin_decel_mps2 = 1.5;    ///< A-
  double catch_up_mps2 = 0.0;     ///< c: > 0 behind the reference, < 0 ahead of it
  double light_scale = 1.0;       ///< s_min = m_light / m: the LIN_ACCEL cut's start after reset
};

struct AccelLimitOutput {
  double accel_mps2 = 0.0;  ///< a_des along +x
  bool acted = false;       ///< the cut or a correction changed a_want
  double trim_up_mps2 = 0.0;    ///< T+
  double trim_down_mps2 = 0.0;  ///< T-
  double scale_up = 1.0;        ///< s+
  double noise_band_mps2 = 0.0; ///< b: the proportional corrections' noise band
};

class AccelLimiter {
 public:
  static constexpr double kProportional = 2.0;
  static constexpr double kIntegral_per_s = 10.0;
  static constexpr double kLeak_mps3 = 0.5;
  static constexpr double kTrimMax_mps2 = 1.5;
  static constexpr double kCatchUpNarrow_mps2 = 0.03;  ///< M_narrow
  static constexpr double kCatchUpWide_mps2 = 0.07;    ///< M_wide
  static constexpr double kNoiseBand = 2.0;            ///< k_b
  static constexpr double kNoiseFloor_mps2 = 0.07;     ///< n_0
  static constexpr double kNoiseTau_s = 2.0;           ///< tau_n
  static constexpr double kNoiseStepMax_mps2 = 0.5;    ///< d_max
  static constexpr double kNoiseBandMax_mps2 = 0.15;   ///< b_max

  AccelLimitOutput update(const AccelLimitInput& in, double dt) noexcept;
  static constexpr double kRaise_per_s = 3.0;
  static constexpr double kRaiseDelay_s = 0.4;
  static constexpr double kScaleMax = 1.3;            ///< s_max
  static constexpr double kHeavyDelay_s = 1.0;        ///< t_h
  static constexpr double kHeavyRaise_per_s = 3.0;    ///< k_h
  static constexpr double kHeavyFall_per_s = 10.0;    ///< k_f

  void reset() noexcept { *this = AccelLimiter{}; }

 private:
  bool have_scale_ = false;
  double scale_up_ = 1.0;
  double at_cut_s_ = 0.0;
  double trim_up_ = 0.0;
  double trim_down_ = 0.0;
  double last_meas_ = 0.0;
  bool have_meas_ = false;
  double noise_ = 0.0;  // n
};

}  // namespace ulc::core

#pragma once
// The ideal references a perfect ULC would track: the scorer's yardsticks (docs/scenarios.md,
// "Scores"). Each restarts on the truth whenever scoring (re)starts and then steps once per
// sample of dt seconds.
//
// IdealSpeedReference r, toward the goal g (v_cmd, or 0 first when v_cmd has the other sign
// than r), with e = g - r, s = sign(e), A = LIN_ACCEL while |r| grows, LIN_DECEL while it
// shrinks, and the scorer's jerk limit J:
//   a_des = s min(A, J (sqrt(dt^2/4 + 2 (|e| - s a dt/2) / J) - dt/2))   (can still ramp down
//           at J onto g: the discrete sqrt(2 J |e|))
//   a    += clamp(a_des - a, -J dt, J dt),   |a| <= A
//   r    += (a_prev + a) dt / 2;  r = g, a = 0 once r reaches or passes g
// With J = 0 the slope steps to +-A at once: r += clamp(g - r, -A dt, A dt).
//
// IdealYawReference q, with w_cmd the commanded yaw rate and v the true speed:
//   w_lim = clamp(w_cmd, -LAT / |v|, LAT / |v|)   (no bound below 0.1 m/s)
//   q    += clamp(w_lim - q, -ANG dt, ANG dt)
//
// Pure: no allocation, no clock, no I/O.

namespace ulc::scenario {

class IdealSpeedReference {
 public:
  /// jerk_mps3: J; 0 for none.
  explicit IdealSpeedReference(double jerk_mps3) noexcept : j_(jerk_mps3) {}

  /// r = v, slope 0.
  void restart(double v_mps) noexcept;
  /// One step toward target_mps (clamped LIN_VEL); returns the slope to report over the step.
  double step(double target_mps, double lin_accel_mps2, double lin_decel_mps2,
              double dt_s) noexcept;

  double speed_mps() const noexcept { return r_; }
  /// Standing still on target_mps: the steady state begins.
  bool settled_on(double target_mps) const noexcept { return r_ == target_mps && a_ == 0.0; }

 private:
  double j_;
  double r_ = 0.0;  ///< m/s
  double a_ = 0.0;  ///< m/s^2, its slope
};

class IdealYawReference {
 public:
  /// q = the true yaw rate.
  void restart(double yaw_rate_radps) noexcept { q_ = yaw_rate_radps; }
  void step(double yaw_rate_cmd_radps, double speed_mps, double lat_accel_mps2,
            double ang_accel_radps2, double dt_s) noexcept;

  double yaw_rate_radps() const noexcept { return q_; }

 private:
  double q_ = 0.0;
};

}  // namespace ulc::scenario

#pragma once
// SPEED_REF and ACCEL_REF: a jerk-limited ramp toward the target speed.
//
// With e = v_target - v_ref, A the magnitude limit for the direction the reference is heading
// (LIN_ACCEL while |v_ref| grows, LIN_DECEL while it shrinks; within 0.05 m/s of v_ref = 0 the
// direction of e decides, so sign noise at standstill never selects LIN_DECEL for a reference
// moving away from 0), J the onset jerk (while |a_ref| grows) and J_a the approach jerk (while |a_ref|
// shrinks):
//
//   a_des  = s * min(A, a_stop),  s = sign(e)            (can still stop the ramp at v_target)
//   a_stop = J_a (-dt/2 + sqrt(dt^2/4 + 2 (|e| - s a_ref dt/2) / J_a))
//            the largest next a_ref from which a ramp-down at J_a still ends on v_target:
//            it solves (a_ref + a) dt / 2 + a^2 / (2 J_a) = |e| (this step, then the
//            ramp-down); it is the discrete form of sqrt(2 J_a |e|), so the ramp arrives with
//            |a_ref| <= J_a dt
//   a_ref  = a_ref + clamp(a_des - a_ref, -J' dt, J' dt)  (jerk limit: J' = J while |a_ref|
//            grows toward a_des, J_a while it shrinks)
//   |a_ref| <= A                                         (accel limit has priority over jerk)
//   v_ref  = v_ref + (a_ref_prev + a_ref) / 2 * dt       (trapezoidal: exact for the ramp)
//   settle (v_ref = v_target, a_ref = 0) when v_ref passed v_target, or when |a_ref| <= J_a dt
//   and |e| <= J_a dt^2: within one jerk step of the target (the discrete ramp-down approaches
//   it geometrically, this ends it)
//
// From rest toward a target far enough away (|e| stays > A^2 / (2 J_a)):
//   v_ref(t) = J t^2 / 2            for t <= A / J
//   v_ref(t) = A t - A^2 / (2 J)    for t >= A / J
// and the slope comes down at J_a over the last A^2 / (2 J_a) before the target.
// e.g. A = 1.0 m/s^2, J = 2.0 m/s^3: v_ref(1.0 s) = 1.0 - 0.25 = 0.75 m/s exactly.

namespace ulc::core {

struct SpeedRefLimits {
  double accel_mps2 = 1.0;  ///< LIN_ACCEL: bound on |a_ref| while |v_ref| grows
  double decel_mps2 = 1.5;  ///< LIN_DECEL: bound on |a_ref| while |v_ref| shrinks
  double jerk_mps3 = 2.0;   ///< bound on |d a_ref / dt| while |a_ref| grows (the onset)
  double approach_jerk_mps3 = 2.0;  ///< ... while |a_ref| shrinks (the approach to the target)
};

/// Which limits shaped this step.
struct SpeedRefActed {
  bool accel = false;  ///< LIN_ACCEL bounded a_des or a_ref
  bool decel = false;  ///< LIN_DECEL bounded a_des or a_ref
  bool jerk = false;   ///< the jerk limit bounded the change of a_ref
};

class SpeedReference {
 public:
  /// Puts the reference at speed v with slope a (used at engagement and in loose tracking).
  void reset(double speed_mps, double accel_mps2) noexcept {
    speed_mps_ = speed_mps;
    accel_mps2_ = accel_mps2;
  }

  /// Moves the reference toward target_mps over dt (dt <= 0 changes nothing).
  SpeedRefActed update(double target_mps, const SpeedRefLimits& lim, double dt) noexcept;

  double speed_mps() const noexcept { return speed_mps_; }
  double accel_mps2() const noexcept { return accel_mps2_; }

 private:
  double speed_mps_ = 0.0;
  double accel_mps2_ = 0.0;
};

}  // namespace ulc::core

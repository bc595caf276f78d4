#pragma once
// Speed control: SPEED_REF / ACCEL_REF to a throttle fraction or a brake torque.
//
// The acceleration the car should show, feedforward plus PI feedback, within the limits in force:
//   e     = v_ref - v
//   a_want = a_ref + t_lead clamp((a_ref - a_ref_prev) / dt, +-J) + kp e + I
//   a_des  = clamp(a_want, -c-, +c+)    moving forward (sign(v_ref), or d while |v_ref| < 0.05 m/s,
//            clamp(a_want, -c+, +c-)    moving backward      so standstill noise never flips it)
//   c+ <= LIN_ACCEL, c- <= LIN_DECEL: the caps of AccelLimiter (accel_limiter.hpp), closed
//   around ACCEL_MEAS, so the car itself, not only the model, respects LIN_ACCEL / LIN_DECEL
//   (t_lead covers the residual lag below, J = max(onset, approach jerk))
// then the inverse longitudinal model to the wheel force, the grade estimate outside the cut
// (it is a force that does not accelerate the car):
//   F     = m_e (a_des + g sin(theta_est)) + (0.5 rho CdA + D) v_ref |v_ref| + Crr m g sat(v_ref / v_roll)
// with the effective mass m_e = m / k_a, k_a = max(1, k) >= 1, and the extra drag D learnt
// online (load_estimator.hpp; k_a = 1, D = 0 until then): a car learnt lighter gets less force,
// one learnt heavier never more than the model's mass asks (wheel_force_n).
// F is along +x (forward); along the gear's direction d (D: +1, R: -1) it is F_d = d F.
//
// Idle creep: in a drive gear the powertrain gives at least T_c(v) = T_creep max(0, 1 - |v| /
// v_fade) with the throttle released (throttle fraction q asks for max(q T_max, T_c)), so
// the brake must hold back what creep gives beyond F_d. With F_c = T_c / r, x = F_d - F_c:
// Pedal split with a coast band of +-coast_band_n and hysteresis on x:
//   throttle active: T_drive* = max(T_c, min(max(0, F_d r), T_max(v))), switch to brake when x < -band
//   brake active:    T_brake* = min(max(0, -x r), max_brake_torque_nm), switch when x > +band
// so |x| < band keeps the pedal in use and lets the car coast when x has the other sign.
// T_max(v) = min(max_drive_torque_nm, max_drive_power_w r / |v|). No throttle unless the gear
// is a drive gear in the direction of the reference.
// Launch against the brake: while the car stands (|v| < stop_speed_mps) and no stop is wanted,
//   T_drive* = max(T_c, min(max(0, F_d r) + k_b B_meas, T_max(v))),   k_b = 0.5, B_meas = BRKTRQA
// so the drive has built by the time the brake has let go through its own lag: static friction
// holds the car while |T - S| <= B (S the slope's torque), so a share of the measured brake
// moves nothing, and the car breaks away when the brake has fallen to twice what the drive
// exceeds the slope by, not to nothing. k_b = 1 broke away before the grade estimate's standing
// band had learnt an uphill slope; 0.5 keeps that band's ratchet (grade_estimator.hpp).
//
// Lag compensation (LagInverse): the axle torque follows the throttle through a first-order lag
// tau_p (powertrain_lag_s), the brake torque its command through tau_b (brake_lag_s). With x^
// the modelled actual torque, alpha = 1 - exp(-dt / tau) and beta = 1 - exp(-dt / tau_r)
// (torque_response_s), the command
//   u = clamp(x^ + (beta / alpha) (T* - x^), 0, T_max),    x^ += alpha (u_applied - x^)
// moves the torque toward T* as fast as a lag of tau_r would: the pedals lead the actuators'
// own lags. tau_p and tau_b are set at or below the true lags, so the car never overshoots a_des.
//   throttle fraction = u_drive / T_max(v);  brake torque = u_brake (and the launch hold below)
// The throttle cannot take torque away faster than the powertrain's own lag: with the command
// clamped at 0 the torque falls only to x^ + alpha (T_c - x^), not to x^ + beta (T* - x^).
// While the reference slows the car (u a_ref < 0, u the direction of travel below) the brake
// takes that excess, through its own lag inverse:
//   E = alpha (T_c - x^) - beta (T* - x^),   u_brake = clamp(b^ + (beta / alpha_b) (E - b^), 0, max)
// when E > coast_band_n r (else 0). Not while the reference does not slow the car: noise in the
// feedback must not put the brake on against a steady push.
//
// Anti-windup: I integrates only while neither pedal is saturated in the direction the error
// asks for and a_want is not cut by LIN_ACCEL / LIN_DECEL against the error, and is clamped to
// +-integral_limit_mps2. It is frozen while holding, zeroed on engagement. Either cut against the
// error for saturation_s makes tracking loose (saturated_against_error): the car may not catch
// up, so SPEED_REF is re-anchored to it.
// Hand-over to the grade estimate: when g sin(theta_est) moves by D in the direction I already
// holds, I gives up min(|I|, |D|), so the two never count the same slope twice.
//
// Standstill (states of LonState):
//   driving  -> holding   when v_target = v_ref = 0 and |v| < stop_speed_mps
//   holding:  throttle 0, brake moves to the hold H_s at hold_apply_rate_nmps (at once when the
//             pedals engage at standstill):
//             slope known: H_s = min(hold_brake_torque_nm, 1.3 (T_c(0) + m |g sin(theta_est)| r) + 100 N-m)
//             (what creep and the slope need, with a margin: a smaller hold lets go sooner at
//             the launch, through the brake's lag); slope unknown, or the car moving faster than
//             rollback_speed_mps while held: H_s = hold_brake_torque_nm
//   holding  -> launching when v_target != 0
//   launching: the hold H: with the slope known (GradeEstimator::Result::known),
//              H = 1.2 m max(0, d g sin(theta_est)) r, what the slope needs with a 20 % margin;
//              with it unknown, H decays to 0 over launch_release_s (0 shipped: the brake's
//              own lag is the release, and the drive above pushes against it); either way it rises again
//              at hold_apply_rate_nmps while the car rolls against d faster than
//              rollback_speed_mps;
//              brake = max(0, H - x^_drive), x^_drive the modelled axle torque (at least the
//              creep), never more than the step before unless the car rolls back, plus any
//              brake the controller itself asks for: the brake lets go as the drive builds
//   launching -> driving  when H = 0
// The hold torque must keep the car on a 10 % grade: the constructor of core::Controller
// rejects hold_brake_torque_nm < 1.2 m g sin(atan 0.1) r.

#include "ulc/core/accel_limiter.hpp"
#include "ulc/core/grade_estimator.hpp"
#include "ulc/core/load_estimator.hpp"
#include "ulc/core/types.hpp"
#include "ulc/params/controller.hpp"
#include "ulc/params/vehicle.hpp"

namespace ulc::core {

struct SpeedControlInput {
  bool active = false;     ///< pedals axis active
  bool engaged = false;    ///< became active this step
  double target_mps = 0.0;      ///< v_target after gear gating
  double speed_ref_mps = 0.0;   ///< v_ref
  double accel_ref_mps2 = 0.0;  ///< a_ref
  double speed_mps = 0.0;       ///< v (measured)
  double axle_torque_nm = 0.0;  ///< AXLTRQ (0x075): the powertrain's torque demand, at engagement
  double grade_accel_mps2 = 0.0;  ///< g sin(theta_est)
  double grade_change_mps2 = 0.0; ///< how much g sin(theta_est) moved this step
  bool grade_known = false;       ///< the estimate holds the slope (GradeEstimator::Result::known)
  double direction = 1.0;       ///< d: -1 in reverse gear, else +1
  bool drive_allowed = false;   ///< the gear may push toward the target
  double brake_actual_nm = 0.0; ///< BRKTRQA, for a smooth handover at engagement
  double lin_accel_mps2 = 1.0;  ///< LIN_ACCEL in force: bound on a_cmd while |v| grows
  double lin_decel_mps2 = 1.5;  ///< LIN_DECEL in force: bound on a_cmd while |v| shrinks
  double accel_meas_mps2 = 0.0; ///< ACCEL_MEAS, for the closed-loop limit (AccelLimiter)
  bool accel_meas_valid = false;  ///< ... from fresh wheel speeds
  double accel_gain = 1.0;        ///< k_a = max(1, k) (LoadEstimator): the force's mass is m / k_a
  double extra_drag_kgpm = 0.0;   ///< D (LoadEstimator): drag beyond 0.5 rho CdA
};

struct SpeedControlOutput {
  LonState state = LonState::kInactive;
  double throttle_fraction = 0.0;  ///< u_drive / T_max(v)
  double brake_torque_nm = 0.0;    ///< u_brake, or the launch hold
  bool braking = false;
  bool coasting = false;
  double speed_error_mps = 0.0;
  double feedback_mps2 = 0.0;
  double integrator_mps2 = 0.0;
  double wheel_force_n = 0.0;
  double drive_torque_nm = 0.0;      ///< F_d r wanted, before saturation and lag compensation
  double drive_torque_max_nm = 0.0;  ///< T_max(v)
  bool throttle_saturated = false;
  bool brake_saturated = false;
  bool anti_windup = false;
  bool accel_clamped = false;  ///< a_cmd cut to LIN_ACCEL / LIN_DECEL (AccelLimiter's caps)
  double accel_trim_up_mps2 = 0.0;    ///< AccelLimiter's T+ (LIN_ACCEL side)
  double accel_trim_down_mps2 = 0.0;  ///< AccelLimiter's T- (LIN_DECEL side)
  double accel_cut_share = 1.0;       ///< AccelLimiter's s+: the LIN_ACCEL cut's share (mass behind it)
  bool saturated_against_error = false;  ///< a pedal saturated, or the LIN_ACCEL/LIN_DECEL cut,
                                         ///< against the direction e asks for
  double hold_s = 0.0;  ///< time in the holding state with the brake at the hold torque
};

class SpeedController {
 public:
  SpeedController(const params::VehicleParams& v, const params::ControllerParams& p) noexcept;

  SpeedControlOutput update(const SpeedControlInput& in, double dt) noexcept;
  /// F of the inverse model (header) for a_des = accel_mps2.
  double wheel_force_n(double accel_mps2, const SpeedControlInput& in) const noexcept;
  void reset() noexcept { s_ = State{}; }
  LonState state() const noexcept { return s_.state; }

 private:
  ResistanceModel model_;
  double wheel_radius_m_;
  double max_drive_torque_nm_;
  double max_drive_power_w_;
  double max_brake_torque_nm_;
  double creep_torque_nm_;
  double creep_fade_speed_mps_;
  double tracking_cut_error_mps_;
  double jerk_mps3_;
  params::SpeedControlParams sc_;
  params::StandstillParams ss_;
  LagStep powertrain_lag_;  // the lags' 1 - exp(-dt / tau), computed when dt changes
  LagStep brake_lag_;
  LagStep torque_response_;

  /// A first-order actuator lag, x += alpha (u - x) per step, and its inverse: the command that
  /// moves the modelled actual torque x toward `want` as fast as a lag of torque_response_s
  /// would, gain = (1 - exp(-dt / response)) / alpha >= 1, within the actuator's range.
  struct LagInverse {
    double estimate = 0.0;  ///< modelled actual torque, N-m
    double alpha = 1.0;     ///< this step's 1 - exp(-dt / tau)
    double gain = 1.0;
    double command(double want, double lo, double hi) const noexcept;
    void advance(double applied) noexcept;
  };

  /// The drive torque the released throttle cannot take away within torque_response_s (the
  /// powertrain's own lag is slower), for the brake to take instead.
  double decay_excess_nm(double drive_want_nm, double creep_nm, double throttle_nm,
                         double response, bool slowing) const noexcept;

  struct State {
    LonState state = LonState::kInactive;
    double integrator_mps2 = 0.0;
    bool braking = false;
    double brake_nm = 0.0;        // brake torque sent last step
    double launch_hold_nm = 0.0;  // H while launching
    double launch_brake_nm = 0.0; // the hold's share of the brake last step
    double hold_s = 0.0;
    bool hold_full = false;       // the car moved while held: the full hold until the launch
    bool have_accel_ref = false;
    double accel_ref_mps2 = 0.0;  // a_ref of the last step, for the lead
    LagInverse drive;             // axle torque (incl. creep) behind the throttle command
    LagInverse brake;             // brake torque behind the brake command
    AccelLimiter limiter;         // LIN_ACCEL / LIN_DECEL on the measured acceleration
  };
  State s_;
};

}  // namespace ulc::core

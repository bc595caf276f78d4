#pragma once
// Speed control: SPEED_REF / ACCEL_REF to a throttle fraction or a brake torque.
//
// Feedforward plus PI feedback, through an inverse longitudinal model to the wheel force:
//   e     = v_ref - v
//   a_ff  = a_ref + t_lead clamp((a_ref - a_ref_prev) / dt, +-J)   (leads the powertrain's
//           lag; the slope is bounded by the jerk limit J, so a limit that cuts a_ref at once
//           does not kick the pedals)
//   a_cmd = a_ff + kp e + I,              I += ki e dt   (anti-windup below)
//   F     = m (a_cmd + g sin(theta_est)) + 0.5 rho CdA v_ref |v_ref| + Crr m g sat(v_ref / v_roll)
// F is along +x (forward); along the gear's direction d (D: +1, R: -1) it is F_d = d F.
//
// Idle creep: in a drive gear the powertrain gives at least T_c(v) = T_creep max(0, 1 - |v| /
// v_fade) with the throttle released (throttle fraction q asks for max(q T_max, T_c)), so
// the brake must hold back what creep gives beyond F_d. With F_c = T_c / r, x = F_d - F_c:
// Pedal split with a coast band of +-coast_band_n and hysteresis on x:
//   throttle active: T_drive = max(0, F_d r), switch to brake when x < -band
//   brake active:    T_brake = max(0, -x r), switch to throttle when x > +band
// so |x| < band keeps the pedal in use and lets the car coast when x has the other sign.
//   throttle fraction = min(T_drive, T_max(v)) / T_max(v),
//   T_max(v) = min(max_drive_torque_nm, max_drive_power_w r / |v|)
//   brake torque      = min(T_brake, max_brake_torque_nm)
// No throttle unless the gear is a drive gear in the direction of the reference.
//
// Anti-windup: I integrates only while neither pedal is saturated in the direction the error
// asks for, and is clamped to +-integral_limit_mps2. It is frozen while holding, zeroed on
// engagement.
// Hand-over to the grade estimate: when g sin(theta_est) moves by D in the direction I already
// holds, I gives up min(|I|, |D|), so the two never count the same slope twice.
//
// Standstill (states of LonState):
//   driving  -> holding   when v_target = v_ref = 0 and |v| < stop_speed_mps
//   holding:  throttle 0, brake rises to hold_brake_torque_nm at hold_apply_rate_nmps (at
//             once when the pedals engage at standstill)
//   holding  -> launching when v_target != 0
//   launching: the hold H decays to 0 over launch_release_s (and rises again at
//              hold_apply_rate_nmps while the car rolls against d faster than
//              rollback_speed_mps);
//              brake = max(0, H - T_drive), T_drive the drive torque asked for (at least the
//              creep), never more than the step before unless the car rolls back, plus any
//              brake the controller itself asks for: the brake lets go as the drive builds
//   launching -> driving  when H = 0
// The hold torque must keep the car on a 10 % grade: the constructor of core::Controller
// rejects hold_brake_torque_nm < 1.2 m g sin(atan 0.1) r.

#include "ulc/core/grade_estimator.hpp"
#include "ulc/core/io.hpp"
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
  double grade_accel_mps2 = 0.0;  ///< g sin(theta_est)
  double grade_change_mps2 = 0.0; ///< how much g sin(theta_est) moved this step
  double direction = 1.0;       ///< d: -1 in reverse gear, else +1
  bool drive_allowed = false;   ///< the gear may push toward the target
  double brake_actual_nm = 0.0; ///< BRKTRQA, for a smooth handover at engagement
};

struct SpeedControlOutput {
  LonState state = LonState::kInactive;
  double throttle_fraction = 0.0;
  double brake_torque_nm = 0.0;
  bool braking = false;
  bool coasting = false;
  double speed_error_mps = 0.0;
  double feedback_mps2 = 0.0;
  double integrator_mps2 = 0.0;
  double wheel_force_n = 0.0;
  double drive_torque_nm = 0.0;      ///< wanted, before saturation
  double drive_torque_max_nm = 0.0;  ///< T_max(v)
  bool throttle_saturated = false;
  bool brake_saturated = false;
  bool anti_windup = false;
  bool saturated_against_error = false;  ///< a pedal saturated in the direction e asks for
  double hold_s = 0.0;  ///< time in the holding state with the brake at the hold torque
};

class SpeedController {
 public:
  SpeedController(const params::VehicleParams& v, const params::ControllerParams& p) noexcept;

  SpeedControlOutput update(const SpeedControlInput& in, double dt) noexcept;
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
  double jerk_mps3_;
  params::SpeedControlParams sc_;
  params::StandstillParams ss_;

  struct State {
    LonState state = LonState::kInactive;
    double integrator_mps2 = 0.0;
    bool braking = false;
    double brake_nm = 0.0;        // brake torque sent last step
    double launch_hold_nm = 0.0;  // H while launching
    double launch_brake_nm = 0.0; // the hold's share of the brake last step
    double hold_s = 0.0;
    bool have_accel_ref = false;
    double accel_ref_mps2 = 0.0;  // a_ref of the last step, for the lead
  };
  State s_;
};

}  // namespace ulc::core

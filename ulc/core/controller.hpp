#pragma once
// The Universal Lat/Lon Controller: ULC command 0x076 and config 0x077 in, steering angle,
// brake torque, throttle and gear commands out, within every configured limit.
// docs/controller.md states each part's law in full; this is the summary.

#include <cstdint>

#include "ulc/core/gear_manager.hpp"
#include "ulc/core/grade_estimator.hpp"
#include "ulc/core/io.hpp"
#include "ulc/core/output_guard.hpp"
#include "ulc/core/lat_lon_controller.hpp"
#include "ulc/core/speed_controller.hpp"
#include "ulc/core/speed_estimator.hpp"
#include "ulc/core/speed_reference.hpp"
#include "ulc/core/steering_controller.hpp"
#include "ulc/core/supervisor.hpp"
#include "ulc/core/tracking_mode.hpp"
#include "ulc/params/controller.hpp"
#include "ulc/params/vehicle.hpp"

namespace ulc::core {

/// The ULC. Every 20 ms: supervise, shape the references, control speed and steering.
///
/// Intake: v_cmd = clamp(LIN_VEL, -7, 45) m/s; each 0x077 field clamped to its saturated range,
/// 0 (or a config older than 1 s) replaced by its default (LIN_ACCEL: a table of |SPEED_REF|).
///
/// Speed reference (jerk-limited ramp), with e = v_target - v_ref, J the onset jerk (|a_ref|
/// grows), J_a the approach jerk (|a_ref| shrinks) and A = LIN_ACCEL when |v_ref| grows,
/// LIN_DECEL when it shrinks:
///   a_des = sign(e) * min(A, a_stop),  a_stop the discrete form of sqrt(2 J_a |e|),
///   a_ref += clamp(a_des - a_ref, -J' dt, J' dt) (J' = J or J_a),  |a_ref| <= A,
///   v_ref += (a_ref_prev + a_ref) / 2 * dt  (settles on v_target; speed_reference.hpp).
/// From rest toward a far target: v_ref(t) = J t^2 / 2 for t <= A/J, A t - A^2 / (2 J) after.
///
/// Tracking mode: loose while any cause holds (pedals inactive or just engaged, launching,
/// a pedal or the LIN_ACCEL / LIN_DECEL cut against the error for saturation_s,
/// |v_ref - v| > loose_error_mps) and for
/// tight_hold_s after; tight otherwise. In loose mode v_ref is re-anchored to the measured v
/// before each ramp step, so the reference never runs away from the car.
///
/// Speed control (feedforward + PI with anti-windup through an inverse longitudinal model):
///   a_des = clamp(a_ref + t_lead d(a_ref)/dt + kp (v_ref - v) + ki * integral(v_ref - v),
///                 -LIN_DECEL, LIN_ACCEL)   (the car itself respects the limits),
///   F = m (a_des + g sin(theta_est)) + 0.5 rho CdA v_ref |v_ref| + Crr m g sat(v_ref / v_roll),
///   drive torque F r as throttle fraction of T_max(v) = min(T_drive_max, P_max r / |v|),
///   brake torque (creep - F r), with a +-coast_band_n hysteresis band between the pedals,
///   each through the inverse of its actuator's assumed lag; at standstill the brake holds
///   hold_brake_torque_nm; a launch holds what a known slope needs, or lets the hold decay over
///   launch_release_s, less the drive torque already built (speed_controller.hpp).
///
/// Steering: kappa = YAW_CMD / max(|v|, v_min) (yaw-rate mode) or YAW_CMD (curvature mode);
///   |kappa| <= LAT_ACCEL / v^2;  |d kappa / dt| <= ANG_ACCEL / max(|v|, v_min);
///   plus integral yaw-rate feedback against the lagged reference (steering_controller.hpp);
///   steering-wheel angle = ratio * (atan(L kappa) + K v^2 kappa), capped at the physical stop
///   and rate-limited to SVEL = MAX_RATE = ratio (L + K v^2) ANG_ACCEL / max(|v|, v_min).
///
/// Supervisor: TMOUT after 100 ms without a command releases both axes; a driver override on
/// any module latches OVERRIDE and releases every axis until CLEAR in a fresh command; a fresh
/// enabled foreign command preempts its axis (PRE_ST / PRE_PD) until it has been silent for
/// 100 ms or sends EN=0; after EN=0 the id is free once silent for foreign_release_s (50 ms,
/// inside the modules' 100 ms watchdog); stale reports and module faults disable the axis that
/// needs them.
///
/// Frames: once an axis has been active its command stream never pauses (EN=0 while inactive,
/// COUNT +1 per frame), except while another sender uses the id; after one, the stream
/// continues that sender's COUNT (one sequence per id, spec 7.1). docs/controller.md has it all.
///
/// Real-time: step() allocates nothing, throws nothing, reads no clock and does no I/O.
class Controller final : public LatLonController {
 public:
  /// Validates both parameter sets; throws params::ParamError naming a bad field.
  Controller(const params::VehicleParams& vehicle, const params::ControllerParams& params);

  /// The Outputs are this controller's, rewritten in place: valid until the next step() or
  /// reset() (lat_lon_controller.hpp).
  const Outputs& step(const Inputs& in, std::int64_t now_ns) noexcept override;
  void reset() noexcept override;
  const char* name() const noexcept override { return "ulc"; }

  const params::VehicleParams& vehicle() const noexcept { return vehicle_; }
  const params::ControllerParams& params() const noexcept { return params_; }

 private:
  /// A command frame stream (0x064, 0x060 or 0x062): when to send and its watchdog COUNT.
  /// The stream starts with the axis' first active step and then never pauses on its own:
  /// EN=1 while active, EN=0 otherwise (an intended release, and a live COUNT, so the modules'
  /// watchdog sees neither a command timeout nor an unintended disable, spec 7.1). It is
  /// silent while another sender uses the id (their frames and ours would fight over the
  /// actuator and the counter). Before it starts it sends only to carry a CLEAR.
  /// counting (supervisor.watchdog_counter): COUNT +1 per frame, which arms the modules'
  /// watchdog counter (spec 7); otherwise COUNT is held, so the counter stays off, unless
  /// another sender on the id has moved it (the module's counter is then armed: we count on).
  class CommandChannel {
   public:
    struct Decision {
      bool send = false;
      bool enable = false;
    };
    explicit CommandChannel(bool counting = true) noexcept : counting_(counting) {}
    Decision decide(bool active, bool foreign, bool clear) noexcept;
    /// COUNT for the next frame sent: 0, 1, 2, ... 255, 0, ..., continuing after follow();
    /// the same value every frame while not counting.
    std::uint8_t next_count() noexcept { return counts() ? count_++ : count_; }
    /// Another sender's frame with this COUNT is on the id while we are silent: the module
    /// checks one COUNT sequence per id (spec 7.1), so our next frame continues it.
    void follow(std::uint8_t foreign_count) noexcept {
      if (followed_ && foreign_count != last_foreign_) armed_ = true;
      followed_ = true;
      last_foreign_ = foreign_count;
      count_ = counts() ? static_cast<std::uint8_t>(foreign_count + 1) : foreign_count;
    }

   private:
    bool counts() const noexcept { return counting_ || armed_; }
    bool counting_ = true;
    bool armed_ = false;     // another sender incremented the id's COUNT
    bool followed_ = false;
    std::uint8_t last_foreign_ = 0;
    bool started_ = false;
    std::uint8_t count_ = 0;
  };

  /// Which axes (re)engaged this step: active now, and inactive last step or after a time gap.
  struct Engagement {
    bool steering = false;
    bool pedals = false;
  };

  // The stages of step(), in order (docs/controller.md, "One step"). Each takes the results of
  // the stages before it and returns its own; those that limit record it in `lim`.
  StepTiming advance_time(std::int64_t now_ns) noexcept;
  Measurements measure(const Inputs& in, const SupervisorResult& sup, double dt) noexcept;
  Engagement engagement(const SupervisorResult& sup, const StepTiming& time) const noexcept;
  Intake take_in(const Inputs& in, const SupervisorResult& sup, LimitFlags& lim) const noexcept;
  GearOutput select_gear(const Inputs& in, const SupervisorResult& sup, const Intake& intake,
                         const Measurements& meas, double dt, LimitFlags& lim) noexcept;
  GradeEstimator::Result estimate_grade(const Inputs& in, const SupervisorResult& sup,
                                        const Measurements& meas, const GearOutput& gear, double dt,
                                        LimitFlags& lim) noexcept;
  LoadEstimator::Result estimate_load(const Inputs& in, const SupervisorResult& sup, const Measurements& meas,
                                      const GradeEstimator::Result& grade, double dt) noexcept;
  Reference track_and_reference(const SupervisorResult& sup, const Engagement& engaged,
                                const Measurements& meas, const Intake& intake,
                                const GearOutput& gear, double dt, LimitFlags& lim) noexcept;
  SpeedControlOutput control_speed(const Inputs& in, const SupervisorResult& sup,
                                   const Engagement& engaged, const Measurements& meas,
                                   const Intake& intake, const GearOutput& gear,
                                   const GradeEstimator::Result& grade, const LoadEstimator::Result& load,
                                   const Reference& ref, double dt, LimitFlags& lim) noexcept;
  SteeringOutput control_steering(const Inputs& in, const SupervisorResult& sup,
                                  const Engagement& engaged, const Measurements& meas,
                                  const Intake& intake, const GearOutput& gear, double dt,
                                  LimitFlags& lim) noexcept;
  /// Writes every frame and send flag of out: a frame not sent is left default.
  void make_frames(const Inputs& in, const Diagnostics& d, Outputs& out) noexcept;
  GuardResult guard(const SpeedControlOutput& speed, Outputs& out, LimitFlags& lim) const noexcept;
  static dbw::UlcReport make_report(const Inputs& in, const Diagnostics& d) noexcept;
  /// Adds this step's events to out.diag.counters.
  void count(Outputs& out) noexcept;

  params::VehicleParams vehicle_;
  params::ControllerParams params_;

  Supervisor supervisor_;
  SpeedEstimator estimator_;
  GradeEstimator grade_;
  LoadEstimator load_;
  GearManager gear_;
  TrackingModeSelector tracking_;
  SpeedReference reference_;
  SpeedController speed_;
  SteeringController steering_;
  CommandChannel steering_channel_{params_.supervisor.watchdog_counter};
  CommandChannel brake_channel_{params_.supervisor.watchdog_counter};
  CommandChannel throttle_channel_{params_.supervisor.watchdog_counter};
  GuardBounds guard_bounds_;

  struct State {
    bool have_time = false;
    std::int64_t last_ns = 0;
    bool steering_active = false;
    bool pedals_active = false;
    bool command_fresh = false;
    bool config_fresh = false;
    bool pre_st = false;
    bool pre_pd = false;
    TrackingMode mode = TrackingMode::kLoose;
    AxisReason steering_reason = AxisReason::kCommandTimeout;
    AxisReason pedals_reason = AxisReason::kCommandTimeout;
    AxisReason shift_reason = AxisReason::kCommandTimeout;
    bool saturated_against_error = false;
    bool held = false;
    double last_brake_actual_nm = 0.0;
    double grade_before_mps2 = 0.0;  // the grade estimate before this step's update
  };
  State s_;
  // What step() returns. Each step assigns every member, except the counters (totals, kept
  // here) and the limit flags (cleared first).
  Outputs out_{};
};

}  // namespace ulc::core

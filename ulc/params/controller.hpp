#pragma once
// The controller's tuning: gains, thresholds, timeouts and the ULC config defaults. Loaded from
// params/controller.yaml by load_controller() (load.hpp); every field, its unit and its allowed
// range are documented in docs/parameters.md. The defaults below are the shipped values.

#include <array>
#include <cstddef>

namespace ulc::params {

/// Piecewise-linear table speed -> acceleration, used for LIN_ACCEL when the config says 0.
/// Speeds strictly increasing; below the first / above the last point the end values hold.
struct LinAccelTable {
  static constexpr std::size_t kMaxPoints = 16;
  std::array<double, kMaxPoints> speed_mps{0.0, 5.0, 10.0, 20.0, 30.0};  ///< |SPEED_REF|
  std::array<double, kMaxPoints> accel_mps2{1.5, 1.5, 1.2, 0.8, 0.6};    ///< in [0.3, 3.0]
  std::size_t size = 5;
};

struct TimingParams {
  double period_s = 0.02;  ///< nominal step period; dt of the first step
  double max_dt_s = 0.1;   ///< a larger dt is a gap: state re-anchors to the measurements
};

/// Ages beyond which a message is not used. Commands: the spec's receive timeouts. Vehicle
/// reports: five periods, at most the spec's 100 ms report timeout (spec 7.1).
struct TimeoutParams {
  double command_s = 0.1;          ///< 0x076 (spec: 100 ms); beyond: TMOUT, both axes released
  double config_s = 1.0;           ///< 0x077 (spec: 1000 ms); beyond: defaults
  double foreign_command_s = 0.1;  ///< foreign 0x064/0x060/0x062 preempt for this long after EN
  /// After a foreign sender's disabling frame (EN=0), its id is free once silent this long:
  /// shorter than the modules' 100 ms command timeout, so the ULC's stream resumes (continuing
  /// the COUNT) before the module's watchdog sees the id go quiet (spec 7.1).
  double foreign_release_s = 0.05;
  /// A 0x078 report this ULC did not send means a second ULC (a module's firmware one) is on
  /// the bus: every axis refuses to enable until its last 0x078 is this old.
  double foreign_ulc_s = 1.0;
  /// A module that reports EN=1 (0x065, 0x061, 0x063) when this ULC's last EN=1 frame on its
  /// id, and any foreign sender's, is older than this was enabled by a controller the bus does
  /// not show: a firmware ULC drives its own module internally. That is a second ULC, like a
  /// foreign 0x078. Above the modules' 100 ms command timeout (a lost EN=0 frame leaves the
  /// module enabled that long) plus a report period.
  double module_enable_s = 0.15;
  double steering_report_s = 0.1;  ///< 0x065, every 20 ms
  double wheel_speed_s = 0.05;     ///< 0x06A, every 10 ms
  double brake_info_s = 0.1;       ///< 0x074, every 20 ms
  double throttle_info_s = 0.05;   ///< 0x075, every 10 ms
  double brake_report_s = 0.1;     ///< 0x061, every 20 ms
  double throttle_report_s = 0.1;  ///< 0x063, every 20 ms
  double gear_report_s = 0.1;      ///< 0x067, every 20 ms
  double module_timeout_grace_s = 0.2;  ///< a module's TMOUT counts once we sent this long
};

/// ULC config 0x077 fields used when the config says 0 or has timed out.
struct ConfigDefaults {
  LinAccelTable lin_accel;          ///< LIN_ACCEL default: speed-dependent table
  double lin_decel_mps2 = 1.5;      ///< LIN_DECEL default (spec)
  double lat_accel_mps2 = 4.0;      ///< LAT_ACCEL default (spec)
  double ang_accel_radps2 = 1.0;    ///< ANG_ACCEL default (spec)
};

struct SpeedReferenceParams {
  double jerk_mps3 = 8.0;           ///< |d ACCEL_REF / dt| limit while |ACCEL_REF| grows
  double approach_jerk_mps3 = 4.0;  ///< ... while it shrinks, on the approach to the target
};

struct TrackingParams {
  double loose_error_mps = 1.0;  ///< tight -> loose when |SPEED_REF - SPEED_MEAS| exceeds it
  double tight_hold_s = 0.5;     ///< loose -> tight after this long with no loose cause
  double saturation_s = 0.2;     ///< a pedal saturated against the error this long: loose
  /// ... or the LIN_ACCEL / LIN_DECEL cut against an error larger than this (smaller ones are
  /// what tracking at the limit leaves anyway)
  double cut_error_mps = 0.1;
};

struct SpeedControlParams {
  double kp_per_s = 3.0;            ///< accel feedback per m/s of speed error
  double feedforward_lead_s = 0.08; ///< a_ff = a_ref + lead * d(a_ref)/dt (the residual lag)
  double powertrain_lag_s = 0.25;   ///< assumed first-order lag of the axle torque behind its demand
  double brake_lag_s = 0.1;         ///< assumed first-order lag of the brake torque behind its command
  double torque_response_s = 0.03;  ///< the lag the commands compensate the actuators' lags down to
  double ki_per_s2 = 0.6;           ///< integral gain
  double integral_limit_mps2 = 1.0; ///< |integrator| bound
  double air_density_kgpm3 = 1.225; ///< rho in the drag 0.5 * rho * CdA * v^2
  double coast_band_n = 200.0;      ///< pedal switches when the wanted force crosses +-band
  double roll_speed_mps = 0.1;      ///< rolling resistance fades in over |v| < this
  double accel_filter_s = 0.1;      ///< time constant of the filtered derivative ACCEL_MEAS
  double grade_filter_s = 0.3;      ///< time constant of the grade estimate
  double grade_min_speed_mps = 0.1; ///< below this |speed| the estimate runs only with the brake released
  double max_grade = 0.3;           ///< |sin(grade)| bound of the estimate
  bool wheel_speed_signed = true;   ///< false: wheel speeds taken as |w|, sign from the gear
  /// m_light / vehicle mass_kg: the lightest car the LIN_ACCEL cut assumes until the car shows,
  /// at the cut, that it is heavier (accel_limiter.hpp)
  double light_mass_ratio = 0.85;
};

struct StandstillParams {
  double stop_speed_mps = 0.15;          ///< |speed| below which the car counts as stopped
  double hold_brake_torque_nm = 1600.0;  ///< brake torque held at standstill
  double hold_apply_rate_nmps = 4000.0;  ///< how fast the brake rises to the hold torque
  double launch_release_s = 0.0;         ///< the hold decays to 0 over this long at a launch (0: at once)
                                         ///< (slope unknown; a known one is held as it needs)
  double rollback_speed_mps = 0.05;      ///< rolling against the gear faster: the hold returns
};

struct ShiftParams {
  double brake_settle_s = 0.2;   ///< held at standstill this long before a shift is sent
  double shift_timeout_s = 3.0;  ///< shift not confirmed by 0x067 this long: give up, retry
};

struct SteeringParams {
  double yaw_min_speed_mps = 1.0;         ///< yaw rate -> curvature uses max(|v|, this)
  double yaw_feedback_ki_per_s = 2.0;     ///< integral yaw-rate feedback (0 = off)
  double yaw_feedback_limit_1pm = 0.01;   ///< |feedback curvature| bound
  double yaw_feedback_min_speed_mps = 3.0; ///< feedback held below this |speed|
  double yaw_feedback_model_lag_s = 0.18;  ///< steering + yaw lag the feedback expects
  double lead_time_s = 0.16;              ///< curvature lead against the steering lag
  /// LAT_ACCEL on the measured motion: the curvature bound's trim grows at this rate times the
  /// excess of |yaw rate x speed| over LAT_ACCEL (0 = off)
  double lat_accel_feedback_per_s = 4.0;
};

struct SupervisorParams {
  double clear_grace_s = 0.2; ///< module OVERRIDE bits ignored this long after a CLEAR
  /// Shutdown of a host that stops stepping the core (ulc_node): cycles of letting go, with
  /// EN=0 frames, before it falls silent. The core itself never stops a started stream.
  int release_cycles = 5;
  /// true: COUNT +1 per command frame, which arms the modules' watchdog counter (spec 7): an
  /// unintended EN 1 -> 0 (a driver override while moving) then brakes with 925 N-m until a
  /// pedal is pressed and all commands are ignored until OK. false: COUNT held constant, the
  /// counter stays off; a driver override just hands control back. docs/parameters.md.
  bool watchdog_counter = true;
};

struct ControllerParams {
  TimingParams timing;
  TimeoutParams timeouts;
  ConfigDefaults defaults;
  SpeedReferenceParams speed_reference;
  TrackingParams tracking;
  SpeedControlParams speed_control;
  StandstillParams standstill;
  ShiftParams shift;
  SteeringParams steering;
  SupervisorParams supervisor;
};

}  // namespace ulc::params

#pragma once
// The vocabulary of the controller's contract, shared by every stage: Inputs (what goes into
// one 20 ms step), the reasons, modes and limits a step reports, and the counters. io.hpp adds
// Outputs and Diagnostics, which hold each stage's result struct; include that one.
//
// Plain data only. Nothing here knows about bytes, sockets or clocks.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "ulc/dbw/messages.hpp"

namespace ulc::core {

/// Age of a message that has never been received.
inline constexpr double kNeverReceived = std::numeric_limits<double>::infinity();

/// The latest value of one message and how old it is at the time of the step.
template <class Msg>
struct Stamped {
  Msg msg{};
  double age_s = kNeverReceived;  ///< now - receive time of msg, seconds; infinity if never
  std::uint32_t count = 0;        ///< frames received so far; a change marks a new frame
};

/// What senders other than this ULC command on the bus. Any of these with EN set and fresh
/// means another source is driving that actuator: the ULC yields (preemption).
struct ForeignCommands {
  Stamped<dbw::SteeringCmd> steering;  ///< 0x064 not sent by this ULC
  Stamped<dbw::BrakeCmd> brake;        ///< 0x060 not sent by this ULC
  Stamped<dbw::ThrottleCmd> throttle;  ///< 0x062 not sent by this ULC
  /// 0x078 not sent by this ULC: a second controller (a module's firmware ULC) is on the bus.
  Stamped<dbw::UlcReport> ulc_report;
};

struct Inputs {
  Stamped<dbw::UlcCmd> command;  ///< 0x076 from the autonomy stack
  Stamped<dbw::UlcCfg> config;   ///< 0x077 from the autonomy stack

  Stamped<dbw::SteeringReport> steering;          ///< 0x065
  Stamped<dbw::WheelSpeedReport> wheel_speed;     ///< 0x06A
  Stamped<dbw::BrakeInfoReport> brake_info;       ///< 0x074
  Stamped<dbw::ThrottleInfoReport> throttle_info;  ///< 0x075
  Stamped<dbw::BrakeReport> brake;                ///< 0x061
  Stamped<dbw::ThrottleReport> throttle;          ///< 0x063
  Stamped<dbw::GearReport> gear;                  ///< 0x067

  ForeignCommands foreign;
};

// =============================================================================================
// Outputs of one step.

/// Why an axis (steering, pedals, shift) is not sending enabled commands. kActive means it is.
/// The first reason that applies, in this order, is reported.
enum class AxisReason : std::uint8_t {
  kActive = 0,            ///< sending enabled commands
  kCommandTimeout,        ///< no ULC command 0x076 within the command timeout (TMOUT)
  kInvalidCommand,        ///< the command holds a non-finite number (library callers only)
  kNotRequested,          ///< the command's STEER / PEDALS / SHIFT bit is 0
  kOverride,              ///< a driver override is latched (OVERRIDE)
  kForeignUlc,            ///< another ULC's report 0x078 is on the bus (or was, < foreign_ulc_s)
  kPreempted,             ///< another sender is commanding this actuator (PRE_ST / PRE_PD)
  kForeignSender,         ///< another sender's frames (EN=0) are on this command's id
  kStaleSteeringReport,   ///< 0x065 older than its staleness limit
  kStaleWheelSpeed,       ///< 0x06A older than its staleness limit
  kStaleBrakeInfo,        ///< 0x074 older than its staleness limit
  kStaleThrottleInfo,     ///< 0x075 older than its staleness limit
  kStaleBrakeReport,      ///< 0x061 older than its staleness limit
  kStaleThrottleReport,   ///< 0x063 older than its staleness limit
  kStaleGearReport,       ///< 0x067 older than its staleness limit
  kInvalidVehicleReport,  ///< a fresh report holds a value outside its physical range, or a
                          ///< non-finite one (library callers only; InputField names it)
  kSteeringFault,         ///< 0x065 FLTPWR, FLTWDC, FLT1, FLT2 or FLTCAL
  kBrakeFault,            ///< 0x061 FLTWDC, FLT1, FLT2 or FLTPWR
  kThrottleFault,         ///< 0x063 FLTWDC, FLT1, FLT2 or FLTPWR
  kGearFault,             ///< 0x067 FLTBUS or REJECT = FAULT
  kSteeringModuleTimeout, ///< 0x065 TMOUT while the ULC was sending: frames are not arriving
  kBrakeModuleTimeout,    ///< 0x061 TMOUT while the ULC was sending
  kThrottleModuleTimeout, ///< 0x063 TMOUT while the ULC was sending
  kPedalsInactive,        ///< shifting needs the pedals axis (the brake holds the car)
};

constexpr const char* to_string(AxisReason r) noexcept {
  switch (r) {
    case AxisReason::kActive: return "active";
    case AxisReason::kCommandTimeout: return "command timeout";
    case AxisReason::kInvalidCommand: return "invalid command";
    case AxisReason::kNotRequested: return "not requested";
    case AxisReason::kOverride: return "driver override";
    case AxisReason::kForeignUlc: return "foreign ULC on the bus";
    case AxisReason::kPreempted: return "preempted";
    case AxisReason::kForeignSender: return "another sender on the id";
    case AxisReason::kStaleSteeringReport: return "stale steering report 0x065";
    case AxisReason::kStaleWheelSpeed: return "stale wheel speed 0x06A";
    case AxisReason::kStaleBrakeInfo: return "stale brake info 0x074";
    case AxisReason::kStaleThrottleInfo: return "stale throttle info 0x075";
    case AxisReason::kStaleBrakeReport: return "stale brake report 0x061";
    case AxisReason::kStaleThrottleReport: return "stale throttle report 0x063";
    case AxisReason::kStaleGearReport: return "stale gear report 0x067";
    case AxisReason::kInvalidVehicleReport: return "implausible vehicle report";
    case AxisReason::kSteeringFault: return "steering module fault";
    case AxisReason::kBrakeFault: return "brake module fault";
    case AxisReason::kThrottleFault: return "throttle module fault";
    case AxisReason::kGearFault: return "gear module fault";
    case AxisReason::kSteeringModuleTimeout: return "steering module timeout";
    case AxisReason::kBrakeModuleTimeout: return "brake module timeout";
    case AxisReason::kThrottleModuleTimeout: return "throttle module timeout";
    case AxisReason::kPedalsInactive: return "pedals inactive";
  }
  return "unknown";
}

/// A vehicle report value the core reads, for naming the one found implausible (outside the
/// physical range its wire field can carry, or not finite: supervisor.hpp).
enum class InputField : std::uint8_t {
  kNone = 0,
  kSteeringAngle,  ///< 0x065 ANGLE, [-3276.8, 3276.7] deg
  kSteeringSpeed,  ///< 0x065 SPEED, [0, 655.35] km/h
  kWheelSpeed,     ///< 0x06A FL, FR, RL, RR, [-327.68, 327.67] rad/s
  kBrakeTorque,    ///< 0x074 BRKTRQA, [0, 12282] N-m
  kAxleTorque,     ///< 0x075 AXLTRQ, [-25600, 25598.4375] N-m
};

constexpr const char* to_string(InputField f) noexcept {
  switch (f) {
    case InputField::kNone: return "none";
    case InputField::kSteeringAngle: return "0x065 ANGLE";
    case InputField::kSteeringSpeed: return "0x065 SPEED";
    case InputField::kWheelSpeed: return "0x06A wheel speed";
    case InputField::kBrakeTorque: return "0x074 BRKTRQA";
    case InputField::kAxleTorque: return "0x075 AXLTRQ";
  }
  return "unknown";
}

/// Speed tracking mode, reported in MODE (0 loose, 1 tight).
enum class TrackingMode : std::uint8_t { kLoose = 0, kTight = 1 };

/// Why tracking is loose (kNone while tight): the cause that holds now, or the last one that
/// held, since loose tracking lasts tight_hold_s after its cause ends.
enum class LooseReason : std::uint8_t {
  kNone = 0,
  kPedalsInactive,  ///< the pedals axis is not active: SPEED_REF follows the measured speed
  kEngaging,        ///< the pedals axis (re)engaged (after TMOUT, an override, a preemption...)
  kSaturated,       ///< throttle or brake saturated, or the acceleration asked for cut to
                    ///< LIN_ACCEL / LIN_DECEL, against the speed error for saturation_s
  kSpeedError,      ///< |SPEED_REF - SPEED_MEAS| exceeded loose_error_mps
};

constexpr const char* to_string(TrackingMode m) noexcept {
  return m == TrackingMode::kTight ? "tight" : "loose";
}

constexpr const char* to_string(LooseReason r) noexcept {
  switch (r) {
    case LooseReason::kNone: return "none";
    case LooseReason::kPedalsInactive: return "pedals inactive";
    case LooseReason::kEngaging: return "engaging";
    case LooseReason::kSaturated: return "saturated against the error";
    case LooseReason::kSpeedError: return "speed error beyond threshold";
  }
  return "unknown";
}

/// What the longitudinal controller is doing.
enum class LonState : std::uint8_t {
  kInactive = 0,  ///< pedals axis not active
  kDriving,       ///< speed control: throttle or brake from the inverse model
  kHolding,       ///< at standstill, brake held at hold_brake_torque_nm
  kLaunching,     ///< leaving the hold: the brake releases as drive torque builds
};

constexpr const char* to_string(LonState s) noexcept {
  switch (s) {
    case LonState::kInactive: return "inactive";
    case LonState::kDriving: return "driving";
    case LonState::kHolding: return "holding";
    case LonState::kLaunching: return "launching";
  }
  return "unknown";
}

/// How the step's dt was obtained from consecutive now_ns.
enum class TimeStep : std::uint8_t {
  kNominal = 0,  ///< 0 < dt <= max_dt_s: used as is
  kFirst,        ///< first step after construction or reset(): dt = period_s
  kRepeated,     ///< now_ns equal to the previous step: dt = 0, nothing integrates
  kBackwards,    ///< now_ns before the previous step: dt = 0, nothing integrates
  kGap,          ///< dt > max_dt_s: dynamic state re-anchored to the measurements
};

constexpr const char* to_string(TimeStep t) noexcept {
  switch (t) {
    case TimeStep::kNominal: return "nominal";
    case TimeStep::kFirst: return "first";
    case TimeStep::kRepeated: return "repeated";
    case TimeStep::kBackwards: return "backwards";
    case TimeStep::kGap: return "gap";
  }
  return "unknown";
}

/// The time stage's result: the dt the step integrates with and how it was obtained.
struct StepTiming {
  double dt_s = 0.0;  ///< the dt the step integrated with
  TimeStep step = TimeStep::kFirst;
};

/// Every limit or substitution the core can apply. Each is a small pure check that says whether
/// it acted; Diagnostics::limits holds this step's flags and Counters::limits their totals.
enum class Limit : std::uint8_t {
  kLinVelSaturated = 0,   ///< LIN_VEL outside [-7, 45] m/s
  kLinAccelSaturated,     ///< LIN_ACCEL outside [0.3, 3.0] m/s^2
  kLinAccelDefaulted,     ///< LIN_ACCEL 0 or config timed out: the speed-dependent table
  kLinDecelSaturated,     ///< LIN_DECEL outside [0.3, 6.0] m/s^2
  kLinDecelDefaulted,     ///< LIN_DECEL 0 or config timed out: 1.5 m/s^2
  kLatAccelSaturated,     ///< LAT_ACCEL outside [1.0, 12.75] m/s^2
  kLatAccelDefaulted,     ///< LAT_ACCEL 0 or config timed out: 4.0 m/s^2
  kAngAccelSaturated,     ///< ANG_ACCEL outside [0.5, 5.1] rad/s^2
  kAngAccelDefaulted,     ///< ANG_ACCEL 0 or config timed out: 1.0 rad/s^2
  kTargetGatedByGear,     ///< LIN_VEL's direction needs another gear: target held at 0
  kSpeedRefAccel,         ///< SPEED_REF slope cut to LIN_ACCEL
  kSpeedRefDecel,         ///< SPEED_REF slope cut to LIN_DECEL
  kSpeedRefJerk,          ///< ACCEL_REF change cut to the jerk limit
  kCurvatureLatAccel,     ///< |curvature| cut to LAT_ACCEL / v^2 (MAX_ANG)
  kCurvatureAngAccel,     ///< curvature rate cut to ANG_ACCEL / v (MAX_RATE)
  kSteeringAngleCap,      ///< steering-wheel angle cut to the physical maximum
  kSteeringRateCap,       ///< steering-wheel angle change cut to SVEL
  kYawFeedbackClamp,      ///< yaw-rate feedback correction at its limit
  kAccelCommandClamp,     ///< acceleration command (feedforward + feedback) cut to LIN_ACCEL /
                          ///< LIN_DECEL: the car itself must respect them, not only SPEED_REF
  kThrottleSaturated,     ///< wanted drive torque above T_max(v)
  kBrakeSaturated,        ///< wanted brake torque above max_brake_torque_nm
  kAntiWindup,            ///< speed integrator held (saturation or its own limit)
  kGradeClamp,            ///< grade estimate at +-max_grade
  kOutputGuard,           ///< the output guard changed a command frame (output_guard.hpp): a
                          ///< bound the stages before it missed
  kCount
};
inline constexpr std::size_t kLimitCount = static_cast<std::size_t>(Limit::kCount);

constexpr const char* to_string(Limit l) noexcept {
  switch (l) {
    case Limit::kLinVelSaturated: return "LIN_VEL saturated";
    case Limit::kLinAccelSaturated: return "LIN_ACCEL saturated";
    case Limit::kLinAccelDefaulted: return "LIN_ACCEL defaulted";
    case Limit::kLinDecelSaturated: return "LIN_DECEL saturated";
    case Limit::kLinDecelDefaulted: return "LIN_DECEL defaulted";
    case Limit::kLatAccelSaturated: return "LAT_ACCEL saturated";
    case Limit::kLatAccelDefaulted: return "LAT_ACCEL defaulted";
    case Limit::kAngAccelSaturated: return "ANG_ACCEL saturated";
    case Limit::kAngAccelDefaulted: return "ANG_ACCEL defaulted";
    case Limit::kTargetGatedByGear: return "target gated by gear";
    case Limit::kSpeedRefAccel: return "SPEED_REF LIN_ACCEL limit";
    case Limit::kSpeedRefDecel: return "SPEED_REF LIN_DECEL limit";
    case Limit::kSpeedRefJerk: return "SPEED_REF jerk limit";
    case Limit::kCurvatureLatAccel: return "curvature LAT_ACCEL limit";
    case Limit::kCurvatureAngAccel: return "curvature ANG_ACCEL limit";
    case Limit::kSteeringAngleCap: return "steering angle cap";
    case Limit::kSteeringRateCap: return "steering rate cap";
    case Limit::kYawFeedbackClamp: return "yaw feedback clamp";
    case Limit::kAccelCommandClamp: return "acceleration command LIN_ACCEL/LIN_DECEL clamp";
    case Limit::kThrottleSaturated: return "throttle saturated";
    case Limit::kBrakeSaturated: return "brake saturated";
    case Limit::kAntiWindup: return "anti-windup";
    case Limit::kGradeClamp: return "grade clamp";
    case Limit::kOutputGuard: return "output guard";
    case Limit::kCount: break;
  }
  return "unknown";
}

/// This step's limit flags, indexed by Limit: bit k of `bits` is Limit k (one word: cleared,
/// tested and counted without a loop over the flags).
struct LimitFlags {
  static_assert(kLimitCount <= 64, "one bit per Limit in a 64-bit word");
  std::uint64_t bits = 0;

  bool operator[](Limit l) const noexcept { return ((bits >> static_cast<unsigned>(l)) & 1U) != 0; }
  void set(Limit l, bool a = true) noexcept { bits |= static_cast<std::uint64_t>(a) << static_cast<unsigned>(l); }
  bool any() const noexcept { return bits != 0; }
};

/// State of one axis this step.
struct AxisStatus {
  bool active = false;                        ///< enabled commands are being sent
  AxisReason reason = AxisReason::kCommandTimeout;  ///< kActive when active
};

/// Totals since construction or reset(). Counts of events (transitions), not of steps spent in
/// a state, except where the name says steps or frames.
struct Counters {
  std::uint64_t steps = 0;
  std::array<std::uint64_t, kLimitCount> limits{};  ///< steps in which each Limit acted
  std::uint32_t command_timeouts = 0;      ///< fresh -> timed out transitions of 0x076
  std::uint32_t config_timeouts = 0;       ///< fresh -> timed out transitions of 0x077
  std::uint32_t overrides_latched = 0;     ///< OVERRIDE 0 -> 1
  std::uint32_t overrides_cleared = 0;     ///< OVERRIDE 1 -> 0 by CLEAR
  std::uint32_t clears_forwarded = 0;      ///< steps in which CLEAR went out to the modules
  std::uint32_t steering_preemptions = 0;  ///< PRE_ST 0 -> 1
  std::uint32_t pedal_preemptions = 0;     ///< PRE_PD 0 -> 1
  std::uint32_t loose_entries = 0;         ///< tight -> loose transitions
  std::uint32_t module_faults = 0;         ///< axis disabled by a module fault or module TMOUT
  std::uint32_t stale_reports = 0;         ///< axis disabled by a stale vehicle report
  std::uint32_t invalid_inputs = 0;        ///< steps with a non-finite input value
  std::uint32_t time_anomalies = 0;        ///< steps with TimeStep kRepeated/kBackwards/kGap
  std::uint32_t shifts_requested = 0;      ///< gear shifts started
  std::uint32_t shifts_completed = 0;      ///< gear shifts confirmed by 0x067
  std::uint32_t shifts_timed_out = 0;      ///< gear shifts not confirmed within shift_timeout_s
  std::uint64_t steering_frames = 0;       ///< 0x064 frames sent
  std::uint64_t brake_frames = 0;          ///< 0x060 frames sent
  std::uint64_t throttle_frames = 0;       ///< 0x062 frames sent
  std::uint64_t gear_frames = 0;           ///< 0x066 frames sent
};

}  // namespace ulc::core

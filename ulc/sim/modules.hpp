#pragma once
// The behaviour of the Dataspeed DBW modules, spec sections 5 and 7, as small state machines
// on typed commands. VirtualPacifica feeds them decoded frames and driver inputs once per
// 1 ms step and builds the reports from their state.
//
// CommandGate: enable, driver override and command timeout of one commanded module
// (steering 0x064, brake 0x060, throttle 0x062). With T = 100 ms:
//   fresh       a command arrived within the last T (elapsed > T is a timeout)
//   TMOUT       set when the commands stop for more than T, cleared by the next command
//               (0 at power-up: nothing has timed out yet)
//   OVERRIDE    latched while the driver acts above the module's threshold (steering torque,
//               pedal) unless the fresh command says IGNORE; cleared by CLEAR or by a rising
//               edge of EN (after a timeout the next EN=1 counts as a rising edge)
//   enabled     fresh and EN and not OVERRIDE and not blocked by a fault
//   unintended  enabled -> disabled without the command saying EN=0 (override, timeout,
//               fault): the steering module chimes for 1 s (unless QUIET) and, with the
//               watchdog armed, it is a watchdog fault condition
// While blocked by a watchdog fault the gate still tracks freshness but ignores EN, CLEAR and
// IGNORE, and forgets EN, so that after the fault is cleared an EN=1 is a rising edge again.
//
// CounterCheck: the watchdog counter rule of spec 7.1 on one command stream. The counter is
// optional ("enabled by incrementing the COUNT bits"): a stream is armed by its first increment
// of 1..3; on an armed stream a COUNT that does not change or jumps by more than 3 (mod 256) is
// a fault condition. Two dropped frames (a jump of 3) are tolerated.
//
// Watchdog: the system-wide fault latch (FLTWDC) with the spec's fault actions: alert for 1 s,
// light braking (watchdog_brake_torque_nm, 925 N-m) until the driver acts on the brake or
// throttle pedal (not the steering wheel), all commands ignored until cleared by the OK button
// or a power cycle, except that steering keeps responding when the source is the brake or the
// throttle. A condition latches only when the vehicle is out of park or moving.
//
// GearModule: the shifter. Shifts only when nearly stopped with the brake applied; otherwise
// rejects with a reason. A driver shift latches OVERRIDE; CLEAR clears it.

#include <cstdint>

#include "ulc/dbw/messages.hpp"
#include "ulc/params/sim.hpp"

namespace ulc::sim {

inline constexpr std::int64_t kCommandTimeoutNs = 100'000'000;  ///< spec 4.1.1 and sec. 5
inline constexpr std::int64_t kReportTimeoutNs = 100'000'000;   ///< spec 7.1
inline constexpr std::int64_t kTurnSignalTimeoutNs = 200'000'000;  ///< spec 4.3
inline constexpr std::int64_t kAlertNs = 1'000'000'000;          ///< chime length, spec 5 and 7.2

struct GateCommand {
  bool en = false;
  bool clear = false;
  bool ignore = false;
};

struct GateEvents {
  bool timed_out = false;    ///< the commands stopped during this update
  bool unintended = false;   ///< enabled -> disabled without a command asking for it
};

class CommandGate {
 public:
  /// A command frame took effect at t_ns. `blocked`: a watchdog fault ignores commands.
  void command(std::int64_t t_ns, const GateCommand& c, bool blocked);

  /// Once per step after the step's commands. driver_active: driver input above the
  /// override threshold. blocked: a module or watchdog fault forbids enabling.
  GateEvents update(std::int64_t t_ns, bool driver_active, bool blocked);

  bool enabled() const { return enabled_; }
  bool override_latched() const { return override_; }
  bool timed_out() const { return timed_out_; }
  bool fresh() const { return fresh_; }
  bool ignoring() const { return fresh_ && ignore_; }
  /// The fresh command asks for EN (what the sender wants, whatever the module does).
  bool commanded() const { return fresh_ && en_; }

 private:
  bool have_cmd_ = false;
  std::int64_t last_cmd_ns_ = 0;
  bool fresh_ = false;
  bool en_ = false;
  bool ignore_ = false;
  bool override_ = false;
  bool timed_out_ = false;
  bool enabled_ = false;
  // The inputs of the last update, and no command since it (see update()).
  bool settled_ = false;
  bool settled_driver_active_ = false;
  bool settled_blocked_ = false;
};

class CounterCheck {
 public:
  /// Returns true when COUNT breaks the rule on an armed stream.
  bool check(std::uint8_t count);
  /// Forget the last COUNT (after a timeout the next frame starts afresh); stays armed.
  void restart() { have_last_ = false; }
  /// Power-up state: unarmed.
  void reset() { *this = CounterCheck{}; }
  bool armed() const { return armed_; }

 private:
  bool have_last_ = false;
  bool armed_ = false;
  std::uint8_t last_ = 0;
};

/// WDCSRC of 0x061/0x063: what raised the watchdog fault (Dataspeed WatchdogCounter enum).
enum class WatchdogSource : std::uint8_t {
  kNone = 0,
  kOtherBrake = 1,
  kOtherThrottle = 2,
  kOtherSteering = 3,
  kBrakeCounter = 4,
  kBrakeDisabled = 5,
  kBrakeCommand = 6,
  kBrakeReport = 7,
  kThrottleCounter = 8,
  kThrottleDisabled = 9,
  kThrottleCommand = 10,
  kThrottleReport = 11,
  kSteeringCounter = 12,
  kSteeringDisabled = 13,
  kSteeringCommand = 14,
  kSteeringReport = 15,
};

/// The three commanded modules, also the index of their per-module state.
enum class Axis : std::uint8_t { kSteering = 0, kBrake = 1, kThrottle = 2 };

/// The watchdog source for a condition on an axis.
enum class WatchdogCondition : std::uint8_t { kCounter, kDisabled, kCommand, kReport };
WatchdogSource watchdog_source(Axis axis, WatchdogCondition condition);

class Watchdog {
 public:
  /// A fault condition at t_ns. Latches (returns true) only when none is latched yet and the
  /// vehicle is out of park or moving.
  bool raise(WatchdogSource source, std::int64_t t_ns, bool vehicle_active);
  /// The driver acted on the brake or throttle pedal: the fault braking stops.
  void driver_on_pedals() { braking_ = false; }
  /// OK button or power cycle.
  void clear() { *this = Watchdog{}; }

  bool faulted() const { return faulted_; }
  WatchdogSource source() const { return source_; }
  bool braking() const { return braking_; }
  bool alert(std::int64_t t_ns) const { return faulted_ && t_ns < alert_until_ns_; }
  /// Commands to this axis are ignored: all axes, except steering for a brake/throttle source.
  bool blocks(Axis axis) const;

 private:
  bool faulted_ = false;
  bool braking_ = false;
  WatchdogSource source_ = WatchdogSource::kNone;
  std::int64_t alert_until_ns_ = 0;
};

// Inline: called for every axis in every 1 ms step of the simulator.
inline GateEvents CommandGate::update(std::int64_t t_ns, bool driver_active, bool blocked) {
  GateEvents ev;
  const bool timeout = have_cmd_ && t_ns - last_cmd_ns_ > kCommandTimeoutNs;
  // An update is idempotent: with the inputs of the last one, no command since and no timeout
  // it would change nothing and report nothing (the common step between two commands).
  if (!timeout && settled_ && driver_active == settled_driver_active_ &&
      blocked == settled_blocked_) {
    return ev;
  }
  settled_ = true;
  settled_driver_active_ = driver_active;
  settled_blocked_ = blocked;
  if (timeout) {
    have_cmd_ = false;
    fresh_ = false;
    en_ = false;
    ignore_ = false;
    timed_out_ = true;
    ev.timed_out = true;
  }
  if (driver_active && !ignoring()) {
    override_ = true;
  }
  const bool was_enabled = enabled_;
  // Bitwise on bools (the same values as && and ||, without a branch for each operand).
  enabled_ = fresh_ & en_ & !override_ & !blocked;
  // A fresh command with EN=0 is the sender's own choice; anything else is unintended.
  const bool commanded_off = fresh_ & !en_;
  ev.unintended = was_enabled & !enabled_ & !commanded_off;
  return ev;
}

inline bool Watchdog::blocks(Axis axis) const {
  if (!faulted_) {
    return false;
  }
  if (axis != Axis::kSteering) {
    return true;
  }
  switch (source_) {
    case WatchdogSource::kOtherBrake:
    case WatchdogSource::kOtherThrottle:
    case WatchdogSource::kBrakeCounter:
    case WatchdogSource::kBrakeDisabled:
    case WatchdogSource::kBrakeCommand:
    case WatchdogSource::kBrakeReport:
    case WatchdogSource::kThrottleCounter:
    case WatchdogSource::kThrottleDisabled:
    case WatchdogSource::kThrottleCommand:
    case WatchdogSource::kThrottleReport:
      return false;  // spec 7.2: steering keeps responding to a brake/throttle fault
    default:
      return true;
  }
}

/// What the transmission needs to shift.
struct ShiftConditions {
  double speed_mps = 0.0;
  double brake_torque_nm = 0.0;
};

class GearModule {
 public:
  GearModule(const params::SimParams::Modules& p, dbw::Gear initial);

  /// A 0x066 frame at t_ns. `blocked`: a watchdog fault ignores commands (REJECT = FAULT).
  void command(std::int64_t t_ns, const dbw::GearCmd& cmd, const ShiftConditions& c, bool blocked);
  /// The driver moves the shifter: latches OVERRIDE; shifts when the conditions allow.
  void driver_shift(std::int64_t t_ns, dbw::Gear gear, const ShiftConditions& c);
  /// Completes a shift in progress.
  void update(std::int64_t t_ns);
  /// Power cycle: keeps the gear the transmission is in, clears the module's state.
  void power_cycle();
  /// Puts the transmission in a gear at once (scenario set-up).
  void place(dbw::Gear gear);

  dbw::Gear gear() const { return gear_; }  ///< engaged gear (the old one during a shift)
  dbw::Gear last_command() const { return last_cmd_; }
  dbw::GearReject reject() const { return reject_; }
  bool override_latched() const { return override_; }
  bool shifting() const { return shifting_; }

 private:
  bool can_shift(const ShiftConditions& c) const;
  void start_shift(std::int64_t t_ns, dbw::Gear target);

  params::SimParams::Modules p_;
  dbw::Gear gear_;
  dbw::Gear target_ = dbw::Gear::kNone;
  dbw::Gear last_cmd_ = dbw::Gear::kNone;
  dbw::GearReject reject_ = dbw::GearReject::kNone;
  bool override_ = false;
  bool shifting_ = false;
  std::int64_t shift_done_ns_ = 0;
};

}  // namespace ulc::sim

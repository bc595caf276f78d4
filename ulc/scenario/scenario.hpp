#pragma once
// A closed-loop scenario: what the autonomy stack commands (ULC command 0x076 and config 0x077
// over time), what the world does (road grade), what the driver does, which faults are injected,
// how long it lasts and, optionally, bounds the ULC's scores must meet.
//
// Plain data, built once by the loader (load.hpp) and then only read: the player (player.hpp)
// and the runner evaluate it as pure functions of time. Times are nanoseconds from the start of
// the scenario, on the caller's clock (simulated time in the runner and in ulc_node --sim).
// The file format is documented in docs/scenarios.md.

#include <cstdint>
#include <string>
#include <vector>

#include "ulc/dbw/descriptors.hpp"
#include "ulc/dbw/messages.hpp"

namespace ulc::scenario {

inline constexpr std::int64_t kNsPerS = 1'000'000'000;

/// A message's period from its dbw descriptor, in nanoseconds.
constexpr std::int64_t period_ns(std::uint32_t can_id) {
  return static_cast<std::int64_t>(dbw::find_descriptor(can_id)->period_ms) * 1'000'000;
}
inline constexpr std::int64_t kCommandPeriodNs = period_ns(dbw::id::kUlcCmd);  ///< 20 ms (spec 4.2.1)
inline constexpr std::int64_t kConfigPeriodNs = period_ns(dbw::id::kUlcCfg);   ///< 200 ms (spec 4.2.2)
/// Foreign senders use the steering command's rate (20 ms) for 0x064, 0x060 and 0x062 alike.
inline constexpr std::int64_t kForeignPeriodNs = period_ns(dbw::id::kSteeringCmd);
static_assert(kCommandPeriodNs == 20'000'000 && kConfigPeriodNs == 200'000'000);

/// One piece of a piecewise signal, in force from t0_ns until the next segment starts.
///   kHold:  v(t) = value
///   kRamp:  v(t) = from + (to - from) * min(1, (t - t0) / duration), then holds `to`
///   kSine:  v(t) = mean + amplitude * sin(2 pi (t - t0) / period + phase)
struct Segment {
  enum class Kind : std::uint8_t { kHold, kRamp, kSine };
  std::int64_t t0_ns = 0;
  Kind kind = Kind::kHold;
  double value = 0.0;  ///< kHold: the value; kRamp: the end value ("to")
  double from = 0.0;   ///< kRamp: the signal's value at t0 (continuity with what came before)
  std::int64_t duration_ns = 0;  ///< kRamp: time to reach `value`, > 0
  double mean = 0.0;             ///< kSine
  double amplitude = 0.0;        ///< kSine
  std::int64_t period_ns = 0;    ///< kSine, > 0
  double phase_rad = 0.0;        ///< kSine
};

/// A scalar as a function of time: segments sorted by strictly increasing t0_ns. Before the
/// first segment (or when there is none) the signal is 0.
struct Signal {
  std::vector<Segment> segments;

  /// The value at t_ns. Pure; no allocation (binary search over the segments).
  double at(std::int64_t t_ns) const noexcept;
};

/// The enable and mode bits of 0x076 from one timeline entry on (piecewise constant).
struct CommandBits {
  std::int64_t t0_ns = 0;
  bool curv = false;    ///< 1 = YAW_CMD is a curvature (1/m), 0 = a yaw rate (rad/s)
  bool park = false;
  bool shift = false;
  bool steer = false;
  bool pedals = false;
  bool clear = false;
};

/// Everything that is not a ULC frame: for the simulator (grade, driver, faults on the bus) or
/// for the player itself (command loss, foreign senders). Instantaneous events have no end;
/// the others have a start and, duration_ns later, an end (see Player).
struct Event {
  enum class Type : std::uint8_t {
    kGrade,            ///< road grade becomes `value` percent (positive uphill); instantaneous
    kDriverSteer,      ///< driver holds `value` N-m on the steering wheel (left positive)
    kDriverBrake,      ///< driver presses the brake pedal to `value` (fraction 0..1)
    kDriverThrottle,   ///< driver presses the accelerator pedal to `value` (fraction 0..1)
    kDriverShift,      ///< driver moves the shifter to `gear`; instantaneous
    kOkButton,         ///< driver presses the OK button (clears a watchdog fault); instantaneous
    kDrop,             ///< the bus drops every frame with id `can_id`
    kDelay,            ///< the bus delivers frames with id `can_id` `value` seconds late
    kCorrupt,          ///< frames with id `can_id` arrive with byte `byte` XORed by `xor_mask`
    kStallReport,      ///< the module stops sending report `can_id`
    kModuleFault,      ///< module `module` raises a fault (FLT1 in its report)
    kCutBus,           ///< nothing crosses the bus in either direction
    kFirmwareUlc,      ///< a module's firmware ULC runs: the car sends 0x078 every 20 ms
    kCommandLoss,      ///< the player stops sending 0x076 and 0x077 (autonomy stack gone)
    kForeignSteering,  ///< another sender sends 0x064, EN set, angle `value` deg (preemption)
    kForeignBrake,     ///< another sender sends 0x060, EN set, torque `value` N-m
    kForeignThrottle,  ///< another sender sends 0x062, EN set, pedal `value` fraction
  };
  enum class Module : std::uint8_t { kSteering, kBrake, kThrottle, kGear };
  /// Where a foreign sender's watchdog COUNT comes from (spec 7.1: a module checks one COUNT
  /// sequence per command id, whoever sends it).
  enum class Counter : std::uint8_t {
    kContinue,  ///< preemption-aware: each frame carries the last COUNT seen on the id, plus 1
    kOwn,       ///< naive: its own sequence from 0; taking over an armed id breaks the sequence
  };

  std::int64_t t_ns = 0;
  Type type = Type::kGrade;
  std::int64_t duration_ns = 0;  ///< 0 for instantaneous types; > 0 otherwise
  double value = 0.0;            ///< meaning set by type (see above)
  std::uint32_t can_id = 0;      ///< kDrop, kDelay, kCorrupt, kStallReport
  std::uint8_t byte = 0;         ///< kCorrupt: which payload byte, 0..7
  std::uint8_t xor_mask = 0xFF;  ///< kCorrupt: the bits flipped in it
  Module module = Module::kSteering;  ///< kModuleFault
  dbw::Gear gear = dbw::Gear::kNone;  ///< kDriverShift
  Counter counter = Counter::kContinue;  ///< kForeignSteering, kForeignBrake, kForeignThrottle
  /// kFirmwareUlc: its 0x078 reaches the bus; false: it does not, and the firmware ULC steers
  /// the steering module from inside (0x065 EN=1 that nothing on the bus commanded).
  bool reports = true;

  /// True for the types that have no end.
  bool instantaneous() const noexcept {
    return type == Type::kGrade || type == Type::kDriverShift || type == Type::kOkButton;
  }
  /// True for the types the player carries out itself (in the frames it sends).
  bool played_by_player() const noexcept {
    return type == Type::kCommandLoss || type == Type::kForeignSteering ||
           type == Type::kForeignBrake || type == Type::kForeignThrottle;
  }
};

const char* to_string(Event::Type type) noexcept;
const char* to_string(Event::Module module) noexcept;

/// A bound on one of the runner's scores for the ULC (apps/ulc_scenarios), e.g.
/// `release_time_s: {max: 0.2}`. The runner rejects metric names it does not compute.
struct Check {
  std::string metric;
  bool has_min = false;
  double min = 0.0;
  bool has_max = false;
  double max = 0.0;
};

/// The vehicle's state when the scenario starts (the runner sets the simulator's truth).
struct Initial {
  double speed_mps = 0.0;  ///< forward speed
  dbw::Gear gear = dbw::Gear::kPark;  ///< must be a driving gear when speed_mps != 0
};

struct Scenario {
  std::string name;         ///< file stem unless the file says otherwise
  std::string description;  ///< one line for tables and plots
  std::string file;         ///< where it was loaded from ("" if built in code)
  /// A fail-safe scenario: what the car does is the DBW modules' fault reaction, the same with
  /// any controller, so it is judged by its own checks (and the limits), not by the RMS ratios.
  bool fail_safe = false;
  std::int64_t duration_ns = 0;
  Initial initial;

  // 0x076: LIN_VEL and YAW_CMD as signals, the bits piecewise constant. Empty bits means the
  // autonomy stack never sends a command. Frames go out every 20 ms from bits.front().t0_ns.
  Signal lin_vel_mps;
  Signal yaw_cmd;  ///< rad/s or 1/m, as the bits in force say (curv)
  std::vector<CommandBits> bits;

  // 0x077: the four limits as the wire says them (0 = the ULC's default), piecewise constant.
  // Empty means no config is ever sent. Frames go out every 200 ms from the first entry.
  struct ConfigEntry {
    std::int64_t t0_ns = 0;
    dbw::UlcCfg cfg;
  };
  std::vector<ConfigEntry> configs;

  std::vector<Event> events;  ///< sorted by t_ns (stable: file order among equal times)
  std::vector<Check> checks;

  /// The 0x076 content at t_ns, before the first entry an all-zero command. Pure, no allocation.
  dbw::UlcCmd command_at(std::int64_t t_ns) const noexcept;
  /// The 0x077 content at t_ns (all zero = defaults before the first entry).
  dbw::UlcCfg config_at(std::int64_t t_ns) const noexcept;
  /// True when the autonomy stack sends at t_ns: after its first entry, before the end, and not
  /// within a command-loss event.
  bool commands_sent_at(std::int64_t t_ns) const noexcept;
  bool configs_sent_at(std::int64_t t_ns) const noexcept;
};

}  // namespace ulc::scenario

#pragma once
// ulc::client: the autonomy stack's side of a ULC on the bus (this project's ulc_node, or a
// module whose firmware runs the ULC) — the role dataspeed_ulc_ros plays for ROS.
//
//   ulc::client::Client ulc;
//   ulc::client::Command cmd;
//   cmd.speed_mps = 10.0;  cmd.yaw_rate_radps = 0.1;  cmd.enable_pedals = cmd.enable_steering = true;
//   const ulc::client::CommandStatus st = ulc.set_command(cmd, now_ns);   // at the stack's rate
//   if (!st.ok()) log(ulc::client::describe(st));   // names the field, its value and the range
//   // the CAN loop, every few milliseconds:
//   for (const ulc::TimedFrame& f : received) ulc.receive(f);   // 0x078 -> report()
//   for (const ulc::CanFrame& f : ulc.poll(now_ns)) send(f);      // 0x076 / 0x077 when due
//   const ulc::client::Report r = ulc.report(now_ns);             // units and ages
//
// What goes on the bus (spec 4.2.1 / 4.2.2):
//   0x076 every 20 ms: the speed, the yaw rate or curvature, the enables and CLEAR of the latest
//         accepted command. The first frame goes out at the first poll() after set_command();
//         then one every 20 ms on a fixed schedule (the ULC's own receive rate), never faster,
//         however often the stack calls set_command() (the latest command is what is sent).
//   0x077 every 200 ms with the four limits, and at once (at the next poll()) when a command
//         changes any limit; the 200 ms schedule restarts from that frame.
//   Both stop when the latest command is older than 100 ms (kCommandTimeoutNs, the ULC's own
//   receive timeout of 0x076): a stack that has gone quiet is not kept alive by its last
//   command, so the ULC reports TMOUT and releases the car, as the spec says. The next
//   set_command() resumes both at once.
//   A poll() late by less than a period keeps the schedule; one later than that restarts the
//   schedule from now (no burst of frames to catch up).
//
// What comes back (spec 4.2.3): every valid 0x078 replaces the report; a malformed one is
// counted and dropped whole (the previous report stays). Report::age_s says how old the latest
// report is; stale means older than 100 ms (five missed 20 ms reports) or never received.
// A 0x076 received from the bus is another sender's (a transport never returns its own
// frames): it is counted in Report::foreign_commands, since two stacks commanding one ULC is a
// wiring or configuration error.
//
// Limits: 0 asks the ULC for its default (spec 4.2.2); otherwise a limit must lie in the range
// the ULC accepts unsaturated. A command with a field out of range or not finite is refused
// whole: the previous command stays in force (and times out if nothing valid follows).
//
// Pure and real-time safe, like the rest of ulc/: no allocation (describe() aside), no
// exceptions, no clock reads, no I/O; time is passed in (ns on the caller's monotonic clock).

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "ulc/common/can_frame.hpp"
#include "ulc/dbw/codec.hpp"
#include "ulc/dbw/messages.hpp"

namespace ulc::client {

inline constexpr std::int64_t kCommandPeriodNs = 20'000'000;   ///< 0x076, spec 4.2.1
inline constexpr std::int64_t kConfigPeriodNs = 200'000'000;   ///< 0x077, spec 4.2.2
inline constexpr std::int64_t kCommandTimeoutNs = 100'000'000;  ///< the ULC's 0x076 timeout
inline constexpr std::int64_t kReportTimeoutNs = 100'000'000;   ///< a report older is stale

/// How the steering target is given (0x076 CURV).
enum class SteerMode : std::uint8_t {
  kYawRate,    ///< yaw_rate_radps, CURV = 0
  kCurvature,  ///< curvature_1pm, CURV = 1
};

/// The ULC's acceleration limits (0x077). 0 = the ULC's default.
struct Limits {
  double lin_accel_mps2 = 0.0;    ///< 0 (speed-dependent table) or 0.3 .. 3.0 m/s^2
  double lin_decel_mps2 = 0.0;    ///< 0 (1.5 m/s^2) or 0.3 .. 6.0 m/s^2
  double lat_accel_mps2 = 0.0;    ///< 0 (4.0 m/s^2) or 1.0 .. 12.75 m/s^2
  double ang_accel_radps2 = 0.0;  ///< 0 (1.0 rad/s^2) or 0.5 .. 5.1 rad/s^2
};

/// What the stack asks for, in physical units.
struct Command {
  double speed_mps = 0.0;  ///< target speed, -7 .. 45 m/s (negative: reverse)
  SteerMode steer_mode = SteerMode::kYawRate;
  double yaw_rate_radps = 0.0;  ///< with kYawRate: -8.192 .. 8.19175 rad/s, left positive
  double curvature_1pm = 0.0;   ///< with kCurvature: -0.1998848 .. 0.1998787 1/m, left positive
  Limits limits;
  bool enable_pedals = false;    ///< PEDALS: brake and throttle control the speed
  bool enable_steering = false;  ///< STEER: steering control
  bool enable_shifting = false;  ///< SHIFT: control of the shifter
  bool allow_park_exit = false;  ///< PARK: shifting out of park allowed
  bool clear_override = false;   ///< CLEAR: request clear of a latched driver override
};

/// Why a command was refused: the field, the value given and the range it must lie in.
struct CommandStatus {
  const char* field = nullptr;  ///< nullptr when the command was accepted
  double value = 0.0;
  double min = 0.0;
  double max = 0.0;
  bool zero_allowed = false;  ///< the field may also be 0 (a limit: the ULC's default)

  constexpr bool ok() const { return field == nullptr; }
};

/// "speed_mps = 50 is outside -7 .. 45" (allocates: for logs, not for the control loop).
std::string describe(const CommandStatus& status);

/// Checks a command without sending it.
CommandStatus check(const Command& command) noexcept;

/// The frames poll() asks the caller to send now, in order (at most one 0x076 and one 0x077).
struct DueFrames {
  std::array<CanFrame, 2> frames{};
  std::size_t count = 0;

  const CanFrame* begin() const { return frames.data(); }
  const CanFrame* end() const { return frames.data() + count; }
  bool empty() const { return count == 0; }
};

/// What receive() did with a frame.
enum class Received : std::uint8_t {
  kReport,         ///< a valid 0x078: now the report
  kRejected,       ///< a 0x078 that failed to decode: counted, dropped whole
  kForeignCommand, ///< a 0x076 from another sender: counted
  kIgnored,        ///< any other frame
};

/// The ULC's report (0x078) with its age, and what the client has sent.
struct Report {
  bool received = false;      ///< a valid 0x078 has arrived
  double age_s = 0.0;         ///< now - its receive time (infinity before the first)
  bool stale = true;          ///< never received, or older than kReportTimeoutNs
  dbw::UlcReport ulc;         ///< the latest valid report, in its units (messages.hpp)
  std::uint64_t reports = 0;  ///< valid 0x078 received
  std::uint64_t rejected = 0;  ///< malformed 0x078 dropped
  dbw::DecodeError last_error = dbw::DecodeError::kNone;  ///< why the last one was
  std::uint64_t foreign_commands = 0;  ///< 0x076 from another sender

  bool sending = false;            ///< poll() is sending (a fresh command is in force)
  double command_age_s = 0.0;      ///< now - the latest accepted set_command() (inf: none)
  double command_sent_age_s = 0.0;  ///< now - the last 0x076 poll() gave out (inf: none)
  double config_sent_age_s = 0.0;   ///< now - the last 0x077 poll() gave out (inf: none)
  std::uint64_t commands_sent = 0;  ///< 0x076 frames poll() gave out
  std::uint64_t configs_sent = 0;   ///< 0x077 frames poll() gave out
  std::uint64_t refused = 0;        ///< set_command() calls refused (check() failed)
};

class Client {
 public:
  /// Takes the command as the one to send from now on, or refuses it whole (see check()).
  CommandStatus set_command(const Command& command, std::int64_t now_ns) noexcept;

  /// The frames due at now_ns. Call it at least every few milliseconds.
  DueFrames poll(std::int64_t now_ns) noexcept;

  /// Takes one received frame (any id; only 0x078 and foreign 0x076 are read).
  Received receive(const TimedFrame& frame) noexcept;

  Report report(std::int64_t now_ns) const noexcept;

  /// The frames the accepted command turns into (what poll() sends).
  const CanFrame& command_frame() const noexcept { return cmd_frame_; }
  const CanFrame& config_frame() const noexcept { return cfg_frame_; }

 private:
  bool fresh(std::int64_t now_ns) const noexcept;

  bool have_command_ = false;
  std::int64_t command_ns_ = 0;  ///< when the latest command was accepted
  CanFrame cmd_frame_;
  CanFrame cfg_frame_;
  bool cfg_changed_ = false;  ///< a command changed the limits: send 0x077 at once

  bool sending_ = false;  ///< the schedule below is running
  std::int64_t next_cmd_ns_ = 0;
  std::int64_t next_cfg_ns_ = 0;

  Report report_{};
  bool any_cmd_sent_ = false;
  bool any_cfg_sent_ = false;
  std::int64_t cmd_sent_ns_ = 0;
  std::int64_t cfg_sent_ns_ = 0;
  std::int64_t report_ns_ = 0;
};

}  // namespace ulc::client

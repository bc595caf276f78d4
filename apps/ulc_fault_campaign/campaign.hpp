#pragma once
// The fault campaign (docs/reliability.md, "Fault campaign"): every fault the virtual Pacifica
// can inject, plus the node-side ones (clock jumps), each played at speed and at rest against
// the ULC in closed loop, and judged cycle by cycle from what the ULC sent and reported.
//
// Each case is a scenario built here in the scenario format (docs/scenarios.md): the stack
// commands steering and pedals from t = 0 (at speed: 10 m/s straight on; at rest: 0 m/s in
// Drive, the brake holding), the fault starts at kFaultStartS and lasts kFaultLengthS; where the
// spec asks for an action to recover (CLEAR for an override or a module timeout, the OK button
// for a watchdog fault) it comes at kRecoveryActionS. Verdicts, each a column of the table:
//   engaged   both axes active in the cycle before the fault (else the case proves nothing);
//   release   each axis the fault concerns sends no EN=1 from at most 100 ms + one cycle after
//             the fault became observable to the ULC (its start, or for a module timeout the
//             module's own 100 ms watchdog later), and no axis it does not concern is released;
//   reason    the reason the ULC gave when it released the axis is one the spec names for it;
//   flags     the 0x078 report shows it (TMOUT, OVERRIDE, PRE_ST or PRE_PD, or STEER/PEDALS 0;
//             for another ULC on the bus, the diagnostics name its 0x078, which ulc_node
//             prints as an error);
//   forbidden no EN=1 on a released axis while the fault (or the latch it leaves) lasts, and
//             never brake and throttle pushing together;
//   recovery  the axis is active again within kRecoveryBoundS of what ends the fault by the
//             spec (the fault's end, CLEAR, or OK; for another ULC, timeouts.foreign_ulc_s after
//             its last 0x078), and not before it.
// A fault the ULC must ride through is judged by "kept": no axis released, and the diagnostics
// show it (config loss: the config timeout with the defaults in force; a clock jump: the time
// anomaly, TimeStep kGap or kBackwards).

#include <cstdint>
#include <string>
#include <vector>

#include "ulc/core/io.hpp"
#include "ulc/params/controller.hpp"
#include "ulc/params/sim.hpp"
#include "ulc/params/vehicle.hpp"

namespace ulc::campaign {

inline constexpr double kFaultStartS = 3.0;
inline constexpr double kFaultLengthS = 1.0;
inline constexpr double kRecoveryActionS = 5.0;
inline constexpr double kDurationS = 8.0;
inline constexpr double kReleaseBoundS = 0.1 + 0.02;  ///< 100 ms + one 20 ms cycle
inline constexpr double kRecoveryBoundS = 1.0;

/// kForeignUlc: diag.supervisor.foreign_ulc_present with foreign_ulc_id 0x078 (0x078 has no bit
/// for it; ulc_node prints the error from these).
enum class Flag : std::uint8_t { kNone, kTmout, kOverride, kPreSt, kPrePd, kForeignUlc };
/// What ends the fault by the spec: its end, CLEAR with the OK button (a latch or a watchdog
/// fault), or timeouts.foreign_ulc_s after its end (another ULC's last 0x078).
enum class Recovery : std::uint8_t { kFaultEnd, kClearAndOk, kForeignUlcGone };
enum class ClockJump : std::uint8_t { kNone, kForward, kBackward };

struct FaultCase {
  std::string name;         ///< e.g. "command_loss"
  std::string description;  ///< what is injected, for the table
  std::string event;        ///< the scenario event (a YAML flow mapping without t_s), or ""
  bool steering = false;    ///< the fault concerns the steering axis
  bool pedals = false;      ///< the fault concerns the pedals axis
  std::vector<core::AxisReason> steering_reasons;  ///< acceptable reasons on release
  std::vector<core::AxisReason> pedal_reasons;
  Flag flag = Flag::kNone;
  Recovery recovery = Recovery::kFaultEnd;
  double observable_after_s = 0.0;  ///< when the ULC can first see the fault, after its start
  double reports_again_after_s = 0.0;  ///< > 0: the report flows again this long after the start
  ClockJump jump = ClockJump::kNone;
  bool ride_through = false;  ///< the ULC must keep both axes (config loss, clock jumps)
};

/// Every case, in table order.
std::vector<FaultCase> all_cases();

struct Verdict {
  bool ok = true;
  std::string text;  ///< "ok", a number, or what failed
};

struct CaseResult {
  std::string name;
  std::string description;
  bool at_speed = false;
  Verdict engaged, release, reason, flags, forbidden, recovery;
  double release_s = -1.0;   ///< from observable to the first cycle without EN=1 (worst axis)
  double recovery_s = -1.0;  ///< from the recovery action to active again (worst axis)
  bool pass() const {
    return engaged.ok && release.ok && reason.ok && flags.ok && forbidden.ok && recovery.ok;
  }
};

struct Setup {
  params::VehicleParams vehicle;
  params::SimParams sim;
  params::ControllerParams controller;
  std::uint64_t seed = 1;
};

/// Plays one case (at speed or at rest) and judges it.
CaseResult run_case(const FaultCase& c, bool at_speed, const Setup& setup);

/// The markdown table of the results (one row per case and condition) and a closing count line.
std::string markdown_table(const std::vector<CaseResult>& results);

}  // namespace ulc::campaign

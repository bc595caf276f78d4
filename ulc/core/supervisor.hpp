#pragma once
// The supervisor: which axes may send enabled commands this step, and why not.
//
// Freshness: a message is fresh while 0 <= age <= its limit (params::TimeoutParams); a NaN or
// infinite age is stale. Command older than 100 ms: TMOUT, every axis released. Config older
// than 1 s: the defaults apply (command_intake).
//
// Override: OVERRIDE of a fresh 0x065, 0x061, 0x063 or 0x067 latches the ULC's OVERRIDE and
// releases every axis. CLEAR in a new (COUNT changed since the last step) and fresh command
// clears the latch and is forwarded to the modules (CLEAR bit in every frame sent that step);
// for clear_grace_s after it the modules' OVERRIDE bits are ignored, so their own latches have
// time to clear before they could re-latch ours.
//
// Preemption: a foreign 0x064 (0x060 or 0x062) with EN set and 0 <= age <= foreign_command_s
// preempts steering (pedals) until foreign_command_s after that frame was received, i.e. until
// the other sender has been silent for foreign_command_s, or until it sends a disabling frame
// (EN=0: it lets go, the window ends when that frame arrived). PRE_ST (PRE_PD) is set when the
// axis would otherwise be active. A foreign frame with EN=0 does not preempt, but two senders
// cannot share an id: the axis stays off (kForeignSender) and the ULC silent on that id while
// the other sender may still be there: for foreign_release_s after its EN=0 frame (it would
// send the next one within a period), for foreign_command_s after an EN=1 frame.
// foreign_release_s (50 ms) is below the modules' 100 ms command timeout: after a sender lets
// go with EN=0 the ULC's stream resumes, continuing the id's COUNT (Controller), before the
// module's watchdog sees the id fall silent (spec 7.1, which would latch FLTWDC). Preemption is
// kept per id (brake_preempted, throttle_preempted) so that the Controller silences only the id
// another sender uses; pedals_preempted, either of them, releases the pedals axis.
//
// Another ULC: a fresh 0x078 that this ULC did not send (Inputs::foreign.ulc_report, age
// 0 <= age <= foreign_ulc_s) means a second controller, e.g. a module's firmware ULC, answers
// 0x076 too. Every axis refuses to enable (kForeignUlc) while it is there and for foreign_ulc_s
// after its last 0x078; foreign_ulc_present says so. The other sign: a fresh module report
// (0x065, 0x061, 0x063) with EN=1 when neither this ULC (Supervisor::sent) nor a foreign sender
// on that id has sent an EN=1 frame within module_enable_s before the report was received:
// something the bus does not show enabled the module, as a firmware ULC does with its own
// module. It refuses every axis for foreign_ulc_s after the last such report, like a 0x078;
// foreign_ulc_id names the frame that showed the other ULC. A report back after a gap counts
// once it has been fresh again for module_enable_s (a delayed frame carries old news); a clock
// jump moves the times of this ULC's frames with it.
//
// Module faults: FLTPWR, FLTWDC, FLT1, FLT2, FLTCAL of 0x065 disable steering (FLTWDC not when
// a fresh 0x061/0x063 names the brake or throttle as its source, WDCSRC: spec 7.2 keeps
// steering responding then); FLTWDC, FLT1,
// FLT2, FLTPWR of 0x061 or 0x063 disable the pedals; FLTBUS or REJECT = FAULT of 0x067 disable
// shifting. A module's TMOUT bit is expected while the ULC is not sending to it; once the ULC
// has sent enabled frames for module_timeout_grace_s, TMOUT means its frames are not arriving:
// the axis is released and stays so until its request bit is cleared or CLEAR arrives.
//
// Plausibility: every vehicle report value the core reads must lie in the physical range its
// wire field can carry (core::InputField lists them with their ranges), so a decoded frame always
// passes and a library caller's absurd value (+-1e300, NaN, inf) cannot reach the arithmetic: a
// fresh report outside it releases the axes that need it (kInvalidVehicleReport) and names the
// field (SupervisorResult::implausible). The command's LIN_VEL and YAW_CMD need only be finite:
// they are requests, saturated by the intake and the curvature limits.
//
// Reasons are checked in the order of core::AxisReason; the first that applies is reported.

#include <cstdint>

#include "ulc/core/types.hpp"
#include "ulc/params/controller.hpp"

namespace ulc::core {

struct SupervisorResult {
  bool command_fresh = false;
  bool command_new = false;     ///< COUNT changed since the last step
  bool command_valid = false;   ///< LIN_VEL and YAW_CMD finite
  bool config_fresh = false;
  bool override_latched = false;
  bool clear_forward = false;   ///< CLEAR goes out this step
  bool steering_preempted = false;  ///< a foreign 0x064 is active
  bool pedals_preempted = false;    ///< a foreign 0x060 or 0x062 is active (brake or throttle)
  bool brake_preempted = false;     ///< a foreign 0x060 is active
  bool throttle_preempted = false;  ///< a foreign 0x062 is active
  bool foreign_steering_present = false;  ///< a foreign 0x064 (any EN) is fresh
  bool foreign_brake_present = false;     ///< a foreign 0x060 (any EN) is fresh
  bool foreign_throttle_present = false;  ///< a foreign 0x062 (any EN) is fresh
  bool foreign_ulc_present = false;  ///< another ULC's sign is younger than foreign_ulc_s
  /// The id of the frame that last showed another ULC: 0x078, or 0x065 / 0x061 / 0x063
  /// reporting EN=1 that nothing on the bus commanded; 0 when none is present.
  std::uint32_t foreign_ulc_id = 0;
  bool wheel_speed_fresh = false;   ///< 0x06A fresh and finite
  bool steering_report_fresh = false;  ///< 0x065 fresh and finite
  bool brake_info_fresh = false;
  bool throttle_info_fresh = false;
  bool gear_report_fresh = false;
  bool invalid_input = false;   ///< some fresh input held a non-finite or implausible number
  InputField implausible = InputField::kNone;  ///< the first implausible report value
  AxisStatus steering;
  AxisStatus pedals;
  AxisStatus shift;
  // Events this step, for the counters.
  bool override_latched_now = false;
  bool override_cleared_now = false;
};

class Supervisor {
 public:
  /// The preemption window of one foreign command id.
  struct ForeignWindow {
    bool seen = false;          ///< an enabled foreign frame has been seen
    std::int64_t until_ns = 0;  ///< preempted while now < this
    std::int64_t enabled_ns = 0;  ///< when the last enabled foreign frame was received
  };

  /// One module's EN as this ULC commanded it and as its report shows it.
  struct EnableWatch {
    bool sent = false;          ///< this ULC has sent an EN=1 frame on the id
    std::int64_t sent_ns = 0;   ///< when it sent the last one
    bool was_fresh = false;     ///< the report was fresh in the last update
    bool gap = false;           ///< the report has been stale at some time
    std::int64_t back_ns = 0;   ///< when it became fresh again
  };

  explicit Supervisor(const params::ControllerParams& p) noexcept;

  /// dt: this step's dt (0 on a repeated timestamp). The result's axes are final.
  SupervisorResult update(const Inputs& in, std::int64_t now_ns, double dt) noexcept;

  /// What the Controller sent this step: EN=1 on 0x064, 0x060, 0x062 (for the other-ULC sign).
  void sent(bool steering_en, bool brake_en, bool throttle_en, std::int64_t now_ns) noexcept;

  void reset() noexcept;

 private:
  params::TimeoutParams t_;
  std::int64_t clear_grace_ns_;      ///< supervisor.clear_grace_s in ns
  std::int64_t enable_window_ns_;    ///< t_.module_enable_s in ns
  std::int64_t foreign_command_ns_;  ///< t_.foreign_command_s in ns
  std::int64_t foreign_ulc_ns_;      ///< t_.foreign_ulc_s in ns

  struct State {
    bool have_command_count = false;
    std::uint32_t last_command_count = 0;
    bool override_latched = false;
    bool grace_active = false;
    std::int64_t grace_until_ns = 0;
    ForeignWindow steering_preempt;  // 0x064
    ForeignWindow brake_preempt;     // 0x060
    ForeignWindow throttle_preempt;  // 0x062
    double steering_active_s = 0.0;  // time the steering axis has been continuously active
    double pedals_active_s = 0.0;
    EnableWatch steering_watch;  // 0x064 sent / 0x065 reported
    EnableWatch brake_watch;     // 0x060 / 0x061
    EnableWatch throttle_watch;  // 0x062 / 0x063
    bool have_now = false;  // the time of the last update
    std::int64_t last_now_ns = 0;
    // Another ULC shown by a module's unexplained EN=1: refused while now < this.
    bool unexplained_enable_seen = false;
    std::int64_t unexplained_enable_until_ns = 0;
    std::uint32_t unexplained_enable_id = 0;
    bool steering_module_timeout = false;  // latched
    bool brake_module_timeout = false;
    bool throttle_module_timeout = false;
  };
  State s_;
};

}  // namespace ulc::core

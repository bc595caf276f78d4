#pragma once
// Gear: which way the car may drive, and shifting when SHIFT (and, out of park, PARK) allow.
//
// Direction the target asks for: LIN_VEL > 0 -> forward (D or L), < 0 -> reverse (R), 0 -> any.
// Target gating (every step, whether or not shifting is enabled):
//   gear D or L: v_target = max(v_cmd, 0);  R: v_target = min(v_cmd, 0);  else v_target = 0,
// so the car never drives against its gear, and stops (and holds) where it cannot follow.
// Shifting, with the shift axis active (SHIFT set, pedals active, 0x067 fresh, no fault):
//   wanted gear = D for forward, R for reverse; leaving P needs PARK as well.
//   The gear command is sent only once the car is held at standstill (LonState kHolding with
//   the brake at the hold torque for brake_settle_s), every step until 0x067 reports the gear;
//   after shift_timeout_s of sending without confirmation the shift is dropped and retried
//   after another shift_timeout_s.

#include "ulc/dbw/messages.hpp"
#include "ulc/params/controller.hpp"

namespace ulc::core {

struct GearInput {
  bool shift_active = false;  ///< shift axis active
  bool park_allowed = false;  ///< PARK bit
  double lin_vel_mps = 0.0;   ///< saturated LIN_VEL
  dbw::Gear gear = dbw::Gear::kNone;  ///< reported gear (kNone when 0x067 is stale)
  bool held = false;          ///< held at standstill for brake_settle_s
};

struct GearOutput {
  double target_mps = 0.0;    ///< v_target after gating
  bool gated = false;         ///< the gating changed the target
  double direction = 1.0;     ///< -1 in R, else +1
  bool drive_allowed = false; ///< the gear is a drive gear
  bool send = false;          ///< put a gear command on the bus
  dbw::Gear command = dbw::Gear::kNone;
  dbw::Gear pending = dbw::Gear::kNone;  ///< gear a shift is waiting for
  bool started = false;
  bool completed = false;
  bool timed_out = false;
};

class GearManager {
 public:
  explicit GearManager(const params::ShiftParams& p) noexcept : p_(p) {}

  GearOutput update(const GearInput& in, double dt) noexcept;
  void reset() noexcept { s_ = State{}; }

 private:
  params::ShiftParams p_;
  struct State {
    dbw::Gear pending = dbw::Gear::kNone;
    double sending_s = 0.0;
    double cooldown_s = 0.0;
  };
  State s_;
};

}  // namespace ulc::core

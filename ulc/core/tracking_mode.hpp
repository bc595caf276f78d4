#pragma once
// Tight or loose speed tracking (MODE in 0x078), with hysteresis in time.
//
// Causes of loose tracking, checked every step:
//   - the pedals axis is not active, or engaged this step (after a timeout, an override, a
//     preemption, a stale report, a time gap...);
//   - the car cannot make up the speed error, for saturation_s: a pedal saturated against it
//     (throttle at T_max(v) while the car is slower than SPEED_REF, brake at its maximum while
//     faster), or the acceleration asked for cut to LIN_ACCEL / LIN_DECEL against it (the car
//     itself must respect them, so it may not catch up faster);
//   - |SPEED_REF - SPEED_MEAS| > loose_error_mps.
// Any cause -> loose at once. Tight again once no cause has held for tight_hold_s.
// In loose mode the controller re-anchors SPEED_REF to SPEED_MEAS before each ramp step, so
// after any disturbance the reference restarts from where the car is, instead of lunging to
// catch up with where it should have been.

#include "ulc/core/types.hpp"
#include "ulc/params/controller.hpp"

namespace ulc::core {

struct TrackingInputs {
  bool pedals_active = false;
  bool engaged = false;     ///< the pedals axis became active this step
  bool saturated = false;   ///< a pedal or the LIN_ACCEL/LIN_DECEL cut acted against the error last step
  double speed_error_mps = 0.0;  ///< SPEED_REF (before this step's ramp) - SPEED_MEAS
};

class TrackingModeSelector {
 public:
  explicit TrackingModeSelector(const params::TrackingParams& p) noexcept : p_(p) {}

  /// Returns the mode for this step; reason() says why when loose.
  TrackingMode update(const TrackingInputs& in, double dt) noexcept;

  TrackingMode mode() const noexcept { return mode_; }
  LooseReason reason() const noexcept { return reason_; }
  void reset() noexcept;

 private:
  params::TrackingParams p_;
  TrackingMode mode_ = TrackingMode::kLoose;
  LooseReason reason_ = LooseReason::kPedalsInactive;
  double quiet_s_ = 0.0;      // time since the last cause
  double saturated_s_ = 0.0;  // time a pedal has been saturated against the error
};

}  // namespace ulc::core

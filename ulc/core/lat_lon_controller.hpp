#pragma once
// The interface every lateral/longitudinal controller in this project implements: the ULC
// (core::Controller) and the scenario suite's baseline, so either can sit in the same loop.
//
// Real-time rules for implementers (ros2_control style):
//   - step() runs every 20 ms on the control thread. It must not allocate, throw, lock, read a
//     clock or do I/O. Time comes in as now_ns; dt is derived from consecutive calls.
//   - All configuration is validated at construction (which may throw); step() never fails: bad
//     inputs make it release the affected axes, with the reason in Outputs::diag.
//   - reset() returns to the just-constructed state (no allocation either).
//   - step() returns a reference to Outputs the controller owns and rewrites every step.

#include <cstdint>

#include "ulc/core/io.hpp"

namespace ulc::core {

class LatLonController {
 public:
  virtual ~LatLonController() = default;

  /// One control cycle. now_ns is a monotonic time in nanoseconds (any epoch). Returns the
  /// controller's own Outputs, which the step overwrites in place (no 1 KB result to zero and
  /// return each cycle): valid until the next step() or reset(); copy it to keep it.
  virtual const Outputs& step(const Inputs& in, std::int64_t now_ns) noexcept = 0;

  /// Forget all state, as if just constructed.
  virtual void reset() noexcept = 0;

  /// A short, static name for logs and score tables ("ulc", "baseline").
  virtual const char* name() const noexcept = 0;

 protected:
  LatLonController() = default;
  LatLonController(const LatLonController&) = default;
  LatLonController& operator=(const LatLonController&) = default;
};

}  // namespace ulc::core

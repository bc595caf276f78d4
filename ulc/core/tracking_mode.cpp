#include "ulc/core/tracking_mode.hpp"

#include <cmath>

namespace ulc::core {
namespace {

// Sums of 20 ms steps are not exact in binary; a hold of 0.5 s is 25 steps, not 26.
constexpr double kTimeEps_s = 1e-9;

}  // namespace

void TrackingModeSelector::reset() noexcept {
  mode_ = TrackingMode::kLoose;
  reason_ = LooseReason::kPedalsInactive;
  quiet_s_ = 0.0;
  saturated_s_ = 0.0;
}

TrackingMode TrackingModeSelector::update(const TrackingInputs& in, double dt) noexcept {
  saturated_s_ = in.saturated && in.pedals_active ? saturated_s_ + dt : 0.0;

  LooseReason cause = LooseReason::kNone;
  if (!in.pedals_active) {
    cause = LooseReason::kPedalsInactive;
  } else if (in.engaged) {
    cause = LooseReason::kEngaging;
  } else if (in.saturated && saturated_s_ + kTimeEps_s >= p_.saturation_s) {
    cause = LooseReason::kSaturated;
  } else if (!(std::fabs(in.speed_error_mps) <= p_.loose_error_mps)) {
    cause = LooseReason::kSpeedError;
  }

  if (cause != LooseReason::kNone) {
    mode_ = TrackingMode::kLoose;
    reason_ = cause;
    quiet_s_ = 0.0;
  } else if (mode_ == TrackingMode::kLoose) {
    quiet_s_ += dt;
    if (quiet_s_ + kTimeEps_s >= p_.tight_hold_s) {
      mode_ = TrackingMode::kTight;
      reason_ = LooseReason::kNone;
    }
  }
  return mode_;
}

}  // namespace ulc::core

#pragma once
// The limits the core applies, as small pure functions that say whether they acted
// (opendbc-safety style): the caller records every `acted` in Diagnostics::limits instead of
// clamping silently. All are noexcept and total: a NaN input comes out at a bound, acted.

#include <cmath>

#include "ulc/params/controller.hpp"

namespace ulc::core {

/// A value after a limit, and whether the limit changed it.
struct Limited {
  double value = 0.0;
  bool acted = false;
};

/// v clamped to [lo, hi] (lo <= hi). NaN becomes lo.
constexpr Limited clamp_to(double v, double lo, double hi) noexcept {
  if (!(v >= lo)) return {lo, true};
  if (v > hi) return {hi, true};
  return {v, false};
}

/// v clamped to [-bound, bound] (bound >= 0).
constexpr Limited clamp_abs(double v, double bound) noexcept { return clamp_to(v, -bound, bound); }

/// Moves prev toward target by at most max_step (>= 0): |result - prev| <= max_step.
constexpr Limited step_toward(double prev, double target, double max_step) noexcept {
  const Limited d = clamp_abs(target - prev, max_step);
  return {d.acted ? prev + d.value : target, d.acted};
}

/// Linear interpolation in a LIN_ACCEL table; the end values hold outside it.
inline double interpolate(const params::LinAccelTable& t, double speed_mps) noexcept {
  if (t.size == 0) return 0.0;
  if (!(speed_mps > t.speed_mps[0])) return t.accel_mps2[0];
  for (std::size_t i = 1; i < t.size; ++i) {
    if (speed_mps <= t.speed_mps[i]) {
      const double f = (speed_mps - t.speed_mps[i - 1]) / (t.speed_mps[i] - t.speed_mps[i - 1]);
      return t.accel_mps2[i - 1] + f * (t.accel_mps2[i] - t.accel_mps2[i - 1]);
    }
  }
  return t.accel_mps2[t.size - 1];
}

/// v rounded up to a whole number of steps (step > 0): the smallest k * step >= v. For a bound
/// reported on a coarser grid than the values it bounds (0x078 MAX_ANG, MAX_RATE), so that the
/// report never understates it. NaN stays NaN.
inline double round_up_to(double v, double step) noexcept { return std::ceil(v / step) * step; }

/// +1, -1 or 0.
constexpr double sign_of(double v) noexcept { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

}  // namespace ulc::core

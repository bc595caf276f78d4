#include "ulc/core/accel_limiter.hpp"

#include <algorithm>
#include <cmath>

namespace ulc::core {

AccelLimitOutput AccelLimiter::update(const AccelLimitInput& in, double dt) noexcept {
  AccelLimitOutput out;
  const double u = in.direction < 0.0 ? -1.0 : 1.0;
  const double want = u * in.accel_want_mps2;
  const double a_m = in.meas_valid ? u * in.accel_meas_mps2 : 0.0;
  const double margin_up = trim_up_ > 0.0 ? kCatchUpNarrow_mps2 : kCatchUpWide_mps2;
  const double margin_down = trim_down_ > 0.0 ? kCatchUpNarrow_mps2 : kCatchUpWide_mps2;
  const double up = in.lin_accel_mps2 + std::clamp(in.catch_up_mps2, 0.0, margin_up);
  const double down = in.lin_decel_mps2 + std::clamp(-in.catch_up_mps2, 0.0, margin_down);
  const double x_up = in.meas_valid ? a_m - up : -up;
  const double x_down = in.meas_valid ? -a_m - down : -down;
  if (!have_scale_) {
    scale_up_ = std::clamp(in.light_scale, 0.1, 1.0);
    have_scale_ = true;
  }
  // The noise level of ACCEL_MEAS, from its step-to-step change (header).
  if (in.meas_valid && dt > 0.0) {
    if (have_meas_) {
      const double step = std::min(std::fabs(in.accel_meas_mps2 - last_meas_), kNoiseStepMax_mps2);
      noise_ += std::min(1.0, dt / kNoiseTau_s) * (step - noise_);
    }
    last_meas_ = in.accel_meas_mps2;
    have_meas_ = true;
  } else if (!in.meas_valid) {
    have_meas_ = false;
  }
  const double band = std::min(kNoiseBand * std::max(0.0, noise_ - kNoiseFloor_mps2), kNoiseBandMax_mps2);
  const double up_cut = scale_up_ * up;
  double a = std::clamp(want, -down, up_cut);
  a = std::max(a - (trim_up_ + kProportional * std::max(0.0, x_up - band)), -down);
  a = std::min(a + (trim_down_ + kProportional * std::max(0.0, x_down - band)), up_cut);
  out.acted = a != want;
  if (dt > 0.0) {
    at_cut_s_ = want >= up_cut ? at_cut_s_ + dt : 0.0;
    if (in.meas_valid && at_cut_s_ >= kRaiseDelay_s && up > 0.0) {
      if (scale_up_ < 1.0) {
        if (x_up < 0.0) scale_up_ = std::min(1.0, scale_up_ - kRaise_per_s * x_up / up * dt);
      } else if (x_up > band) {
        scale_up_ = std::max(1.0, scale_up_ - kHeavyFall_per_s * (x_up - band) / up * dt);
      } else if (x_up < -band && at_cut_s_ >= kHeavyDelay_s) {
        scale_up_ = std::min(kScaleMax, scale_up_ - kHeavyRaise_per_s * (x_up + band) / up * dt);
      }
    }
    const auto trim = [dt](double& t, bool at_cut, double excess) {
      t = excess > 0.0 || at_cut ? t + kIntegral_per_s * excess * dt : t - kLeak_mps3 * dt;
      t = std::clamp(t, 0.0, kTrimMax_mps2);
    };
    trim(trim_up_, want >= up_cut, x_up);
    trim(trim_down_, -want >= down, x_down);
  }
  out.accel_mps2 = u * a;
  out.trim_up_mps2 = trim_up_;
  out.trim_down_mps2 = trim_down_;
  out.scale_up = scale_up_;
  out.noise_band_mps2 = band;
  return out;
}

}  // namespace ulc::core

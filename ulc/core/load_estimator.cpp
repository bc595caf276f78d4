#include "ulc/core/load_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace ulc::core {

LoadEstimator::LoadEstimator(double model_mass_kg) noexcept : model_mass_kg_(model_mass_kg) { reset(); }

void LoadEstimator::reset() noexcept {
  theta_[0] = 1.0;
  theta_[1] = 0.0;
  theta_[2] = 0.0;
  for (auto& row : p_) std::fill(std::begin(row), std::end(row), 0.0);
  p_[0][0] = kGainVar0;
  p_[1][1] = kDragVar0;
  p_[2][2] = kOffsetVar0;
  last_push_mps2_ = 0.0;
  have_push_ = false;
  settled_s_ = 0.0;
  gain_sigma_ = std::sqrt(kGainVar0);
}

LoadEstimator::Result LoadEstimator::result(bool learning, bool bounded) const noexcept {
  Result r;
  r.accel_gain = theta_[0];
  r.applied_gain = applied_gain();
  r.gain_sigma = gain_sigma_;
  r.mass_kg = model_mass_kg_ / theta_[0];
  r.extra_drag_kgpm = theta_[1];
  r.offset_mps2 = theta_[2];
  r.learning = learning;
  r.gain_bounded = bounded;
  return r;
}

LoadEstimator::Result LoadEstimator::update(const Input& in, double dt) noexcept {
  if (!in.valid || dt <= 0.0) {
    if (!in.valid) {
      have_push_ = false;
      settled_s_ = 0.0;
    }
    return result(false, false);
  }
  const double rate = have_push_ ? (in.push_mps2 - last_push_mps2_) / dt : 0.0;
  last_push_mps2_ = in.push_mps2;
  have_push_ = true;
  const bool steady = in.torque_settled && std::fabs(rate) <= kSettledRate_mps3;
  settled_s_ = steady ? settled_s_ + dt : 0.0;
  const bool sample = settled_s_ >= kSettle_s && !in.stationary && std::fabs(in.speed_mps) >= kMinSpeed_mps;
  if (!sample) return result(false, false);

  // Random walk, then the measurement update (header).
  p_[0][0] += kGainWalk * dt;
  p_[1][1] += kDragWalk * dt;
  p_[2][2] += kOffsetWalk * dt;
  const double phi[3] = {in.push_mps2, -in.drag_per_mass, -1.0};
  double p_phi[3];
  // The update's loops are unrolled (GCC's -O2 keeps loops of 3 as loops, whose counters and
  // indexing cost as much as the arithmetic): the same operations in the same order.
  #pragma GCC unroll 3
  for (int i = 0; i < 3; ++i) p_phi[i] = p_[i][0] * phi[0] + p_[i][1] * phi[1] + p_[i][2] * phi[2];
  const double s = kNoiseVar + phi[0] * p_phi[0] + phi[1] * p_phi[1] + phi[2] * p_phi[2];
  const double innovation = in.accel_meas_mps2 - (phi[0] * theta_[0] + phi[1] * theta_[1] + phi[2] * theta_[2]);
  double k[3];
  #pragma GCC unroll 3
  for (int i = 0; i < 3; ++i) {
    k[i] = p_phi[i] / s;
    theta_[i] += k[i] * innovation;
  }
  #pragma GCC unroll 3
  for (int i = 0; i < 3; ++i) {
    #pragma GCC unroll 3
    for (int j = 0; j < 3; ++j) p_[i][j] -= k[i] * p_phi[j];  // P phi = (phi^T P)^T: P symmetric
  }
  // Bounds, and P no larger than at reset in any state (scaled as a whole: it stays positive).
  const double unbounded_gain = theta_[0];
  theta_[0] = std::clamp(theta_[0], kGainMin, kGainMax);
  theta_[1] = std::clamp(theta_[1], -kDragMax_kgpm, kDragMax_kgpm);
  const double var0[3] = {kGainVar0, kDragVar0, kOffsetVar0};
  double scale = 1.0;
  #pragma GCC unroll 3
  for (int i = 0; i < 3; ++i) scale = std::min(scale, var0[i] / std::max(p_[i][i], 1e-12));
  if (scale < 1.0) {
    #pragma GCC unroll 3
    for (auto& row : p_) std::transform(std::begin(row), std::end(row), std::begin(row), [scale](double x) { return x * scale; });
  }
  gain_sigma_ = std::sqrt(std::max(0.0, p_[0][0]));
  return result(true, theta_[0] != unbounded_gain);
}

}  // namespace ulc::core

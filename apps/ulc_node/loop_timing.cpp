#include "apps/ulc_node/loop_timing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace ulc::node {

namespace {
constexpr std::int64_t kBinNs = 1000;

Quantiles quantiles(const DurationHistogram& h) {
  return Quantiles{h.quantile_ns(0.50), h.quantile_ns(0.99), h.max_ns(), h.mean_ns()};
}
}  // namespace

DurationHistogram::DurationHistogram(std::int64_t ceiling_ns)
    : bins_(static_cast<std::size_t>(ceiling_ns / kBinNs + 1), 0) {}

void DurationHistogram::add(std::int64_t ns) noexcept {
  if (ns < 0) ns = 0;
  const auto last = static_cast<std::int64_t>(bins_.size()) - 1;
  ++bins_[static_cast<std::size_t>(std::min(ns / kBinNs, last))];
  ++count_;
  sum_ns_ += ns;
  max_ns_ = std::max(max_ns_, ns);
}

std::int64_t DurationHistogram::quantile_ns(double q) const {
  if (count_ == 0) return 0;
  const auto wanted = static_cast<std::int64_t>(std::ceil(q * static_cast<double>(count_)));
  std::int64_t seen = 0;
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    seen += bins_[i];
    if (seen >= std::max<std::int64_t>(wanted, 1)) {
      if (i + 1 == bins_.size()) return max_ns_;
      return std::min(static_cast<std::int64_t>(i + 1) * kBinNs, max_ns_);
    }
  }
  return max_ns_;
}

LoopTiming::LoopTiming(std::int64_t nominal_period_ns)
    : nominal_ns_(nominal_period_ns),
      jitter_(nominal_period_ns),
      lateness_(nominal_period_ns),
      step_(nominal_period_ns),
      cycle_(nominal_period_ns) {}

void LoopTiming::begin(std::int64_t deadline_ns, std::int64_t start_ns) noexcept {
  current_.lateness_ns = start_ns - deadline_ns;
  current_.period_ns = previous_start_ns_ < 0 ? 0 : start_ns - previous_start_ns_;
  current_.step_ns = 0;
  lateness_.add(current_.lateness_ns);
  if (previous_start_ns_ >= 0) jitter_.add(std::abs(current_.period_ns - nominal_ns_));
  previous_start_ns_ = start_ns;
}

void LoopTiming::end(std::int64_t cycle_ns, std::int64_t skipped) noexcept {
  current_.cycle_ns = cycle_ns;
  current_.overruns += skipped;
  step_.add(current_.step_ns);
  cycle_.add(current_.cycle_ns);
  ++cycles_;
}

LoopTimingSummary LoopTiming::summary() const {
  LoopTimingSummary s;
  s.cycles = cycles_;
  s.overruns = current_.overruns;
  s.period_jitter = quantiles(jitter_);
  s.lateness = quantiles(lateness_);
  s.step = quantiles(step_);
  s.cycle = quantiles(cycle_);
  return s;
}

}  // namespace ulc::node

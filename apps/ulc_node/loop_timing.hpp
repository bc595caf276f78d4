#pragma once
// Loop timing of ulc_node: what each cycle measured, and the distribution over the run.
//
//   period_ns   = start_k - start_(k-1)           (start = when the cycle began its work)
//   lateness_ns = start_k - deadline_k             (>= 0: the wake-up jitter)
//   jitter_ns   = |period_ns - nominal period|     (the period jitter, summarised as p50/p99/max)
//   step_ns     = time spent in Controller::step()
//   cycle_ns    = time from start_k to the end of the cycle's work (decode, step, encode, send);
//                 between begin() and end() current() still holds the previous cycle's
//   overruns    = deadlines skipped because a cycle ran past the next one
//
// Every histogram is allocated at construction; record() allocates nothing.

#include <cstdint>
#include <vector>

namespace ulc::node {

/// Counts of durations in 1 microsecond bins up to a ceiling; longer ones land in the last bin.
/// max_ns and mean_ns are exact whatever the ceiling.
class DurationHistogram {
 public:
  explicit DurationHistogram(std::int64_t ceiling_ns);

  void add(std::int64_t ns) noexcept;
  std::int64_t count() const { return count_; }
  std::int64_t max_ns() const { return max_ns_; }
  double mean_ns() const { return count_ > 0 ? static_cast<double>(sum_ns_) / static_cast<double>(count_) : 0.0; }
  /// Smallest bin upper edge below which at least fraction q (0..1] of the samples lie, in ns;
  /// exact to the 1 us bin width (the max when it falls in the last bin). 0 with no samples.
  std::int64_t quantile_ns(double q) const;

 private:
  std::vector<std::int64_t> bins_;
  std::int64_t count_ = 0;
  std::int64_t sum_ns_ = 0;
  std::int64_t max_ns_ = 0;
};

/// One cycle's timing, as published in telemetry.
struct CycleTiming {
  std::int64_t period_ns = 0;    ///< 0 on the first cycle
  std::int64_t lateness_ns = 0;
  std::int64_t step_ns = 0;
  std::int64_t cycle_ns = 0;     ///< the previous cycle's until end() sets this one's
  std::int64_t overruns = 0;     ///< cumulative
};

struct Quantiles {
  std::int64_t p50_ns = 0;
  std::int64_t p99_ns = 0;
  std::int64_t max_ns = 0;
  double mean_ns = 0.0;
};

struct LoopTimingSummary {
  std::int64_t cycles = 0;
  std::int64_t overruns = 0;
  Quantiles period_jitter;  ///< |period - nominal|
  Quantiles lateness;
  Quantiles step;
  Quantiles cycle;
};

class LoopTiming {
 public:
  explicit LoopTiming(std::int64_t nominal_period_ns);

  /// A cycle began its work at start_ns for the given deadline (both on the same clock).
  void begin(std::int64_t deadline_ns, std::int64_t start_ns) noexcept;
  /// The controller step took step_ns.
  void step_took(std::int64_t step_ns) noexcept { current_.step_ns = step_ns; }
  /// The cycle's work took cycle_ns (wall clock); `skipped` deadlines were missed
  /// (DeadlineSchedule::advance).
  void end(std::int64_t cycle_ns, std::int64_t skipped) noexcept;

  /// The cycle being measured (between begin() and the next begin()).
  const CycleTiming& current() const { return current_; }
  LoopTimingSummary summary() const;

 private:
  std::int64_t nominal_ns_;
  std::int64_t previous_start_ns_ = -1;
  CycleTiming current_;
  std::int64_t cycles_ = 0;
  DurationHistogram jitter_, lateness_, step_, cycle_;
};

}  // namespace ulc::node

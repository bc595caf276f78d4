#pragma once
// Goal exceptions: the comparisons of the issue-6 goal that are out of reach without breaking a
// limit, each with the ratio measured when it was listed, a bound just above it and the
// physical reason (params/goal_exceptions.yaml, docs/results.md). `ulc_scenarios --goal` always
// checks the full goal; with --goal-exceptions FILE (the ctest) a listed comparison passes when
// its ratio lies in (0.5, bound]: above the bound it has regressed, at or below 0.5 it meets the
// goal and the entry must go ("remove the exception"), so the list can only shrink.
//
// File format:
//   goal_exceptions:
//     - {scenario: s_curve, metric: speed_rms_ratio, measured: 1.63, bound: 1.70,
//        reason: "one line"}
// metric: speed_rms_ratio or yaw_rate_rms_ratio (ULC RMS error / baseline RMS error).

#include <cstdint>
#include <string>
#include <vector>

#include "apps/ulc_scenarios/results.hpp"

namespace ulc::runner {

struct GoalException {
  std::string scenario;
  enum class Metric : std::uint8_t { kSpeedRmsRatio, kYawRateRmsRatio } metric = Metric::kSpeedRmsRatio;
  double measured = 0.0;  ///< the ratio when the entry was written
  double bound = 0.0;     ///< fails above this (a regression)
  std::string reason;
};

const char* to_string(GoalException::Metric m) noexcept;

/// Reads the file; throws params::ParamError naming the field for a bad or unknown entry
/// (bound must be > 0.5 and >= measured; one entry per scenario and metric).
std::vector<GoalException> load_goal_exceptions(const std::string& path);

/// One listed comparison against a run.
struct ExceptionCheck {
  GoalException exception;
  bool found = false;     ///< the scenario ran and the comparison applies
  double ratio = 0.0;
  bool ok = false;        ///< 0.5 < ratio <= bound
  std::string verdict;    ///< why not ok ("regressed: ...", "meets the goal: remove ...")
};

/// Applies the exceptions to the goal results: a listed comparison that fails the 0.5 ratio is
/// judged against its entry instead. Returns one check per entry; an entry whose scenario did
/// not run is found = false (and not ok when `require_all`, i.e. the full suite ran).
std::vector<ExceptionCheck> apply_goal_exceptions(const std::vector<GoalException>& exceptions,
                                                  std::vector<GoalResult>& goal, bool require_all);

}  // namespace ulc::runner

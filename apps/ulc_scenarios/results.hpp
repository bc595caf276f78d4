#pragma once
// What the runner writes: the goal check, JSON, the markdown table, CSV traces.

#include <iosfwd>
#include <string>
#include <vector>

#include "apps/ulc_scenarios/closed_loop.hpp"

namespace ulc::runner {

/// The goal on one scenario: the ULC at most `ratio` (0.5) of the baseline's RMS speed error and
/// of its RMS yaw-rate error, with zero limit violations, its true longitudinal acceleration
/// within the limit in force + kAccelMarginMps2 (much tighter than the violation tolerance of
/// 0.5 m/s^2: the ULC must respect LIN_ACCEL / LIN_DECEL, not the scorer's tolerance), and
/// every scenario check passing. A comparison that does not apply (the scorer says why) is
/// skipped, and says so.
inline constexpr double kAccelMarginMps2 = 0.15;

struct GoalResult {
  std::string scenario;
  bool speed_applies = false;
  std::string speed_skip_reason;
  double speed_ratio = 0.0;  ///< ulc / baseline RMS speed error
  bool speed_ok = true;
  bool yaw_applies = false;
  std::string yaw_skip_reason;
  double yaw_ratio = 0.0;
  bool yaw_ok = true;
  std::uint32_t violations = 0;  ///< the ULC's
  bool accel_applies = false;          ///< the ULC's speed was scored while it commanded pedals
  double accel_excess_mps2 = 0.0;      ///< the ULC's lon_accel_excess_max_mps2
  bool accel_ok = true;                ///< accel_excess_mps2 <= kAccelMarginMps2
  bool checks_ok = true;
  std::string failed_checks;  ///< "metric = value (bound)", comma-separated
  bool ok() const { return speed_ok && yaw_ok && violations == 0 && accel_ok && checks_ok; }
};

GoalResult evaluate_goal(const RunResult& ulc, const RunResult& baseline, double ratio = 0.5);

/// {"runs": [one object per scenario and controller], "goal": [one per scenario]}.
void write_json(std::ostream& os, const std::vector<RunResult>& runs, const std::vector<GoalResult>& goal);

/// The markdown results table (one row per scenario and controller) and the goal table.
struct ExceptionCheck;
/// ... and, when given, the goal exceptions with their verdicts (goal_exceptions.hpp).
std::string markdown_tables(const std::vector<RunResult>& runs, const std::vector<GoalResult>& goal,
                            const std::vector<ExceptionCheck>& exceptions = {});

/// Replaces what lies between "<!-- results:begin -->" and "<!-- results:end -->" in the file
/// (markers kept); throws std::runtime_error when the file or a marker is missing.
void replace_marked_section(const std::string& path, const std::string& body);

/// One row per cycle: the truth, the ideal references, what the controller sent and reported.
void write_trace_csv(std::ostream& os, const RunResult& run);

/// A human-readable line per run for the terminal.
std::string summary_line(const RunResult& run);

}  // namespace ulc::runner

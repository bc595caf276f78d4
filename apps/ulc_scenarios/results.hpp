#pragma once
// What the runner writes: the goal check, JSON, the markdown table, CSV traces.

#include <iosfwd>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/ulc_scenarios/closed_loop.hpp"

namespace ulc::runner {

/// The goal on one scenario (issue 9): the ULC at most `ratio` (0.5) of the limit-matched
/// baseline's RMS speed error and of its RMS yaw-rate error (not on a fail-safe scenario, which
/// its checks judge), with zero limit violations; its true longitudinal acceleration within the
/// limit in force + kAccelMarginMps2 and its lateral acceleration within LAT_ACCEL +
/// kAccelMarginMps2 (0.5 s means); rollback at most kRollbackMaxM; the steady-state speed error
/// at most kSteadyErrorMaxMps; every scenario check passing. A comparison that does not apply
/// (the scorer says why) is skipped, and says so. Nominally the RMS speed error against the
/// ideal reference is also at most kNominalSpeedRmsMps (reported, `nominal_speed_ok`).
inline constexpr double kAccelMarginMps2 = 0.10;
inline constexpr double kRollbackMaxM = 0.05;
inline constexpr double kSteadyErrorMaxMps = 0.05;
inline constexpr double kNominalSpeedRmsMps = 0.10;

struct GoalResult {
  std::string scenario;
  std::string baseline;      ///< the controller compared against
  bool fail_safe = false;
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
  double accel_excess_mps2 = 0.0;      ///< the ULC's lon_accel_excess_mean_max_mps2
  bool accel_ok = true;                ///< accel_excess_mps2 <= kAccelMarginMps2
  bool lat_applies = false;
  double lat_excess_mps2 = 0.0;        ///< the ULC's lat_accel_excess_mean_max_mps2
  bool lat_ok = true;
  double rollback_m = 0.0;
  bool rollback_ok = true;
  double steady_error_mps = 0.0;
  bool steady_ok = true;
  double speed_rms_mps = 0.0;          ///< the ULC's RMS speed error against the ideal
  bool nominal_speed_ok = true;        ///< speed_rms_mps <= kNominalSpeedRmsMps (or not scored)
  bool checks_ok = true;
  std::string failed_checks;  ///< "metric = value (bound)", comma-separated
  bool ok() const {
    return speed_ok && yaw_ok && violations == 0 && accel_ok && lat_ok && rollback_ok && steady_ok &&
           checks_ok;
  }
  /// The parts that missed, as short names ("speed", "yaw", "violations", "accel", "lat",
  /// "rollback", "steady", "checks"), comma-separated; "" when ok().
  std::string missed() const;
};

GoalResult evaluate_goal(const RunResult& ulc, const RunResult& baseline, double ratio = 0.5);

/// One run's scores (every metric of scenario::metric_names() by name), one goal result.
nlohmann::json run_json(const RunResult& run);
nlohmann::json goal_json(const GoalResult& goal);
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

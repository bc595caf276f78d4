#pragma once
// What a run of ulc_node did, for the table printed at the end and for --summary FILE.json.
//
// Tracking errors come from the simulator's truth (--sim only), sampled at every cycle in which
// the axis was active:
//   speed error    = true speed - SPEED_REF                      (pedals active)
//   yaw-rate error = true yaw rate - kappa_ref * true speed      (steering active), kappa_ref =
//                    the curvature after the LAT_ACCEL and ANG_ACCEL limits (before feedback)

#include <cstdint>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "apps/ulc_node/loop_timing.hpp"
#include "apps/ulc_node/telemetry_builder.hpp"
#include "ulc/core/io.hpp"
#include "ulc/version.hpp"

namespace ulc::node {

/// RMS and largest absolute value of a sampled error.
class ErrorStats {
 public:
  void add(double e) noexcept;
  std::int64_t samples() const { return n_; }
  double rms() const;
  double max_abs() const { return max_abs_; }

 private:
  std::int64_t n_ = 0;
  double sum_sq_ = 0.0;
  double max_abs_ = 0.0;
};

struct RunSummary {
  std::string version = ULC_VERSION;  ///< the ULC that ran
  std::string mode;        ///< "sim (fast)", "sim (real time)" or "can"
  std::string source;      ///< scenario name, or the CAN interface
  std::string end_reason;  ///< "scenario end", "duration", "SIGINT", "SIGTERM"
  double duration_s = 0.0;  ///< node time from the first cycle to the last
  double wall_s = 0.0;      ///< wall-clock time of the run
  std::int64_t cycles = 0;

  // --sim only.
  bool have_truth = false;
  double distance_m = 0.0;
  double final_speed_mps = 0.0;
  ErrorStats speed_error_mps;
  ErrorStats yaw_rate_error_radps;

  // The controller's counters at the end.
  std::vector<std::pair<std::string, std::uint64_t>> limit_cycles;  ///< limits that acted
  core::Counters counters;

  BusCounts bus;
  CommandCounts commands;       ///< the command source and the other source's counts
  bool lcm_input = false;       ///< LCM's command channels were subscribed (LCM joined)
  std::string lcm_command_channel;
  std::string lcm_config_channel;
  bool lcm_input_failed = false;  ///< LCM reported an error and the node stopped receiving
  std::string lcm_last_rejection;  ///< the last LCM message rejected, and why ("" if none)
  std::uint64_t encoder_refused = 0;
  std::uint64_t encoder_saturated = 0;
  std::uint64_t telemetry_published = 0;
  std::uint64_t telemetry_failed = 0;
  std::string record_path;
  std::uint64_t record_frames = 0;

  LoopTimingSummary timing;
  bool timing_simulated = false;  ///< --fast: period and lateness are exact by construction
};

/// The human-readable table (what ulc_node prints at the end).
void print_summary_table(const RunSummary& s, std::ostream& out);
/// The same as one JSON object. Throws std::runtime_error naming the path if it cannot write.
void write_summary_json(const RunSummary& s, const std::string& path);
/// The JSON text (write_summary_json writes exactly this).
std::string summary_json(const RunSummary& s);

}  // namespace ulc::node

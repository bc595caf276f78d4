#pragma once
// ulc_node's command line (CLI11). parse_options() is pure apart from reading the file system
// for path checks, so tests can drive it with argument vectors.

#include <string>

#include "apps/ulc_node/command_source.hpp"

namespace ulc::node {

/// Telemetry channel name used when --channel is not given.
inline constexpr const char* kDefaultTelemetryChannel = "ULC_TELEMETRY";
/// LCM command channels used when --lcm-command-channel / --lcm-config-channel are not given.
inline constexpr const char* kDefaultCommandChannel = "ULC_COMMAND";
inline constexpr const char* kDefaultConfigChannel = "ULC_CONFIG";
/// Scenario played by --sim when --scenario is not given.
inline constexpr const char* kDefaultScenario = "demo_drive";

struct NodeOptions {
  std::string can_interface;     ///< --can: SocketCAN interface (empty with --sim)
  bool sim = false;              ///< --sim: virtual Pacifica on an in-process bus
  std::string params_path;       ///< --params: directory or file
  CommandSource command_source = CommandSource::kCan;  ///< --command-source
  bool telemetry = true;         ///< false with --no-telemetry
  std::string lcm_url;           ///< --lcm: empty = LCM's default
  bool lcm_url_given = false;    ///< --lcm was on the command line
  std::string channel = kDefaultTelemetryChannel;  ///< --channel: telemetry
  std::string lcm_command_channel = kDefaultCommandChannel;  ///< --lcm-command-channel
  std::string lcm_config_channel = kDefaultConfigChannel;    ///< --lcm-config-channel
  std::string record_path;       ///< --record: candump log, empty = none
  std::string scenario = kDefaultScenario;  ///< --scenario: NAME or FILE (with --sim)
  bool fast = false;             ///< --fast: simulated time as fast as the CPU allows
  double duration_s = 0.0;       ///< --duration: 0 = scenario length (--sim) or until a signal
  std::string summary_path;      ///< --summary: JSON file, empty = none
  int rt_priority = 0;           ///< --rt-priority: SCHED_FIFO priority, 0 = normal scheduling
  bool lock_memory = false;      ///< --lock-memory
  bool quiet = false;            ///< --quiet: no progress line and no summary table

  /// The node joins LCM only when something needs it: telemetry, or commands from LCM.
  bool needs_lcm() const { return telemetry || command_source == CommandSource::kLcm; }
};

/// What the command line asks for: run with `options`, or exit with `exit_code` after printing
/// `out` (help, on stdout) or `err` (usage error, on stderr; exit code 2).
struct ParseResult {
  bool run = false;
  int exit_code = 0;
  std::string out;
  std::string err;
  NodeOptions options;
};

/// `default_params` is the --params default shown in --help (apps/common/data_dir.hpp).
ParseResult parse_options(int argc, const char* const* argv, const std::string& default_params);

}  // namespace ulc::node

#include "apps/ulc_node/options.hpp"

#include <CLI/CLI.hpp>

#include <sstream>

#include "apps/common/version_text.hpp"

namespace ulc::node {

namespace {

constexpr std::size_t kMaxChannelLength = 63;  // LCM_MAX_CHANNEL_NAME_LENGTH

/// A channel name LCM can publish on: 1..63 characters.
CLI::Validator channel_name() {
  return CLI::Validator(
      [](std::string& name) -> std::string {
        if (name.empty() || name.size() > kMaxChannelLength) {
          return "an LCM channel name has 1 to " + std::to_string(kMaxChannelLength) +
                 " characters, '" + name + "' has " + std::to_string(name.size());
        }
        return "";
      },
      "");
}

/// A channel name the node can subscribe to: also only letters, digits, '_', '-' and '/', since
/// LCM reads a subscription's channel as a regular expression.
CLI::Validator subscribed_channel_name() {
  return CLI::Validator(
      [](std::string& name) -> std::string {
        std::string err = channel_name()(name);
        if (!err.empty()) return err;
        for (const char c : name) {
          const bool plain = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
                             (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '/';
          if (!plain) {
            return "'" + name + "' holds '" + std::string(1, c) +
                   "': a subscribed LCM channel may hold only letters, digits, '_', '-' and '/' "
                   "(LCM reads it as a regular expression)";
          }
        }
        return "";
      },
      "");
}

/// --duration: a positive number of seconds up to kMaxDurationS (one year). The bound keeps the
/// run's length in nanoseconds far inside int64 and reads as a number a person would write.
constexpr double kMaxDurationS = 31'536'000.0;

CLI::Validator duration_seconds() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double s = 0.0;
        if (!CLI::detail::lexical_cast(text, s) || !(s > 0.0) || s > kMaxDurationS) {
          return "'" + text + "' is not a duration: give seconds, more than 0 and at most " +
                 std::to_string(static_cast<long>(kMaxDurationS)) + " (one year)";
        }
        return "";
      },
      "");
}

ParseResult usage_error(const std::string& text) {
  ParseResult r;
  r.err = "ulc_node: " + text + "\nRun with --help for more information.\n";
  r.exit_code = 2;
  return r;
}

}  // namespace

ParseResult parse_options(int argc, const char* const* argv, const std::string& default_params) {
  ParseResult result;
  NodeOptions& o = result.options;
  o.params_path = default_params;

  CLI::App app{
      "ulc_node: the Universal Lat/Lon Controller on a CAN bus.\n"
      "Reads the car's reports from the bus and the autonomy stack's ULC commands (0x076) and\n"
      "configs (0x077) from the bus or, with --command-source lcm, from LCM; runs the controller\n"
      "every 20 ms on absolute deadlines; sends steering, brake, throttle and gear commands and\n"
      "the ULC report (0x078); publishes one LCM telemetry message per cycle. It joins LCM only\n"
      "for telemetry or LCM commands. On SIGINT or SIGTERM it sends disabling commands, flushes\n"
      "its records and exits 0.",
      "ulc_node"};
  app.get_formatter()->column_width(34);
  app.set_version_flag("--version", apps::version_text("ulc_node"));

  auto* can = app.add_option("--can", o.can_interface,
                             "Run on this SocketCAN interface (e.g. can0), in real time")
                 ->type_name("IFACE");
  auto* sim = app.add_flag("--sim", o.sim,
                           "Run against the built-in virtual Pacifica on an in-process bus; a "
                           "scenario plays the autonomy stack");
  can->excludes(sim);
  sim->excludes(can);

  app.add_option("--params", o.params_path,
                 "Parameter directory (holding pacifica.yaml, controller.yaml and scenarios/) "
                 "or a single YAML file with the vehicle:, controller: and (for --sim) sim: "
                 "sections (default: $ULC_DATA_DIR/params, else the installed "
                 "share/ulc/params, else the source tree's params/)")
      ->type_name("DIR|FILE")
      ->check(CLI::ExistingPath)
      ->capture_default_str();
  std::string source = to_string(o.command_source);
  app.add_option("--command-source", source,
                 "Where the ULC command and config come from: can = frames 0x076/0x077 on the "
                 "bus; lcm = ulc_lcm.ulc_command_t/ulc_config_t on LCM "
                 "(apps/lcm/ulc_command.lcm), handled like decoded frames. The other source's "
                 "messages are counted and ignored. With --sim, lcm stands in for the "
                 "scenario's commands (real time only)")
      ->type_name("can|lcm")
      ->check(CLI::IsMember({"can", "lcm"}).description(""))
      ->capture_default_str();
  app.add_option("--lcm", o.lcm_url,
                 "LCM URL, joined only for telemetry or --command-source lcm (default: LCM's "
                 "own default, $LCM_DEFAULT_URL or udpm://239.255.76.67:7667?ttl=0, which stays "
                 "on this host); memq:// keeps it inside the process")
      ->type_name("URL");
  auto* no_telemetry = app.add_flag("--no-telemetry", "Publish no telemetry (without "
                                    "--command-source lcm the node then never joins LCM)");
  auto* channel = app.add_option("--channel", o.channel, "LCM channel of the telemetry messages")
                      ->type_name("NAME")
                      ->check(channel_name())
                      ->capture_default_str();
  channel->excludes(no_telemetry);
  app.add_option("--lcm-command-channel", o.lcm_command_channel,
                 "LCM channel of the ULC commands (ulc_lcm.ulc_command_t); subscribed whenever "
                 "the node joins LCM (with --command-source can, to count what it ignores)")
      ->type_name("NAME")
      ->check(subscribed_channel_name())
      ->capture_default_str();
  app.add_option("--lcm-config-channel", o.lcm_config_channel,
                 "LCM channel of the ULC configs (ulc_lcm.ulc_config_t); subscribed like "
                 "--lcm-command-channel")
      ->type_name("NAME")
      ->check(subscribed_channel_name())
      ->capture_default_str();
  app.add_option("--record", o.record_path,
                 "Write every frame sent and received to FILE as a candump -L log "
                 "(replayable with canplayer)")
      ->type_name("FILE");
  auto* scenario = app.add_option("--scenario", o.scenario,
                                  "With --sim: scenario NAME (params/scenarios/NAME.yaml) or "
                                  "FILE")
                       ->type_name("NAME|FILE")
                       ->capture_default_str();
  auto* fast = app.add_flag("--fast", o.fast,
                            "With --sim: run simulated time as fast as the CPU allows "
                            "(default: real time)");
  scenario->needs(sim);
  fast->needs(sim);
  app.add_option("--duration", o.duration_s,
                 "Stop after S seconds (default: the scenario's length with --sim, until a "
                 "signal with --can)")
      ->type_name("S")
      ->check(duration_seconds());
  app.add_option("--summary", o.summary_path, "Write the end-of-run summary to FILE as JSON")
      ->type_name("FILE");
  app.add_option("--rt-priority", o.rt_priority,
                 "Run the loop under SCHED_FIFO at priority N (1-99) when permitted; a clear "
                 "message and normal scheduling otherwise")
      ->type_name("N")
      ->check(CLI::Range(1, 99));
  app.add_flag("--lock-memory", o.lock_memory,
               "Lock all memory in RAM (mlockall) when permitted; a clear message otherwise");
  app.add_flag("--quiet", o.quiet,
               "No progress line and no summary table (warnings and errors still print)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::ostringstream out;
    std::ostringstream err;
    const int code = app.exit(e, out, err);
    result.out = out.str();
    result.err = err.str();
    result.exit_code = code == 0 ? 0 : 2;
    return result;
  }
  if (o.can_interface.empty() && !o.sim) {
    return usage_error("say where to run: --can IFACE (SocketCAN) or --sim (virtual Pacifica)");
  }
  o.command_source = source == "lcm" ? CommandSource::kLcm : CommandSource::kCan;
  o.telemetry = no_telemetry->count() == 0;
  o.lcm_url_given = app.count("--lcm") > 0;
  const bool lcm_commands = o.command_source == CommandSource::kLcm;
  if (lcm_commands && o.fast) {
    return usage_error(
        "--fast cannot run with --command-source lcm: an LCM autonomy stack runs on the wall "
        "clock and simulated time would outrun it (every command would time out); drop --fast");
  }
  if (!o.needs_lcm()) {
    for (const char* opt : {"--lcm", "--lcm-command-channel", "--lcm-config-channel"}) {
      if (app.count(opt) > 0) {
        return usage_error(std::string(opt) +
                           " has no effect: with --no-telemetry and --command-source can the "
                           "node does not join LCM");
      }
    }
  }
  if (o.lcm_command_channel == o.lcm_config_channel) {
    return usage_error("--lcm-command-channel and --lcm-config-channel are both '" +
                       o.lcm_command_channel + "': commands and configs need a channel each");
  }
  if (o.telemetry && (o.channel == o.lcm_command_channel || o.channel == o.lcm_config_channel)) {
    return usage_error("the telemetry channel '" + o.channel +
                       "' is also an LCM command channel: give them different names");
  }
  result.run = true;
  return result;
}

}  // namespace ulc::node

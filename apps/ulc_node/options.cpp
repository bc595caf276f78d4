#include "apps/ulc_node/options.hpp"

#include <CLI/CLI.hpp>

#include <sstream>

namespace ulc::node {

ParseResult parse_options(int argc, const char* const* argv, const std::string& default_params) {
  ParseResult result;
  NodeOptions& o = result.options;
  o.params_path = default_params;

  CLI::App app{
      "ulc_node: the Universal Lat/Lon Controller on a CAN bus.\n"
      "Reads ULC commands (0x076) and configs (0x077) and the car's reports from the bus, runs\n"
      "the controller every 20 ms on absolute deadlines, sends steering, brake, throttle and gear\n"
      "commands and the ULC report (0x078), and publishes one LCM telemetry message per cycle.\n"
      "On SIGINT or SIGTERM it sends disabling commands, flushes its records and exits 0.",
      "ulc_node"};
  app.get_formatter()->column_width(34);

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
                 "sections")
      ->type_name("DIR|FILE")
      ->check(CLI::ExistingPath)
      ->capture_default_str();
  app.add_option("--lcm", o.lcm_url,
                 "LCM URL for telemetry (default: LCM's own default, $LCM_DEFAULT_URL or "
                 "udpm://239.255.76.67:7667?ttl=0); memq:// keeps it inside the process")
      ->type_name("URL");
  app.add_option("--channel", o.channel, "LCM channel of the telemetry messages")
      ->type_name("NAME")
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
      ->check(CLI::PositiveNumber);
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
    result.err = "ulc_node: say where to run: --can IFACE (SocketCAN) or --sim (virtual "
                 "Pacifica)\nRun with --help for more information.\n";
    result.exit_code = 2;
    return result;
  }
  o.lcm_url_given = app.count("--lcm") > 0;
  result.run = true;
  return result;
}

}  // namespace ulc::node

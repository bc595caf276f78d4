// ulc_node: the Universal Lat/Lon Controller on a CAN bus. See docs/node.md and --help.
//
// Exit status: 0 after a normal end (duration, scenario end, SIGINT, SIGTERM); 1 when setup
// fails (bad parameters, unknown scenario, CAN interface missing or down, LCM URL refused or
// LCM unable to receive when --command-source lcm needs it, record or summary file not writable)
// or when a write fails (stdout, the record, the summary; the error names it); 2 for a
// command-line error.

#include <csignal>
#include <cstdio>
#include <ctime>
#include <exception>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <lcm/lcm-cpp.hpp>

#include "apps/common/checked_output.hpp"
#include "apps/common/data_dir.hpp"
#include "apps/lcm/command_input.hpp"
#include "apps/lcm/lcm_open.hpp"
#include "apps/lcm/telemetry_publisher.hpp"
#include "apps/ulc_node/deadline_loop.hpp"
#include "apps/ulc_node/frame_recorder.hpp"
#include "apps/ulc_node/node_loop.hpp"
#include "apps/ulc_node/node_params.hpp"
#include "apps/ulc_node/options.hpp"
#include "apps/ulc_node/realtime.hpp"
#include "apps/ulc_node/run_observer.hpp"
#include "apps/ulc_node/run_summary.hpp"
#include "apps/ulc_node/shutdown_signals.hpp"
#include "apps/ulc_node/sim_world.hpp"
#include "apps/ulc_node/ulc_node.hpp"
#include "can_io/socketcan.hpp"
#include "ulc/core/controller.hpp"
#include "ulc/scenario/load.hpp"

namespace {

using namespace ulc;
using namespace ulc::node;

constexpr std::uint64_t kSimSeed = 1;  // one seed: every --sim run of a scenario is identical

std::int64_t realtime_minus_monotonic_ns() {
  timespec rt{};
  clock_gettime(CLOCK_REALTIME, &rt);
  const std::int64_t mono = monotonic_now_ns();
  return static_cast<std::int64_t>(rt.tv_sec) * 1'000'000'000 + rt.tv_nsec - mono;
}

/// Information: what the node is doing (not with --quiet).
void note(const NodeOptions& o, const std::string& text) {
  if (!o.quiet) (void)std::fprintf(stderr, "ulc_node: %s\n", text.c_str());  // stderr: nowhere else
}

/// Something the user asked for that the node runs without (always shown).
void warn(const std::string& text) { (void)std::fprintf(stderr, "ulc_node: warning: %s\n", text.c_str()); }

void report(const NodeOptions& o, const RealtimeResult& r) {
  if (r.applied) {
    note(o, r.message);
  } else {
    warn(r.message);
  }
}

/// LCM and what uses it: the telemetry publisher and the command input (each null when off).
struct LcmSide {
  std::unique_ptr<lcm::LCM> lcm;
  std::unique_ptr<lcm_io::TelemetryPublisher> telemetry;
  std::unique_ptr<lcm_io::LcmCommandInput> commands;
};

/// Joins LCM only when telemetry or LCM commands need it. The default URL failing costs only
/// telemetry and the counting of ignored LCM commands (a warning); it is an error when the URL
/// was given, or when the commands come from LCM.
LcmSide open_lcm_side(const NodeOptions& o) {
  LcmSide side;
  if (!o.needs_lcm()) return side;
  const bool commands_from_lcm = o.command_source == CommandSource::kLcm;
  try {
    side.lcm = lcm_io::open_lcm(o.lcm_url);
  } catch (const lcm_io::LcmOpenError& e) {
    if (commands_from_lcm) {
      throw lcm_io::LcmOpenError(
          std::string(e.what()) +
          ", and --command-source lcm needs it: give the URL the autonomy stack publishes on "
          "with --lcm URL");
    }
    if (o.lcm_url_given) {
      throw lcm_io::LcmOpenError(std::string(e.what()) +
                                 "; give another with --lcm URL (memq:// keeps telemetry inside "
                                 "the process), or --no-telemetry");
    }
    warn(std::string(e.what()) +
         "; running without telemetry (--lcm URL picks another, --no-telemetry asks for none)");
    return side;
  }
  if (o.telemetry) {
    side.telemetry = std::make_unique<lcm_io::TelemetryPublisher>(*side.lcm, o.channel);
  }
  try {
    side.commands = std::make_unique<lcm_io::LcmCommandInput>(*side.lcm, o.lcm_command_channel,
                                                              o.lcm_config_channel);
  } catch (const lcm_io::LcmOpenError& e) {
    const std::string what = std::string(e.what()) + " at " + lcm_io::describe_url(o.lcm_url);
    if (commands_from_lcm) throw lcm_io::LcmOpenError(what);
    warn(what + "; LCM commands sent while the source is can are not counted");
  }
  return side;
}

int run(const NodeOptions& o, ShutdownSignals& signals) {
  // Opened first, so that an unwritable --summary path stops the node before it runs.
  std::optional<apps::OutputFile> summary_file;
  if (!o.summary_path.empty()) summary_file.emplace(o.summary_path, "summary");
  const NodeParams params = load_node_params(o.params_path, o.sim);
  core::Controller controller(params.vehicle, params.controller);
  const bool commands_from_lcm = o.command_source == CommandSource::kLcm;

  std::optional<scenario::Scenario> sc;
  std::unique_ptr<SimWorld> world;
  std::unique_ptr<can_io::Transport> socketcan;
  can_io::Transport* bus = nullptr;
  if (o.sim) {
    sc = scenario::load_scenario_file(
        scenario::resolve_scenario_path(o.scenario, params.scenario_dir));
    // With LCM commands the LCM stack is the autonomy stack: the scenario's own commands stay
    // off the bus; its driver, faults, grade and foreign senders still play.
    world = std::make_unique<SimWorld>(params.vehicle, params.sim, *sc, kSimSeed,
                                       controller_id_filter(),
                                       /*play_commands=*/!commands_from_lcm);
    bus = &world->node_endpoint();
  } else {
    can_io::SocketCanOptions can_options;
    can_options.filter = controller_id_filter();
    auto can = can_io::SocketCanTransport::open(o.can_interface, can_options);
    // The loop drains the socket once per cycle: its buffer must hold a full bus until then.
    const int granted = can->receive_buffer_bytes();
    if (granted >= 0 && granted < can_options.receive_buffer_bytes) {
      warn("the receive buffer of " + o.can_interface + " is " + std::to_string(granted) +
           " bytes, not " + std::to_string(can_options.receive_buffer_bytes) + ": it holds " +
           std::to_string(can_io::frames_held(granted) * 1000 / can_io::kWorstCaseFramesPerSecond) +
           " ms of a full bus, not " + std::to_string(can_io::kReceiveWindowNs / 1'000'000) +
           " (sysctl -w net.core.rmem_max=" +
           std::to_string((can_options.receive_buffer_bytes + 1) / 2) + ")");
    }
    socketcan = std::move(can);
    bus = socketcan.get();
  }

  // Before SCHED_FIFO (below), so that LCM's receive thread keeps normal scheduling.
  const LcmSide lcm = open_lcm_side(o);

  std::unique_ptr<FrameRecorder> recorder;
  if (!o.record_path.empty()) {
    recorder = std::make_unique<FrameRecorder>(o.record_path, bus->name(),
                                               o.sim ? kSimRecordEpochNs : realtime_minus_monotonic_ns());
  }

  if (o.lock_memory) report(o, lock_memory());
  if (o.rt_priority > 0) report(o, set_fifo_priority(o.rt_priority));

  UlcNode node(*bus, controller, recorder.get(), lcm.telemetry.get(), lcm.commands.get(),
               o.command_source);

  LoopOptions loop;
  loop.fast = o.fast;
  loop.release_cycles = params.controller.supervisor.release_cycles;
  const double duration_s = o.duration_s > 0 ? o.duration_s
                            : o.sim          ? static_cast<double>(sc->duration_ns) * 1e-9
                                             : 0.0;
  loop.duration_ns = static_cast<std::int64_t>(duration_s * 1e9);
  if (o.sim) {
    loop.base_ns = monotonic_now_ns();
    loop.first_deadline_ns = 0;
  } else {
    loop.base_ns = 0;
    loop.first_deadline_ns = monotonic_now_ns() + kCyclePeriodNs;
  }

  if (o.sim) {
    note(o, "scenario " + sc->name + ": " + sc->description + " (" +
                std::to_string(static_cast<int>(duration_s)) + " s" +
                (o.fast ? ", as fast as the CPU allows" : ", real time") + ")");
  } else {
    note(o, "running on " + o.can_interface + "; SIGINT or SIGTERM to stop");
  }
  if (commands_from_lcm) {
    note(o, "ULC commands from LCM " + o.lcm_command_channel + " and " + o.lcm_config_channel +
                " at " + lcm_io::describe_url(o.lcm_url) +
                (o.sim ? " (the scenario's own commands are not played)" : "") +
                "; 0x076/0x077 on the bus are ignored");
  }
  RunObserver observer(world.get(), !o.quiet, duration_s);
  const LoopOutcome outcome = run_loop(node, signals, world.get(), recorder.get(), &observer, loop);
  observer.finish();

  RunSummary s;
  s.mode = o.sim ? (o.fast ? "sim (fast)" : "sim (real time)") : "can";
  s.source = o.sim ? sc->name : o.can_interface;
  s.end_reason = outcome.signal == SIGINT    ? "SIGINT"
                 : outcome.signal == SIGTERM ? "SIGTERM"
                 : o.duration_s > 0          ? "duration"
                                             : "scenario end";
  s.duration_s = static_cast<double>(outcome.last_cycle_ns - outcome.first_cycle_ns) * 1e-9;
  s.wall_s = outcome.wall_s;
  s.cycles = node.cycles();
  if (world) {
    const sim::Truth& truth = world->car().truth();
    s.have_truth = true;
    s.distance_m = truth.distance_m;
    s.final_speed_mps = truth.speed_mps;
    s.speed_error_mps = observer.speed_error();
    s.yaw_rate_error_radps = observer.yaw_rate_error();
  }
  const core::Counters& counters = node.outputs().diag.counters;
  s.counters = counters;
  for (std::size_t i = 0; i < core::kLimitCount; ++i) {
    if (counters.limits[i] > 0) {
      s.limit_cycles.emplace_back(core::to_string(static_cast<core::Limit>(i)),
                                  counters.limits[i]);
    }
  }
  s.bus = node.bus_counts();
  if (s.bus.rx_dropped > 0) {
    warn(std::to_string(s.bus.rx_dropped) + " frames were dropped before the node could read them" +
         (o.sim ? " (the node's virtual-bus queue was full)"
                : " (the socket's receive buffer overflowed, SO_RXQ_OVFL)"));
  }
  s.commands = node.command_counts();
  if (const lcm_io::LcmCommandInput* in = node.lcm_commands()) {
    s.lcm_input = true;
    s.lcm_command_channel = in->command_channel();
    s.lcm_config_channel = in->config_channel();
    s.lcm_input_failed = in->failed();
    s.lcm_last_rejection = in->last_rejection();
    if (in->failed()) warn("LCM reported an error and the node stopped receiving LCM commands");
  }
  s.encoder_refused = node.encoder().counters().refused;
  s.encoder_saturated = node.encoder().counters().saturated;
  if (lcm.telemetry) {
    s.telemetry_published = static_cast<std::uint64_t>(lcm.telemetry->published());
    s.telemetry_failed = static_cast<std::uint64_t>(lcm.telemetry->failed());
  }
  if (recorder) {
    s.record_path = recorder->path();
    s.record_frames = recorder->frames_written();
    if (!recorder->good()) {
      warn("writing the record " + recorder->path() + " failed");
    }
  }
  s.timing = outcome.timing;
  s.timing_simulated = o.sim && o.fast;

  if (!o.quiet) print_summary_table(s, std::cout);
  if (summary_file) summary_file->commit(summary_json(s));
  const std::string out_error = apps::flush_stdout("writing the summary table");
  if (!out_error.empty()) {
    (void)std::fprintf(stderr, "ulc_node: %s\n", out_error.c_str());  // stderr: nowhere else to say it
    return 1;
  }
  return recorder && !recorder->good() ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    // First, before LCM can start a thread: SIGINT/SIGTERM are latched for the loop.
    ShutdownSignals signals;
    const ParseResult parsed = parse_options(argc, argv, apps::default_params_dir());
    if (!parsed.run) {
      (void)std::fputs(parsed.out.c_str(), stdout);  // checked by flush_stdout (ferror) below
      (void)std::fputs(parsed.err.c_str(), stderr);  // stderr: nowhere else to say it
      const std::string out_error = apps::flush_stdout();
      if (!out_error.empty()) {
        (void)std::fprintf(stderr, "ulc_node: %s\n", out_error.c_str());
        return 1;
      }
      return parsed.exit_code;
    }
    return run(parsed.options, signals);
  } catch (const std::exception& e) {
    (void)std::fprintf(stderr, "ulc_node: %s\n", e.what());  // stderr: nowhere else to say it
    return 1;
  }
}

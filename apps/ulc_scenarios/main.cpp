// ulc_scenarios: plays scenarios through a controller (the ULC and the twist-controller
// baseline) and the virtual Pacifica in simulated time, scores them from the simulator's truth
// and writes JSON, a markdown table and per-cycle CSV traces. docs/scenarios.md explains the
// scores; docs/results.md shows them.

#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "apps/common/checked_output.hpp"
#include "apps/common/data_dir.hpp"
#include "apps/common/version_text.hpp"
#include "apps/ulc_scenarios/cars.hpp"
#include "apps/ulc_scenarios/closed_loop.hpp"
#include "apps/ulc_scenarios/goal_exceptions.hpp"
#include "apps/ulc_scenarios/results.hpp"
#include "apps/ulc_scenarios/sweep.hpp"
#include "ulc/baseline/twist_controller.hpp"
#include "ulc/core/controller.hpp"
#include "ulc/params/load.hpp"
#include "ulc/scenario/load.hpp"

namespace {

struct Options {
  std::vector<std::string> scenarios;
  // Defaults under the data directory (apps/common/data_dir.hpp), set in main().
  std::string scenarios_dir;
  std::string vehicle_file;
  std::string controller_file;
  std::vector<std::string> controllers = {"ulc", "baseline_limits", "baseline"};
  bool controllers_given = false;
  std::uint64_t seed = 1;
  std::string json_file;
  std::string results_md;
  std::string trace_dir;
  bool goal = false;
  std::string goal_exceptions;
  bool list = false;
  bool quiet = false;
  std::string cars_file;
  std::string robustness_md;
};

std::unique_ptr<ulc::core::LatLonController> make_controller(const std::string& name,
                                                            const ulc::params::VehicleParams& vehicle,
                                                            const ulc::params::ControllerParams& params) {
  if (name == "ulc") return std::make_unique<ulc::core::Controller>(vehicle, params);
  if (name == "baseline") return std::make_unique<ulc::baseline::TwistController>(vehicle);
  if (name == "baseline_limits") {
    ulc::baseline::TwistParams p;
    p.limits_from_config = true;
    return std::make_unique<ulc::baseline::TwistController>(vehicle, p);
  }
  throw std::invalid_argument("unknown controller '" + name + "' (known: ulc, baseline_limits, baseline)");
}

// The goal compares the ULC with the limit-matched baseline when it ran, else the default one.
const ulc::runner::RunResult* find_run(const std::vector<ulc::runner::RunResult>& runs, std::size_t first,
                                      const std::string& controller) {
  for (std::size_t i = first; i < runs.size(); ++i) {
    if (runs[i].controller == controller) return &runs[i];
  }
  return nullptr;
}

const ulc::runner::RunResult* goal_baseline(const std::vector<ulc::runner::RunResult>& runs, std::size_t first) {
  const ulc::runner::RunResult* b = find_run(runs, first, "baseline_limits");
  return b != nullptr ? b : find_run(runs, first, "baseline");
}

/// `status`, or 2 (with the error on stderr) when what was printed did not reach stdout.
int stdout_status(int status = 0) {
  const std::string err = ulc::apps::flush_stdout();
  if (err.empty()) return status;
  std::cerr << "ulc_scenarios: " << err << "\n";
  return 2;
}

int run(const Options& o) {
  namespace sc = ulc::scenario;
  // Opened first, so that an unwritable --json path stops the program before the runs.
  std::optional<ulc::apps::OutputFile> json_file;
  if (!o.json_file.empty()) json_file.emplace(o.json_file, "JSON results");
  std::vector<std::string> names = o.scenarios;
  if (names.empty()) names = sc::list_scenarios(o.scenarios_dir);
  if (names.empty()) throw std::runtime_error("no scenarios in " + o.scenarios_dir);
  std::vector<sc::Scenario> scenarios;
  scenarios.reserve(names.size());
  for (const std::string& n : names) {
    scenarios.push_back(sc::load_scenario_file(sc::resolve_scenario_path(n, o.scenarios_dir)));
  }
  if (o.list) {
    for (const sc::Scenario& s : scenarios) {
      std::cout << s.name << "  " << static_cast<double>(s.duration_ns) * 1e-9 << " s  " << s.description << "\n";
    }
    return stdout_status();
  }

  ulc::runner::RunSetup setup;
  setup.vehicle = ulc::params::load_vehicle_file(o.vehicle_file);
  setup.sim = ulc::params::load_sim_file(o.vehicle_file);
  const ulc::params::ControllerParams controller_params = ulc::params::load_controller_file(o.controller_file);
  setup.score.lin_accel_table = controller_params.defaults.lin_accel;
  setup.seed = o.seed;
  setup.keep_trace = !o.trace_dir.empty();

  if (!o.cars_file.empty()) {
    // The robustness sweep: every scenario on every car, the ULC against the limit-matched
    // baseline (docs/robustness.md).
    ulc::runner::SweepSetup sw;
    sw.base = setup;
    sw.cars = ulc::runner::load_cars(o.cars_file, o.vehicle_file);
    sw.controllers = o.controllers_given ? o.controllers : std::vector<std::string>{"ulc", "baseline_limits"};
    sw.trace_dir = o.trace_dir;
    sw.progress = !o.quiet;
    const auto make = [&](const std::string& name) { return make_controller(name, setup.vehicle, controller_params); };
    const ulc::runner::SweepResult result = ulc::runner::run_sweep(sw, scenarios, make);
    if (json_file) json_file->commit(ulc::runner::sweep_json(result).dump(2) + "\n");
    if (!o.robustness_md.empty()) {
      ulc::runner::replace_marked_section(o.robustness_md, ulc::runner::sweep_markdown(result));
    }
    std::cout << ulc::runner::sweep_summary(result);
    return stdout_status(o.goal && !result.all_met() ? 1 : 0);
  }

  std::vector<std::unique_ptr<ulc::core::LatLonController>> controllers;
  controllers.reserve(o.controllers.size());
  for (const std::string& c : o.controllers) {
    controllers.push_back(make_controller(c, setup.vehicle, controller_params));
  }
  if (!o.trace_dir.empty()) std::filesystem::create_directories(o.trace_dir);

  std::vector<ulc::runner::RunResult> runs;
  std::vector<ulc::runner::GoalResult> goal;
  for (const sc::Scenario& s : scenarios) {
    const ulc::runner::RunResult* ulc_run = nullptr;
    const ulc::runner::RunResult* baseline_run = nullptr;
    const std::size_t first = runs.size();
    for (auto& c : controllers) {
      runs.push_back(ulc::runner::run_closed_loop(s, *c, setup));
      ulc::runner::RunResult& r = runs.back();
      if (!o.quiet) {
        std::cout << ulc::runner::summary_line(r) << '\n' << std::flush;
        ulc::apps::require_stdout();
      }
      if (!o.trace_dir.empty()) {
        ulc::apps::OutputFile csv(o.trace_dir + "/" + r.scenario + "." + r.controller + ".csv",
                                  "trace");
        std::ostringstream text;
        ulc::runner::write_trace_csv(text, r);
        csv.commit(text.str());
        r.trace.clear();
        r.trace.shrink_to_fit();
      }
    }
    ulc_run = find_run(runs, first, "ulc");
    baseline_run = goal_baseline(runs, first);
    if (ulc_run != nullptr && baseline_run != nullptr) {
      goal.push_back(ulc::runner::evaluate_goal(*ulc_run, *baseline_run));
    }
  }

  std::vector<ulc::runner::GoalException> exceptions;
  std::vector<ulc::runner::ExceptionCheck> exception_checks;
  std::vector<ulc::runner::GoalResult> judged = goal;  // the full goal stays in `goal`
  if (!o.goal_exceptions.empty()) {
    exceptions = ulc::runner::load_goal_exceptions(o.goal_exceptions);
    exception_checks = ulc::runner::apply_goal_exceptions(exceptions, judged, o.scenarios.empty());
  }

  if (json_file) {
    std::ostringstream js;
    ulc::runner::write_json(js, runs, goal);
    json_file->commit(js.str());
  }
  if (!o.results_md.empty()) {
    ulc::runner::replace_marked_section(o.results_md,
                                        ulc::runner::markdown_tables(runs, goal, exception_checks));
  }

  bool met = true;
  for (const ulc::runner::GoalResult& g : goal) {
    if (g.ok()) continue;
    met = false;
    std::cout << "goal missed on " << g.scenario << ":";
    if (!g.speed_ok) std::cout << " speed RMS ratio " << g.speed_ratio << " > 0.5;";
    if (!g.yaw_ok) std::cout << " yaw-rate RMS ratio " << g.yaw_ratio << " > 0.5;";
    if (g.violations) std::cout << " " << g.violations << " limit violations;";
    if (!g.accel_ok) std::cout << " peak accel " << g.accel_excess_mps2 << " m/s^2 over its limit;";
    if (!g.checks_ok) std::cout << " failed checks: " << g.failed_checks << ";";
    std::cout << "\n";
  }
  if (o.goal) {
    if (goal.size() != scenarios.size()) {
      std::cerr << "ulc_scenarios: --goal needs the ulc and a baseline controller\n";
      return 2;
    }
    std::cout << (met ? "goal met on every scenario" : "goal missed") << " (" << goal.size() << " scenarios)\n";
    if (o.goal_exceptions.empty()) return stdout_status(met ? 0 : 1);
    // CI: every comparison not listed must meet the goal; a listed one must stay within its
    // entry, and an entry that meets the goal must be removed.
    bool ci_ok = true;
    for (const ulc::runner::GoalResult& g : judged) ci_ok = ci_ok && g.ok();
    for (const ulc::runner::ExceptionCheck& c : exception_checks) {
      std::cout << "exception " << c.exception.scenario << " " << to_string(c.exception.metric) << ": "
                << (c.ok ? "holds, " : "FAILS, ") << c.verdict << "\n";
      ci_ok = ci_ok && c.ok;
    }
    std::cout << (ci_ok ? "goal met except for the listed exceptions" : "goal missed beyond the listed exceptions")
              << " (" << o.goal_exceptions << ")\n";
    return stdout_status(ci_ok ? 0 : 1);
  }
  return stdout_status();
}

}  // namespace

// A function try block: nothing the set-up throws (CLI11, the paths) escapes main.
int main(int argc, char** argv) try {
  Options o;
  const std::string params = ulc::apps::default_params_dir();
  o.scenarios_dir = params + "/scenarios";
  o.vehicle_file = params + "/pacifica.yaml";
  o.controller_file = params + "/controller.yaml";
  CLI::App app{
      "Plays ULC scenarios through the ULC and the twist-controller baseline on the virtual\n"
      "Pacifica in simulated time and scores every run from the simulator's truth\n"
      "(docs/scenarios.md, \"Scores\"). Prints one line per run; --json, --results-md and\n"
      "--trace-dir write the results. Exit status: 0 done (with --goal: goal met), 1 goal\n"
      "missed (--goal), 2 bad input or an output that could not be written (named).\n"
      "Parameter and scenario files default to $ULC_DATA_DIR/params, else the installed\n"
      "share/ulc/params, else the source tree's params/."};
  app.name("ulc_scenarios");
  app.set_version_flag("--version", ulc::apps::version_text("ulc_scenarios"));
  app.add_option("scenarios", o.scenarios,
                 "Scenario names (looked up in --scenarios-dir) or files; default: every *.yaml there");
  app.add_option("--scenarios-dir", o.scenarios_dir, "Directory of scenario files")->capture_default_str();
  app.add_option("--vehicle", o.vehicle_file, "Vehicle file: its vehicle: and sim: sections")
      ->capture_default_str();
  app.add_option("--controller-params", o.controller_file,
                 "ULC tuning (also gives the LIN_ACCEL default table the ideal reference uses)")
      ->capture_default_str();
  app.add_option("--controllers", o.controllers,
                 "Controllers to run, in order: ulc, baseline_limits (the twist controller with its "
                 "accel clamp at the LIN_ACCEL / LIN_DECEL in force: the goal's comparison), baseline "
                 "(its default clamp); with --cars the default is ulc,baseline_limits")
      ->delimiter(',')
      ->capture_default_str()
      ->each([&o](const std::string&) { o.controllers_given = true; });
  app.add_option("--seed", o.seed, "Simulator seed (sensor noise)")->capture_default_str();
  app.add_option("--json", o.json_file, "Write every run's scores and the goal table as JSON");
  app.add_option("--results-md", o.results_md,
                 "Replace the section between <!-- results:begin --> and <!-- results:end --> of "
                 "this markdown file with the results tables (e.g. docs/results.md)");
  app.add_option("--trace-dir", o.trace_dir,
                 "Write one CSV per run, <dir>/<scenario>.<controller>.csv, one row per 20 ms cycle");
  app.add_flag("--goal", o.goal,
               "Exit 1 unless, on every scenario (with --cars: on every car), the ULC meets the goal: at "
               "most half the limit-matched baseline's RMS speed and yaw-rate errors (where they apply, "
               "not on fail-safe scenarios), no limit violations, accelerations within the limits + "
               "0.10 m/s^2 (0.5 s means), rollback <= 0.05 m, steady-state error <= 0.05 m/s, checks passed");
  app.add_option("--cars", o.cars_file,
                 "Robustness sweep: play every scenario on every car of this file (e.g. "
                 "params/robustness/cars.yaml; each car changes fields of the vehicle file's sim:)");
  app.add_option("--robustness-md", o.robustness_md,
                 "With --cars: replace the section between <!-- results:begin --> and <!-- results:end --> "
                 "of this markdown file with the pass matrix and the worst cases (e.g. docs/robustness.md)");
  app.add_option("--goal-exceptions", o.goal_exceptions,
                 "With --goal: judge the comparisons listed in this file (e.g. params/goal_exceptions.yaml) "
                 "against their entries instead of the 0.5 ratio; an entry that meets the goal fails "
                 "(remove it). Without it --goal checks the full goal. Listed in the markdown too");
  app.add_flag("--list", o.list, "List the scenarios (name, duration, description) and exit");
  app.add_flag("--quiet", o.quiet, "No per-run lines");
  CLI11_PARSE(app, argc, argv);
  return run(o);
} catch (const std::exception& e) {
  std::cerr << "ulc_scenarios: " << e.what() << "\n";
  return 2;
}

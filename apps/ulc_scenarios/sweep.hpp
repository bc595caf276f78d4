#pragma once
// The robustness sweep (docs/robustness.md): every scenario on every car of a cars file
// (cars.hpp), the ULC against the limit-matched baseline, the goal (results.hpp) per
// (car, scenario), a pass matrix and the worst case per metric.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/ulc_scenarios/cars.hpp"
#include "apps/ulc_scenarios/closed_loop.hpp"
#include "apps/ulc_scenarios/results.hpp"

namespace ulc::runner {

struct SweepSetup {
  RunSetup base;                         ///< vehicle, score parameters; sim and seed per car
  std::vector<Car> cars;
  std::vector<std::string> controllers;  ///< e.g. ulc, baseline_limits
  std::string trace_dir;                 ///< "" or DIR: DIR/<car>/<scenario>.<controller>.csv
  bool progress = true;                  ///< one line per car on stdout
};

struct CarResult {
  Car car;
  std::vector<RunResult> runs;   ///< traces dropped
  std::vector<GoalResult> goal;  ///< one per scenario (when ulc and a baseline ran)
};

struct SweepResult {
  std::vector<std::string> scenarios;
  std::vector<CarResult> cars;
  bool all_met() const;
};

using ControllerFactory = std::function<std::unique_ptr<core::LatLonController>(const std::string&)>;

SweepResult run_sweep(const SweepSetup& setup, const std::vector<scenario::Scenario>& scenarios,
                      const ControllerFactory& make);

/// {"cars": [{"name", "description", "seed", "runs": [...], "goal": [...]}]}.
nlohmann::json sweep_json(const SweepResult& r);
/// The pass matrix (scenario x car: "met" or what missed) and the worst case of each goal metric.
std::string sweep_markdown(const SweepResult& r);
/// A few lines for the terminal: pairs meeting the goal, the worst cases.
std::string sweep_summary(const SweepResult& r);

}  // namespace ulc::runner

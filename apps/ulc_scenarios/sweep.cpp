#include "apps/ulc_scenarios/sweep.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace ulc::runner {
namespace {

std::string fixed(double v, int decimals) {
  char buf[64];
  (void)std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// One goal metric: how to read it from a GoalResult, its bound, and the worst value seen.
struct Metric {
  const char* name;
  const char* bound_text;
  int decimals;
  std::function<bool(const GoalResult&, double&)> value;  // false: does not apply
  std::function<bool(const GoalResult&)> ok;
};

const std::vector<Metric>& metrics() {
  static const std::vector<Metric> kMetrics = {
      {"speed RMS ulc / baseline_limits", "<= 0.5", 2,
       [](const GoalResult& g, double& v) { v = g.speed_ratio; return g.speed_applies; },
       [](const GoalResult& g) { return g.speed_ok; }},
      {"yaw-rate RMS ulc / baseline_limits", "<= 0.5", 2,
       [](const GoalResult& g, double& v) { v = g.yaw_ratio; return g.yaw_applies; },
       [](const GoalResult& g) { return g.yaw_ok; }},
      {"lon accel over the limit in force, 0.5 s mean (m/s^2)", "<= 0.10", 3,
       [](const GoalResult& g, double& v) { v = g.accel_excess_mps2; return g.accel_applies; },
       [](const GoalResult& g) { return g.accel_ok; }},
      {"lat accel over LAT_ACCEL, 0.5 s mean (m/s^2)", "<= 0.10", 3,
       [](const GoalResult& g, double& v) { v = g.lat_excess_mps2; return g.lat_applies; },
       [](const GoalResult& g) { return g.lat_ok; }},
      {"rollback (m)", "<= 0.05", 3,
       [](const GoalResult& g, double& v) { v = g.rollback_m; return true; },
       [](const GoalResult& g) { return g.rollback_ok; }},
      {"steady-state speed error, 0.5 s mean (m/s)", "<= 0.05", 3,
       [](const GoalResult& g, double& v) { v = g.steady_error_mps; return true; },
       [](const GoalResult& g) { return g.steady_ok; }},
      {"limit violations (samples)", "0", 0,
       [](const GoalResult& g, double& v) { v = g.violations; return true; },
       [](const GoalResult& g) { return g.violations == 0; }},
      {"scenario checks failed", "0", 0,
       [](const GoalResult& g, double& v) { v = g.checks_ok ? 0.0 : 1.0; return true; },
       [](const GoalResult& g) { return g.checks_ok; }},
  };
  return kMetrics;
}

}  // namespace

bool SweepResult::all_met() const {
  for (const CarResult& c : cars) {
    for (const GoalResult& g : c.goal) {
      if (!g.ok()) return false;
    }
  }
  return true;
}

SweepResult run_sweep(const SweepSetup& setup, const std::vector<scenario::Scenario>& scenarios,
                      const ControllerFactory& make) {
  SweepResult out;
  for (const scenario::Scenario& s : scenarios) out.scenarios.push_back(s.name);
  std::vector<std::unique_ptr<core::LatLonController>> controllers;
  controllers.reserve(setup.controllers.size());
  for (const std::string& c : setup.controllers) controllers.push_back(make(c));
  for (const Car& car : setup.cars) {
    RunSetup rs = setup.base;
    rs.sim = car.sim;
    rs.seed = car.seed;
    rs.keep_trace = !setup.trace_dir.empty();
    const std::string dir = setup.trace_dir.empty() ? "" : setup.trace_dir + "/" + car.name;
    if (!dir.empty()) std::filesystem::create_directories(dir);
    CarResult cr;
    cr.car = car;
    for (const scenario::Scenario& s : scenarios) {
      const std::size_t first = cr.runs.size();
      for (auto& c : controllers) {
        cr.runs.push_back(run_closed_loop(s, *c, rs));
        RunResult& r = cr.runs.back();
        if (!dir.empty()) {
          std::ofstream csv(dir + "/" + r.scenario + "." + r.controller + ".csv");
          write_trace_csv(csv, r);
          if (!csv) throw std::runtime_error("cannot write the trace of " + r.scenario + " to " + dir);
        }
        r.trace.clear();
        r.trace.shrink_to_fit();
      }
      const RunResult* u = nullptr;
      const RunResult* b = nullptr;
      for (std::size_t i = first; i < cr.runs.size(); ++i) {
        if (cr.runs[i].controller == "ulc") u = &cr.runs[i];
        if (cr.runs[i].controller == "baseline_limits" || (b == nullptr && cr.runs[i].controller == "baseline")) {
          b = &cr.runs[i];
        }
      }
      if (u != nullptr && b != nullptr) cr.goal.push_back(evaluate_goal(*u, *b));
    }
    if (setup.progress) {
      std::size_t met = 0;
      for (const GoalResult& g : cr.goal) met += g.ok() ? 1 : 0;
      std::cout << "car " << car.name << ": goal met on " << met << " of " << cr.goal.size() << " scenarios\n"
                << std::flush;
    }
    out.cars.push_back(std::move(cr));
  }
  return out;
}

nlohmann::json sweep_json(const SweepResult& r) {
  nlohmann::json j;
  j["scenarios"] = r.scenarios;
  j["cars"] = nlohmann::json::array();
  for (const CarResult& c : r.cars) {
    nlohmann::json cj;
    cj["name"] = c.car.name;
    cj["description"] = c.car.description;
    cj["seed"] = c.car.seed;
    cj["runs"] = nlohmann::json::array();
    for (const RunResult& run : c.runs) cj["runs"].push_back(run_json(run));
    cj["goal"] = nlohmann::json::array();
    for (const GoalResult& g : c.goal) cj["goal"].push_back(goal_json(g));
    j["cars"].push_back(cj);
  }
  return j;
}

std::string sweep_markdown(const SweepResult& r) {
  std::ostringstream os;
  std::size_t pairs = 0, met = 0;
  for (const CarResult& c : r.cars) {
    for (const GoalResult& g : c.goal) {
      ++pairs;
      met += g.ok() ? 1 : 0;
    }
  }
  os << "Goal met on " << met << " of " << pairs << " (car, scenario) pairs.\n\n";
  os << "| car | description | seed | goal met |\n| --- | --- | --- | --- |\n";
  for (const CarResult& c : r.cars) {
    std::size_t m = 0;
    for (const GoalResult& g : c.goal) m += g.ok() ? 1 : 0;
    os << "| " << c.car.name << " | " << c.car.description << " | " << c.car.seed << " | " << m << " / "
       << c.goal.size() << " |\n";
  }
  os << "\nPass matrix: `met`, or the parts of the goal that missed.\n\n| scenario |";
  for (const CarResult& c : r.cars) os << " " << c.car.name << " |";
  os << "\n| --- |";
  for (std::size_t i = 0; i < r.cars.size(); ++i) os << " --- |";
  os << "\n";
  for (std::size_t k = 0; k < r.scenarios.size(); ++k) {
    os << "| " << r.scenarios[k] << " |";
    for (const CarResult& c : r.cars) {
      const GoalResult* g = nullptr;
      for (const GoalResult& x : c.goal) {
        if (x.scenario == r.scenarios[k]) g = &x;
      }
      os << " " << (g == nullptr ? "–" : g->ok() ? "met" : "**" + g->missed() + "**") << " |";
    }
    os << "\n";
  }
  os << "\nWorst case per metric over every car and scenario:\n\n"
        "| metric | bound | worst | where (car / scenario) | pairs outside the bound |\n"
        "| --- | --- | --- | --- | --- |\n";
  for (const Metric& m : metrics()) {
    double worst = -std::numeric_limits<double>::infinity();
    std::string where = "–";
    std::size_t outside = 0;
    for (const CarResult& c : r.cars) {
      for (const GoalResult& g : c.goal) {
        double v = 0.0;
        if (!m.value(g, v)) continue;
        if (!m.ok(g)) ++outside;
        if (v > worst) {
          worst = v;
          where = c.car.name + " / " + g.scenario;
        }
      }
    }
    os << "| " << m.name << " | " << m.bound_text << " | "
       << (std::isfinite(worst) ? fixed(worst, m.decimals) : std::string("–")) << " | " << where << " | "
       << outside << " |\n";
  }
  return os.str();
}

std::string sweep_summary(const SweepResult& r) {
  std::ostringstream os;
  std::size_t pairs = 0, met = 0;
  for (const CarResult& c : r.cars) {
    for (const GoalResult& g : c.goal) {
      ++pairs;
      met += g.ok() ? 1 : 0;
    }
  }
  os << "robustness sweep: goal met on " << met << " of " << pairs << " (car, scenario) pairs\n";
  for (const CarResult& c : r.cars) {
    for (const GoalResult& g : c.goal) {
      if (!g.ok()) os << "  missed: " << c.car.name << " / " << g.scenario << ": " << g.missed() << "\n";
    }
  }
  return os.str();
}

}  // namespace ulc::runner

#include "apps/ulc_scenarios/goal_exceptions.hpp"

#include <sstream>

#include "ulc/params/yaml_fields.hpp"

namespace ulc::runner {

using params::ParamError;
using params::Section;

const char* to_string(GoalException::Metric m) noexcept {
  return m == GoalException::Metric::kSpeedRmsRatio ? "speed_rms_ratio" : "yaw_rate_rms_ratio";
}

std::vector<GoalException> load_goal_exceptions(const std::string& path) {
  const YAML::Node root = params::load_yaml_file(path);
  if (!root["goal_exceptions"] || !root["goal_exceptions"].IsSequence()) {
    throw ParamError(path + ": goal_exceptions must be a list");
  }
  const YAML::Node list = root["goal_exceptions"];
  std::vector<GoalException> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string name = "goal_exceptions[" + std::to_string(i) + "]";
    YAML::Node wrap;
    wrap[name] = list[i];
    Section s(wrap, name, path);
    GoalException e;
    e.scenario = s.text("scenario");
    const std::string metric = s.text("metric");
    if (metric == "speed_rms_ratio") {
      e.metric = GoalException::Metric::kSpeedRmsRatio;
    } else if (metric == "yaw_rate_rms_ratio") {
      e.metric = GoalException::Metric::kYawRateRmsRatio;
    } else {
      throw ParamError(s.where("metric") + " = '" + metric +
                       "' is not one of speed_rms_ratio, yaw_rate_rms_ratio");
    }
    e.measured = s.number("measured", 0.5, 1e6, "");
    e.bound = s.number("bound", e.measured, 1e6, "");
    e.reason = s.text("reason");
    if (e.reason.empty()) throw ParamError(s.where("reason") + " must say why");
    s.reject_unknown();
    for (const GoalException& o : out) {
      if (o.scenario == e.scenario && o.metric == e.metric) {
        throw ParamError(s.where("scenario") + " = '" + e.scenario + "' is listed twice for " + metric);
      }
    }
    out.push_back(e);
  }
  return out;
}

std::vector<ExceptionCheck> apply_goal_exceptions(const std::vector<GoalException>& exceptions,
                                                  std::vector<GoalResult>& goal, bool require_all) {
  std::vector<ExceptionCheck> checks;
  for (const GoalException& e : exceptions) {
    ExceptionCheck c;
    c.exception = e;
    for (GoalResult& g : goal) {
      if (g.scenario != e.scenario) continue;
      const bool speed = e.metric == GoalException::Metric::kSpeedRmsRatio;
      const bool applies = speed ? g.speed_applies : g.yaw_applies;
      if (!applies) {
        c.verdict = std::string("the comparison does not apply (") +
                    (speed ? g.speed_skip_reason : g.yaw_skip_reason) + ")";
        break;
      }
      c.found = true;
      c.ratio = speed ? g.speed_ratio : g.yaw_ratio;
      std::ostringstream v;
      if (c.ratio <= 0.5) {
        v << "ratio " << c.ratio << " meets the goal: remove the exception";
      } else if (c.ratio > e.bound) {
        v << "ratio " << c.ratio << " is above the exception's bound " << e.bound << " (regressed)";
      } else {
        c.ok = true;
        v << "ratio " << c.ratio << " within the exception (measured " << e.measured << ", bound "
          << e.bound << ")";
      }
      c.verdict = v.str();
      if (c.ok) (speed ? g.speed_ok : g.yaw_ok) = true;
      break;
    }
    if (!c.found && c.verdict.empty()) {
      c.verdict = "scenario not run";
      c.ok = !require_all;
    }
    checks.push_back(c);
  }
  return checks;
}

}  // namespace ulc::runner

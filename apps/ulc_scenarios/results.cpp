#include "apps/ulc_scenarios/results.hpp"

#include "apps/common/checked_output.hpp"

#include "apps/ulc_scenarios/goal_exceptions.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace ulc::runner {
namespace {

using scenario::ReleaseTime;

// printf's %.*g and %.*f through a stream (the same digits), with no buffer to overrun or cut.
std::string num(double v, int precision = 4) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream s;
  s.precision(precision + 2);
  s << v;
  return s.str();
}

std::string fixed(double v, int decimals) {
  std::ostringstream s;
  s.setf(std::ios::fixed, std::ios::floatfield);
  s.precision(decimals);
  s << v;
  return s.str();
}

std::string release_cell(const ReleaseTime& r) {
  switch (r.state) {
    case ReleaseTime::State::kNotApplicable: return "–";
    case ReleaseTime::State::kNotTriggered: return "not triggered";
    case ReleaseTime::State::kReleased: return fixed(r.seconds, 2);
    case ReleaseTime::State::kNever: return "never";
  }
  return "?";
}

}  // namespace

std::string GoalResult::missed() const {
  std::string out;
  const auto add = [&out](bool ok, const char* name) {
    if (ok) return;
    if (!out.empty()) out += ", ";
    out += name;
  };
  add(speed_ok, "speed");
  add(yaw_ok, "yaw");
  add(violations == 0, "violations");
  add(accel_ok, "accel");
  add(lat_ok, "lat");
  add(rollback_ok, "rollback");
  add(steady_ok, "steady");
  add(checks_ok, "checks");
  return out;
}

GoalResult evaluate_goal(const RunResult& ulc, const RunResult& baseline, double ratio) {
  GoalResult g;
  g.scenario = ulc.scenario;
  g.baseline = baseline.controller;
  g.fail_safe = ulc.fail_safe;
  const scenario::Scores& u = ulc.scores;
  const scenario::Scores& b = baseline.scores;
  static const std::string kFailSafe = "fail-safe scenario: judged by its checks";
  g.speed_applies = !g.fail_safe && u.speed_compared && b.speed_compared;
  g.speed_skip_reason = g.fail_safe ? kFailSafe : !u.speed_compared ? u.speed_skip_reason : b.speed_skip_reason;
  if (g.speed_applies) {
    g.speed_ratio = b.speed_rms_error_mps > 0.0 ? u.speed_rms_error_mps / b.speed_rms_error_mps : std::numeric_limits<double>::infinity();
    g.speed_ok = u.speed_rms_error_mps <= ratio * b.speed_rms_error_mps;
  }
  g.yaw_applies = !g.fail_safe && u.yaw_compared && b.yaw_compared;
  g.yaw_skip_reason = g.fail_safe ? kFailSafe : !u.yaw_compared ? u.yaw_skip_reason : b.yaw_skip_reason;
  if (g.yaw_applies) {
    g.yaw_ratio = b.yaw_rate_rms_error_radps > 0.0 ? u.yaw_rate_rms_error_radps / b.yaw_rate_rms_error_radps
                                                   : std::numeric_limits<double>::infinity();
    g.yaw_ok = u.yaw_rate_rms_error_radps <= ratio * b.yaw_rate_rms_error_radps;
  }
  g.violations = u.limit_violations();
  g.accel_applies = scenario::metric_value(u, "lon_accel_excess_mean_max_mps2", g.accel_excess_mps2);
  g.accel_ok = !g.accel_applies || g.accel_excess_mps2 <= kAccelMarginMps2;
  g.lat_applies = scenario::metric_value(u, "lat_accel_excess_mean_max_mps2", g.lat_excess_mps2);
  g.lat_ok = !g.lat_applies || g.lat_excess_mps2 <= kAccelMarginMps2;
  g.rollback_m = u.rollback_m;
  g.rollback_ok = u.rollback_m <= kRollbackMaxM;
  g.steady_error_mps = u.steady_speed_error_max_mps;
  g.steady_ok = g.steady_error_mps <= kSteadyErrorMaxMps;
  g.speed_rms_mps = u.speed_rms_error_mps;
  g.nominal_speed_ok = g.fail_safe || !u.speed_compared || u.speed_rms_error_mps <= kNominalSpeedRmsMps;
  for (const scenario::CheckResult& c : ulc.checks) {
    if (c.pass) continue;
    g.checks_ok = false;
    if (!g.failed_checks.empty()) g.failed_checks += ", ";
    g.failed_checks += c.check.metric + " = " + (c.has_value ? num(c.value) : std::string("none"));
    if (c.check.has_min) g.failed_checks += " (min " + num(c.check.min) + ")";
    if (c.check.has_max) g.failed_checks += " (max " + num(c.check.max) + ")";
  }
  return g;
}

namespace {

nlohmann::json number_or_null(bool has, double v) { return has && std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json release_json(const ReleaseTime& r) {
  return number_or_null(r.state == ReleaseTime::State::kReleased, r.seconds);
}

nlohmann::json reason_or_null(bool applies, const std::string& reason) {
  return applies ? nlohmann::json() : nlohmann::json(reason);
}

}  // namespace

nlohmann::json run_json(const RunResult& r) {
  const scenario::Scores& s = r.scores;
  nlohmann::json j;
  j["scenario"] = r.scenario;
  j["controller"] = r.controller;
  j["description"] = r.description;
  j["fail_safe"] = r.fail_safe;
  j["simulated_s"] = r.simulated_s;
  j["speed_rms_error_mps"] = s.speed_rms_error_mps;
  j["speed_max_error_mps"] = s.speed_max_error_mps;
  j["speed_compared"] = s.speed_compared;
  j["speed_skip_reason"] = reason_or_null(s.speed_compared, s.speed_skip_reason);
  j["yaw_rate_rms_error_radps"] = s.yaw_rate_rms_error_radps;
  j["yaw_rate_max_error_radps"] = s.yaw_rate_max_error_radps;
  j["yaw_rate_compared"] = s.yaw_compared;
  j["yaw_rate_skip_reason"] = reason_or_null(s.yaw_compared, s.yaw_skip_reason);
  // Every metric a check may bound, under its name (null where it has no value).
  for (const std::string& name : scenario::metric_names()) {
    double v = 0.0;
    const bool has = scenario::metric_value(s, name, v);
    j[name] = number_or_null(has, v);
  }
  j["timeout_release_time_s"] = release_json(s.timeout_release);
  j["timeout_release"] = to_string(s.timeout_release.state);
  j["override_release_time_s"] = release_json(s.override_release);
  j["override_release"] = to_string(s.override_release.state);
  j["preemption_release_time_s"] = release_json(s.preemption_release);
  j["preemption_release"] = to_string(s.preemption_release.state);
  j["violations"] = {{"lat_accel", s.lat_accel_violations},
                     {"yaw_accel", s.yaw_accel_violations},
                     {"lon_accel", s.lon_accel_violations}};
  j["samples"] = {{"total", s.samples}, {"speed_scored", s.speed_samples}, {"yaw_scored", s.yaw_samples}};
  j["plumbing"] = {{"frames_rejected_by_car", r.frames_rejected_by_car},
                   {"frames_rejected_by_controller", r.frames_rejected_by_controller},
                   {"frames_refused_by_encoder", r.frames_refused_by_encoder},
                   {"player_encode_errors", r.player_encode_errors}};
  nlohmann::json checks = nlohmann::json::array();
  for (const scenario::CheckResult& c : r.checks) {
    checks.push_back({{"metric", c.check.metric},
                      {"min", number_or_null(c.check.has_min, c.check.min)},
                      {"max", number_or_null(c.check.has_max, c.check.max)},
                      {"value", number_or_null(c.has_value, c.value)},
                      {"pass", c.pass}});
  }
  j["checks"] = checks;
  return j;
}

nlohmann::json goal_json(const GoalResult& g) {
  return {{"scenario", g.scenario},
          {"baseline", g.baseline},
          {"fail_safe", g.fail_safe},
          {"speed_compared", g.speed_applies},
          {"speed_ratio", number_or_null(g.speed_applies, g.speed_ratio)},
          {"speed_skip_reason", reason_or_null(g.speed_applies, g.speed_skip_reason)},
          {"speed_ok", g.speed_ok},
          {"yaw_rate_compared", g.yaw_applies},
          {"yaw_rate_ratio", number_or_null(g.yaw_applies, g.yaw_ratio)},
          {"yaw_rate_skip_reason", reason_or_null(g.yaw_applies, g.yaw_skip_reason)},
          {"yaw_rate_ok", g.yaw_ok},
          {"ulc_limit_violations", g.violations},
          {"ulc_accel_excess_mps2", number_or_null(g.accel_applies, g.accel_excess_mps2)},
          {"accel_ok", g.accel_ok},
          {"ulc_lat_accel_excess_mps2", number_or_null(g.lat_applies, g.lat_excess_mps2)},
          {"lat_ok", g.lat_ok},
          {"ulc_rollback_m", g.rollback_m},
          {"rollback_ok", g.rollback_ok},
          {"ulc_steady_speed_error_mps", g.steady_error_mps},
          {"steady_ok", g.steady_ok},
          {"ulc_speed_rms_error_mps", g.speed_rms_mps},
          {"nominal_speed_ok", g.nominal_speed_ok},
          {"checks_ok", g.checks_ok},
          {"failed_checks", g.failed_checks.empty() ? nlohmann::json() : nlohmann::json(g.failed_checks)},
          {"missed", g.missed()},
          {"ok", g.ok()}};
}

void write_json(std::ostream& os, const std::vector<RunResult>& runs, const std::vector<GoalResult>& goal) {
  nlohmann::json j;
  j["runs"] = nlohmann::json::array();
  for (const RunResult& r : runs) j["runs"].push_back(run_json(r));
  j["goal"] = nlohmann::json::array();
  for (const GoalResult& g : goal) j["goal"].push_back(goal_json(g));
  os << j.dump(2) << "\n";
}

std::string markdown_tables(const std::vector<RunResult>& runs, const std::vector<GoalResult>& goal,
                            const std::vector<ExceptionCheck>& exceptions) {
  std::ostringstream os;
  os << "| scenario | controller | speed RMS / max error (m/s) | yaw-rate RMS / max error (rad/s) "
        "| peak lon accel / decel (m/s^2) | peak lat accel (m/s^2) | peak lat jerk (m/s^3) "
        "| peak steer rate (deg/s) | creep / rollback (m) | release: timeout / override / preempt (s) "
        "| limit violations |\n";
  os << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const RunResult& r : runs) {
    const scenario::Scores& s = r.scores;
    os << "| " << r.scenario << " | " << r.controller << " | " << fixed(s.speed_rms_error_mps, 3) << " / "
       << fixed(s.speed_max_error_mps, 2) << (s.speed_compared ? "" : " (not compared)") << " | "
       << fixed(s.yaw_rate_rms_error_radps, 4) << " / " << fixed(s.yaw_rate_max_error_radps, 3)
       << (s.yaw_compared ? "" : " (not compared)") << " | " << fixed(s.lon_accel_max_mps2, 2) << " / "
       << fixed(s.lon_decel_max_mps2, 2) << " | " << fixed(s.lat_accel_max_mps2, 2) << " | "
       << fixed(s.lat_jerk_max_mps3, 1) << " | " << fixed(s.steer_rate_max_degps, 0) << " | "
       << fixed(s.standstill_creep_m, 3) << " / " << fixed(s.rollback_m, 3) << " | "
       << release_cell(s.timeout_release) << " / " << release_cell(s.override_release) << " / "
       << release_cell(s.preemption_release) << " | " << s.limit_violations() << " |\n";
  }
  if (!goal.empty()) {
    os << "\n| scenario | compared with | speed RMS ulc/baseline | yaw-rate RMS ulc/baseline | ULC violations "
          "| ULC lon accel over limit, 0.5 s mean (m/s^2) | ULC lat accel over LAT_ACCEL, 0.5 s mean (m/s^2) "
          "| rollback (m) | steady-state speed error (m/s) | ULC speed RMS vs ideal (m/s) | ULC checks | goal |\n"
          "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const GoalResult& g : goal) {
      const std::string margin = " (> " + fixed(kAccelMarginMps2, 2) + ")";
      os << "| " << g.scenario << " | " << g.baseline << " | "
         << (g.speed_applies ? fixed(g.speed_ratio, 2) + (g.speed_ok ? "" : " (> 0.5)")
                             : (g.fail_safe ? "fail-safe" : "not compared"))
         << " | "
         << (g.yaw_applies ? fixed(g.yaw_ratio, 2) + (g.yaw_ok ? "" : " (> 0.5)")
                           : (g.fail_safe ? "fail-safe" : "not compared"))
         << " | " << g.violations << " | "
         << (g.accel_applies ? fixed(g.accel_excess_mps2, 2) + (g.accel_ok ? "" : margin) : "–") << " | "
         << (g.lat_applies ? fixed(g.lat_excess_mps2, 2) + (g.lat_ok ? "" : margin) : "–") << " | "
         << fixed(g.rollback_m, 3) << (g.rollback_ok ? "" : " (> 0.05)") << " | "
         << fixed(g.steady_error_mps, 3) << (g.steady_ok ? "" : " (> 0.05)") << " | "
         << fixed(g.speed_rms_mps, 3) << (g.nominal_speed_ok ? "" : " (> 0.10)") << " | "
         << (g.checks_ok ? "pass" : "FAIL: " + g.failed_checks) << " | "
         << (g.ok() ? "met" : "**missed: " + g.missed() + "**") << " |\n";
    }
  }
  if (!exceptions.empty()) {
    os << "\n| goal exception | metric | measured when listed | bound | ratio now | verdict | reason |\n"
          "| --- | --- | --- | --- | --- | --- | --- |\n";
    for (const ExceptionCheck& c : exceptions) {
      os << "| " << c.exception.scenario << " | " << to_string(c.exception.metric) << " | "
         << fixed(c.exception.measured, 2) << " | " << fixed(c.exception.bound, 2) << " | "
         << (c.found ? fixed(c.ratio, 2) : "–") << " | " << (c.ok ? "holds" : "**fails**") << " | "
         << c.exception.reason << " |\n";
    }
  }
  return os.str();
}

void replace_marked_section(const std::string& path, const std::string& body) {
  apps::replace_marked_section(path, "results", body, "results");
}

void write_trace_csv(std::ostream& os, const RunResult& run) {
  os << "t_s,lin_vel_mps,speed_ref_ideal_mps,speed_ref_reported_mps,speed_mps,accel_ref_ideal_mps2,"
        "accel_mps2,yaw_rate_cmd_radps,yaw_rate_ref_ideal_radps,yaw_rate_radps,lat_accel_mps2,"
        "steering_wheel_angle_deg,steering_cmd_deg,max_ang_deg,steering_wheel_rate_degps,max_rate_degps,"
        "throttle_cmd,brake_cmd_nm,gear,lin_accel_mps2,lin_decel_mps2,lat_accel_limit_mps2,"
        "ang_accel_limit_radps2,mode_tight,tmout,pedals,steer,override,pre_st,pre_pd,speed_scored,"
        "yaw_scored,violation,steering_enabled,brake_enabled,throttle_enabled,diag_lon_state,"
        "diag_loose_reason,diag_accel_feedback_mps2,diag_integrator_mps2,diag_grade_accel_mps2,diag_accel_gain\n";
  for (const TraceRow& row : run.trace) {
    const scenario::Sample& s = row.sample;
    const scenario::Reference& r = row.reference;
    const dbw::UlcReport& p = row.report;
    os << num(static_cast<double>(s.t_ns) * 1e-9, 6) << ',' << num(r.lin_vel_mps) << ',' << num(r.speed_ref_mps)
       << ',' << num(p.speed_ref_mps) << ',' << num(s.speed_mps) << ',' << num(r.accel_ref_mps2) << ','
       << num(s.accel_mps2) << ',' << num(r.yaw_rate_cmd_radps) << ',' << num(r.yaw_rate_ref_radps) << ','
       << num(s.yaw_rate_radps) << ',' << num(s.lat_accel_mps2) << ',' << num(s.steering_wheel_angle_deg)
       << ',' << num(row.steering_cmd_deg) << ',' << num(p.max_ang_deg) << ','
       << num(s.steering_wheel_rate_degps) << ',' << num(p.max_rate_degps) << ',' << num(row.throttle_cmd)
       << ',' << num(row.brake_cmd_nm) << ',' << static_cast<int>(row.gear) << ',' << num(r.lin_accel_mps2)
       << ',' << num(r.lin_decel_mps2) << ',' << num(r.lat_accel_mps2) << ',' << num(r.ang_accel_radps2)
       << ',' << p.mode << ',' << p.tmout << ',' << p.pedals << ',' << p.steer << ',' << p.override << ','
       << p.pre_st << ',' << p.pre_pd << ',' << r.speed_scored << ',' << r.yaw_scored << ',' << r.violation
       << ',' << s.steering_enabled << ',' << s.brake_enabled << ',' << s.throttle_enabled << ','
       << static_cast<int>(row.lon_state) << ',' << static_cast<int>(row.loose_reason) << ','
       << num(row.accel_feedback_mps2) << ',' << num(row.integrator_mps2) << ','
       << num(row.grade_accel_mps2) << ',' << num(row.accel_gain) << '\n';
  }
}

std::string summary_line(const RunResult& r) {
  const scenario::Scores& s = r.scores;
  std::ostringstream os;
  os << r.scenario << " [" << r.controller << "]: speed RMS " << fixed(s.speed_rms_error_mps, 3)
     << " m/s, yaw-rate RMS " << fixed(s.yaw_rate_rms_error_radps, 4) << " rad/s, peak lat "
     << fixed(s.lat_accel_max_mps2, 2) << " m/s^2, violations " << s.limit_violations()
     << (r.checks_pass() ? "" : ", CHECK FAILED");
  return os.str();
}

}  // namespace ulc::runner

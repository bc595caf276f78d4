#include "apps/ulc_scenarios/results.hpp"

#include "apps/ulc_scenarios/goal_exceptions.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace ulc::runner {
namespace {

using scenario::ReleaseTime;

std::string num(double v, int precision = 4) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision + 2, v);
  return buf;
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string release_json(const ReleaseTime& r) {
  return r.state == ReleaseTime::State::kReleased ? num(r.seconds) : "null";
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

GoalResult evaluate_goal(const RunResult& ulc, const RunResult& baseline, double ratio) {
  GoalResult g;
  g.scenario = ulc.scenario;
  const scenario::Scores& u = ulc.scores;
  const scenario::Scores& b = baseline.scores;
  g.speed_applies = u.speed_compared && b.speed_compared;
  g.speed_skip_reason = !u.speed_compared ? u.speed_skip_reason : b.speed_skip_reason;
  if (g.speed_applies) {
    g.speed_ratio = b.speed_rms_error_mps > 0.0 ? u.speed_rms_error_mps / b.speed_rms_error_mps : std::numeric_limits<double>::infinity();
    g.speed_ok = u.speed_rms_error_mps <= ratio * b.speed_rms_error_mps;
  }
  g.yaw_applies = u.yaw_compared && b.yaw_compared;
  g.yaw_skip_reason = !u.yaw_compared ? u.yaw_skip_reason : b.yaw_skip_reason;
  if (g.yaw_applies) {
    g.yaw_ratio = b.yaw_rate_rms_error_radps > 0.0 ? u.yaw_rate_rms_error_radps / b.yaw_rate_rms_error_radps
                                                   : std::numeric_limits<double>::infinity();
    g.yaw_ok = u.yaw_rate_rms_error_radps <= ratio * b.yaw_rate_rms_error_radps;
  }
  g.violations = u.limit_violations();
  g.accel_applies = scenario::metric_value(u, "lon_accel_excess_max_mps2", g.accel_excess_mps2);
  g.accel_ok = !g.accel_applies || g.accel_excess_mps2 <= kAccelMarginMps2;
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

void write_json(std::ostream& os, const std::vector<RunResult>& runs, const std::vector<GoalResult>& goal) {
  os << "{\n  \"runs\": [";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunResult& r = runs[i];
    const scenario::Scores& s = r.scores;
    os << (i ? "," : "") << "\n    {";
    os << "\"scenario\": " << quote(r.scenario) << ", \"controller\": " << quote(r.controller)
       << ", \"description\": " << quote(r.description) << ", \"simulated_s\": " << num(r.simulated_s)
       << ",\n     \"speed_rms_error_mps\": " << num(s.speed_rms_error_mps)
       << ", \"speed_max_error_mps\": " << num(s.speed_max_error_mps)
       << ", \"speed_compared\": " << (s.speed_compared ? "true" : "false")
       << ", \"speed_skip_reason\": " << (s.speed_compared ? "null" : quote(s.speed_skip_reason))
       << ",\n     \"yaw_rate_rms_error_radps\": " << num(s.yaw_rate_rms_error_radps)
       << ", \"yaw_rate_max_error_radps\": " << num(s.yaw_rate_max_error_radps)
       << ", \"yaw_rate_compared\": " << (s.yaw_compared ? "true" : "false")
       << ", \"yaw_rate_skip_reason\": " << (s.yaw_compared ? "null" : quote(s.yaw_skip_reason))
       << ",\n     \"lon_accel_max_mps2\": " << num(s.lon_accel_max_mps2)
       << ", \"lon_decel_max_mps2\": " << num(s.lon_decel_max_mps2)
       << ", \"lon_jerk_max_mps3\": " << num(s.lon_jerk_max_mps3)
       << ", \"lon_accel_excess_max_mps2\": "
       << (s.lon_accel_excess_max_mps2 > -scenario::Scores::kNoSample ? num(s.lon_accel_excess_max_mps2) : "null")
       << ", \"lat_accel_max_mps2\": " << num(s.lat_accel_max_mps2)
       << ", \"lat_jerk_max_mps3\": " << num(s.lat_jerk_max_mps3)
       << ", \"yaw_accel_max_radps2\": " << num(s.yaw_accel_max_radps2)
       << ", \"steer_rate_max_degps\": " << num(s.steer_rate_max_degps)
       << ",\n     \"standstill_creep_m\": " << num(s.standstill_creep_m)
       << ", \"rollback_m\": " << num(s.rollback_m) << ", \"final_speed_mps\": " << num(s.final_speed_mps)
       << ",\n     \"timeout_release_time_s\": " << release_json(s.timeout_release)
       << ", \"timeout_release\": " << quote(to_string(s.timeout_release.state))
       << ", \"override_release_time_s\": " << release_json(s.override_release)
       << ", \"override_release\": " << quote(to_string(s.override_release.state))
       << ", \"preemption_release_time_s\": " << release_json(s.preemption_release)
       << ", \"preemption_release\": " << quote(to_string(s.preemption_release.state))
       << ",\n     \"watchdog_faults\": " << s.watchdog_faults
       << ", \"preempted_enabled_cycles\": " << s.preempted_enabled_cycles
       << ", \"faulted_enabled_cycles\": " << s.faulted_enabled_cycles
       << ", \"pre_st_reported_cycles\": " << s.pre_st_reported_cycles
       << ",\n     \"limit_violations\": " << s.limit_violations()
       << ", \"violations\": {\"lat_accel\": " << s.lat_accel_violations
       << ", \"yaw_accel\": " << s.yaw_accel_violations << ", \"lon_accel\": " << s.lon_accel_violations
       << "}, \"samples\": {\"total\": " << s.samples << ", \"speed_scored\": " << s.speed_samples
       << ", \"yaw_scored\": " << s.yaw_samples << "}"
       << ",\n     \"plumbing\": {\"frames_rejected_by_car\": " << r.frames_rejected_by_car
       << ", \"frames_rejected_by_controller\": " << r.frames_rejected_by_controller
       << ", \"frames_refused_by_encoder\": " << r.frames_refused_by_encoder
       << ", \"player_encode_errors\": " << r.player_encode_errors << "}"
       << ",\n     \"checks\": [";
    for (std::size_t k = 0; k < r.checks.size(); ++k) {
      const scenario::CheckResult& c = r.checks[k];
      os << (k ? ", " : "") << "{\"metric\": " << quote(c.check.metric)
         << ", \"min\": " << (c.check.has_min ? num(c.check.min) : "null")
         << ", \"max\": " << (c.check.has_max ? num(c.check.max) : "null")
         << ", \"value\": " << (c.has_value ? num(c.value) : "null")
         << ", \"pass\": " << (c.pass ? "true" : "false") << "}";
    }
    os << "]}";
  }
  os << "\n  ],\n  \"goal\": [";
  for (std::size_t i = 0; i < goal.size(); ++i) {
    const GoalResult& g = goal[i];
    os << (i ? "," : "") << "\n    {\"scenario\": " << quote(g.scenario)
       << ", \"speed_compared\": " << (g.speed_applies ? "true" : "false")
       << ", \"speed_ratio\": " << (g.speed_applies ? num(g.speed_ratio) : "null")
       << ", \"speed_skip_reason\": " << (g.speed_applies ? "null" : quote(g.speed_skip_reason))
       << ", \"speed_ok\": " << (g.speed_ok ? "true" : "false")
       << ", \"yaw_rate_compared\": " << (g.yaw_applies ? "true" : "false")
       << ", \"yaw_rate_ratio\": " << (g.yaw_applies ? num(g.yaw_ratio) : "null")
       << ", \"yaw_rate_skip_reason\": " << (g.yaw_applies ? "null" : quote(g.yaw_skip_reason))
       << ", \"yaw_rate_ok\": " << (g.yaw_ok ? "true" : "false")
       << ", \"ulc_limit_violations\": " << g.violations
       << ", \"ulc_accel_excess_mps2\": " << (g.accel_applies ? num(g.accel_excess_mps2) : "null")
       << ", \"accel_ok\": " << (g.accel_ok ? "true" : "false")
       << ", \"checks_ok\": " << (g.checks_ok ? "true" : "false")
       << ", \"failed_checks\": " << (g.failed_checks.empty() ? "null" : quote(g.failed_checks))
       << ", \"ok\": " << (g.ok() ? "true" : "false") << "}";
  }
  os << "\n  ]\n}\n";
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
    os << "\n| scenario | speed RMS ulc/baseline | yaw-rate RMS ulc/baseline | ULC violations "
          "| ULC peak accel over limit (m/s^2) | ULC checks | goal |\n"
          "| --- | --- | --- | --- | --- | --- | --- |\n";
    for (const GoalResult& g : goal) {
      os << "| " << g.scenario << " | "
         << (g.speed_applies ? fixed(g.speed_ratio, 2) + (g.speed_ok ? "" : " (> 0.5)") : "not compared")
         << " | " << (g.yaw_applies ? fixed(g.yaw_ratio, 2) + (g.yaw_ok ? "" : " (> 0.5)") : "not compared")
         << " | " << g.violations << " | "
         << (g.accel_applies ? fixed(g.accel_excess_mps2, 2) + (g.accel_ok ? "" : " (> 0.15)") : "–")
         << " | " << (g.checks_ok ? "pass" : "FAIL: " + g.failed_checks) << " | "
         << (g.ok() ? "met" : "**missed**") << " |\n";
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
  static const std::string kBegin = "<!-- results:begin -->";
  static const std::string kEnd = "<!-- results:end -->";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  const std::size_t b = text.find(kBegin);
  const std::size_t e = text.find(kEnd);
  if (b == std::string::npos || e == std::string::npos || e < b) {
    throw std::runtime_error(path + ": needs the markers " + kBegin + " and " + kEnd);
  }
  const std::string out = text.substr(0, b + kBegin.size()) + "\n" + body + text.substr(e);
  std::ofstream of(path);
  of << out;
  of.close();  // a full disk shows only at the close
  if (of.fail()) throw std::runtime_error(path + ": cannot write");
}

void write_trace_csv(std::ostream& os, const RunResult& run) {
  os << "t_s,lin_vel_mps,speed_ref_ideal_mps,speed_ref_reported_mps,speed_mps,accel_ref_ideal_mps2,"
        "accel_mps2,yaw_rate_cmd_radps,yaw_rate_ref_ideal_radps,yaw_rate_radps,lat_accel_mps2,"
        "steering_wheel_angle_deg,steering_cmd_deg,max_ang_deg,steering_wheel_rate_degps,max_rate_degps,"
        "throttle_cmd,brake_cmd_nm,gear,lin_accel_mps2,lin_decel_mps2,lat_accel_limit_mps2,"
        "ang_accel_limit_radps2,mode_tight,tmout,pedals,steer,override,pre_st,pre_pd,speed_scored,"
        "yaw_scored,violation,steering_enabled,brake_enabled,throttle_enabled,diag_lon_state,"
        "diag_loose_reason,diag_accel_feedback_mps2,diag_integrator_mps2,diag_grade_accel_mps2\n";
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
       << num(row.grade_accel_mps2) << '\n';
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

#include "ulc/client/client.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <cstdio>
#include <limits>

namespace ulc::client {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kCurvatureLsb = 6.1e-6;  // 1/m per LSB of YAW_CMD with CURV = 1

/// One field of a command and the range it must lie in.
struct Rule {
  const char* field;
  double value;
  double min;
  double max;
  bool zero_allowed;
};

bool holds(const Rule& r) {
  if (r.zero_allowed && r.value == 0.0) return true;
  return r.value >= r.min && r.value <= r.max;  // false for NaN
}

double age_s(std::int64_t now_ns, std::int64_t then_ns) {
  return now_ns > then_ns ? static_cast<double>(now_ns - then_ns) * 1e-9 : 0.0;
}

/// The next due time after sending at now_ns, due at due_ns: one period after the due time,
/// or one period after now when the send was a period or more late.
std::int64_t next_due(std::int64_t due_ns, std::int64_t now_ns, std::int64_t period_ns) {
  const std::int64_t next = due_ns + period_ns;
  return next > now_ns ? next : now_ns + period_ns;
}

}  // namespace

CommandStatus check(const Command& c) noexcept {
  const bool curvature = c.steer_mode == SteerMode::kCurvature;
  const Rule rules[] = {
      {"speed_mps", c.speed_mps, -7.0, 45.0, false},
      curvature ? Rule{"curvature_1pm", c.curvature_1pm, -32768 * kCurvatureLsb,
                       32767 * kCurvatureLsb, false}
                : Rule{"yaw_rate_radps", c.yaw_rate_radps, -8.192, 8.19175, false},
      {"limits.lin_accel_mps2", c.limits.lin_accel_mps2, 0.3, 3.0, true},
      {"limits.lin_decel_mps2", c.limits.lin_decel_mps2, 0.3, 6.0, true},
      {"limits.lat_accel_mps2", c.limits.lat_accel_mps2, 1.0, 12.75, true},
      {"limits.ang_accel_radps2", c.limits.ang_accel_radps2, 0.5, 5.1, true},
  };
  const Rule* broken = std::find_if(std::begin(rules), std::end(rules),
                                    [](const Rule& r) { return !holds(r); });
  if (broken == std::end(rules)) return CommandStatus{};
  return CommandStatus{broken->field, broken->value, broken->min, broken->max, broken->zero_allowed};
}

std::string describe(const CommandStatus& s) {
  if (s.ok()) return "command accepted";
  char text[160];
  const int n = std::snprintf(text, sizeof text, "%s = %g is %s %g .. %g%s", s.field, s.value,
                              s.zero_allowed ? "neither 0 (the ULC's default) nor within"
                                             : "outside",
                              s.min, s.max, std::isfinite(s.value) ? "" : " (not a finite number)");
  if (n < 0) return std::string(s.field) + " is out of range";
  return text;
}

CommandStatus Client::set_command(const Command& c, std::int64_t now_ns) noexcept {
  const CommandStatus status = check(c);
  if (!status.ok()) {
    ++report_.refused;
    return status;
  }
  dbw::UlcCmd cmd;
  cmd.lin_vel_mps = c.speed_mps;
  cmd.curv = c.steer_mode == SteerMode::kCurvature;
  cmd.yaw_cmd = cmd.curv ? c.curvature_1pm : c.yaw_rate_radps;
  cmd.pedals = c.enable_pedals;
  cmd.steer = c.enable_steering;
  cmd.shift = c.enable_shifting;
  cmd.park = c.allow_park_exit;
  cmd.clear = c.clear_override;
  dbw::UlcCfg cfg;
  cfg.lin_accel_mps2 = c.limits.lin_accel_mps2;
  cfg.lin_decel_mps2 = c.limits.lin_decel_mps2;
  cfg.lat_accel_mps2 = c.limits.lat_accel_mps2;
  cfg.ang_accel_radps2 = c.limits.ang_accel_radps2;

  // check() keeps every field finite and inside the wire's range, so encode cannot refuse.
  CanFrame cmd_frame;
  CanFrame cfg_frame;
  const dbw::EncodeStatus cmd_status = dbw::encode(cmd, cmd_frame);
  const dbw::EncodeStatus cfg_status = dbw::encode(cfg, cfg_frame);
  if (!cmd_status.ok() || !cfg_status.ok()) {
    ++report_.refused;
    const dbw::FieldIssue& f = cmd_status.ok() ? cfg_status.refused : cmd_status.refused;
    return CommandStatus{f.field, f.value, f.min, f.max, false};
  }
  cfg_changed_ = cfg_changed_ || !have_command_ || cfg_frame != cfg_frame_;
  cmd_frame_ = cmd_frame;
  cfg_frame_ = cfg_frame;
  have_command_ = true;
  command_ns_ = now_ns;
  return status;
}

bool Client::fresh(std::int64_t now_ns) const noexcept {
  return have_command_ && now_ns - command_ns_ <= kCommandTimeoutNs;
}

DueFrames Client::poll(std::int64_t now_ns) noexcept {
  DueFrames due;
  if (!fresh(now_ns)) {
    sending_ = false;
    return due;
  }
  if (!sending_) {  // first command, or resuming after a timeout: both frames at once
    sending_ = true;
    next_cmd_ns_ = now_ns;
    next_cfg_ns_ = now_ns;
  }
  if (now_ns >= next_cmd_ns_) {
    due.frames[due.count++] = cmd_frame_;
    next_cmd_ns_ = next_due(next_cmd_ns_, now_ns, kCommandPeriodNs);
    ++report_.commands_sent;
    any_cmd_sent_ = true;
    cmd_sent_ns_ = now_ns;
  }
  if (cfg_changed_ || now_ns >= next_cfg_ns_) {
    due.frames[due.count++] = cfg_frame_;
    next_cfg_ns_ = cfg_changed_ ? now_ns + kConfigPeriodNs
                                : next_due(next_cfg_ns_, now_ns, kConfigPeriodNs);
    cfg_changed_ = false;
    ++report_.configs_sent;
    any_cfg_sent_ = true;
    cfg_sent_ns_ = now_ns;
  }
  return due;
}

Received Client::receive(const TimedFrame& f) noexcept {
  if (f.frame.error || f.frame.extended) return Received::kIgnored;
  if (f.frame.id == dbw::id::kUlcCmd) {
    ++report_.foreign_commands;
    return Received::kForeignCommand;
  }
  if (f.frame.id != dbw::id::kUlcReport) return Received::kIgnored;
  dbw::UlcReport msg;
  const dbw::DecodeStatus status = dbw::decode(f.frame, msg);
  if (!status.ok()) {
    ++report_.rejected;
    report_.last_error = status.error;
    return Received::kRejected;
  }
  report_.ulc = msg;
  report_.received = true;
  ++report_.reports;
  report_ns_ = f.t_ns;
  return Received::kReport;
}

Report Client::report(std::int64_t now_ns) const noexcept {
  Report r = report_;
  r.age_s = r.received ? age_s(now_ns, report_ns_) : kInf;
  r.stale = !r.received || now_ns - report_ns_ > kReportTimeoutNs;
  r.sending = sending_ && fresh(now_ns);
  r.command_age_s = have_command_ ? age_s(now_ns, command_ns_) : kInf;
  r.command_sent_age_s = any_cmd_sent_ ? age_s(now_ns, cmd_sent_ns_) : kInf;
  r.config_sent_age_s = any_cfg_sent_ ? age_s(now_ns, cfg_sent_ns_) : kInf;
  return r;
}

}  // namespace ulc::client

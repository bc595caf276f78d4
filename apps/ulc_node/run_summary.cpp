#include "apps/ulc_node/run_summary.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>

namespace ulc::node {

void ErrorStats::add(double e) noexcept {
  ++n_;
  sum_sq_ += e * e;
  max_abs_ = std::max(max_abs_, std::fabs(e));
}

double ErrorStats::rms() const { return n_ > 0 ? std::sqrt(sum_sq_ / static_cast<double>(n_)) : 0.0; }

namespace {

/// printf's format `f` of one double, whatever its length (a diverged error can be 1e300).
std::string fmt(const char* f, double v) {
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, f, v);
  if (n < 0) return "?";
  if (static_cast<std::size_t>(n) < sizeof buf) return buf;
  std::string text(static_cast<std::size_t>(n) + 1, '\0');
  (void)std::snprintf(text.data(), text.size(), f, v);  // the same format: n characters
  text.resize(static_cast<std::size_t>(n));
  return text;
}

std::string us(std::int64_t ns) { return fmt("%.1f us", static_cast<double>(ns) / 1000.0); }

nlohmann::json quantiles(const Quantiles& q) {
  return {{"p50_us", static_cast<double>(q.p50_ns) / 1000.0},
          {"p99_us", static_cast<double>(q.p99_ns) / 1000.0},
          {"max_us", static_cast<double>(q.max_ns) / 1000.0},
          {"mean_us", q.mean_ns / 1000.0}};
}

nlohmann::json errors(const ErrorStats& e) {
  return {{"rms", e.rms()}, {"max_abs", e.max_abs()}, {"samples", e.samples()}};
}

std::string lcm_counts(const lcm_io::LcmChannelCounts& c) {
  return std::to_string(c.received) + " received (" + std::to_string(c.used) + " used, " +
         std::to_string(c.rejected) + " rejected, " + std::to_string(c.ignored) + " ignored)";
}

nlohmann::json lcm_counts_json(const lcm_io::LcmChannelCounts& c) {
  return {{"received", c.received}, {"used", c.used}, {"rejected", c.rejected},
          {"ignored", c.ignored}};
}

}  // namespace

void print_summary_table(const RunSummary& s, std::ostream& out) {
  auto row = [&out](const std::string& k, const std::string& v) {
    std::string key = k;  // "  %-28s %s\n", with no buffer to cut a long value
    if (key.size() < 28) key.append(28 - key.size(), ' ');
    out << "  " << key << ' ' << v << '\n';
  };
  out << "ulc_node " << s.version << " summary (" << s.mode << ": " << s.source << ")\n";
  row("ended by", s.end_reason);
  row("duration", fmt("%.2f s", s.duration_s) + " (" + std::to_string(s.cycles) + " cycles, " +
                      fmt("%.2f s", s.wall_s) + " wall clock)");
  if (s.have_truth) {
    row("distance", fmt("%.1f m", s.distance_m));
    row("final speed", fmt("%.3f m/s", s.final_speed_mps));
    row("speed error (truth - ref)", fmt("rms %.3f", s.speed_error_mps.rms()) +
                                         fmt(", max %.3f m/s", s.speed_error_mps.max_abs()));
    row("yaw-rate error (truth - ref)",
        fmt("rms %.4f", s.yaw_rate_error_radps.rms()) +
            fmt(", max %.4f rad/s", s.yaw_rate_error_radps.max_abs()));
  }
  if (s.limit_cycles.empty()) {
    row("limits acted", "none");
  } else {
    for (std::size_t i = 0; i < s.limit_cycles.size(); ++i) {
      row(i == 0 ? "limits acted (cycles)" : "", s.limit_cycles[i].first + ": " +
                                                    std::to_string(s.limit_cycles[i].second));
    }
  }
  const core::Counters& c = s.counters;
  row("timeouts (command/config)",
      std::to_string(c.command_timeouts) + " / " + std::to_string(c.config_timeouts));
  row("overrides (latched/cleared)",
      std::to_string(c.overrides_latched) + " / " + std::to_string(c.overrides_cleared));
  row("preemptions (steer/pedals)",
      std::to_string(c.steering_preemptions) + " / " + std::to_string(c.pedal_preemptions));
  const CommandCounts& cc = s.commands;
  if (cc.source == CommandSource::kLcm) {
    row("command source", "lcm (" + s.lcm_command_channel + ", " + s.lcm_config_channel + ")");
    row("LCM commands", lcm_counts(cc.lcm_cmd));
    row("LCM configs", lcm_counts(cc.lcm_cfg));
    row("CAN 0x076/0x077 ignored",
        std::to_string(cc.can_cmd_ignored) + " / " + std::to_string(cc.can_cfg_ignored));
  } else {
    row("command source", "can (0x076, 0x077)");
    if (s.lcm_input) {
      row("LCM commands/configs ignored", std::to_string(cc.lcm_cmd.ignored) + " / " +
                                              std::to_string(cc.lcm_cfg.ignored) + " (on " +
                                              s.lcm_command_channel + ", " +
                                              s.lcm_config_channel + ")");
      if (cc.lcm_cmd.rejected + cc.lcm_cfg.rejected > 0) {
        row("LCM commands/configs rejected", std::to_string(cc.lcm_cmd.rejected) + " / " +
                                                 std::to_string(cc.lcm_cfg.rejected));
      }
    }
  }
  if (!s.lcm_last_rejection.empty()) row("last LCM rejection", s.lcm_last_rejection);
  if (s.lcm_input_failed) row("LCM input", "failed: stopped receiving");
  row("frames received", std::to_string(s.bus.frames_received) + " (" +
                             std::to_string(s.bus.frames_used) + " used, " +
                             std::to_string(s.bus.frames_rejected) + " rejected, " +
                             std::to_string(s.bus.rx_dropped) + " dropped)");
  row("frames sent", std::to_string(s.bus.frames_sent) + " (" +
                         std::to_string(s.bus.tx_queue_full) + " queue full, " +
                         std::to_string(s.bus.tx_failed) + " failed)");
  if (s.bus.error_frames > 0) row("CAN error frames", std::to_string(s.bus.error_frames));
  const LoopTimingSummary& t = s.timing;
  if (s.timing_simulated) {
    row("loop period", "simulated (--fast): exact 20 ms, no waiting");
  } else {
    row("period jitter p50/p99/max",
        us(t.period_jitter.p50_ns) + " / " + us(t.period_jitter.p99_ns) + " / " +
            us(t.period_jitter.max_ns));
    row("wake lateness p50/p99/max", us(t.lateness.p50_ns) + " / " + us(t.lateness.p99_ns) +
                                         " / " + us(t.lateness.max_ns));
  }
  row("step p50/p99/max",
      us(t.step.p50_ns) + " / " + us(t.step.p99_ns) + " / " + us(t.step.max_ns));
  row("cycle p50/p99/max",
      us(t.cycle.p50_ns) + " / " + us(t.cycle.p99_ns) + " / " + us(t.cycle.max_ns));
  row("overruns", std::to_string(t.overruns));
  row("telemetry messages", std::to_string(s.telemetry_published) +
                                (s.telemetry_failed > 0
                                     ? " (" + std::to_string(s.telemetry_failed) + " failed)"
                                     : ""));
  if (!s.record_path.empty()) {
    row("record", s.record_path + " (" + std::to_string(s.record_frames) + " frames)");
  }
}

std::string summary_json(const RunSummary& s) {
  nlohmann::json j;
  j["version"] = s.version;
  j["mode"] = s.mode;
  j["source"] = s.source;
  j["end_reason"] = s.end_reason;
  j["duration_s"] = s.duration_s;
  j["wall_s"] = s.wall_s;
  j["cycles"] = s.cycles;
  if (s.have_truth) {
    j["distance_m"] = s.distance_m;
    j["final_speed_mps"] = s.final_speed_mps;
    j["speed_error_mps"] = errors(s.speed_error_mps);
    j["yaw_rate_error_radps"] = errors(s.yaw_rate_error_radps);
  }
  nlohmann::json limits = nlohmann::json::object();
  for (const auto& [name, n] : s.limit_cycles) limits[name] = n;
  j["limit_cycles"] = limits;
  const core::Counters& c = s.counters;
  j["counters"] = {{"command_timeouts", c.command_timeouts},
                   {"config_timeouts", c.config_timeouts},
                   {"overrides_latched", c.overrides_latched},
                   {"overrides_cleared", c.overrides_cleared},
                   {"steering_preemptions", c.steering_preemptions},
                   {"pedal_preemptions", c.pedal_preemptions},
                   {"loose_entries", c.loose_entries},
                   {"module_faults", c.module_faults},
                   {"stale_reports", c.stale_reports},
                   {"shifts_completed", c.shifts_completed}};
  j["frames"] = {{"received", s.bus.frames_received}, {"used", s.bus.frames_used},
                 {"rejected", s.bus.frames_rejected}, {"rx_dropped", s.bus.rx_dropped},
                 {"sent", s.bus.frames_sent},         {"tx_queue_full", s.bus.tx_queue_full},
                 {"tx_failed", s.bus.tx_failed},      {"error_frames", s.bus.error_frames},
                 {"encoder_refused", s.encoder_refused},
                 {"encoder_saturated", s.encoder_saturated}};
  const CommandCounts& cc = s.commands;
  nlohmann::json commands = {
      {"source", to_string(cc.source)},
      {"can_ignored", {{"command", cc.can_cmd_ignored}, {"config", cc.can_cfg_ignored}}}};
  if (s.lcm_input) {
    commands["lcm"] = {{"command_channel", s.lcm_command_channel},
                       {"config_channel", s.lcm_config_channel},
                       {"command", lcm_counts_json(cc.lcm_cmd)},
                       {"config", lcm_counts_json(cc.lcm_cfg)},
                       {"last_rejection", s.lcm_last_rejection},
                       {"failed", s.lcm_input_failed}};
  } else {
    commands["lcm"] = nullptr;  // LCM's command channels were not subscribed
  }
  j["commands"] = commands;
  j["loop"] = {{"simulated", s.timing_simulated},
               {"cycles", s.timing.cycles},
               {"overruns", s.timing.overruns},
               {"period_jitter", quantiles(s.timing.period_jitter)},
               {"lateness", quantiles(s.timing.lateness)},
               {"step", quantiles(s.timing.step)},
               {"cycle", quantiles(s.timing.cycle)}};
  j["telemetry"] = {{"published", s.telemetry_published}, {"failed", s.telemetry_failed}};
  if (!s.record_path.empty()) {
    j["record"] = {{"path", s.record_path}, {"frames", s.record_frames}};
  }
  return j.dump(2) + "\n";
}

void write_summary_json(const RunSummary& s, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write the summary");
  out << summary_json(s);
  out.flush();
  if (!out) throw std::runtime_error(path + ": writing the summary failed");
}

}  // namespace ulc::node

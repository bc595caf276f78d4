#include "ulc/scenario/score.hpp"

#include <algorithm>
#include <cmath>

#include "ulc/dbw/codec.hpp"

namespace ulc::scenario {
namespace {

// Spec 4.2 with NOTES: receiver-side saturation and defaults of 0x076 / 0x077.
constexpr double kLinVelMin = -7.0, kLinVelMax = 45.0;
constexpr double kLinAccelMin = 0.3, kLinAccelMax = 3.0;
constexpr double kLinDecelDefault = 1.5, kLinDecelMin = 0.3, kLinDecelMax = 6.0;
constexpr double kLatAccelDefault = 4.0, kLatAccelMin = 1.0, kLatAccelMax = 12.75;
constexpr double kAngAccelDefault = 1.0, kAngAccelMin = 0.5, kAngAccelMax = 5.1;
constexpr std::int64_t kConfigTimeoutNs = 1'000'000'000;
constexpr double kStoppedMps = 0.01;
constexpr double kStandstillMps = 0.1;
constexpr std::int64_t kNever = INT64_MAX;

// What the receiver sees: the message after the wire's quantisation.
template <class Msg>
Msg wire(const Msg& m) noexcept {
  CanFrame f;
  Msg out = m;
  if (dbw::encode(m, f).ok()) {
    Msg decoded;
    if (dbw::decode(f, decoded).ok()) out = decoded;
  }
  return out;
}

double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

double table_at(const params::LinAccelTable& t, double speed_mps) {
  if (t.size == 0) return kLinAccelMin;
  if (speed_mps <= t.speed_mps[0]) return t.accel_mps2[0];
  for (std::size_t i = 1; i < t.size; ++i) {
    if (speed_mps <= t.speed_mps[i]) {
      const double f = (speed_mps - t.speed_mps[i - 1]) / (t.speed_mps[i] - t.speed_mps[i - 1]);
      return t.accel_mps2[i - 1] + f * (t.accel_mps2[i] - t.accel_mps2[i - 1]);
    }
  }
  return t.accel_mps2[t.size - 1];
}

double or_default(double wire_value, double dflt, double lo, double hi) {
  return wire_value == 0.0 ? dflt : std::clamp(wire_value, lo, hi);
}

// False while no controller could make the car follow a reference toward `target`: a shift is
// under way, or the car stands in a gear that cannot move it that way.
bool drivetrain_ready(const Sample& s, double target) {
  if (s.shifting) return false;
  if (std::abs(s.speed_mps) >= kStandstillMps || target == 0.0) return true;
  const bool forward = s.gear == dbw::Gear::kDrive || s.gear == dbw::Gear::kLow;
  return target > 0.0 ? forward : s.gear == dbw::Gear::kReverse;
}

bool is_driver(Event::Type t) {
  return t == Event::Type::kDriverSteer || t == Event::Type::kDriverBrake ||
         t == Event::Type::kDriverThrottle || t == Event::Type::kDriverShift;
}

bool is_fault(Event::Type t) {
  return t == Event::Type::kDrop || t == Event::Type::kDelay || t == Event::Type::kCorrupt ||
         t == Event::Type::kStallReport || t == Event::Type::kModuleFault || t == Event::Type::kCutBus ||
         t == Event::Type::kFirmwareUlc;
}

// The first time at or after t_ns at which the stack sends CLEAR (or the scenario's end).
std::int64_t first_clear_at_or_after(const Scenario& sc, std::int64_t t_ns) {
  for (std::size_t i = 0; i < sc.bits.size(); ++i) {
    const std::int64_t start = sc.bits[i].t0_ns;
    const std::int64_t end = i + 1 < sc.bits.size() ? sc.bits[i + 1].t0_ns : sc.duration_ns;
    if (sc.bits[i].clear && end > t_ns) return std::max(start, t_ns);
  }
  return sc.duration_ns;
}

}  // namespace

const char* to_string(ReleaseTime::State state) noexcept {
  switch (state) {
    case ReleaseTime::State::kNotApplicable: return "n/a";
    case ReleaseTime::State::kNotTriggered: return "not triggered";
    case ReleaseTime::State::kReleased: return "released";
    case ReleaseTime::State::kNever: return "never";
  }
  return "?";
}

Scorer::Scorer(const Scenario& scenario, const ScoreParams& params)
    : sc_(scenario), p_(params), speed_ref_(params.ideal_jerk_mps3) {
  const auto foreign_ns = static_cast<std::int64_t>(std::llround(p_.foreign_release_s * 1e9));
  for (const Event& e : sc_.events) {
    const std::int64_t end = e.t_ns + e.duration_ns;
    if (is_driver(e.type)) {
      const std::int64_t resume = first_clear_at_or_after(sc_, end);
      speed_pause_.push_back({e.t_ns, resume});
      yaw_pause_.push_back({e.t_ns, resume});
      if (e.type != Event::Type::kDriverShift) {
        triggers_.push_back({Trigger::Kind::kOverride, e.t_ns, resume});
        has_override_ = true;
      }
    } else if (e.type == Event::Type::kCommandLoss) {
      speed_pause_.push_back({e.t_ns, end});
      yaw_pause_.push_back({e.t_ns, end});
      triggers_.push_back({Trigger::Kind::kTimeout, e.t_ns, end});
      has_timeout_ = true;
    } else if (e.type == Event::Type::kForeignSteering) {
      yaw_pause_.push_back({e.t_ns, end + foreign_ns});
      foreign_.push_back({true, e.t_ns, end});
      triggers_.push_back({Trigger::Kind::kPreemptSteering, e.t_ns, end});
      has_preemption_ = true;
    } else if (e.type == Event::Type::kForeignBrake || e.type == Event::Type::kForeignThrottle) {
      speed_pause_.push_back({e.t_ns, end + foreign_ns});
      foreign_.push_back({false, e.t_ns, end});
      triggers_.push_back({Trigger::Kind::kPreemptPedals, e.t_ns, end});
      has_preemption_ = true;
    } else if (is_fault(e.type)) {
      speed_pause_.push_back({e.t_ns, end});
      yaw_pause_.push_back({e.t_ns, end});
    }
  }
  cfg_grid_ns_ = sc_.configs.empty() ? kNever : sc_.configs.front().t0_ns;
  const auto window = static_cast<std::size_t>(std::llround(p_.mean_window_s / 0.02));
  lon_excess_.resize(window);
  lat_excess_.resize(window);
  steady_error_.resize(window);
}

void Scorer::WindowMean::push(double x) noexcept {
  if (count_ == n_) sum_ -= values_[next_];
  else ++count_;
  values_[next_] = x;
  sum_ += x;
  next_ = (next_ + 1) % n_;
}

bool Scorer::inside(const std::vector<Window>& w, std::int64_t t) noexcept {
  for (const Window& x : w) {
    if (t >= x.from_ns && t < x.until_ns) return true;
  }
  return false;
}

void Scorer::update_config(std::int64_t t_ns) noexcept {
  while (cfg_grid_ns_ <= t_ns) {
    if (sc_.configs_sent_at(cfg_grid_ns_)) {
      cfg_sent_ns_ = cfg_grid_ns_;
      cfg_ = wire(sc_.config_at(cfg_grid_ns_));
    }
    cfg_grid_ns_ += kConfigPeriodNs;
  }
}

void Scorer::update_triggers(const Sample& s) noexcept {
  for (Trigger& g : triggers_) {
    if (g.released_ns >= 0) continue;
    if (g.triggered_ns < 0) {
      const bool armed = s.t_ns >= g.from_ns && s.t_ns < g.until_ns;
      const bool fires = g.kind == Trigger::Kind::kOverride ? s.override_latched : true;
      if (armed && fires) g.triggered_ns = s.t_ns;
    }
    if (g.triggered_ns < 0) continue;
    bool released = false;
    switch (g.kind) {
      case Trigger::Kind::kTimeout:
        released = !s.steering_enabled && !s.brake_enabled && !s.throttle_enabled;
        break;
      case Trigger::Kind::kOverride:
        released = !s.sent_steering_en && !s.sent_pedals_en;
        break;
      case Trigger::Kind::kPreemptSteering:
        released = !s.sent_steering_en;
        break;
      case Trigger::Kind::kPreemptPedals:
        released = !s.sent_pedals_en;
        break;
    }
    if (released) g.released_ns = s.t_ns;
  }
}

Scorer::Given Scorer::given_at(std::int64_t t_ns) noexcept {
  update_config(t_ns);
  const bool cfg_fresh = cfg_sent_ns_ >= 0 && t_ns - cfg_sent_ns_ <= kConfigTimeoutNs;
  const dbw::UlcCfg cfg = cfg_fresh ? cfg_ : dbw::UlcCfg{};
  Given g;
  g.sent = sc_.commands_sent_at(t_ns);
  g.cmd = wire(sc_.command_at(t_ns));
  g.target_mps = std::clamp(g.cmd.lin_vel_mps, kLinVelMin, kLinVelMax);
  g.lin_accel_mps2 = cfg.lin_accel_mps2 == 0.0
                         ? table_at(p_.lin_accel_table, std::abs(speed_ref_.speed_mps()))
                         : std::clamp(cfg.lin_accel_mps2, kLinAccelMin, kLinAccelMax);
  g.lin_decel_mps2 = or_default(cfg.lin_decel_mps2, kLinDecelDefault, kLinDecelMin, kLinDecelMax);
  g.lat_accel_mps2 = or_default(cfg.lat_accel_mps2, kLatAccelDefault, kLatAccelMin, kLatAccelMax);
  g.ang_accel_radps2 = or_default(cfg.ang_accel_radps2, kAngAccelDefault, kAngAccelMin, kAngAccelMax);
  return g;
}

double Scorer::track_speed(const Sample& s, const Given& g, double dt) noexcept {
  pedals_ever_ = true;
  double slope = 0.0;
  if (!prev_speed_scored_) {
    speed_ref_.restart(s.speed_mps);  // (re)start: anchored to the truth
    steady_s_ = 0.0;
  } else {
    slope = speed_ref_.step(g.target_mps, g.lin_accel_mps2, g.lin_decel_mps2, dt);
  }
  steady_s_ = speed_ref_.settled_on(g.target_mps) ? steady_s_ + dt : 0.0;
  const double e = speed_ref_.speed_mps() - s.speed_mps;
  speed_sq_ += e * e;
  acc_.speed_max_error_mps = std::max(acc_.speed_max_error_mps, std::abs(e));
  ++acc_.speed_samples;
  return slope;
}

void Scorer::track_yaw(const Sample& s, const Given& g, double yaw_rate_cmd_radps,
                       double dt) noexcept {
  yaw_nonzero_ = yaw_nonzero_ || g.cmd.yaw_cmd != 0.0;
  if (!prev_yaw_scored_) {
    yaw_ref_.restart(s.yaw_rate_radps);
  } else {
    yaw_ref_.step(yaw_rate_cmd_radps, s.speed_mps, g.lat_accel_mps2, g.ang_accel_radps2, dt);
  }
  const double e = yaw_ref_.yaw_rate_radps() - s.yaw_rate_radps;
  yaw_sq_ += e * e;
  acc_.yaw_rate_max_error_radps = std::max(acc_.yaw_rate_max_error_radps, std::abs(e));
  ++acc_.yaw_samples;
}

bool Scorer::score_longitudinal(const Sample& s, const Given& g, double dt) noexcept {
  const double v = s.speed_mps;
  bool violation = false;
  acc_.lon_accel_max_mps2 = std::max(acc_.lon_accel_max_mps2, s.accel_mps2);
  acc_.lon_decel_max_mps2 = std::max(acc_.lon_decel_max_mps2, -s.accel_mps2);
  if (prev_speed_scored_ && dt > 0.0) {
    acc_.lon_jerk_max_mps3 =
        std::max(acc_.lon_jerk_max_mps3, std::abs(s.accel_mps2 - prev_.accel_mps2) / dt);
  }
  const bool controlling = (s.brake_enabled || s.throttle_enabled) && s.sent_pedals_en;
  const bool speeding_up = s.accel_mps2 * v > 0.0;
  const double bound = speeding_up ? g.lin_accel_mps2 : g.lin_decel_mps2;
  const double limit = bound + p_.lon_accel_tolerance_mps2;
  if (controlling) {
    acc_.lon_accel_excess_max_mps2 = std::max(acc_.lon_accel_excess_max_mps2, std::abs(s.accel_mps2) - bound);
  }
  if (controlling && std::abs(s.accel_mps2) > limit) {
    ++acc_.lon_accel_violations;
    violation = true;
  }
  if (controlling) {
    lon_excess_.push(std::abs(s.accel_mps2) - bound);
    if (lon_excess_.full()) {
      acc_.lon_accel_excess_mean_max_mps2 = std::max(acc_.lon_accel_excess_mean_max_mps2, lon_excess_.mean());
    }
  } else {
    lon_excess_.clear();
  }
  // Steady state is the controller's only while it drives the pedals: not once a watchdog fault
  // has the modules ignore it and brake (a fail-safe scenario's stop).
  if (controlling && steady_s_ + 1e-9 >= p_.steady_after_s) {
    steady_error_.push(std::abs(v - g.target_mps));
    if (steady_error_.full()) {
      acc_.steady_speed_error_max_mps = std::max(acc_.steady_speed_error_max_mps, steady_error_.mean());
    }
  } else {
    steady_error_.clear();
  }
  return violation;
}

bool Scorer::score_lateral(const Sample& s, const Given& g, double dt) noexcept {
  bool violation = false;
  acc_.lat_accel_max_mps2 = std::max(acc_.lat_accel_max_mps2, std::abs(s.lat_accel_mps2));
  acc_.steer_rate_max_degps = std::max(acc_.steer_rate_max_degps, std::abs(s.steering_wheel_rate_degps));
  const bool controlling = s.steering_enabled && s.sent_steering_en;
  if (controlling && std::abs(s.lat_accel_mps2) > g.lat_accel_mps2 + p_.lat_accel_tolerance_mps2) {
    ++acc_.lat_accel_violations;
    violation = true;
  }
  if (controlling) {
    lat_excess_.push(std::abs(s.lat_accel_mps2) - g.lat_accel_mps2);
    if (lat_excess_.full()) {
      acc_.lat_accel_excess_mean_max_mps2 = std::max(acc_.lat_accel_excess_mean_max_mps2, lat_excess_.mean());
    }
  } else {
    lat_excess_.clear();
  }
  if (prev_yaw_scored_ && dt > 0.0) {
    acc_.lat_jerk_max_mps3 =
        std::max(acc_.lat_jerk_max_mps3, std::abs(s.lat_accel_mps2 - prev_.lat_accel_mps2) / dt);
    const double yaw_accel = std::abs(s.yaw_rate_radps - prev_.yaw_rate_radps) / dt;
    acc_.yaw_accel_max_radps2 = std::max(acc_.yaw_accel_max_radps2, yaw_accel);
    if (controlling && std::abs(s.speed_mps) > p_.yaw_accel_min_speed_mps &&
        yaw_accel > g.ang_accel_radps2 + p_.yaw_accel_tolerance_radps2) {
      ++acc_.yaw_accel_violations;
      violation = true;
    }
  }
  return violation;
}

void Scorer::score_standstill(const Sample& s, double target_mps, bool speed_scored,
                              double dt) noexcept {
  const double v = s.speed_mps;
  // Standstill creep: distance moved while command and reference are 0, from the first rest.
  if (speed_scored && target_mps == 0.0 && speed_ref_.speed_mps() == 0.0) {
    if (!holding_ && std::abs(v) < kStoppedMps) {
      holding_ = true;
      hold_start_m_ = s.distance_m;
    }
    if (holding_) {
      acc_.standstill_creep_m = std::max(acc_.standstill_creep_m, s.distance_m - hold_start_m_);
    }
  } else {
    holding_ = false;
  }
  // Rollback: distance moved against the target's direction in a launch from standstill.
  if (speed_scored && target_mps != 0.0) {
    const bool new_target = prev_target_ == 0.0 || sign(target_mps) != dir_;
    if (launching_ && sign(target_mps) != dir_) launching_ = false;
    dir_ = sign(target_mps);
    if (!launching_ && new_target && dir_ * v <= p_.launch_end_speed_mps) {
      launching_ = true;
      launch_rollback_m_ = 0.0;
    }
    if (launching_) {
      launch_rollback_m_ += std::max(0.0, -dir_ * v) * dt;
      acc_.rollback_m = std::max(acc_.rollback_m, launch_rollback_m_);
      if (dir_ * v > p_.launch_end_speed_mps) launching_ = false;
    }
  } else {
    launching_ = false;
  }
}

void Scorer::score_preemption(const Sample& s) noexcept {
  if (s.watchdog_fault && !(have_prev_ && prev_.watchdog_fault)) ++acc_.watchdog_faults;
  if (s.watchdog_fault && ((s.sent_steering_en && s.watchdog_blocks_steering) || s.sent_pedals_en)) {
    ++acc_.faulted_enabled_cycles;
  }
  if (s.reported_pre_st) ++acc_.pre_st_reported_cycles;
  for (const ForeignWindow& w : foreign_) {
    if (s.t_ns < w.from_ns || s.t_ns > w.until_ns) continue;
    if (w.steering ? s.sent_steering_en : s.sent_pedals_en) {
      ++acc_.preempted_enabled_cycles;
      break;
    }
  }
}

Reference Scorer::add(const Sample& s) noexcept {
  const double dt = have_prev_ ? static_cast<double>(s.t_ns - prev_.t_ns) * 1e-9 : 0.0;
  ++acc_.samples;

  const Given g = given_at(s.t_ns);
  const bool speed_scored = g.sent && g.cmd.pedals && !inside(speed_pause_, s.t_ns) &&
                            drivetrain_ready(s, g.target_mps);
  const bool yaw_scored = g.sent && g.cmd.steer && !inside(yaw_pause_, s.t_ns);
  const double w_cmd = g.cmd.curv ? g.cmd.yaw_cmd * s.speed_mps : g.cmd.yaw_cmd;

  Reference ref;
  ref.lin_vel_mps = g.cmd.lin_vel_mps;
  ref.lin_accel_mps2 = g.lin_accel_mps2;
  ref.lin_decel_mps2 = g.lin_decel_mps2;
  ref.lat_accel_mps2 = g.lat_accel_mps2;
  ref.ang_accel_radps2 = g.ang_accel_radps2;
  ref.speed_scored = speed_scored;
  ref.yaw_scored = yaw_scored;
  ref.yaw_rate_cmd_radps = w_cmd;

  if (speed_scored) ref.accel_ref_mps2 = track_speed(s, g, dt);
  if (yaw_scored) track_yaw(s, g, w_cmd, dt);
  ref.speed_ref_mps = speed_ref_.speed_mps();
  ref.yaw_rate_ref_radps = yaw_ref_.yaw_rate_radps();

  // Peaks and violations while the axis is scored (jerk and yaw acceleration need two samples).
  if (speed_scored) {
    ref.violation = score_longitudinal(s, g, dt) || ref.violation;
  } else {
    lon_excess_.clear();
    steady_error_.clear();
  }
  if (yaw_scored) {
    ref.violation = score_lateral(s, g, dt) || ref.violation;
  } else {
    lat_excess_.clear();
  }
  score_standstill(s, g.target_mps, speed_scored, dt);
  score_preemption(s);

  prev_target_ = speed_scored ? g.target_mps : 0.0;
  update_triggers(s);
  acc_.final_speed_mps = std::abs(s.speed_mps);
  prev_ = s;
  have_prev_ = true;
  prev_speed_scored_ = speed_scored;
  prev_yaw_scored_ = yaw_scored;
  return ref;
}

Scores Scorer::finish() const {
  Scores s = acc_;
  s.speed_rms_error_mps = s.speed_samples ? std::sqrt(speed_sq_ / static_cast<double>(s.speed_samples)) : 0.0;
  s.yaw_rate_rms_error_radps = s.yaw_samples ? std::sqrt(yaw_sq_ / static_cast<double>(s.yaw_samples)) : 0.0;

  s.speed_compared = s.speed_samples > 0 && pedals_ever_;
  if (!s.speed_compared) s.speed_skip_reason = "speed is never scored (PEDALS never set while commands flow)";
  s.yaw_compared = s.yaw_samples > 0 && yaw_nonzero_;
  if (s.yaw_samples == 0) {
    s.yaw_skip_reason = "yaw rate is never scored (STEER never set while commands flow)";
  } else if (!yaw_nonzero_) {
    s.yaw_skip_reason = "YAW_CMD is 0 throughout: straight-line hold, scored but not compared";
  }

  auto aggregate = [&](bool applicable, Trigger::Kind a, Trigger::Kind b, ReleaseTime& out) {
    if (!applicable) return;
    out.state = ReleaseTime::State::kNotTriggered;
    for (const Trigger& g : triggers_) {
      if (g.kind != a && g.kind != b) continue;
      if (g.triggered_ns < 0) continue;
      if (g.released_ns < 0) {
        out.state = ReleaseTime::State::kNever;
        out.seconds = 0.0;
        return;
      }
      out.state = ReleaseTime::State::kReleased;
      out.seconds = std::max(out.seconds, static_cast<double>(g.released_ns - g.triggered_ns) * 1e-9);
    }
  };
  aggregate(has_timeout_, Trigger::Kind::kTimeout, Trigger::Kind::kTimeout, s.timeout_release);
  aggregate(has_override_, Trigger::Kind::kOverride, Trigger::Kind::kOverride, s.override_release);
  aggregate(has_preemption_, Trigger::Kind::kPreemptSteering, Trigger::Kind::kPreemptPedals,
            s.preemption_release);
  return s;
}

namespace {

// Every metric a check may bound, once, in table order: its name and where its value is. A
// metric has no value here when it was never sampled or its release did not happen.
struct Metric {
  enum class Kind : std::uint8_t { kValue, kCount, kExcess, kRelease, kViolations };
  const char* name;
  Kind kind;
  double Scores::*value = nullptr;         ///< kValue, kExcess
  std::uint32_t Scores::*count = nullptr;  ///< kCount
  ReleaseTime Scores::*release = nullptr;  ///< kRelease
};

constexpr Metric value(const char* name, double Scores::*m) { return {name, Metric::Kind::kValue, m}; }
constexpr Metric excess(const char* name, double Scores::*m) { return {name, Metric::Kind::kExcess, m}; }
constexpr Metric count(const char* name, std::uint32_t Scores::*m) {
  return {name, Metric::Kind::kCount, nullptr, m};
}
constexpr Metric release(const char* name, ReleaseTime Scores::*m) {
  return {name, Metric::Kind::kRelease, nullptr, nullptr, m};
}

const Metric kMetrics[] = {
    value("speed_rms_error_mps", &Scores::speed_rms_error_mps),
    value("speed_max_error_mps", &Scores::speed_max_error_mps),
    value("yaw_rate_rms_error_radps", &Scores::yaw_rate_rms_error_radps),
    value("yaw_rate_max_error_radps", &Scores::yaw_rate_max_error_radps),
    value("lon_accel_max_mps2", &Scores::lon_accel_max_mps2),
    value("lon_decel_max_mps2", &Scores::lon_decel_max_mps2),
    value("lon_jerk_max_mps3", &Scores::lon_jerk_max_mps3),
    excess("lon_accel_excess_max_mps2", &Scores::lon_accel_excess_max_mps2),
    excess("lon_accel_excess_mean_max_mps2", &Scores::lon_accel_excess_mean_max_mps2),
    excess("lat_accel_excess_mean_max_mps2", &Scores::lat_accel_excess_mean_max_mps2),
    value("steady_speed_error_max_mps", &Scores::steady_speed_error_max_mps),
    value("lat_accel_max_mps2", &Scores::lat_accel_max_mps2),
    value("lat_jerk_max_mps3", &Scores::lat_jerk_max_mps3),
    value("yaw_accel_max_radps2", &Scores::yaw_accel_max_radps2),
    value("steer_rate_max_degps", &Scores::steer_rate_max_degps),
    value("standstill_creep_m", &Scores::standstill_creep_m),
    value("rollback_m", &Scores::rollback_m),
    value("final_speed_mps", &Scores::final_speed_mps),
    release("timeout_release_time_s", &Scores::timeout_release),
    release("override_release_time_s", &Scores::override_release),
    release("preemption_release_time_s", &Scores::preemption_release),
    {"limit_violations", Metric::Kind::kViolations},
    count("watchdog_faults", &Scores::watchdog_faults),
    count("preempted_enabled_cycles", &Scores::preempted_enabled_cycles),
    count("faulted_enabled_cycles", &Scores::faulted_enabled_cycles),
    count("pre_st_reported_cycles", &Scores::pre_st_reported_cycles),
};

bool read(const Metric& m, const Scores& s, double& out) {
  switch (m.kind) {
    case Metric::Kind::kValue:
      out = s.*m.value;
      return true;
    case Metric::Kind::kExcess:
      out = s.*m.value;
      return out > -Scores::kNoSample;
    case Metric::Kind::kCount:
      out = s.*m.count;
      return true;
    case Metric::Kind::kRelease:
      if ((s.*m.release).state != ReleaseTime::State::kReleased) return false;
      out = (s.*m.release).seconds;
      return true;
    case Metric::Kind::kViolations:
      out = s.limit_violations();
      return true;
  }
  return false;
}

}  // namespace

const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> names;
    for (const Metric& m : kMetrics) names.emplace_back(m.name);
    return names;
  }();
  return kNames;
}

bool metric_value(const Scores& s, const std::string& name, double& value) {
  for (const Metric& m : kMetrics) {
    if (name == m.name) return read(m, s, value);
  }
  return false;
}

std::vector<CheckResult> evaluate_checks(const Scenario& sc, const Scores& s) {
  std::vector<CheckResult> out;
  for (const Check& c : sc.checks) {
    CheckResult r;
    r.check = c;
    r.has_value = metric_value(s, c.metric, r.value);
    r.pass = r.has_value && (!c.has_min || r.value >= c.min) && (!c.has_max || r.value <= c.max);
    out.push_back(r);
  }
  return out;
}

}  // namespace ulc::scenario

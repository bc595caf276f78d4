#include "ulc/scenario/scenario.hpp"

#include <algorithm>
#include <cmath>

namespace ulc::scenario {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// The last element whose t0 (as given by key) is <= t, or end if there is none.
template <class Vec, class Key>
auto last_started(const Vec& v, std::int64_t t_ns, Key key) {
  auto it = std::upper_bound(v.begin(), v.end(), t_ns,
                             [&](std::int64_t t, const auto& e) { return t < key(e); });
  return it == v.begin() ? v.end() : std::prev(it);
}

}  // namespace

double Signal::at(std::int64_t t_ns) const noexcept {
  const auto it = last_started(segments, t_ns, [](const Segment& s) { return s.t0_ns; });
  if (it == segments.end()) {
    return 0.0;
  }
  const Segment& s = *it;
  const double elapsed_ns = static_cast<double>(t_ns - s.t0_ns);
  switch (s.kind) {
    case Segment::Kind::kHold:
      return s.value;
    case Segment::Kind::kRamp: {
      const double f = std::min(1.0, elapsed_ns / static_cast<double>(s.duration_ns));
      return s.from + (s.value - s.from) * f;
    }
    case Segment::Kind::kSine:
      return s.mean + s.amplitude * std::sin(kTwoPi * elapsed_ns / static_cast<double>(s.period_ns) +
                                             s.phase_rad);
  }
  return 0.0;
}

dbw::UlcCmd Scenario::command_at(std::int64_t t_ns) const noexcept {
  dbw::UlcCmd c;
  const auto it = last_started(bits, t_ns, [](const CommandBits& b) { return b.t0_ns; });
  if (it == bits.end()) {
    return c;
  }
  c.lin_vel_mps = lin_vel_mps.at(t_ns);
  c.yaw_cmd = yaw_cmd.at(t_ns);
  c.curv = it->curv;
  c.park = it->park;
  c.shift = it->shift;
  c.steer = it->steer;
  c.pedals = it->pedals;
  c.clear = it->clear;
  return c;
}

dbw::UlcCfg Scenario::config_at(std::int64_t t_ns) const noexcept {
  const auto it = last_started(configs, t_ns, [](const ConfigEntry& e) { return e.t0_ns; });
  return it == configs.end() ? dbw::UlcCfg{} : it->cfg;
}

namespace {
bool in_command_loss(const std::vector<Event>& events, std::int64_t t_ns) {
  return std::any_of(events.begin(), events.end(), [&](const Event& e) {
    return e.type == Event::Type::kCommandLoss && t_ns >= e.t_ns && t_ns < e.t_ns + e.duration_ns;
  });
}
}  // namespace

bool Scenario::commands_sent_at(std::int64_t t_ns) const noexcept {
  return !bits.empty() && t_ns >= bits.front().t0_ns && t_ns < duration_ns &&
         !in_command_loss(events, t_ns);
}

bool Scenario::configs_sent_at(std::int64_t t_ns) const noexcept {
  return !configs.empty() && t_ns >= configs.front().t0_ns && t_ns < duration_ns &&
         !in_command_loss(events, t_ns);
}

const char* to_string(Event::Type type) noexcept {
  switch (type) {
    case Event::Type::kGrade: return "grade";
    case Event::Type::kDriverSteer: return "driver_steer";
    case Event::Type::kDriverBrake: return "driver_brake";
    case Event::Type::kDriverThrottle: return "driver_throttle";
    case Event::Type::kDriverShift: return "driver_shift";
    case Event::Type::kOkButton: return "ok_button";
    case Event::Type::kDrop: return "drop";
    case Event::Type::kDelay: return "delay";
    case Event::Type::kCorrupt: return "corrupt";
    case Event::Type::kStallReport: return "stall_report";
    case Event::Type::kModuleFault: return "module_fault";
    case Event::Type::kCutBus: return "cut_bus";
    case Event::Type::kFirmwareUlc: return "firmware_ulc";
    case Event::Type::kCommandLoss: return "command_loss";
    case Event::Type::kForeignSteering: return "foreign_steering";
    case Event::Type::kForeignBrake: return "foreign_brake";
    case Event::Type::kForeignThrottle: return "foreign_throttle";
  }
  return "?";
}

const char* to_string(Event::Module module) noexcept {
  switch (module) {
    case Event::Module::kSteering: return "steering";
    case Event::Module::kBrake: return "brake";
    case Event::Module::kThrottle: return "throttle";
    case Event::Module::kGear: return "gear";
  }
  return "?";
}

}  // namespace ulc::scenario

#include "ulc/scenario/load.hpp"

#include "ulc/scenario/score.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace ulc::scenario {
namespace {

using params::ParamError;
using params::Section;

constexpr double kPi = 3.141592653589793;

// Wire ranges of 0x076 and 0x077 (spec 4.2 with NOTES): what the frame can carry. The ULC
// saturates some of them further; scenarios may ask for more to exercise that saturation.
constexpr double kLinVelLsb = 0.0025;
constexpr double kYawRateLsb = 2.5e-4;
constexpr double kCurvatureLsb = 6.1e-6;
constexpr double kLinVelMin = -32768 * kLinVelLsb, kLinVelMax = 32767 * kLinVelLsb;
constexpr double kYawRateMin = -32768 * kYawRateLsb, kYawRateMax = 32767 * kYawRateLsb;
constexpr double kCurvMin = -32768 * kCurvatureLsb, kCurvMax = 32767 * kCurvatureLsb;
constexpr double kMaxDurationS = 3600.0;

std::int64_t to_ns(double s) { return std::llround(s * static_cast<double>(kNsPerS)); }

// Section of the i-th element of a list, named "path[i]" in errors.
Section list_item(const YAML::Node& list, std::size_t i, const std::string& path,
                  const std::string& file) {
  const std::string name = path + "[" + std::to_string(i) + "]";
  YAML::Node wrap;
  wrap[name] = list[i];
  return Section(wrap, name, file);
}

YAML::Node list_of(Section& s, const std::string& key) {
  const YAML::Node n = s.node(key);
  if (!n.IsSequence()) {
    throw ParamError(s.where(key) + " must be a list");
  }
  return n;
}

// A number, {ramp: {to, duration_s}} or {sine: {mean, amplitude, period_s, phase_deg}} into
// a segment starting at t0_ns. from_value is the signal's value at t0 (a ramp starts there).
Segment read_segment(Section& s, const std::string& key, std::int64_t t0_ns, double from_value,
                     double lo, double hi, const char* unit) {
  Segment seg;
  seg.t0_ns = t0_ns;
  if (s.node(key).IsScalar()) {
    seg.kind = Segment::Kind::kHold;
    seg.value = s.number(key, lo, hi, unit);
    return seg;
  }
  Section shape = s.section(key);
  const bool ramp = shape.has("ramp");
  const bool sine = shape.has("sine");
  if (ramp == sine) {
    throw ParamError(s.where(key) + " must be a number, {ramp: {to, duration_s}} or " +
                     "{sine: {mean, amplitude, period_s}}");
  }
  if (ramp) {
    Section r = shape.section("ramp");
    seg.kind = Segment::Kind::kRamp;
    seg.from = from_value;
    seg.value = r.number("to", lo, hi, unit);
    seg.duration_ns = to_ns(r.number("duration_s", 0.001, kMaxDurationS, "s"));
    r.reject_unknown();
  } else {
    Section w = shape.section("sine");
    seg.kind = Segment::Kind::kSine;
    seg.mean = w.number("mean", lo, hi, unit);
    seg.amplitude = w.number("amplitude", 0.0, hi - lo, unit);
    seg.period_ns = to_ns(w.number("period_s", 0.02, kMaxDurationS, "s"));
    seg.phase_rad = w.has("phase_deg") ? w.number("phase_deg", -360.0, 360.0, "deg") * kPi / 180.0
                                       : 0.0;
    if (seg.mean - seg.amplitude < lo || seg.mean + seg.amplitude > hi) {
      std::ostringstream e;
      e << w.where("amplitude") << ": mean " << seg.mean << " +- amplitude " << seg.amplitude
        << " leaves [" << lo << ", " << hi << "] " << unit;
      throw ParamError(e.str());
    }
    w.reject_unknown();
  }
  shape.reject_unknown();
  return seg;
}

std::int64_t read_time(Section& s, std::int64_t duration_ns, std::int64_t after_ns,
                       const std::string& what) {
  const std::int64_t t = to_ns(s.number("t_s", 0.0, static_cast<double>(duration_ns) / kNsPerS, "s"));
  if (t <= after_ns) {
    std::ostringstream e;
    e << s.where("t_s") << " = " << static_cast<double>(t) / kNsPerS << " must come after the previous "
      << what << " (t_s = " << static_cast<double>(after_ns) / kNsPerS << ")";
    throw ParamError(e.str());
  }
  return t;
}

dbw::Gear read_gear(Section& s, const std::string& key) {
  const std::string g = s.text(key);
  if (g == "park") return dbw::Gear::kPark;
  if (g == "reverse") return dbw::Gear::kReverse;
  if (g == "neutral") return dbw::Gear::kNeutral;
  if (g == "drive") return dbw::Gear::kDrive;
  if (g == "low") return dbw::Gear::kLow;
  throw ParamError(s.where(key) + " = '" + g + "' is not one of park, reverse, neutral, drive, low");
}

void read_commands(Section& root, Scenario& sc) {
  const YAML::Node list = list_of(root, "commands");
  CommandBits bits;
  std::int64_t prev_t = -1;
  for (std::size_t i = 0; i < list.size(); ++i) {
    Section c = list_item(list, i, root.path() + ".commands", root.file());
    const std::int64_t t = read_time(c, sc.duration_ns, prev_t, "command");
    prev_t = t;
    bits.t0_ns = t;
    if (c.has("lin_vel_mps")) {
      sc.lin_vel_mps.segments.push_back(read_segment(c, "lin_vel_mps", t, sc.lin_vel_mps.at(t),
                                                     kLinVelMin, kLinVelMax, "m/s"));
    }
    const bool rate = c.has("yaw_rate_radps");
    const bool curvature = c.has("curvature_1pm");
    if (rate && curvature) {
      throw ParamError(c.where("curvature_1pm") +
                       " and yaw_rate_radps cannot both be set: YAW_CMD is one or the other");
    }
    if (rate || curvature) {
      const std::string key = rate ? "yaw_rate_radps" : "curvature_1pm";
      Segment seg = rate ? read_segment(c, key, t, sc.yaw_cmd.at(t), kYawRateMin, kYawRateMax, "rad/s")
                         : read_segment(c, key, t, sc.yaw_cmd.at(t), kCurvMin, kCurvMax, "1/m");
      if (seg.kind == Segment::Kind::kRamp && bits.curv != curvature && !sc.yaw_cmd.segments.empty()) {
        throw ParamError(c.where(key) + " ramps from a " +
                         (curvature ? "yaw rate to a curvature" : "curvature to a yaw rate") +
                         ": a ramp cannot cross a change of steering mode");
      }
      bits.curv = curvature;
      sc.yaw_cmd.segments.push_back(seg);
    }
    if (c.has("steer")) bits.steer = c.boolean("steer");
    if (c.has("pedals")) bits.pedals = c.boolean("pedals");
    if (c.has("shift")) bits.shift = c.boolean("shift");
    if (c.has("park")) bits.park = c.boolean("park");
    if (c.has("clear")) bits.clear = c.boolean("clear");
    c.reject_unknown();
    sc.bits.push_back(bits);
  }
}

void read_configs(Section& root, Scenario& sc) {
  const YAML::Node list = list_of(root, "configs");
  dbw::UlcCfg cfg;
  std::int64_t prev_t = -1;
  for (std::size_t i = 0; i < list.size(); ++i) {
    Section c = list_item(list, i, root.path() + ".configs", root.file());
    const std::int64_t t = read_time(c, sc.duration_ns, prev_t, "config");
    prev_t = t;
    // Wire ranges (uint8 x LSB); 0 asks for the ULC's default.
    if (c.has("lin_accel_mps2")) cfg.lin_accel_mps2 = c.number("lin_accel_mps2", 0.0, 255 * 0.025, "m/s^2");
    if (c.has("lin_decel_mps2")) cfg.lin_decel_mps2 = c.number("lin_decel_mps2", 0.0, 255 * 0.025, "m/s^2");
    if (c.has("lat_accel_mps2")) cfg.lat_accel_mps2 = c.number("lat_accel_mps2", 0.0, 255 * 0.05, "m/s^2");
    if (c.has("ang_accel_radps2")) cfg.ang_accel_radps2 = c.number("ang_accel_radps2", 0.0, 255 * 0.02, "rad/s^2");
    c.reject_unknown();
    sc.configs.push_back({t, cfg});
  }
}

Event::Type event_type(Section& s) {
  static const std::pair<const char*, Event::Type> kTypes[] = {
      {"grade", Event::Type::kGrade},
      {"driver_steer", Event::Type::kDriverSteer},
      {"driver_brake", Event::Type::kDriverBrake},
      {"driver_throttle", Event::Type::kDriverThrottle},
      {"driver_shift", Event::Type::kDriverShift},
      {"ok_button", Event::Type::kOkButton},
      {"drop", Event::Type::kDrop},
      {"delay", Event::Type::kDelay},
      {"corrupt", Event::Type::kCorrupt},
      {"stall_report", Event::Type::kStallReport},
      {"module_fault", Event::Type::kModuleFault},
      {"cut_bus", Event::Type::kCutBus},
      {"firmware_ulc", Event::Type::kFirmwareUlc},
      {"command_loss", Event::Type::kCommandLoss},
      {"foreign_steering", Event::Type::kForeignSteering},
      {"foreign_brake", Event::Type::kForeignBrake},
      {"foreign_throttle", Event::Type::kForeignThrottle},
  };
  const std::string name = s.text("type");
  std::string known;
  for (const auto& [text, type] : kTypes) {
    if (name == text) return type;
    known += known.empty() ? text : std::string(", ") + text;
  }
  throw ParamError(s.where("type") + " = '" + name + "' is not one of " + known);
}

Event::Module read_module(Section& s) {
  const std::string m = s.text("module");
  if (m == "steering") return Event::Module::kSteering;
  if (m == "brake") return Event::Module::kBrake;
  if (m == "throttle") return Event::Module::kThrottle;
  if (m == "gear") return Event::Module::kGear;
  throw ParamError(s.where("module") + " = '" + m + "' is not one of steering, brake, throttle, gear");
}

Event::Counter read_counter(Section& s) {
  const std::string c = s.text("counter");
  if (c == "continue") return Event::Counter::kContinue;
  if (c == "own") return Event::Counter::kOwn;
  throw ParamError(s.where("counter") + " = '" + c + "' is not one of continue, own");
}

void read_events(Section& root, Scenario& sc) {
  const YAML::Node list = list_of(root, "events");
  for (std::size_t i = 0; i < list.size(); ++i) {
    Section s = list_item(list, i, root.path() + ".events", root.file());
    Event e;
    e.t_ns = to_ns(s.number("t_s", 0.0, static_cast<double>(sc.duration_ns) / kNsPerS, "s"));
    e.type = event_type(s);
    using T = Event::Type;
    switch (e.type) {
      case T::kGrade: e.value = s.number("percent", -30.0, 30.0, "%"); break;
      case T::kDriverSteer: e.value = s.number("torque_nm", -15.0, 15.0, "N-m"); break;
      case T::kDriverBrake:
      case T::kDriverThrottle: e.value = s.number("pedal", 0.0, 1.0, "(fraction)"); break;
      case T::kDriverShift: e.gear = read_gear(s, "gear"); break;
      case T::kOkButton: break;
      case T::kCorrupt:
        if (s.has("byte")) e.byte = static_cast<std::uint8_t>(s.integer("byte", 0, 7));
        if (s.has("xor_mask")) e.xor_mask = static_cast<std::uint8_t>(s.integer("xor_mask", 1, 0xFF));
        e.can_id = static_cast<std::uint32_t>(s.integer("id", 0, 0x7FF));
        break;
      case T::kDelay: e.value = s.number("delay_ms", 1.0, 5000.0, "ms") / 1000.0; [[fallthrough]];
      case T::kDrop:
      case T::kStallReport: e.can_id = static_cast<std::uint32_t>(s.integer("id", 0, 0x7FF)); break;
      case T::kModuleFault: e.module = read_module(s); break;
      case T::kFirmwareUlc:
        if (s.has("reports")) e.reports = s.boolean("reports");
        break;
      case T::kCutBus:
      case T::kCommandLoss: break;
      case T::kForeignSteering: e.value = s.number("angle_deg", -550.0, 550.0, "deg"); break;
      case T::kForeignBrake: e.value = s.number("torque_nm", 0.0, 12282.0, "N-m"); break;
      case T::kForeignThrottle: e.value = s.number("pedal", 0.0, 1.0, "(fraction)"); break;
    }
    if (e.played_by_player() && e.type != T::kCommandLoss && s.has("counter")) {
      e.counter = read_counter(s);
    }
    if (!e.instantaneous()) {
      e.duration_ns = to_ns(s.number("duration_s", 0.001, kMaxDurationS, "s"));
    }
    s.reject_unknown();
    sc.events.push_back(e);
  }
  std::stable_sort(sc.events.begin(), sc.events.end(),
                   [](const Event& a, const Event& b) { return a.t_ns < b.t_ns; });
}

void read_checks(Section& root, Scenario& sc) {
  Section checks = root.section("checks");
  for (const auto& kv : root.node("checks")) {
    const std::string metric = checks.key_name(kv.first);
    const std::vector<std::string>& known = metric_names();
    if (std::find(known.begin(), known.end(), metric) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += list.empty() ? k : ", " + k;
      throw ParamError(checks.where(metric) + " is not a metric the runner computes (known: " + list + ")");
    }
    Section b = checks.section(metric);
    Check c;
    c.metric = metric;
    c.has_min = b.has("min");
    c.has_max = b.has("max");
    if (!c.has_min && !c.has_max) {
      throw ParamError(checks.where(metric) + " needs a min, a max or both");
    }
    if (c.has_min) c.min = b.number("min", -1e9, 1e9, "");
    if (c.has_max) c.max = b.number("max", c.has_min ? c.min : -1e9, 1e9, "");
    b.reject_unknown();
    sc.checks.push_back(c);
  }
}

}  // namespace

Scenario load_scenario(const YAML::Node& root, const std::string& file) {
  Section s(root, "scenario", file);
  Scenario sc;
  sc.file = file;
  sc.name = s.has("name") ? s.text("name") : std::filesystem::path(file).stem().string();
  if (s.has("description")) sc.description = s.text("description");
  if (s.has("fail_safe")) sc.fail_safe = s.boolean("fail_safe");
  sc.duration_ns = to_ns(s.number("duration_s", 0.02, kMaxDurationS, "s"));
  if (s.has("initial")) {
    Section in = s.section("initial");
    if (in.has("speed_mps")) sc.initial.speed_mps = in.number("speed_mps", -7.0, 45.0, "m/s");
    if (in.has("gear")) sc.initial.gear = read_gear(in, "gear");
    const bool driving = sc.initial.gear == dbw::Gear::kDrive || sc.initial.gear == dbw::Gear::kLow ||
                         sc.initial.gear == dbw::Gear::kReverse;
    if (sc.initial.speed_mps != 0.0 && !driving) {
      throw ParamError(in.where("speed_mps") + " is not 0, so initial.gear must be drive, low or reverse");
    }
    in.reject_unknown();
  }
  if (s.has("commands")) read_commands(s, sc);
  if (s.has("configs")) read_configs(s, sc);
  if (s.has("events")) read_events(s, sc);
  if (s.has("checks")) read_checks(s, sc);
  s.reject_unknown();
  return sc;
}

Scenario load_scenario_file(const std::string& path) {
  return load_scenario(params::load_yaml_file(path), path);
}

std::vector<std::string> list_scenarios(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      names.push_back(entry.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string resolve_scenario_path(const std::string& name_or_file, const std::string& dir) {
  if (std::filesystem::is_regular_file(name_or_file)) {
    return name_or_file;
  }
  std::string path = (std::filesystem::path(dir) / (name_or_file + ".yaml")).string();
  if (std::filesystem::is_regular_file(path)) {
    return path;
  }
  std::string known;
  for (const std::string& n : list_scenarios(dir)) {
    known += known.empty() ? n : ", " + n;
  }
  throw ParamError("scenario '" + name_or_file + "' is neither a file nor a scenario in " + dir +
                   (known.empty() ? std::string(" (which has none)") : " (known: " + known + ")"));
}

}  // namespace ulc::scenario

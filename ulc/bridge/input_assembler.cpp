#include "ulc/bridge/input_assembler.hpp"

namespace ulc::bridge {

namespace {

struct SlotInfo {
  std::uint32_t id;
  const char* name;
};

constexpr std::array<SlotInfo, kSlotCount> kSlots{{
    {dbw::id::kUlcCmd, "UlcCmd 0x076"},
    {dbw::id::kUlcCfg, "UlcCfg 0x077"},
    {dbw::id::kSteeringReport, "SteeringReport 0x065"},
    {dbw::id::kWheelSpeedReport, "WheelSpeedReport 0x06A"},
    {dbw::id::kBrakeInfoReport, "BrakeInfoReport 0x074"},
    {dbw::id::kThrottleInfoReport, "ThrottleInfoReport 0x075"},
    {dbw::id::kBrakeReport, "BrakeReport 0x061"},
    {dbw::id::kThrottleReport, "ThrottleReport 0x063"},
    {dbw::id::kGearReport, "GearReport 0x067"},
    {dbw::id::kSteeringCmd, "foreign SteeringCmd 0x064"},
    {dbw::id::kBrakeCmd, "foreign BrakeCmd 0x060"},
    {dbw::id::kThrottleCmd, "foreign ThrottleCmd 0x062"},
    {dbw::id::kUlcReport, "foreign UlcReport 0x078"},
}};

constexpr std::size_t index(Slot s) { return static_cast<std::size_t>(s); }

template <class Msg>
void set_age(core::Stamped<Msg>& s, std::int64_t received_ns, std::int64_t now_ns) {
  if (s.count == 0) {
    s.age_s = core::kNeverReceived;
  } else {
    s.age_s = now_ns > received_ns ? static_cast<double>(now_ns - received_ns) * 1e-9 : 0.0;
  }
}

}  // namespace

std::uint32_t slot_id(Slot slot) noexcept { return kSlots[index(slot)].id; }
const char* slot_name(Slot slot) noexcept { return kSlots[index(slot)].name; }

template <class Msg>
void AssemblerBase::keep(const Msg& msg, std::int64_t received_ns, Slot slot,
                          core::Stamped<Msg>& latest) noexcept {
  latest.msg = msg;
  ++latest.count;
  received_ns_[index(slot)] = received_ns;
  ++stats_[index(slot)].used;
}

template <class Msg>
FrameUse AssemblerBase::take(const TimedFrame& frame, Slot slot,
                              core::Stamped<Msg>& latest) noexcept {
  SlotStats& st = stats_[index(slot)];
  Msg decoded{};
  const dbw::DecodeStatus status = dbw::decode(frame.frame, decoded);
  if (!status.ok()) {
    ++st.rejected;
    st.last_error = status.error;
    st.last_error_field = status.field;
    ++counters_.rejected;
    return FrameUse::kRejected;
  }
  keep(decoded, frame.t_ns, slot, latest);
  if (status.reserved_set()) ++st.reserved_bits;
  ++counters_.used;
  return FrameUse::kUsed;
}

template <class Msg>
FrameUse AssemblerBase::take_command(const TimedFrame& frame, Slot slot,
                                      core::Stamped<Msg>& latest) noexcept {
  if (!commands_direct_) return take(frame, slot, latest);
  ++stats_[index(slot)].other_source;
  ++counters_.other_source;
  return FrameUse::kOtherSource;
}

void AssemblerBase::keep_command(const dbw::UlcCmd& command, std::int64_t received_ns) noexcept {
  keep(command, received_ns, Slot::kUlcCmd, latest_.command);
}

void AssemblerBase::keep_config(const dbw::UlcCfg& config, std::int64_t received_ns) noexcept {
  keep(config, received_ns, Slot::kUlcCfg, latest_.config);
}

void AssemblerBase::reset() noexcept {
  latest_ = core::Inputs{};
  received_ns_ = {};
  stats_ = {};
  counters_ = {};
}

FrameUse AssemblerBase::accept(const TimedFrame& frame) noexcept {
  ++counters_.frames;
  // Extended-id frames belong to other protocols on the same bus; error frames never reach
  // here (transports decode them), but are no message of ours either.
  if (frame.frame.extended || frame.frame.error) {
    ++counters_.ignored;
    return FrameUse::kIgnored;
  }
  core::Inputs& in = latest_;
  switch (frame.frame.id) {
    case dbw::id::kUlcCmd: return take_command(frame, Slot::kUlcCmd, in.command);
    case dbw::id::kUlcCfg: return take_command(frame, Slot::kUlcCfg, in.config);
    case dbw::id::kSteeringReport: return take(frame, Slot::kSteeringReport, in.steering);
    case dbw::id::kWheelSpeedReport: return take(frame, Slot::kWheelSpeed, in.wheel_speed);
    case dbw::id::kBrakeInfoReport: return take(frame, Slot::kBrakeInfo, in.brake_info);
    case dbw::id::kThrottleInfoReport: return take(frame, Slot::kThrottleInfo, in.throttle_info);
    case dbw::id::kBrakeReport: return take(frame, Slot::kBrakeReport, in.brake);
    case dbw::id::kThrottleReport: return take(frame, Slot::kThrottleReport, in.throttle);
    case dbw::id::kGearReport: return take(frame, Slot::kGearReport, in.gear);
    case dbw::id::kSteeringCmd: return take(frame, Slot::kForeignSteering, in.foreign.steering);
    case dbw::id::kBrakeCmd: return take(frame, Slot::kForeignBrake, in.foreign.brake);
    case dbw::id::kThrottleCmd: return take(frame, Slot::kForeignThrottle, in.foreign.throttle);
    case dbw::id::kUlcReport: return take(frame, Slot::kForeignUlcReport, in.foreign.ulc_report);
    default: ++counters_.ignored; return FrameUse::kIgnored;
  }
}

core::Inputs AssemblerBase::inputs(std::int64_t now_ns) const noexcept {
  core::Inputs in = latest_;
  const auto& t = received_ns_;
  set_age(in.command, t[index(Slot::kUlcCmd)], now_ns);
  set_age(in.config, t[index(Slot::kUlcCfg)], now_ns);
  set_age(in.steering, t[index(Slot::kSteeringReport)], now_ns);
  set_age(in.wheel_speed, t[index(Slot::kWheelSpeed)], now_ns);
  set_age(in.brake_info, t[index(Slot::kBrakeInfo)], now_ns);
  set_age(in.throttle_info, t[index(Slot::kThrottleInfo)], now_ns);
  set_age(in.brake, t[index(Slot::kBrakeReport)], now_ns);
  set_age(in.throttle, t[index(Slot::kThrottleReport)], now_ns);
  set_age(in.gear, t[index(Slot::kGearReport)], now_ns);
  set_age(in.foreign.steering, t[index(Slot::kForeignSteering)], now_ns);
  set_age(in.foreign.brake, t[index(Slot::kForeignBrake)], now_ns);
  set_age(in.foreign.throttle, t[index(Slot::kForeignThrottle)], now_ns);
  set_age(in.foreign.ulc_report, t[index(Slot::kForeignUlcReport)], now_ns);
  return in;
}

}  // namespace ulc::bridge

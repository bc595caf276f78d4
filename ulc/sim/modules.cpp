#include "ulc/sim/modules.hpp"

#include <cmath>

namespace ulc::sim {

// ---------------------------------------------------------------------------------------------
void CommandGate::command(std::int64_t t_ns, const GateCommand& c, bool blocked) {
  have_cmd_ = true;
  settled_ = false;
  last_cmd_ns_ = t_ns;
  fresh_ = true;
  timed_out_ = false;
  if (blocked) {
    en_ = false;
    ignore_ = false;
    return;
  }
  if (c.clear || (c.en && !en_)) {
    override_ = false;
  }
  en_ = c.en;
  ignore_ = c.ignore;
}

// ---------------------------------------------------------------------------------------------
bool CounterCheck::check(std::uint8_t count) {
  if (!have_last_) {
    have_last_ = true;
    last_ = count;
    return false;
  }
  const auto delta = static_cast<std::uint8_t>(count - last_);
  last_ = count;
  if (delta >= 1 && delta <= 3) {
    armed_ = true;
    return false;
  }
  return armed_;
}

// ---------------------------------------------------------------------------------------------
WatchdogSource watchdog_source(Axis axis, WatchdogCondition condition) {
  const int base = axis == Axis::kBrake ? 4 : (axis == Axis::kThrottle ? 8 : 12);
  return static_cast<WatchdogSource>(base + static_cast<int>(condition));
}

bool Watchdog::raise(WatchdogSource source, std::int64_t t_ns, bool vehicle_active) {
  if (faulted_ || !vehicle_active) {
    return false;
  }
  faulted_ = true;
  braking_ = true;
  source_ = source;
  alert_until_ns_ = t_ns + kAlertNs;
  return true;
}

// ---------------------------------------------------------------------------------------------
GearModule::GearModule(const params::SimParams::Modules& p, dbw::Gear initial)
    : p_(p), gear_(initial) {}

bool GearModule::can_shift(const ShiftConditions& c) const {
  return std::abs(c.speed_mps) < p_.shift_max_speed_mps &&
         c.brake_torque_nm >= p_.shift_min_brake_torque_nm;
}

void GearModule::start_shift(std::int64_t t_ns, dbw::Gear target) {
  target_ = target;
  shifting_ = true;
  shift_done_ns_ = t_ns + static_cast<std::int64_t>(std::llround(p_.shift_duration_s * 1e9));
}

void GearModule::command(std::int64_t t_ns, const dbw::GearCmd& cmd, const ShiftConditions& c,
                         bool blocked) {
  if (blocked) {
    if (cmd.gcmd != dbw::Gear::kNone) {
      reject_ = dbw::GearReject::kFault;  // everything ignored, CLEAR too
    }
    return;
  }
  if (cmd.clear) {
    override_ = false;
  }
  if (cmd.gcmd == dbw::Gear::kNone) {
    return;
  }
  last_cmd_ = cmd.gcmd;
  if (override_) {
    reject_ = dbw::GearReject::kOverride;
  } else if (shifting_) {
    reject_ = cmd.gcmd == target_ ? dbw::GearReject::kNone : dbw::GearReject::kShiftInProgress;
  } else if (cmd.gcmd == gear_) {
    reject_ = dbw::GearReject::kNone;
  } else if (!can_shift(c)) {
    reject_ = dbw::GearReject::kVehicle;
  } else {
    reject_ = dbw::GearReject::kNone;
    start_shift(t_ns, cmd.gcmd);
  }
}

void GearModule::driver_shift(std::int64_t t_ns, dbw::Gear gear, const ShiftConditions& c) {
  override_ = true;
  if (gear != gear_ && gear != dbw::Gear::kNone && can_shift(c)) {
    start_shift(t_ns, gear);
  }
}

void GearModule::update(std::int64_t t_ns) {
  if (shifting_ && t_ns >= shift_done_ns_) {
    gear_ = target_;
    shifting_ = false;
  }
}

void GearModule::power_cycle() {
  const dbw::Gear engaged = shifting_ ? target_ : gear_;
  *this = GearModule(p_, engaged);
}

void GearModule::place(dbw::Gear gear) {
  gear_ = gear;
  shifting_ = false;
}

}  // namespace ulc::sim

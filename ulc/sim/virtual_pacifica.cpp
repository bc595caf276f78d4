#include "ulc/sim/virtual_pacifica.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ulc/dbw/codec.hpp"

namespace ulc::sim {
namespace {

constexpr double kStepS = 1e-3;
constexpr double kPi = 3.14159265358979323846;
constexpr double kCountsPerRev = 125.5;        ///< spec 4.6
constexpr double kThrottlePedalMin = 0.15;     ///< pedal-position units of 0x062/0x063
constexpr double kThrottlePedalMax = 0.80;
constexpr double kMaxTorqueCmdNm = 5.0;        ///< spec 4.1.1, torque mode
constexpr std::array<std::uint8_t, 7> kLicensePages{
    {dbw::license_mux::kFeatureBase, dbw::license_mux::kMac, dbw::license_mux::kDate0,
     dbw::license_mux::kDate1, dbw::license_mux::kVin0, dbw::license_mux::kVin1,
     dbw::license_mux::kVin2}};

std::size_t index(Axis a) { return static_cast<std::size_t>(a); }

/// Accelerator fraction (share of travel) -> pedal-position units 0.15..0.80.
double throttle_position(double fraction) {
  return kThrottlePedalMin + (kThrottlePedalMax - kThrottlePedalMin) * fraction;
}

/// Wraps a count to the int16 the wheel position report carries.
std::int16_t wrap_counts(double revolutions) {
  const auto counts = static_cast<std::int64_t>(std::floor(revolutions * kCountsPerRev));
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(counts & 0xFFFF));
}

}  // namespace

VirtualPacifica::VirtualPacifica(const params::VehicleParams& vehicle,
                                 const params::SimParams& sim, std::uint64_t seed)
    : vehicle_(vehicle),
      sim_(sim),
      rng_(seed),
      steering_(vehicle, sim.steering, kStepS),
      lon_(vehicle, sim.longitudinal, kStepS),
      lat_(vehicle, sim.lateral, sim.longitudinal.mass_kg, kStepS),
      gear_(sim.modules, dbw::Gear::kPark),
      reports_{{{dbw::id::kSteeringReport, 20, 1},
                {dbw::id::kWheelSpeedReport, 10, 2},
                {dbw::id::kBrakeReport, 20, 3},
                {dbw::id::kThrottleInfoReport, 10, 4},
                {dbw::id::kThrottleReport, 20, 5},
                {dbw::id::kGearReport, 20, 7},
                {dbw::id::kWheelPositionReport, 20, 9},
                {dbw::id::kBrakeInfoReport, 20, 11},
                {dbw::id::kMiscReport, 50, 13},
                {dbw::id::kLicense, 250, 17},
                {dbw::id::kVersion, 1000, 19}}} {
  if (sim.identity.vin.size() != 17 || sim.identity.build_date.size() != 10) {
    throw std::invalid_argument("sim identity: the VIN needs 17 and the build date 10 characters");
  }
  update_truth(driver_now_);
}

// ---------------------------------------------------------------------------------------------
// Set-up

void VirtualPacifica::reset(const InitialState& s) {
  if (s.speed_mps != 0.0 && s.gear == dbw::Gear::kPark) {
    throw std::invalid_argument("initial state: a car in Park cannot move");
  }
  lon_.reset(s.speed_mps);
  lat_.reset(s.x_m, s.y_m, s.yaw_rad);
  steering_.reset(s.steering_wheel_angle_deg);
  gear_.place(s.gear);
  update_truth(driver_now_);
}

void VirtualPacifica::set_grade(double grade) {
  lon_.set_grade(grade);
  truth_.grade = grade;
}

void VirtualPacifica::power_cycle() {
  gates_ = {};
  for (auto& c : counters_wdc_) c.reset();
  last_report_tx_ns_.fill(now_ns_);
  watchdog_.clear();
  gear_.power_cycle();
  steer_ = SteeringState{};
  brake_cmd_ = dbw::BrakeCmd{};
  have_brake_cmd_ = false;
  throttle_cmd_ = dbw::ThrottleCmd{};
  have_throttle_cmd_ = false;
  turn_ = dbw::TurnSignal::kNone;
  chime_until_ns_ = 0;
  license_page_ = 0;
}

// ---------------------------------------------------------------------------------------------
// Frames in

void VirtualPacifica::receive(const TimedFrame& frame) {
  ++counters_.frames_received;
  TimedFrame f = frame;
  if (!faults_.pass(f, Link::kToCar)) {
    return;
  }
  if (inbox_n_ == inbox_.size()) {
    ++counters_.rx_overflow;
    return;
  }
  // Insert after every frame stamped at or before f: time order, arrival order among equals.
  std::size_t i = inbox_n_;
  while (i > 0 && inbox_[i - 1].t_ns > f.t_ns) {
    inbox_[i] = inbox_[i - 1];
    --i;
  }
  inbox_[i] = f;
  ++inbox_n_;
}

void VirtualPacifica::dispatch(const CanFrame& frame, std::int64_t t_ns) {
  // Only standard data frames reach the modules; the codec rejects the rest for the known ids.
  const auto apply = [&](auto msg, auto&& handler) {
    if (dbw::decode(frame, msg).ok()) {
      ++counters_.frames_applied;
      handler(msg);
    } else {
      ++counters_.frames_rejected;
    }
  };
  switch (frame.id) {
    case dbw::id::kSteeringCmd:
      apply(dbw::SteeringCmd{}, [&](const dbw::SteeringCmd& m) { on_steering(m, t_ns); });
      break;
    case dbw::id::kBrakeCmd:
      apply(dbw::BrakeCmd{}, [&](const dbw::BrakeCmd& m) { on_brake(m, t_ns); });
      break;
    case dbw::id::kThrottleCmd:
      apply(dbw::ThrottleCmd{}, [&](const dbw::ThrottleCmd& m) { on_throttle(m, t_ns); });
      break;
    case dbw::id::kGearCmd:
      apply(dbw::GearCmd{}, [&](const dbw::GearCmd& m) { on_gear(m, t_ns); });
      break;
    case dbw::id::kTurnSignalCmd:
      apply(dbw::TurnSignalCmd{}, [&](const dbw::TurnSignalCmd& m) { on_turn_signal(m, t_ns); });
      break;
    default:
      ++counters_.frames_ignored;
      break;
  }
}

bool VirtualPacifica::raise(Axis axis, WatchdogCondition condition, std::int64_t t_ns) {
  return watchdog_.raise(watchdog_source(axis, condition), t_ns, vehicle_active());
}

void VirtualPacifica::on_steering(const dbw::SteeringCmd& cmd, std::int64_t t_ns) {
  const Axis axis = Axis::kSteering;
  if (counters_wdc_[index(axis)].check(cmd.count)) {
    raise(axis, WatchdogCondition::kCounter, t_ns);
  }
  const bool blocked = watchdog_.blocks(axis);
  gates_[index(axis)].command(t_ns, GateCommand{cmd.en, cmd.clear, cmd.ignore}, blocked);
  if (!blocked) {
    steer_.cmd = cmd;
    steer_.have = true;
  }
}

void VirtualPacifica::on_brake(const dbw::BrakeCmd& cmd, std::int64_t t_ns) {
  const Axis axis = Axis::kBrake;
  if (counters_wdc_[index(axis)].check(cmd.count)) {
    raise(axis, WatchdogCondition::kCounter, t_ns);
  }
  const bool blocked = watchdog_.blocks(axis);
  gates_[index(axis)].command(t_ns, GateCommand{cmd.en, cmd.clear, cmd.ignore}, blocked);
  if (!blocked) {
    brake_cmd_ = cmd;
    have_brake_cmd_ = true;
  }
}

void VirtualPacifica::on_throttle(const dbw::ThrottleCmd& cmd, std::int64_t t_ns) {
  const Axis axis = Axis::kThrottle;
  if (counters_wdc_[index(axis)].check(cmd.count)) {
    raise(axis, WatchdogCondition::kCounter, t_ns);
  }
  const bool blocked = watchdog_.blocks(axis);
  gates_[index(axis)].command(t_ns, GateCommand{cmd.en, cmd.clear, cmd.ignore}, blocked);
  if (!blocked) {
    throttle_cmd_ = cmd;
    have_throttle_cmd_ = true;
  }
}

void VirtualPacifica::on_gear(const dbw::GearCmd& cmd, std::int64_t t_ns) {
  gear_.command(t_ns, cmd, shift_conditions(), watchdog_.faulted() || gear_fltbus_);
}

void VirtualPacifica::on_turn_signal(const dbw::TurnSignalCmd& cmd, std::int64_t t_ns) {
  // Spec 4.3: silently rejected while any override is latched; 3 is "not used".
  if (any_override() || cmd.trncmd == dbw::TurnSignal::kNotUsed) {
    return;
  }
  turn_ = cmd.trncmd;
  turn_last_ns_ = t_ns;
}

// ---------------------------------------------------------------------------------------------
// Stepping

void VirtualPacifica::advance_to(std::int64_t t_ns, FrameSink& out) {
  while (now_ns_ + kStepNs <= t_ns) {
    step(out);
  }
}

void VirtualPacifica::step(FrameSink& out) {
  const std::int64_t t = now_ns_;

  // 1. Driver.
  driver_now_ = driver_.inputs_at(t);
  const ShiftConditions cond = shift_conditions();
  driver_.shifts_between(t - kStepNs, t, [&](dbw::Gear g) { gear_.driver_shift(t, g, cond); });
  if (driver_.ok_pressed_between(t - kStepNs, t)) {
    watchdog_.clear();  // spec 7: the OK button clears a watchdog counter event
  }

  // 2. Frames due, seen by modules with the faults they have now.
  sample_faults(t);
  std::size_t taken = 0;
  while (taken < inbox_n_ && inbox_[taken].t_ns <= t) {
    dispatch(inbox_[taken].frame, t);
    ++taken;
  }
  if (taken > 0) {
    std::copy(inbox_.begin() + static_cast<std::ptrdiff_t>(taken),
              inbox_.begin() + static_cast<std::ptrdiff_t>(inbox_n_), inbox_.begin());
    inbox_n_ -= taken;
  }

  // A silent firmware ULC steers from inside the module, after the frames of the bus.
  if (faults_.firmware_ulc_steering(t)) {
    const Axis axis = Axis::kSteering;
    const bool blocked = watchdog_.blocks(axis);
    gates_[index(axis)].command(t, GateCommand{true, false, false}, blocked);
    if (!blocked) {
      steer_.cmd = dbw::SteeringCmd{};
      steer_.cmd.en = true;
      steer_.cmd.scmd = truth_.steering_wheel_angle_deg;  // holds the wheel where it is
      steer_.have = true;
    }
  }

  // 3. Modules, 4. plant, 5. reports.
  update_modules(t, driver_now_);
  step_plant(driver_now_);
  now_ns_ += kStepNs;
  update_truth(driver_now_);
  emit_reports(now_ns_, out);
}

bool VirtualPacifica::vehicle_active() const {
  return gear_.gear() != dbw::Gear::kPark || !lon_.stopped();
}

void VirtualPacifica::sample_faults(std::int64_t t_ns) {
  const Module modules[3] = {Module::kSteering, Module::kBrake, Module::kThrottle};
  for (std::size_t i = 0; i < 3; ++i) {
    FaultFlags& f = module_faults_[i];
    f.flt1 = faults_.active(modules[i], ModuleFault::kFlt1, t_ns);
    f.flt2 = faults_.active(modules[i], ModuleFault::kFlt2, t_ns);
    f.fltpwr = faults_.active(modules[i], ModuleFault::kFltPwr, t_ns);
    f.fltcal = faults_.active(modules[i], ModuleFault::kFltCal, t_ns);
  }
  gear_fltbus_ = faults_.active(Module::kGear, ModuleFault::kFltBus, t_ns);
  misc_fltbus_ = faults_.active(Module::kMisc, ModuleFault::kFltBus, t_ns);
}

bool VirtualPacifica::any_override() const {
  return std::any_of(gates_.begin(), gates_.end(),
                     [](const CommandGate& g) { return g.override_latched(); });
}

ShiftConditions VirtualPacifica::shift_conditions() const {
  return ShiftConditions{lon_.speed_mps(), lon_.brake_torque_nm()};
}

void VirtualPacifica::update_modules(std::int64_t t, const DriverInputs& d) {
  const auto& m = sim_.modules;
  const std::array<bool, 3> driver_active{
      {std::abs(d.steering_torque_nm) > m.steer_override_torque_nm,
       d.brake_pedal > m.brake_override_pedal, d.throttle_pedal > m.throttle_override_pedal}};
  if (driver_active[index(Axis::kBrake)] || driver_active[index(Axis::kThrottle)]) {
    watchdog_.driver_on_pedals();  // spec 7.2: the fault braking lasts until the driver acts
  }

  const bool armed = std::any_of(counters_wdc_.begin(), counters_wdc_.end(),
                                 [](const CounterCheck& c) { return c.armed(); });
  for (const Axis axis : {Axis::kSteering, Axis::kBrake, Axis::kThrottle}) {
    const std::size_t i = index(axis);
    if (armed && t - last_report_tx_ns_[i] > kReportTimeoutNs) {
      raise(axis, WatchdogCondition::kReport, t);
    }
    const bool blocked = module_faults_[i].any() || watchdog_.blocks(axis);
    const GateEvents ev = gates_[i].update(t, driver_active[i], blocked);
    if (ev.timed_out) {
      counters_wdc_[i].restart();
      if (counters_wdc_[i].armed()) {
        raise(axis, WatchdogCondition::kCommand, t);
      }
    }
    if (ev.unintended) {
      const bool quiet = steer_.have && steer_.cmd.quiet && gates_[index(Axis::kSteering)].fresh();
      if (!quiet) {
        chime_until_ns_ = t + kAlertNs;
      }
      if (!ev.timed_out && counters_wdc_[i].armed() && m.watchdog_fault_on_disengage) {
        raise(axis, WatchdogCondition::kDisabled, t);
      }
    }
  }

  gear_.update(t);
  if (t - turn_last_ns_ > kTurnSignalTimeoutNs) {
    turn_ = dbw::TurnSignal::kNone;
  }
}

double VirtualPacifica::brake_command_torque_nm() const {
  if (!have_brake_cmd_) {
    return 0.0;
  }
  const double max_nm = vehicle_.max_brake_torque_nm;
  const double p = brake_cmd_.pcmd;
  switch (brake_cmd_.cmd_type) {
    case dbw::BrakeCmdType::kPedal:
    case dbw::BrakeCmdType::kPercent:
      return std::clamp(p, 0.0, 1.0) * max_nm;
    case dbw::BrakeCmdType::kTorque:
    case dbw::BrakeCmdType::kTorqueRq:
      return std::clamp(p, 0.0, max_nm);
    case dbw::BrakeCmdType::kDecel:
      return std::clamp(p * sim_.longitudinal.mass_kg * vehicle_.wheel_radius_m, 0.0, max_nm);
    case dbw::BrakeCmdType::kNone:
      return 0.0;
  }
  return 0.0;
}

double VirtualPacifica::throttle_command() const {
  if (!have_throttle_cmd_) {
    return 0.0;
  }
  switch (throttle_cmd_.cmd_type) {
    case dbw::ThrottleCmdType::kPedal:
      return std::clamp((throttle_cmd_.pcmd - kThrottlePedalMin) / (kThrottlePedalMax - kThrottlePedalMin),
                        0.0, 1.0);
    case dbw::ThrottleCmdType::kPercent:
      return std::clamp(throttle_cmd_.pcmd, 0.0, 1.0);
    case dbw::ThrottleCmdType::kNone:
      return 0.0;
  }
  return 0.0;
}

void VirtualPacifica::step_plant(const DriverInputs& d) {
  // Steering.
  SteeringInput s;
  s.driver_torque_nm = d.steering_torque_nm;
  if (gates_[index(Axis::kSteering)].enabled()) {
    const dbw::SteeringCmd& c = steer_.cmd;
    if (c.cmd_type == dbw::SteerCmdType::kAngle) {
      s.mode = SteerMode::kAngle;
      s.target_deg = c.scmd;
      s.rate_limit_degps = c.svel_degps;
    } else {
      s.mode = SteerMode::kTorque;
      s.torque_cmd_nm = std::clamp(c.scmd, -kMaxTorqueCmdNm, kMaxTorqueCmdNm);
    }
  }
  steering_.step(s);

  // Pedals: an enabled module replaces the driver's throttle; brakes add up (the larger wins).
  accelerator_ = gates_[index(Axis::kThrottle)].enabled() ? throttle_command() : d.throttle_pedal;
  const double cmd_nm = gates_[index(Axis::kBrake)].enabled() ? brake_command_torque_nm() : 0.0;
  const double driver_nm = d.brake_pedal * vehicle_.max_brake_torque_nm;
  const double watchdog_nm = watchdog_.braking() ? sim_.modules.watchdog_brake_torque_nm : 0.0;
  brake_demand_nm_ = std::max({cmd_nm, driver_nm, watchdog_nm});

  lon_.step(LongitudinalInput{accelerator_, brake_demand_nm_, gear_.gear()});
  const double u = lon_.speed_mps();
  const double delta = steering_.angle_deg() * kPi / 180.0 / vehicle_.steering_ratio;
  lat_.step(u, delta);

  // Wheels: the velocity of each wheel centre along its own heading, over the rolling radius.
  const double r = lat_.yaw_rate_radps();
  const double vy = lat_.lateral_velocity_mps();
  const double half_track = 0.5 * vehicle_.track_width_m;
  const double a = vehicle_.cg_to_front_axle_m;
  const double front_lat = vy + a * r;
  const double cd = std::cos(delta);
  const double sd = std::sin(delta);
  const double radius = vehicle_.wheel_radius_m;
  wheel_radps_[0] = ((u - r * half_track) * cd + front_lat * sd) / radius;
  wheel_radps_[1] = ((u + r * half_track) * cd + front_lat * sd) / radius;
  wheel_radps_[2] = (u - r * half_track) / radius;
  wheel_radps_[3] = (u + r * half_track) / radius;
  for (std::size_t i = 0; i < 4; ++i) {
    wheel_revs_[i] += wheel_radps_[i] * kStepS / (2.0 * kPi);
  }
}

void VirtualPacifica::update_truth(const DriverInputs& d) {
  Truth& t = truth_;
  t.t_ns = now_ns_;
  t.x_m = lat_.x_m();
  t.y_m = lat_.y_m();
  t.yaw_rad = lat_.yaw_rad();
  t.speed_mps = lon_.speed_mps();
  t.lateral_velocity_mps = lat_.lateral_velocity_mps();
  t.accel_mps2 = lon_.accel_mps2();
  t.yaw_rate_radps = lat_.yaw_rate_radps();
  t.lat_accel_mps2 = lat_.lateral_accel_mps2();
  t.distance_m = lon_.distance_m();
  t.grade = lon_.grade();
  t.stationary = lon_.stopped();
  t.steering_wheel_angle_deg = steering_.angle_deg();
  t.steering_wheel_rate_degps = steering_.rate_degps();
  t.road_wheel_angle_rad = steering_.angle_deg() * kPi / 180.0 / vehicle_.steering_ratio;
  t.driver_torque_nm = d.steering_torque_nm;
  t.wheel_speed_radps = wheel_radps_;
  t.gear = gear_.gear();
  t.shifting = gear_.shifting();
  t.accelerator = accelerator_;
  t.axle_torque_nm = lon_.axle_torque_nm();
  t.axle_torque_demand_nm = lon_.axle_torque_demand_nm();
  t.brake_torque_nm = lon_.brake_torque_nm();
  t.brake_torque_demand_nm = lon_.brake_torque_demand_nm();
  const auto module_truth = [&](Axis axis) {
    const CommandGate& g = gates_[index(axis)];
    const FaultFlags& f = module_faults_[index(axis)];
    ModuleTruth mt;
    mt.enabled = g.enabled();
    mt.override_latched = g.override_latched();
    mt.timed_out = g.timed_out();
    mt.flt1 = f.flt1;
    mt.flt2 = f.flt2;
    mt.fltpwr = f.fltpwr;
    mt.fltcal = f.fltcal;
    return mt;
  };
  t.steering = module_truth(Axis::kSteering);
  t.brake = module_truth(Axis::kBrake);
  t.throttle = module_truth(Axis::kThrottle);
  t.gear_override = gear_.override_latched();
  t.gear_reject = gear_.reject();
  t.watchdog_fault = watchdog_.faulted();
  t.watchdog_source = watchdog_.source();
  t.watchdog_braking = watchdog_.braking();
  t.chime = now_ns_ < chime_until_ns_ || watchdog_.alert(now_ns_);
  t.airbag_lights_flashing = watchdog_.faulted();
  t.turn_signal = turn_;
}

// ---------------------------------------------------------------------------------------------
// Frames out

void VirtualPacifica::emit_reports(std::int64_t t_ns, FrameSink& out) {
  // Delayed frames whose time has come go first, in time order.
  std::size_t released = 0;
  while (released < outbox_n_ && outbox_[released].t_ns <= t_ns) {
    out.push(outbox_[released]);
    ++counters_.frames_sent;
    ++released;
  }
  if (released > 0) {
    std::copy(outbox_.begin() + static_cast<std::ptrdiff_t>(released),
              outbox_.begin() + static_cast<std::ptrdiff_t>(outbox_n_), outbox_.begin());
    outbox_n_ -= released;
  }

  const std::int64_t t_ms = t_ns / kStepNs;
  for (const Report& r : reports_) {
    if (t_ms % r.period_ms == r.phase_ms) {
      transmit(r.id, t_ns, out);
    }
  }
  // A module's firmware ULC, when the fault runs it, reports in 0x078 every 20 ms.
  if (t_ms % 20 == 0 && faults_.firmware_ulc_active(t_ns)) {
    dbw::UlcReport report;
    report.speed_meas_mps = std::clamp(truth_.speed_mps, -81.9, 81.9);
    TimedFrame f;
    f.t_ns = t_ns;
    if (dbw::encode(report, f.frame).ok()) {
      faults_.count_firmware_ulc_report();
      send(f, out);
    } else {
      ++counters_.encode_failures;
    }
  }
}

void VirtualPacifica::transmit(std::uint32_t id, std::int64_t t_ns, FrameSink& out) {
  if (faults_.stalled(id, t_ns)) {
    faults_.count_stall();
    if (id == dbw::id::kLicense) {
      license_page_ = (license_page_ + 1) % kLicensePages.size();
    }
    return;
  }
  TimedFrame f;
  f.t_ns = t_ns;
  if (!build(id, f.frame)) {
    ++counters_.encode_failures;
    return;
  }
  // The other modules see every report the module transmits (the link faults are the
  // caller's side of the bus).
  if (id == dbw::id::kSteeringReport) last_report_tx_ns_[index(Axis::kSteering)] = t_ns;
  if (id == dbw::id::kBrakeReport) last_report_tx_ns_[index(Axis::kBrake)] = t_ns;
  if (id == dbw::id::kThrottleReport) last_report_tx_ns_[index(Axis::kThrottle)] = t_ns;
  send(f, out);
}

void VirtualPacifica::send(const TimedFrame& frame, FrameSink& out) {
  TimedFrame f = frame;
  if (!faults_.pass(f, Link::kFromCar)) {
    return;
  }
  if (f.t_ns <= frame.t_ns) {
    out.push(f);
    ++counters_.frames_sent;
    return;
  }
  if (outbox_n_ == outbox_.size()) {
    ++counters_.tx_overflow;
    return;
  }
  std::size_t i = outbox_n_;
  while (i > 0 && outbox_[i - 1].t_ns > f.t_ns) {
    outbox_[i] = outbox_[i - 1];
    --i;
  }
  outbox_[i] = f;
  ++outbox_n_;
}

bool VirtualPacifica::build(std::uint32_t id, CanFrame& frame) {
  const auto& n = sim_.noise;
  const DriverInputs& d = driver_now_;
  const double t_max = vehicle_.max_brake_torque_nm;
  const auto enc = [&](const auto& msg) { return dbw::encode(msg, frame).ok(); };
  const auto flags = [&](Axis axis, auto& r) {
    const CommandGate& g = gates_[index(axis)];
    const FaultFlags& f = module_faults_[index(axis)];
    r.override = g.override_latched();
    r.fltwdc = watchdog_.faulted();
    r.flt1 = f.flt1;
    r.flt2 = f.flt2;
    r.fltpwr = f.fltpwr;
    r.tmout = g.timed_out();
  };

  switch (id) {
    case dbw::id::kSteeringReport: {
      dbw::SteeringReport r;
      r.angle_deg = steering_.angle_deg() + rng_.normal(n.steering_angle_deg);
      r.tmode = steer_.cmd.cmd_type == dbw::SteerCmdType::kTorque;
      r.cmd = steer_.cmd.scmd;
      r.speed_kph = std::max(0.0, std::abs(lon_.speed_mps()) + rng_.normal(n.vehicle_speed_mps)) * 3.6;
      r.torque_nm = d.steering_torque_nm + rng_.normal(n.steering_torque_nm);
      r.en = gates_[index(Axis::kSteering)].enabled();
      flags(Axis::kSteering, r);
      r.fltcal = module_faults_[index(Axis::kSteering)].fltcal;
      return enc(r);
    }
    case dbw::id::kBrakeReport: {
      dbw::BrakeReport r;
      r.btype = 0;  // pedal fractions of the maximum brake torque
      r.pi = d.brake_pedal;
      r.pc = brake_command_torque_nm() / t_max;
      r.po = brake_demand_nm_ / t_max;
      r.wdcbrk = watchdog_.braking();
      r.wdcsrc = static_cast<std::uint8_t>(watchdog_.source());
      r.enabled = gates_[index(Axis::kBrake)].enabled();
      r.driver = d.brake_pedal > sim_.modules.brake_override_pedal;
      flags(Axis::kBrake, r);
      return enc(r);
    }
    case dbw::id::kThrottleReport: {
      dbw::ThrottleReport r;
      r.pi = throttle_position(d.throttle_pedal);
      r.pc = have_throttle_cmd_ ? throttle_position(throttle_command()) : 0.0;
      r.po = throttle_position(accelerator_);
      r.wdcsrc = static_cast<std::uint8_t>(watchdog_.source());
      r.enabled = gates_[index(Axis::kThrottle)].enabled();
      r.driver = d.throttle_pedal > sim_.modules.throttle_override_pedal;
      flags(Axis::kThrottle, r);
      return enc(r);
    }
    case dbw::id::kGearReport: {
      dbw::GearReport r;
      const bool fltbus = gear_fltbus_;
      r.state = gear_.gear();
      r.override = gear_.override_latched();
      r.cmd = gear_.last_command();
      r.fltbus = fltbus;
      r.reject = gear_.reject();
      r.ready = !watchdog_.faulted() && !fltbus;
      return enc(r);
    }
    case dbw::id::kMiscReport: {
      dbw::MiscReport r;
      r.trnstat = turn_;
      r.ldok = d.ok_pressed;
      r.fltbus = misc_fltbus_;
      return enc(r);
    }
    case dbw::id::kWheelSpeedReport: {
      dbw::WheelSpeedReport r;
      r.fl_radps = wheel_radps_[0] + rng_.normal(n.wheel_speed_radps);
      r.fr_radps = wheel_radps_[1] + rng_.normal(n.wheel_speed_radps);
      r.rl_radps = wheel_radps_[2] + rng_.normal(n.wheel_speed_radps);
      r.rr_radps = wheel_radps_[3] + rng_.normal(n.wheel_speed_radps);
      return enc(r);
    }
    case dbw::id::kWheelPositionReport: {
      dbw::WheelPositionReport r;
      r.fl = wrap_counts(wheel_revs_[0]);
      r.fr = wrap_counts(wheel_revs_[1]);
      r.rl = wrap_counts(wheel_revs_[2]);
      r.rr = wrap_counts(wheel_revs_[3]);
      return enc(r);
    }
    case dbw::id::kBrakeInfoReport: {
      dbw::BrakeInfoReport r;
      r.brktrqr_nm = brake_demand_nm_;
      r.brktrqa_nm = std::max(0.0, lon_.brake_torque_nm() + rng_.normal(n.brake_torque_nm));
      r.bpedpc_pct = 100.0 * d.brake_pedal;
      r.brkprsr_bar = lon_.brake_torque_nm() / sim_.longitudinal.brake_nm_per_bar;
      r.statnry = lon_.stopped();
      return enc(r);
    }
    case dbw::id::kThrottleInfoReport: {
      dbw::ThrottleInfoReport r;
      r.axltrq_nm = lon_.axle_torque_demand_nm() + rng_.normal(n.axle_torque_nm);
      r.apedpc_pct = 100.0 * accelerator_;
      return enc(r);
    }
    case dbw::id::kLicense: {
      const auto& ident = sim_.identity;
      dbw::License r;
      r.mux = kLicensePages[license_page_];
      license_page_ = (license_page_ + 1) % kLicensePages.size();
      r.ready = true;
      const auto chars = [&](const std::string& s, std::size_t from, std::size_t count) {
        for (std::size_t i = 0; i < count; ++i) {
          r.bytes[i] = static_cast<std::uint8_t>(s[from + i]);
        }
      };
      switch (r.mux) {
        case dbw::license_mux::kFeatureBase:
          r.feature_enabled = true;
          break;
        case dbw::license_mux::kMac:
          r.bytes = ident.mac;
          break;
        case dbw::license_mux::kDate0:
          chars(ident.build_date, 0, 6);
          break;
        case dbw::license_mux::kDate1:
          chars(ident.build_date, 6, 4);
          break;
        case dbw::license_mux::kVin0:
          chars(ident.vin, 0, 6);
          break;
        case dbw::license_mux::kVin1:
          chars(ident.vin, 6, 6);
          break;
        case dbw::license_mux::kVin2:
          chars(ident.vin, 12, 5);
          break;
        default:
          break;
      }
      return enc(r);
    }
    case dbw::id::kVersion: {
      dbw::Version r;
      r.module = 0x03;    // steering module
      r.platform = 0x10;  // FCA_RU
      r.major = sim_.identity.firmware_major;
      r.minor = sim_.identity.firmware_minor;
      r.build = sim_.identity.firmware_build;
      return enc(r);
    }
    default:
      return false;
  }
}

}  // namespace ulc::sim

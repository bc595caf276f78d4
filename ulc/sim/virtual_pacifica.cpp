#include "ulc/sim/virtual_pacifica.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ulc/dbw/codec.hpp"

namespace ulc::sim {
namespace {

constexpr double kStepS = 1e-3;
constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxTorqueCmdNm = 5.0;        ///< spec 4.1.1, torque mode
std::size_t index(Axis a) { return static_cast<std::size_t>(a); }

/// What the steering actuator is asked to do: the last accepted command while the module is
/// enabled (torque commands clamped to spec 4.1.1's range), else nothing but the driver.
SteeringInput steering_input(const dbw::SteeringCmd& c, bool enabled, double driver_torque_nm) {
  SteeringInput s;
  s.driver_torque_nm = driver_torque_nm;
  if (enabled) {
    if (c.cmd_type == dbw::SteerCmdType::kAngle) {
      s.mode = SteerMode::kAngle;
      s.target_deg = c.scmd;
      s.rate_limit_degps = c.svel_degps;
    } else {
      s.mode = SteerMode::kTorque;
      s.torque_cmd_nm = std::clamp(c.scmd, -kMaxTorqueCmdNm, kMaxTorqueCmdNm);
    }
  }
  return s;
}

/// Wheel speeds FL, FR, RL, RR (rad/s): the velocity of each wheel centre along its own
/// heading, over the rolling radius, for speed u, yaw rate r, lateral velocity vy and road
/// wheel angle delta (front wheels), given as cd = cos(delta) and sd = sin(delta).
std::array<double, 4> wheel_speeds(const params::VehicleParams& v, double u, double r, double vy,
                                   double cd, double sd) {
  const double half_track = 0.5 * v.track_width_m;
  const double front_lat = vy + v.cg_to_front_axle_m * r;
  const double radius = v.wheel_radius_m;
  return {((u - r * half_track) * cd + front_lat * sd) / radius,
          ((u + r * half_track) * cd + front_lat * sd) / radius, (u - r * half_track) / radius,
          (u + r * half_track) / radius};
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
      gear_(sim.modules, dbw::Gear::kPark) {
  if (sim.identity.vin.size() != 17 || sim.identity.build_date.size() != 10) {
    throw std::invalid_argument("sim identity: the VIN needs 17 and the build date 10 characters");
  }
  update_truth();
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
  update_truth();
}

void VirtualPacifica::set_grade(double grade) {
  truth();  // the truth of the last step, before the change (its grade is the new one)
  lon_.set_grade(grade);
  truth_.grade = grade;
}

void VirtualPacifica::power_cycle() {
  truth();  // the truth of the last step shows the modules before the power cycle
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
  brake_cmd_nm_ = brake_command_torque_nm();
  throttle_cmd_fraction_ = throttle_command();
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
  if (!inbox_.push(f)) {
    ++counters_.rx_overflow;
  }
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

bool VirtualPacifica::accept_command(Axis axis, const GateCommand& gate, std::uint8_t count,
                                     std::int64_t t_ns) {
  if (counters_wdc_[index(axis)].check(count)) {
    raise(axis, WatchdogCondition::kCounter, t_ns);
  }
  const bool blocked = watchdog_.blocks(axis);
  gates_[index(axis)].command(t_ns, gate, blocked);
  return !blocked;
}

void VirtualPacifica::on_steering(const dbw::SteeringCmd& cmd, std::int64_t t_ns) {
  if (accept_command(Axis::kSteering, GateCommand{cmd.en, cmd.clear, cmd.ignore}, cmd.count, t_ns)) {
    steer_.cmd = cmd;
    steer_.have = true;
  }
}

void VirtualPacifica::on_brake(const dbw::BrakeCmd& cmd, std::int64_t t_ns) {
  if (accept_command(Axis::kBrake, GateCommand{cmd.en, cmd.clear, cmd.ignore}, cmd.count, t_ns)) {
    brake_cmd_ = cmd;
    have_brake_cmd_ = true;
    brake_cmd_nm_ = brake_command_torque_nm();
  }
}

void VirtualPacifica::on_throttle(const dbw::ThrottleCmd& cmd, std::int64_t t_ns) {
  if (accept_command(Axis::kThrottle, GateCommand{cmd.en, cmd.clear, cmd.ignore}, cmd.count, t_ns)) {
    throttle_cmd_ = cmd;
    have_throttle_cmd_ = true;
    throttle_cmd_fraction_ = throttle_command();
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
  if (driver_.idle()) {
    driver_now_ = DriverInputs{};
  } else {
    driver_now_ = driver_.inputs_at(t);
    const ShiftConditions cond = shift_conditions();
    driver_.shifts_between(t - kStepNs, t, [&](dbw::Gear g) { gear_.driver_shift(t, g, cond); });
    if (driver_.ok_pressed_between(t - kStepNs, t)) {
      watchdog_.clear();  // spec 7: the OK button clears a watchdog counter event
    }
  }

  // 2. Frames due, seen by modules with the faults they have now.
  if (!faults_.empty() || !module_faults_clear_) {
    sample_faults(t);
  }
  inbox_.release_until(t, [&](const TimedFrame& f) { dispatch(f.frame, t); });

  // A silent firmware ULC steers from inside the module, after the frames of the bus.
  if (!faults_.empty() && faults_.firmware_ulc_steering(t)) {
    const Axis axis = Axis::kSteering;
    const bool blocked = watchdog_.blocks(axis);
    gates_[index(axis)].command(t, GateCommand{true, false, false}, blocked);
    if (!blocked) {
      steer_.cmd = dbw::SteeringCmd{};
      steer_.cmd.en = true;
      steer_.cmd.scmd = steering_.angle_deg();  // holds the wheel where it is
      steer_.have = true;
    }
  }

  // 3. Modules, 4. plant, 5. reports.
  update_modules(t, driver_now_);
  step_plant(driver_now_);
  now_ns_ += kStepNs;
  if (++report_slot_ == kReportCycleSteps) {
    report_slot_ = 0;
  }
  truth_stale_ = true;
  emit_reports(now_ns_, out);
}

bool VirtualPacifica::vehicle_active() const {
  return gear_.gear() != dbw::Gear::kPark || !lon_.stopped();
}

void VirtualPacifica::sample_faults(std::int64_t t_ns) {
  if (faults_.empty()) {  // the common case: no rule, no fault, no queries
    module_faults_ = {};
    gear_fltbus_ = misc_fltbus_ = false;
    module_faults_clear_ = true;
    return;
  }
  module_faults_clear_ = false;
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

template <Axis axis>
inline void VirtualPacifica::update_axis(std::int64_t t, bool driver_active, bool armed) {
  constexpr std::size_t i = static_cast<std::size_t>(axis);
  if (armed && t - last_report_tx_ns_[i] > kReportTimeoutNs) {
    raise(axis, WatchdogCondition::kReport, t);
  }
  const bool blocked = (!module_faults_clear_ && module_faults_[i].any()) || watchdog_.blocks(axis);
  const GateEvents ev = gates_[i].update(t, driver_active, blocked);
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
    if (!ev.timed_out && counters_wdc_[i].armed() && sim_.modules.watchdog_fault_on_disengage) {
      raise(axis, WatchdogCondition::kDisabled, t);
    }
  }
}

void VirtualPacifica::update_modules(std::int64_t t, const DriverInputs& d) {
  const auto& m = sim_.modules;
  const std::array<bool, 3> driver_active{
      {std::abs(d.steering_torque_nm) > m.steer_override_torque_nm,
       d.brake_pedal > m.brake_override_pedal, d.throttle_pedal > m.throttle_override_pedal}};
  if (driver_active[index(Axis::kBrake)] || driver_active[index(Axis::kThrottle)]) {
    watchdog_.driver_on_pedals();  // spec 7.2: the fault braking lasts until the driver acts
  }

  const bool armed = counters_wdc_[0].armed() || counters_wdc_[1].armed() || counters_wdc_[2].armed();
  // In axis order: a fault raised for one axis blocks the axes after it in the same step.
  update_axis<Axis::kSteering>(t, driver_active[0], armed);
  update_axis<Axis::kBrake>(t, driver_active[1], armed);
  update_axis<Axis::kThrottle>(t, driver_active[2], armed);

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
  steering_.step(steering_input(steer_.cmd, gates_[index(Axis::kSteering)].enabled(),
                                d.steering_torque_nm));

  // Pedals: an enabled module replaces the driver's throttle; brakes add up (the larger wins).
  accelerator_ = gates_[index(Axis::kThrottle)].enabled() ? throttle_cmd_fraction_ : d.throttle_pedal;
  const double cmd_nm = gates_[index(Axis::kBrake)].enabled() ? brake_cmd_nm_ : 0.0;
  const double driver_nm = d.brake_pedal * vehicle_.max_brake_torque_nm;
  const double watchdog_nm = watchdog_.braking() ? sim_.modules.watchdog_brake_torque_nm : 0.0;
  brake_demand_nm_ = std::max({cmd_nm, driver_nm, watchdog_nm});

  lon_.step(LongitudinalInput{accelerator_, brake_demand_nm_, gear_.gear()});
  const double u = lon_.speed_mps();
  const double delta = steering_.angle_deg() * kPi / 180.0 / vehicle_.steering_ratio;
  lat_.step(u, delta);

  const AngleTrig& wheel = wheel_delta_.at(delta);
  wheel_radps_ = wheel_speeds(vehicle_, u, lat_.yaw_rate_radps(), lat_.lateral_velocity_mps(),
                              wheel.cos, wheel.sin);
  for (std::size_t i = 0; i < 4; ++i) {
    wheel_revs_[i] += wheel_radps_[i] * kStepS / (2.0 * kPi);
  }
}

void VirtualPacifica::update_truth() const {
  const DriverInputs& d = driver_now_;
  Truth& t = truth_;
  truth_stale_ = false;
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

}  // namespace ulc::sim

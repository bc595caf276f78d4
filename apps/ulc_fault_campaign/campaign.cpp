#include "apps/ulc_fault_campaign/campaign.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ulc/bridge/input_assembler.hpp"
#include "ulc/bridge/output_encoder.hpp"
#include "ulc/core/controller.hpp"
#include "ulc/scenario/load.hpp"
#include "ulc/scenario/player.hpp"
#include "ulc/scenario/sim_program.hpp"
#include "ulc/sim/fault_injector.hpp"
#include "ulc/sim/virtual_pacifica.hpp"

namespace ulc::campaign {
namespace {

using core::AxisReason;
constexpr std::int64_t kCycleNs = 20'000'000;
constexpr std::int64_t kClockJumpNs = 1'000'000'000;

std::int64_t ns(double s) { return static_cast<std::int64_t>(std::llround(s * 1e9)); }

std::string fmt_ms(double s) { return std::to_string(std::llround(s * 1e3)) + " ms"; }

class ToController final : public sim::FrameSink {
 public:
  ToController(bridge::InputAssembler& rx, const std::int64_t& offset_ns) : rx_(rx), offset_ns_(offset_ns) {}
  void push(const TimedFrame& frame) override {
    TimedFrame f = frame;
    f.t_ns += offset_ns_;  // the node's clock stamps what it receives
    rx_.accept(f);
  }

 private:
  bridge::InputAssembler& rx_;
  const std::int64_t& offset_ns_;
};

/// The scenario of one case, in the scenario file format.
std::string scenario_yaml(const FaultCase& c, bool at_speed) {
  const double v = at_speed ? 10.0 : 0.0;
  std::ostringstream y;
  y << "scenario:\n"
    << "  name: " << c.name << (at_speed ? "_at_speed" : "_at_rest") << "\n"
    << "  description: \"" << c.description << "\"\n"
    << "  duration_s: " << kDurationS << "\n"
    << "  initial: {speed_mps: " << v << ", gear: drive}\n"
    << "  commands:\n"
    << "    - {t_s: 0, lin_vel_mps: " << v << ", yaw_rate_radps: 0, steer: true, pedals: true}\n";
  if (c.recovery == Recovery::kClearAndOk) {
    y << "    - {t_s: " << kRecoveryActionS << ", clear: true}\n"
      << "    - {t_s: " << kRecoveryActionS + 0.1 << ", clear: false}\n";
  }
  y << "  configs:\n"
    << "    - {t_s: 0, lin_accel_mps2: 1.0, lin_decel_mps2: 2.0, lat_accel_mps2: 4.0, "
       "ang_accel_radps2: 1.0}\n";
  const bool events = !c.event.empty() || c.recovery == Recovery::kClearAndOk;
  if (events) y << "  events:\n";
  if (!c.event.empty()) {
    y << "    - {t_s: " << kFaultStartS << ", " << c.event;
    if (c.event.find("ok_button") == std::string::npos) y << ", duration_s: " << kFaultLengthS;
    y << "}\n";
  }
  if (c.recovery == Recovery::kClearAndOk) {
    y << "    - {t_s: " << kRecoveryActionS << ", type: ok_button}\n";
  }
  return y.str();
}

struct Cycle {
  std::int64_t t_ns = 0;
  core::AxisStatus steering, pedals;
  bool steer_en = false, brake_en = false, throttle_en = false;
  bool both_pedals_pushing = false;
  dbw::UlcReport report;
  bool config_timed_out = false;
  bool foreign_ulc_present = false;
  std::uint32_t foreign_ulc_id = 0;
  bool lin_accel_defaulted = false;
  core::TimeStep time_step = core::TimeStep::kNominal;
  bool watchdog_fault = false;  ///< the car's latched watchdog fault (truth)
  int watchdog_source = 0;      ///< its WDCSRC
};

bool concerned_en(const Cycle& k, bool steering_axis) {
  return steering_axis ? k.steer_en : (k.brake_en || k.throttle_en);
}

std::string reasons_text(const std::vector<AxisReason>& rs) {
  std::string t;
  for (AxisReason r : rs) t += (t.empty() ? "" : " or ") + std::string(core::to_string(r));
  return t;
}

FaultCase make_case(std::string name, std::string description, std::string event, bool steering,
                    bool pedals, std::vector<AxisReason> steering_reasons,
                    std::vector<AxisReason> pedal_reasons, Flag flag, Recovery recovery) {
  FaultCase c;
  c.name = std::move(name);
  c.description = std::move(description);
  c.event = std::move(event);
  c.steering = steering;
  c.pedals = pedals;
  c.steering_reasons = std::move(steering_reasons);
  c.pedal_reasons = std::move(pedal_reasons);
  c.flag = flag;
  c.recovery = recovery;
  return c;
}

}  // namespace

std::vector<FaultCase> all_cases() {
  using R = AxisReason;
  const std::vector<R> timeout = {R::kCommandTimeout};
  const std::vector<R> override_ = {R::kOverride};
  std::vector<FaultCase> v;
  auto add = [&v](FaultCase c) { v.push_back(std::move(c)); };
  // Message timeouts: the command 0x076 (the stack gone, the id dropped, its frames corrupted).
  add(make_case("command_loss", "the stack stops sending 0x076/0x077", "type: command_loss", true, true,
       timeout, timeout, Flag::kTmout, Recovery::kFaultEnd));
  add(make_case("drop_0x076", "the bus drops every 0x076", "type: drop, id: 0x076", true, true, timeout,
       timeout, Flag::kTmout, Recovery::kFaultEnd));
  add(make_case("corrupt_0x076", "0x076 byte 7 XOR 0xFF (reserved bits: rejected)",
       "type: corrupt, id: 0x076, byte: 7, xor_mask: 0xFF", true, true, timeout, timeout,
       Flag::kTmout, Recovery::kFaultEnd));
  {
    FaultCase c = make_case("config_loss", "the bus drops every 0x077 (config)",
                            "type: drop, id: 0x077", false, false, {}, {}, Flag::kNone,
                            Recovery::kFaultEnd);
    c.ride_through = true;
    add(c);
  }
  // Stale reports (a module stops transmitting, or the bus drops or delays the id).
  add(make_case("drop_0x065", "the bus drops the steering report 0x065", "type: drop, id: 0x065", true,
       false, {R::kStaleSteeringReport}, {}, Flag::kNone, Recovery::kFaultEnd));
  {
    // The ULC sees only the 300 ms gap: the late frames that follow carry no time of their own,
    // so it may take them (and the axis) again once they flow.
    FaultCase c = make_case("delay_0x065", "0x065 delivered 300 ms late (a 300 ms gap)",
                            "type: delay, id: 0x065, delay_ms: 300", true, false,
                            {R::kStaleSteeringReport}, {}, Flag::kNone, Recovery::kFaultEnd);
    c.reports_again_after_s = 0.3;
    add(c);
  }
  add(make_case("stall_0x06A", "wheel speed 0x06A not transmitted", "type: stall_report, id: 0x06A", false,
       true, {}, {R::kStaleWheelSpeed}, Flag::kNone, Recovery::kFaultEnd));
  add(make_case("stall_0x074", "brake info 0x074 not transmitted", "type: stall_report, id: 0x074", false,
       true, {}, {R::kStaleBrakeInfo}, Flag::kNone, Recovery::kFaultEnd));
  add(make_case("stall_0x075", "throttle info 0x075 not transmitted", "type: stall_report, id: 0x075",
       false, true, {}, {R::kStaleThrottleInfo}, Flag::kNone, Recovery::kFaultEnd));
  // The other modules watch 0x061 / 0x063 too (spec 7.1): a stalled pedal report is a watchdog
  // fault (a pedal source: steering keeps responding), cleared by the OK button.
  add(make_case("stall_0x061", "brake report 0x061 not transmitted", "type: stall_report, id: 0x061", false,
       true, {}, {R::kStaleBrakeReport}, Flag::kNone, Recovery::kClearAndOk));
  add(make_case("stall_0x063", "throttle report 0x063 not transmitted", "type: stall_report, id: 0x063",
       false, true, {}, {R::kStaleThrottleReport}, Flag::kNone, Recovery::kClearAndOk));
  // Module faults: FLT1 (steering, brake, throttle). The module disables itself without EN=0:
  // an unintended disengage, which the armed watchdog latches until the OK button.
  // Raised by the steering module, the watchdog stops the pedals too (spec 7.2).
  add(make_case("fault_steering", "steering module FLT1", "type: module_fault, module: steering", true,
       true, {R::kSteeringFault}, {R::kBrakeFault, R::kThrottleFault}, Flag::kNone,
       Recovery::kClearAndOk));
  add(make_case("fault_brake", "brake module FLT1", "type: module_fault, module: brake", false, true, {},
       {R::kBrakeFault}, Flag::kNone, Recovery::kClearAndOk));
  // The brake report shows the watchdog fault the throttle raised (FLTWDC) in the same cycle;
  // the ULC names the first pedal fault of its list, the brake's.
  add(make_case("fault_throttle", "throttle module FLT1", "type: module_fault, module: throttle", false,
       true, {}, {R::kThrottleFault, R::kBrakeFault}, Flag::kNone, Recovery::kClearAndOk));
  // Our own commands lost on the way to a module: its 100 ms TMOUT is an unintended disengage,
  // which the armed watchdog latches; raised by the steering module it stops every module
  // (spec 7.2: only a brake or throttle source leaves the steering responding).
  {
    FaultCase c = make_case("drop_0x064", "the bus drops the ULC's 0x064 (module TMOUT)",
                "type: drop, id: 0x064", true, true,
                {R::kSteeringModuleTimeout, R::kSteeringFault},
                {R::kBrakeFault, R::kThrottleFault}, Flag::kNone, Recovery::kClearAndOk);
    c.observable_after_s = 0.1;
    add(c);
  }
  {
    FaultCase c = make_case("drop_0x060", "the bus drops the ULC's 0x060 (module TMOUT)",
                "type: drop, id: 0x060", false, true, {},
                {R::kBrakeModuleTimeout, R::kBrakeFault, R::kThrottleFault}, Flag::kNone,
                Recovery::kClearAndOk);
    c.observable_after_s = 0.1;
    add(c);
  }
  // The watchdog counter: COUNT of the ULC's 0x064 jumps by 128 on the way to the module.
  add(make_case("watchdog_counter", "0x064 COUNT XOR 0x80 (watchdog counter fault)",
       "type: corrupt, id: 0x064, byte: 7, xor_mask: 0x80", true, true, {R::kSteeringFault},
       {R::kBrakeFault, R::kThrottleFault}, Flag::kNone, Recovery::kClearAndOk));
  // Driver overrides: OVERRIDE latches (both axes) until CLEAR.
  add(make_case("override_steer", "driver holds 5 N-m on the wheel", "type: driver_steer, torque_nm: 5.0",
       true, true, override_, override_, Flag::kOverride, Recovery::kClearAndOk));
  add(make_case("override_brake", "driver presses the brake to 50 %", "type: driver_brake, pedal: 0.5",
       true, true, override_, override_, Flag::kOverride, Recovery::kClearAndOk));
  add(make_case("override_throttle", "driver presses the accelerator to 50 %",
       "type: driver_throttle, pedal: 0.5", true, true, override_, override_, Flag::kOverride,
       Recovery::kClearAndOk));
  // Foreign senders (preemption): the ULC yields the axis while they command it.
  add(make_case("foreign_steering", "another sender commands 0x064 (EN, 10 deg)",
       "type: foreign_steering, angle_deg: 10.0", true, false, {R::kPreempted}, {}, Flag::kPreSt,
       Recovery::kFaultEnd));
  add(make_case("foreign_brake", "another sender commands 0x060 (EN, 1000 N-m)",
       "type: foreign_brake, torque_nm: 1000.0", false, true, {}, {R::kPreempted}, Flag::kPrePd,
       Recovery::kFaultEnd));
  add(make_case("foreign_throttle", "another sender commands 0x062 (EN, 10 %)",
       "type: foreign_throttle, pedal: 0.1", false, true, {}, {R::kPreempted}, Flag::kPrePd,
       Recovery::kFaultEnd));
  // A second ULC on the bus: a module's firmware ULC answers 0x076 too and sends its own 0x078.
  // Every axis is refused (and stays refused while it is there and timeouts.foreign_ulc_s after
  // its last 0x078), whatever the stack asks.
  add(make_case("firmware_ulc", "a module's firmware ULC sends 0x078 every 20 ms (a second ULC)",
       "type: firmware_ulc", true, true, {R::kForeignUlc}, {R::kForeignUlc}, Flag::kForeignUlc,
       Recovery::kForeignUlcGone));
  // The whole bus.
  add(make_case("cut_bus", "nothing crosses the bus", "type: cut_bus", true, true,
       {R::kCommandTimeout, R::kStaleSteeringReport},
       {R::kCommandTimeout, R::kStaleWheelSpeed, R::kStaleThrottleInfo, R::kStaleBrakeInfo,
        R::kStaleBrakeReport, R::kStaleThrottleReport},
       Flag::kNone, Recovery::kClearAndOk));
  // The node's clock jumps: what it received before the jump is 1 s old (or from the future),
  // but the 20 ms and 10 ms messages arrive again in the same cycle, stamped by the new clock.
  // The ULC must ride through: the step's dt is a gap (re-anchored) or backwards (nothing
  // integrates), and nothing is released.
  for (const ClockJump jump : {ClockJump::kForward, ClockJump::kBackward}) {
    const bool fwd = jump == ClockJump::kForward;
    FaultCase c = make_case(fwd ? "clock_forward" : "clock_backward",
                            fwd ? "the node's clock jumps 1 s ahead" : "the node's clock jumps 1 s back",
                            "", false, false, {}, {}, Flag::kNone, Recovery::kFaultEnd);
    c.jump = jump;
    c.ride_through = true;
    add(c);
  }
  return v;
}

CaseResult run_case(const FaultCase& c, bool at_speed, const Setup& setup) {
  const std::string file = c.name + (at_speed ? "_at_speed" : "_at_rest") + ".yaml";
  const scenario::Scenario sc = scenario::load_scenario(YAML::Load(scenario_yaml(c, at_speed)), file);

  sim::VirtualPacifica car(setup.vehicle, setup.sim, setup.seed);
  car.reset(scenario::initial_state(sc));
  sim::FaultInjector stack_faults;
  scenario::program_simulator(sc, car, &stack_faults);
  scenario::Player player(sc);
  bridge::InputAssembler rx;
  bridge::OutputEncoder tx;
  core::Controller ulc(setup.vehicle, setup.controller);
  std::int64_t offset_ns = 0;  // the node's clock minus simulated time
  ToController to_controller(rx, offset_ns);
  scenario::StackLink stack(stack_faults);

  const std::int64_t fault_ns = ns(kFaultStartS);
  std::vector<Cycle> cycles;
  for (std::int64_t t = 0; t < sc.duration_ns; t += kCycleNs) {
    if (c.jump != ClockJump::kNone && t == fault_ns) {
      offset_ns = c.jump == ClockJump::kForward ? kClockJumpNs : -kClockJumpNs;
    }
    scenario::EventEdge edge;
    while (player.next_event(t, edge)) {
      car.advance_to(edge.t_ns, to_controller);
      scenario::apply_edge(edge, car);
    }
    scenario::PlayedFrame played;
    while (player.next_frame(t, played)) {
      TimedFrame f = played.timed();
      if (played.kind == scenario::PlayedFrame::Kind::kUlcCmd ||
          played.kind == scenario::PlayedFrame::Kind::kUlcCfg) {
        stack.send(f);
      } else {
        car.receive(f);
        f.t_ns += offset_ns;
        rx.accept(f);
      }
    }
    car.advance_to(t, to_controller);
    stack.deliver_until(t, [&rx, &offset_ns](const TimedFrame& f) {
      TimedFrame g = f;
      g.t_ns += offset_ns;
      rx.accept(g);
    });
    const std::int64_t now = t + offset_ns;
    const core::Outputs out = ulc.step(rx.inputs(now), now);
    for (const CanFrame& frame : tx.encode(out)) {
      car.receive(TimedFrame{t, frame});
      player.observe(frame);
    }
    Cycle k;
    k.t_ns = t;
    k.steering = out.diag.supervisor.steering;
    k.pedals = out.diag.supervisor.pedals;
    k.steer_en = out.send_steering && out.steering.en;
    k.brake_en = out.send_brake && out.brake.en;
    k.throttle_en = out.send_throttle && out.throttle.en;
    k.both_pedals_pushing =
        k.brake_en && k.throttle_en && out.brake.pcmd > 0.0 && out.throttle.pcmd > 0.0;
    k.report = out.report;
    k.config_timed_out = !out.diag.supervisor.config_fresh;
    k.foreign_ulc_present = out.diag.supervisor.foreign_ulc_present;
    k.foreign_ulc_id = out.diag.supervisor.foreign_ulc_id;
    k.lin_accel_defaulted = out.diag.limits[core::Limit::kLinAccelDefaulted];
    k.time_step = out.diag.time.step;
    k.watchdog_fault = car.truth().watchdog_fault;
    k.watchdog_source = static_cast<int>(car.truth().watchdog_source);
    cycles.push_back(k);
  }

  CaseResult r;
  r.name = c.name;
  r.description = c.description;
  r.at_speed = at_speed;
  auto fail = [](Verdict& v, const std::string& why) {
    if (v.ok) v.text.clear();
    v.ok = false;
    v.text += (v.text.empty() ? "" : "; ") + why;
  };
  const std::size_t i_fault = static_cast<std::size_t>(fault_ns / kCycleNs);
  const Cycle& before = cycles[i_fault - 1];
  r.engaged.text = "ok";
  if (!before.steering.active || !before.pedals.active || !before.steer_en ||
      !(before.brake_en || before.throttle_en)) {
    fail(r.engaged, "not engaged before the fault");
  }
  r.forbidden.text = "ok";
  for (const Cycle& k : cycles) {
    if (k.both_pedals_pushing) {
      fail(r.forbidden, "brake and throttle both pushing at " + fmt_ms(static_cast<double>(k.t_ns) * 1e-9));
      break;
    }
  }

  const std::int64_t fault_end_ns = c.jump != ClockJump::kNone ? fault_ns : fault_ns + ns(kFaultLengthS);
  const std::int64_t action_ns = c.recovery == Recovery::kClearAndOk ? ns(kRecoveryActionS)
                                 : c.recovery == Recovery::kForeignUlcGone
                                     ? fault_end_ns + ns(setup.controller.timeouts.foreign_ulc_s)
                                 : c.reports_again_after_s > 0.0
                                     ? fault_ns + ns(c.reports_again_after_s)
                                     : fault_end_ns;

  if (c.ride_through) {
    r.release.text = "kept";
    r.reason.text = "-";
    const bool clock = c.jump != ClockJump::kNone;
    r.flags.text = clock ? "time anomaly reported" : "config timeout, defaults";
    r.recovery.text = "-";
    bool saw_timeout = false;
    bool saw_default = false;
    bool saw_anomaly = false;
    for (std::size_t i = i_fault; i < cycles.size(); ++i) {
      const Cycle& k = cycles[i];
      if (k.t_ns >= fault_end_ns + ns(0.5)) break;
      if (!k.steering.active || !k.pedals.active || !k.steer_en) {
        fail(r.release, std::string("released at ") + fmt_ms(static_cast<double>(k.t_ns - fault_ns) * 1e-9) +
                            " (" + core::to_string(k.steering.active ? k.pedals.reason : k.steering.reason) + ")");
        break;
      }
      saw_timeout = saw_timeout || k.config_timed_out;
      saw_default = saw_default || k.lin_accel_defaulted;
      saw_anomaly = saw_anomaly || k.time_step == core::TimeStep::kGap ||
                    k.time_step == core::TimeStep::kBackwards;
    }
    if (clock && !saw_anomaly) fail(r.flags, "no time anomaly reported");
    if (!clock && (!saw_timeout || !saw_default)) fail(r.flags, "no config timeout with defaults reported");
    return r;
  }

  const std::int64_t observable_ns = fault_ns + ns(c.observable_after_s);
  r.release.text = "ok";
  r.reason.text = "ok";
  r.flags.text = "ok";
  r.recovery.text = "ok";
  double worst_release = 0.0;
  double worst_recovery = 0.0;
  std::string reasons_seen;
  for (const bool steering_axis : {true, false}) {
    const bool concerned = steering_axis ? c.steering : c.pedals;
    const char* axis = steering_axis ? "steering" : "pedals";
    // First cycle at or after the fault with no EN=1 on the axis.
    std::size_t i_rel = cycles.size();
    for (std::size_t i = i_fault; i < cycles.size() && cycles[i].t_ns < fault_end_ns + ns(0.5); ++i) {
      if (!concerned_en(cycles[i], steering_axis)) {
        i_rel = i;
        break;
      }
    }
    if (!concerned) {
      if (i_rel < cycles.size() && cycles[i_rel].t_ns < fault_end_ns) {
        const core::AxisStatus& st = steering_axis ? cycles[i_rel].steering : cycles[i_rel].pedals;
        fail(r.release, std::string(axis) + " released too (" + core::to_string(st.reason) + ")");
      }
      continue;
    }
    if (i_rel == cycles.size()) {
      fail(r.release, std::string(axis) + " never released");
      continue;
    }
    const Cycle& rel = cycles[i_rel];
    const double latency = static_cast<double>(rel.t_ns - observable_ns) * 1e-9;
    worst_release = std::max(worst_release, latency);
    if (latency > kReleaseBoundS + 1e-9) {
      fail(r.release, std::string(axis) + " released after " + fmt_ms(latency));
    }
    const core::AxisStatus& st = steering_axis ? rel.steering : rel.pedals;
    const std::vector<AxisReason>& want = steering_axis ? c.steering_reasons : c.pedal_reasons;
    reasons_seen += (reasons_seen.empty() ? "" : ", ") + std::string(core::to_string(st.reason));
    if (std::find(want.begin(), want.end(), st.reason) == want.end()) {
      fail(r.reason, std::string(axis) + ": '" + core::to_string(st.reason) + "', want " + reasons_text(want));
    }
    // Flags: the report's own bit for the fault, and the axis' enabled bit cleared.
    bool flag_seen = c.flag == Flag::kNone;
    bool axis_bit_cleared = false;
    for (std::size_t i = i_rel; i < cycles.size() && cycles[i].t_ns < action_ns; ++i) {
      const dbw::UlcReport& rep = cycles[i].report;
      switch (c.flag) {
        case Flag::kNone: break;
        case Flag::kTmout: flag_seen = flag_seen || rep.tmout; break;
        case Flag::kOverride: flag_seen = flag_seen || rep.override; break;
        case Flag::kPreSt: flag_seen = flag_seen || rep.pre_st; break;
        case Flag::kPrePd: flag_seen = flag_seen || rep.pre_pd; break;
        case Flag::kForeignUlc:
          flag_seen = flag_seen || (cycles[i].foreign_ulc_present && cycles[i].foreign_ulc_id == dbw::id::kUlcReport);
          break;
      }
      axis_bit_cleared = axis_bit_cleared || !(steering_axis ? rep.steer : rep.pedals);
    }
    if (!flag_seen) {
      fail(r.flags, std::string(axis) + (c.flag == Flag::kForeignUlc ? ": the foreign 0x078 never reported"
                                                                     : ": the report's flag never set"));
    }
    if (!axis_bit_cleared) fail(r.flags, std::string(axis) + ": STEER/PEDALS still 1 in 0x078");
    // Forbidden: EN=1 again before the recovery action.
    std::size_t i = i_rel;
    for (; i < cycles.size() && cycles[i].t_ns < action_ns; ++i) {
      if (concerned_en(cycles[i], steering_axis)) {
        fail(r.forbidden, std::string(axis) + " EN=1 at +" +
                              fmt_ms(static_cast<double>(cycles[i].t_ns - fault_ns) * 1e-9) +
                              " before the recovery");
        break;
      }
    }
    // Recovery: active with EN=1 within the bound after the action.
    std::size_t i_back = cycles.size();
    for (std::size_t j = i; j < cycles.size(); ++j) {
      const core::AxisStatus& s = steering_axis ? cycles[j].steering : cycles[j].pedals;
      if (cycles[j].t_ns >= action_ns && s.active && concerned_en(cycles[j], steering_axis)) {
        i_back = j;
        break;
      }
    }
    if (i_back == cycles.size()) {
      const core::AxisStatus& s = steering_axis ? cycles.back().steering : cycles.back().pedals;
      std::string why = std::string(axis) + " never active again (" + core::to_string(s.reason) + ")";
      for (std::size_t j = i_fault; j < cycles.size(); ++j) {
        if (!cycles[j].watchdog_fault) continue;
        why += ", the car's watchdog fault latched at +" +
               fmt_ms(static_cast<double>(cycles[j].t_ns - fault_ns) * 1e-9) + " (WDCSRC " +
               std::to_string(cycles[j].watchdog_source) + ")";
        break;
      }
      fail(r.recovery, why);
      continue;
    }
    const double back = static_cast<double>(cycles[i_back].t_ns - action_ns) * 1e-9;
    worst_recovery = std::max(worst_recovery, back);
    if (back > kRecoveryBoundS + 1e-9) fail(r.recovery, std::string(axis) + " back after " + fmt_ms(back));
  }
  r.release_s = worst_release;
  r.recovery_s = worst_recovery;
  if (r.release.ok) r.release.text = fmt_ms(worst_release);
  if (r.reason.ok) r.reason.text = reasons_seen;
  if (r.recovery.ok) r.recovery.text = fmt_ms(worst_recovery);
  return r;
}

std::string markdown_table(const std::vector<CaseResult>& results) {
  std::ostringstream o;
  o << "| fault | what is injected | condition | engaged | release | reason | flags | forbidden "
       "| recovery | verdict |\n"
    << "|---|---|---|---|---|---|---|---|---|---|\n";
  std::size_t passed = 0;
  for (const CaseResult& r : results) {
    if (r.pass()) ++passed;
    o << "| " << r.name << " | " << r.description << " | " << (r.at_speed ? "10 m/s" : "at rest")
      << " | " << r.engaged.text << " | " << r.release.text << " | " << r.reason.text << " | "
      << r.flags.text << " | " << r.forbidden.text << " | " << r.recovery.text << " | "
      << (r.pass() ? "pass" : "**FAIL**") << " |\n";
  }
  o << "\n" << passed << " passed, " << results.size() - passed << " failed\n";
  return o.str();
}

}  // namespace ulc::campaign

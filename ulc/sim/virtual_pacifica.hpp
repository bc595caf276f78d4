#pragma once
// The virtual Pacifica: vehicle dynamics and Dataspeed DBW module behaviour behind the same
// CAN frames as the real car.
//
//   VirtualPacifica car(vehicle_params, sim_params, /*seed=*/42);
//   car.receive({t_ns, steering_cmd_frame});   // frames sent to the car, stamped with their time
//   car.advance_to(t_ns + 20'000'000, sink);   // runs 1 ms steps, pushes every report due
//   car.truth().speed_mps;                     // what really happened, for scoring
//
// One step of kStepNs = 1 ms at simulated time t, in this order:
//   1. driver: sample the scripted inputs at t, apply shifts and OK presses since the last step
//   2. frames: every received frame stamped <= t is decoded and handed to its module
//      (malformed frames are rejected and counted, never half-used)
//   3. modules: timeouts, overrides, module faults, watchdog (ulc/sim/modules.hpp)
//   4. plant: steering actuator, longitudinal and lateral models, wheels, over [t, t + 1 ms)
//   5. reports: every report due at t + 1 ms is built from the state at t + 1 ms, noised,
//      encoded (the codec quantises to each field's resolution) and pushed to the sink
// advance_to(T) runs steps while t + 1 ms <= T, so after it the state is at floor(T) ms and
// every report stamped <= T has been pushed. A frame received with time T takes effect in the
// step that starts at T (or the next step, if T is already past).
//
// Report periods (ms) and phase within the period: 0x065 20/1, 0x06A 10/2, 0x061 20/3,
// 0x075 10/4, 0x063 20/5, 0x067 20/7, 0x070 20/9, 0x074 20/11, 0x069 50/13, 0x07E 250/17,
// 0x07F 1000/19. The pedal and gear reports' 20 ms is the Dataspeed DBW1 convention
// (ulc/dbw/descriptors.hpp); the phases only spread the load on the bus.
//
// Deterministic for a given seed: no clock reads, one seeded generator, a fixed order of
// draws. Real-time safe: advance_to() allocates nothing (fixed-capacity queues); the driver
// script and fault rules are set up beforehand.

#include <array>
#include <cstddef>
#include <cstdint>

#include "ulc/common/can_frame.hpp"
#include "ulc/dbw/messages.hpp"
#include "ulc/params/sim.hpp"
#include "ulc/params/vehicle.hpp"
#include "ulc/sim/driver.hpp"
#include "ulc/sim/fault_injector.hpp"
#include "ulc/sim/lateral.hpp"
#include "ulc/sim/longitudinal.hpp"
#include "ulc/sim/modules.hpp"
#include "ulc/sim/rng.hpp"
#include "ulc/sim/steering_actuator.hpp"
#include "ulc/sim/timed_queue.hpp"

namespace ulc::sim {

/// Where the car's reports go. push() is called from advance_to(); a real-time caller's sink
/// must not allocate.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void push(const TimedFrame& frame) = 0;
};

struct ModuleTruth {
  bool enabled = false;
  bool override_latched = false;
  bool timed_out = false;
  bool flt1 = false;
  bool flt2 = false;
  bool fltpwr = false;
  bool fltcal = false;  ///< steering only
};

/// The simulator's ground truth after the last step, in SI units (angles of the steering wheel
/// in deg, as on the bus). Position, yaw and speed are exact, not noised or quantised.
struct Truth {
  std::int64_t t_ns = 0;
  // Motion. Yaw is unwrapped (keeps counting past +-pi), left positive.
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  double speed_mps = 0.0;             ///< signed, along the heading; negative in reverse
  double lateral_velocity_mps = 0.0;  ///< at the centre of mass, left positive
  double accel_mps2 = 0.0;            ///< d speed / dt
  double yaw_rate_radps = 0.0;
  double lat_accel_mps2 = 0.0;
  double distance_m = 0.0;            ///< path length travelled
  double grade = 0.0;                 ///< rise over run under the car
  bool stationary = true;
  // Steering.
  double steering_wheel_angle_deg = 0.0;
  double steering_wheel_rate_degps = 0.0;
  double road_wheel_angle_rad = 0.0;
  double driver_torque_nm = 0.0;
  std::array<double, 4> wheel_speed_radps{};  ///< FL, FR, RL, RR, signed
  // Powertrain and brakes.
  dbw::Gear gear = dbw::Gear::kPark;
  bool shifting = false;
  double accelerator = 0.0;             ///< accelerator fraction the engine sees, 0..1
  double axle_torque_nm = 0.0;          ///< actual drive torque (magnitude)
  double axle_torque_demand_nm = 0.0;
  double brake_torque_nm = 0.0;         ///< actual
  double brake_torque_demand_nm = 0.0;
  // Modules.
  ModuleTruth steering;
  ModuleTruth brake;
  ModuleTruth throttle;
  bool gear_override = false;
  dbw::GearReject gear_reject = dbw::GearReject::kNone;
  bool watchdog_fault = false;
  WatchdogSource watchdog_source = WatchdogSource::kNone;
  bool watchdog_braking = false;
  bool chime = false;                   ///< park-aid chime: unintended disengage or fault alert
  bool airbag_lights_flashing = false;  ///< spec 7.2: shows a latched watchdog fault
  dbw::TurnSignal turn_signal = dbw::TurnSignal::kNone;
};

struct SimCounters {
  std::uint64_t frames_received = 0;  ///< offered to receive()
  std::uint64_t frames_applied = 0;   ///< decoded and handed to a module
  std::uint64_t frames_rejected = 0;  ///< malformed: the codec refused them
  std::uint64_t frames_ignored = 0;   ///< ids the car does not consume (e.g. 0x076..0x078)
  std::uint64_t rx_overflow = 0;      ///< lost because the receive queue was full
  std::uint64_t tx_overflow = 0;      ///< lost because the delayed-transmit queue was full
  std::uint64_t frames_sent = 0;      ///< pushed to the sink
  std::uint64_t encode_failures = 0;  ///< reports the codec refused (a bug if ever non-zero)
};

/// Where and how the car stands at the start of a scenario.
struct InitialState {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  double speed_mps = 0.0;  ///< non-zero needs a gear other than Park
  double steering_wheel_angle_deg = 0.0;
  dbw::Gear gear = dbw::Gear::kPark;
};

class VirtualPacifica {
 public:
  static constexpr std::int64_t kStepNs = 1'000'000;
  static constexpr std::size_t kQueueCapacity = 512;
  /// The report schedule repeats every kReportCycleSteps steps (one second).
  static constexpr std::size_t kReportCycleSteps = 1000;

  /// Throws std::invalid_argument for parameters the models cannot run with.
  VirtualPacifica(const params::VehicleParams& vehicle, const params::SimParams& sim,
                  std::uint64_t seed);

  /// A frame sent to the car at frame.t_ns. Link faults apply here (kToCar).
  void receive(const TimedFrame& frame);
  /// Runs the 1 ms steps up to t_ns and pushes every report due to `out`.
  void advance_to(std::int64_t t_ns, FrameSink& out);

  /// Places the car (pose, speed, wheel angle, gear) with idle actuators; module state is
  /// kept. Throws std::invalid_argument for a moving car in Park.
  void reset(const InitialState& state);
  void set_grade(double grade);
  /// Power cycle of every DBW module: back to the power-up state, watchdog fault cleared.
  void power_cycle();

  std::int64_t now_ns() const { return now_ns_; }
  /// The state after the last step. Built when asked, not in every 1 ms step: the first call
  /// after a step fills it (so truth() is const but not safe to call from two threads at once).
  const Truth& truth() const {
    if (truth_stale_) {
      update_truth();
    }
    return truth_;
  }
  const SimCounters& counters() const { return counters_; }
  Driver& driver() { return driver_; }
  FaultInjector& faults() { return faults_; }
  const params::SimParams& sim_params() const { return sim_; }

 private:
  struct SteeringState {
    dbw::SteeringCmd cmd;  ///< last accepted command
    bool have = false;
  };
  /// The module faults as the modules saw them at the start of the last step.
  struct FaultFlags {
    bool flt1 = false;
    bool flt2 = false;
    bool fltpwr = false;
    bool fltcal = false;
    bool any() const { return flt1 || flt2 || fltpwr || fltcal; }
  };
  static constexpr double kThrottlePedalMin = 0.15;  ///< pedal-position units of 0x062/0x063
  static constexpr double kThrottlePedalMax = 0.80;
  /// Accelerator fraction (share of travel) -> pedal-position units 0.15..0.80.
  static double throttle_position(double fraction) {
    return kThrottlePedalMin + (kThrottlePedalMax - kThrottlePedalMin) * fraction;
  }

  void step(FrameSink& out);
  void dispatch(const CanFrame& frame, std::int64_t t_ns);
  /// A module command's watchdog counter and enable gate; true when the module takes the
  /// command (a watchdog fault does not block the axis).
  bool accept_command(Axis axis, const GateCommand& gate, std::uint8_t count, std::int64_t t_ns);
  void on_steering(const dbw::SteeringCmd& cmd, std::int64_t t_ns);
  void on_brake(const dbw::BrakeCmd& cmd, std::int64_t t_ns);
  void on_throttle(const dbw::ThrottleCmd& cmd, std::int64_t t_ns);
  void on_gear(const dbw::GearCmd& cmd, std::int64_t t_ns);
  void on_turn_signal(const dbw::TurnSignalCmd& cmd, std::int64_t t_ns);
  void update_modules(std::int64_t t_ns, const DriverInputs& d);
  /// One commanded module's report timeout, gate and its events, within update_modules().
  template <Axis axis>
  void update_axis(std::int64_t t_ns, bool driver_active, bool armed);
  void step_plant(const DriverInputs& d);
  /// Fills truth_ from the state after the last step (and driver_now_, its driver inputs).
  void update_truth() const;
  // Stage 5 (virtual_pacifica_reports.cpp).
  void emit_reports(std::int64_t t_ns, FrameSink& out);
  void transmit(std::uint32_t id, std::int64_t t_ns, FrameSink& out);
  void send(const TimedFrame& f, FrameSink& out);
  bool build(std::uint32_t id, CanFrame& frame);
  bool raise(Axis axis, WatchdogCondition condition, std::int64_t t_ns);
  bool vehicle_active() const;
  void sample_faults(std::int64_t t_ns);
  bool any_override() const;
  ShiftConditions shift_conditions() const;
  double brake_command_torque_nm() const;
  double throttle_command() const;

  params::VehicleParams vehicle_;
  params::SimParams sim_;
  Rng rng_;
  Driver driver_;
  FaultInjector faults_;

  SteeringActuator steering_;
  LongitudinalModel lon_;
  LateralModel lat_;

  std::array<CommandGate, 3> gates_{};
  std::array<CounterCheck, 3> counters_wdc_{};
  std::array<std::int64_t, 3> last_report_tx_ns_{};  ///< 0x065, 0x061, 0x063 by Axis
  std::array<FaultFlags, 3> module_faults_{};         ///< by Axis
  bool module_faults_clear_ = true;  ///< module_faults_ and the fltbus flags all false
  bool gear_fltbus_ = false;
  bool misc_fltbus_ = false;
  Watchdog watchdog_;
  GearModule gear_;
  SteeringState steer_;
  dbw::BrakeCmd brake_cmd_;
  bool have_brake_cmd_ = false;
  dbw::ThrottleCmd throttle_cmd_;
  bool have_throttle_cmd_ = false;
  // What the last accepted commands ask for, computed when they arrive (not in every step).
  double brake_cmd_nm_ = 0.0;          ///< brake_command_torque_nm()
  double throttle_cmd_fraction_ = 0.0;  ///< throttle_command()
  dbw::TurnSignal turn_ = dbw::TurnSignal::kNone;
  std::int64_t turn_last_ns_ = 0;
  std::int64_t chime_until_ns_ = 0;
  DriverInputs driver_now_;
  double accelerator_ = 0.0;
  double brake_demand_nm_ = 0.0;

  std::array<double, 4> wheel_radps_{};  ///< FL, FR, RL, RR
  SinCosTracker wheel_delta_;            ///< cos and sin of the road-wheel angle
  std::array<double, 4> wheel_revs_{};   ///< revolutions since power-up

  std::size_t license_page_ = 0;

  TimedQueue<kQueueCapacity> inbox_;   ///< received frames not yet due
  TimedQueue<kQueueCapacity> outbox_;  ///< delayed reports

  std::int64_t now_ns_ = 0;
  std::size_t report_slot_ = 0;  ///< (now_ns_ / kStepNs) mod kReportCycleSteps
  mutable Truth truth_;
  mutable bool truth_stale_ = false;  ///< a step ran since truth_ was filled
  SimCounters counters_;
};

}  // namespace ulc::sim

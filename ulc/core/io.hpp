#pragma once
// The controller's contract: what goes into one 20 ms step (Inputs, types.hpp) and what comes
// out (Outputs, below).
//
// Plain data only. The node (apps/ulc_node), the scenario runner and any autonomy stack that
// links ulc::core fill Inputs from decoded CAN frames and their receive times, call step(), and
// encode Outputs. Nothing here knows about bytes, sockets or clocks.
//
// Diagnostics holds each stage's result struct as the stage returned it, in the order of
// Controller::step() (docs/controller.md, "One step"): no field is copied or renamed on the way.

#include "ulc/core/command_intake.hpp"
#include "ulc/core/gear_manager.hpp"
#include "ulc/core/grade_estimator.hpp"
#include "ulc/core/load_estimator.hpp"
#include "ulc/core/output_guard.hpp"
#include "ulc/core/speed_controller.hpp"
#include "ulc/core/speed_estimator.hpp"
#include "ulc/core/speed_reference.hpp"
#include "ulc/core/steering_controller.hpp"
#include "ulc/core/supervisor.hpp"
#include "ulc/core/types.hpp"

namespace ulc::core {

/// The measurement stage's result: what the step knows about the car.
struct Measurements {
  SpeedMeasurement speed;             ///< SPEED_MEAS, ACCEL_MEAS, yaw rate (speed_estimator.hpp)
  dbw::Gear gear = dbw::Gear::kNone;  ///< reported gear (kNone when 0x067 is stale)
  double brake_actual_nm = 0.0;       ///< BRKTRQA, held at its last valid value
};

/// The tracking-and-reference stage's result.
struct Reference {
  TrackingMode mode = TrackingMode::kLoose;                  ///< MODE
  LooseReason loose_reason = LooseReason::kPedalsInactive;   ///< why loose (kNone while tight)
  double speed_mps = 0.0;   ///< SPEED_REF after this step's ramp
  double accel_mps2 = 0.0;  ///< ACCEL_REF
  SpeedRefActed acted;      ///< which limits shaped the ramp (all false while pedals are off)
};

/// Everything the core decided this step and why, one member per stage of step(). Fixed size,
/// no strings: use to_string().
struct Diagnostics {
  StepTiming time;               ///< 1 time: dt and how it was obtained
  SupervisorResult supervisor;   ///< 2 which axes may act and why not; freshness; CLEAR
  Measurements measurements;     ///< 3 speed, acceleration, yaw rate, gear, brake torque
  Intake intake;                 ///< 4 LIN_VEL and the config in force
  GearOutput gear;               ///< 5 the target after gating; shifting
  GradeEstimator::Result grade;  ///< 5 g sin(theta) estimate
  LoadEstimator::Result load;    ///< 5 effective mass (acceleration gain) and road load
  Reference reference;           ///< 6 tracking mode, SPEED_REF, ACCEL_REF
  SpeedControlOutput speed;      ///< 7 pedal commands and the speed law's terms
  SteeringOutput steering;       ///< 8 curvature through each limit, SCMD, MAX_ANG, MAX_RATE
  GuardResult guard;             ///< 10 which bounds the output guard enforced on the frames
  LimitFlags limits;             ///< which limits acted this step
  Counters counters;             ///< totals since construction or reset()
};

/// One step's result. The report is sent every step; each command frame only when its send_*
/// flag is set (see docs/controller.md, "What is sent"). COUNT is filled in every command frame.
struct Outputs {
  dbw::SteeringCmd steering{};  ///< angle mode, SVEL = MAX_RATE
  bool send_steering = false;
  dbw::BrakeCmd brake{};  ///< BrakeCmdType::kTorque, N-m
  bool send_brake = false;
  dbw::ThrottleCmd throttle{};  ///< ThrottleCmdType::kPercent, fraction of T_max(v)
  bool send_throttle = false;
  dbw::GearCmd gear{};
  bool send_gear = false;
  dbw::UlcReport report{};  ///< 0x078, every step
  Diagnostics diag{};
};

}  // namespace ulc::core

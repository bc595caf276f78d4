// ulc._ulc, core part: the controller's step (ulc::core::Controller on core::Inputs, giving
// core::Outputs), and the bridge that turns received frames into Inputs and Outputs into
// frames (ulc::bridge::InputAssembler, DirectInputAssembler, OutputEncoder).
//
// Inputs, Outputs and Diagnostics are the C++ structs as Python objects, field for field
// (ulc/core/io.hpp). Their nested members are references into the object:
// `inputs.command.msg.lin_vel_mps = 5.0` changes `inputs`.

#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "python/src/bindings.hpp"
#include "ulc/baseline/twist_controller.hpp"
#include "ulc/bridge/input_assembler.hpp"
#include "ulc/bridge/output_encoder.hpp"
#include "ulc/core/controller.hpp"
#include "ulc/core/io.hpp"

namespace ulc::python {
namespace {

using namespace ulc::core;

template <class Msg>
void bind_stamped(py::module_& m, const char* name) {
  py::class_<Stamped<Msg>>(m, name, "The latest value of one message, its age and frame count.")
      .def(py::init<>())
      .def_readwrite("msg", &Stamped<Msg>::msg)
      .def_readwrite("age_s", &Stamped<Msg>::age_s, "seconds since it was received; inf if never")
      .def_readwrite("count", &Stamped<Msg>::count, "frames received so far");
}

/// Frames as Python (can_id, payload) tuples.
std::vector<std::tuple<std::uint32_t, py::bytes>> frames_of(const bridge::CycleFrames& frames) {
  std::vector<std::tuple<std::uint32_t, py::bytes>> out;
  for (const CanFrame& f : frames) out.emplace_back(f.id, payload(f));
  return out;
}

py::dict counters_dict(const Counters& c) {
  py::dict d;
  d["steps"] = c.steps;
  py::dict limits;
  for (std::size_t i = 0; i < kLimitCount; ++i) limits[to_string(static_cast<Limit>(i))] = c.limits[i];
  d["limits"] = limits;
  d["command_timeouts"] = c.command_timeouts;
  d["config_timeouts"] = c.config_timeouts;
  d["overrides_latched"] = c.overrides_latched;
  d["overrides_cleared"] = c.overrides_cleared;
  d["clears_forwarded"] = c.clears_forwarded;
  d["steering_preemptions"] = c.steering_preemptions;
  d["pedal_preemptions"] = c.pedal_preemptions;
  d["loose_entries"] = c.loose_entries;
  d["module_faults"] = c.module_faults;
  d["stale_reports"] = c.stale_reports;
  d["invalid_inputs"] = c.invalid_inputs;
  d["time_anomalies"] = c.time_anomalies;
  d["shifts_requested"] = c.shifts_requested;
  d["shifts_completed"] = c.shifts_completed;
  d["shifts_timed_out"] = c.shifts_timed_out;
  d["steering_frames"] = c.steering_frames;
  d["brake_frames"] = c.brake_frames;
  d["throttle_frames"] = c.throttle_frames;
  d["gear_frames"] = c.gear_frames;
  return d;
}

/// A controller built from parameter files (with overrides), owned by Python.
std::unique_ptr<LatLonController> make_controller(const std::string& kind, const py::object& vehicle_file,
                                                  const py::object& controller_file, const py::object& overrides) {
  const Loaded p = load_params(param_files(vehicle_file, controller_file), overrides_from(overrides),
                               {"vehicle", "controller"});
  if (kind == "ulc") return std::make_unique<Controller>(p.vehicle, p.controller);
  if (kind == "baseline") return std::make_unique<baseline::TwistController>(p.vehicle);
  throw py::value_error("unknown controller '" + kind + "' (known: ulc, baseline)");
}

}  // namespace

void bind_core(py::module_& m) {
  bind_stamped<dbw::UlcCmd>(m, "StampedUlcCmd");
  bind_stamped<dbw::UlcCfg>(m, "StampedUlcCfg");
  bind_stamped<dbw::SteeringReport>(m, "StampedSteeringReport");
  bind_stamped<dbw::WheelSpeedReport>(m, "StampedWheelSpeedReport");
  bind_stamped<dbw::BrakeInfoReport>(m, "StampedBrakeInfoReport");
  bind_stamped<dbw::ThrottleInfoReport>(m, "StampedThrottleInfoReport");
  bind_stamped<dbw::BrakeReport>(m, "StampedBrakeReport");
  bind_stamped<dbw::ThrottleReport>(m, "StampedThrottleReport");
  bind_stamped<dbw::GearReport>(m, "StampedGearReport");
  bind_stamped<dbw::SteeringCmd>(m, "StampedSteeringCmd");
  bind_stamped<dbw::BrakeCmd>(m, "StampedBrakeCmd");
  bind_stamped<dbw::ThrottleCmd>(m, "StampedThrottleCmd");

  py::class_<ForeignCommands>(m, "ForeignCommands", "Commands of other senders on the bus (preemption).")
      .def(py::init<>())
      .def_readwrite("steering", &ForeignCommands::steering)
      .def_readwrite("brake", &ForeignCommands::brake)
      .def_readwrite("throttle", &ForeignCommands::throttle);

  py::class_<Inputs>(m, "Inputs", "core::Inputs: the latest of every message the controller reads.")
      .def(py::init<>())
      .def_readwrite("command", &Inputs::command, "0x076 from the autonomy stack")
      .def_readwrite("config", &Inputs::config, "0x077 from the autonomy stack")
      .def_readwrite("steering", &Inputs::steering, "0x065")
      .def_readwrite("wheel_speed", &Inputs::wheel_speed, "0x06A")
      .def_readwrite("brake_info", &Inputs::brake_info, "0x074")
      .def_readwrite("throttle_info", &Inputs::throttle_info, "0x075")
      .def_readwrite("brake", &Inputs::brake, "0x061")
      .def_readwrite("throttle", &Inputs::throttle, "0x063")
      .def_readwrite("gear", &Inputs::gear, "0x067")
      .def_readwrite("foreign", &Inputs::foreign);

  py::enum_<AxisReason>(m, "AxisReason")
      .value("ACTIVE", AxisReason::kActive)
      .value("COMMAND_TIMEOUT", AxisReason::kCommandTimeout)
      .value("INVALID_COMMAND", AxisReason::kInvalidCommand)
      .value("NOT_REQUESTED", AxisReason::kNotRequested)
      .value("OVERRIDE", AxisReason::kOverride)
      .value("FOREIGN_ULC", AxisReason::kForeignUlc)
      .value("PREEMPTED", AxisReason::kPreempted)
      .value("FOREIGN_SENDER", AxisReason::kForeignSender)
      .value("STALE_STEERING_REPORT", AxisReason::kStaleSteeringReport)
      .value("STALE_WHEEL_SPEED", AxisReason::kStaleWheelSpeed)
      .value("STALE_BRAKE_INFO", AxisReason::kStaleBrakeInfo)
      .value("STALE_THROTTLE_INFO", AxisReason::kStaleThrottleInfo)
      .value("STALE_BRAKE_REPORT", AxisReason::kStaleBrakeReport)
      .value("STALE_THROTTLE_REPORT", AxisReason::kStaleThrottleReport)
      .value("STALE_GEAR_REPORT", AxisReason::kStaleGearReport)
      .value("INVALID_VEHICLE_REPORT", AxisReason::kInvalidVehicleReport)
      .value("STEERING_FAULT", AxisReason::kSteeringFault)
      .value("BRAKE_FAULT", AxisReason::kBrakeFault)
      .value("THROTTLE_FAULT", AxisReason::kThrottleFault)
      .value("GEAR_FAULT", AxisReason::kGearFault)
      .value("STEERING_MODULE_TIMEOUT", AxisReason::kSteeringModuleTimeout)
      .value("BRAKE_MODULE_TIMEOUT", AxisReason::kBrakeModuleTimeout)
      .value("THROTTLE_MODULE_TIMEOUT", AxisReason::kThrottleModuleTimeout)
      .value("PEDALS_INACTIVE", AxisReason::kPedalsInactive);
  py::enum_<TrackingMode>(m, "TrackingMode").value("LOOSE", TrackingMode::kLoose).value("TIGHT", TrackingMode::kTight);
  py::enum_<LooseReason>(m, "LooseReason")
      .value("NONE", LooseReason::kNone).value("PEDALS_INACTIVE", LooseReason::kPedalsInactive)
      .value("ENGAGING", LooseReason::kEngaging).value("SATURATED", LooseReason::kSaturated)
      .value("SPEED_ERROR", LooseReason::kSpeedError);
  py::enum_<LonState>(m, "LonState")
      .value("INACTIVE", LonState::kInactive).value("DRIVING", LonState::kDriving)
      .value("HOLDING", LonState::kHolding).value("LAUNCHING", LonState::kLaunching);
  py::enum_<TimeStep>(m, "TimeStep")
      .value("NOMINAL", TimeStep::kNominal).value("FIRST", TimeStep::kFirst).value("REPEATED", TimeStep::kRepeated)
      .value("BACKWARDS", TimeStep::kBackwards).value("GAP", TimeStep::kGap);

  py::class_<AxisStatus>(m, "AxisStatus")
      .def_readonly("active", &AxisStatus::active)
      .def_readonly("reason", &AxisStatus::reason)
      .def("__repr__", [](const AxisStatus& a) {
        return std::string("AxisStatus(") + (a.active ? "active" : to_string(a.reason)) + ")";
      });

  // A flat view of the stage results (Diagnostics holds one struct per stage of step(); see
  // docs/controller.md): each attribute names the C++ member it reads.
  py::class_<Diagnostics>(m, "Diagnostics", "core::Diagnostics, flattened: what the step decided and why (io.hpp).")
      .def_property_readonly("dt_s", [](const Diagnostics& d) { return d.time.dt_s; }, "diag.time.dt_s")
      .def_property_readonly("time_step", [](const Diagnostics& d) { return d.time.step; }, "diag.time.step")
      .def_property_readonly("steering", [](const Diagnostics& d) { return d.supervisor.steering; }, "diag.supervisor.steering")
      .def_property_readonly("pedals", [](const Diagnostics& d) { return d.supervisor.pedals; }, "diag.supervisor.pedals")
      .def_property_readonly("shift", [](const Diagnostics& d) { return d.supervisor.shift; }, "diag.supervisor.shift")
      .def_property_readonly("command_timed_out", [](const Diagnostics& d) { return !d.supervisor.command_fresh; }, "diag.supervisor.command_fresh")
      .def_property_readonly("config_timed_out", [](const Diagnostics& d) { return !d.supervisor.config_fresh; }, "diag.supervisor.config_fresh")
      .def_property_readonly("override_latched", [](const Diagnostics& d) { return d.supervisor.override_latched; }, "diag.supervisor.override_latched")
      .def_property_readonly("clear_forwarded", [](const Diagnostics& d) { return d.supervisor.clear_forward; }, "diag.supervisor.clear_forward")
      .def_property_readonly("steering_preempted", [](const Diagnostics& d) { return d.supervisor.steering_preempted; }, "diag.supervisor.steering_preempted")
      .def_property_readonly("pedals_preempted", [](const Diagnostics& d) { return d.supervisor.pedals_preempted; }, "diag.supervisor.pedals_preempted")
      .def_property_readonly("lin_accel_mps2", [](const Diagnostics& d) { return d.intake.config.lin_accel_mps2; }, "diag.intake.config.lin_accel_mps2")
      .def_property_readonly("lin_decel_mps2", [](const Diagnostics& d) { return d.intake.config.lin_decel_mps2; }, "diag.intake.config.lin_decel_mps2")
      .def_property_readonly("lat_accel_mps2", [](const Diagnostics& d) { return d.intake.config.lat_accel_mps2; }, "diag.intake.config.lat_accel_mps2")
      .def_property_readonly("ang_accel_radps2", [](const Diagnostics& d) { return d.intake.config.ang_accel_radps2; }, "diag.intake.config.ang_accel_radps2")
      .def_property_readonly("mode", [](const Diagnostics& d) { return d.reference.mode; }, "diag.reference.mode")
      .def_property_readonly("loose_reason", [](const Diagnostics& d) { return d.reference.loose_reason; }, "diag.reference.loose_reason")
      .def_property_readonly("lon_state", [](const Diagnostics& d) { return d.speed.state; }, "diag.speed.state")
      .def_property_readonly("braking", [](const Diagnostics& d) { return d.speed.braking; }, "diag.speed.braking")
      .def_property_readonly("coasting", [](const Diagnostics& d) { return d.speed.coasting; }, "diag.speed.coasting")
      .def_property_readonly("lin_vel_mps", [](const Diagnostics& d) { return d.intake.lin_vel_mps; }, "diag.intake.lin_vel_mps")
      .def_property_readonly("speed_target_mps", [](const Diagnostics& d) { return d.gear.target_mps; }, "diag.gear.target_mps")
      .def_property_readonly("speed_ref_mps", [](const Diagnostics& d) { return d.reference.speed_mps; }, "diag.reference.speed_mps")
      .def_property_readonly("accel_ref_mps2", [](const Diagnostics& d) { return d.reference.accel_mps2; }, "diag.reference.accel_mps2")
      .def_property_readonly("speed_meas_mps", [](const Diagnostics& d) { return d.measurements.speed.speed_mps; }, "diag.measurements.speed.speed_mps")
      .def_property_readonly("accel_meas_mps2", [](const Diagnostics& d) { return d.measurements.speed.accel_mps2; }, "diag.measurements.speed.accel_mps2")
      .def_property_readonly("speed_error_mps", [](const Diagnostics& d) { return d.speed.speed_error_mps; }, "diag.speed.speed_error_mps")
      .def_property_readonly("accel_feedback_mps2", [](const Diagnostics& d) { return d.speed.feedback_mps2; }, "diag.speed.feedback_mps2")
      .def_property_readonly("integrator_mps2", [](const Diagnostics& d) { return d.speed.integrator_mps2; }, "diag.speed.integrator_mps2")
      .def_property_readonly("grade_accel_mps2", [](const Diagnostics& d) { return d.grade.grade_accel_mps2; }, "diag.grade.grade_accel_mps2")
      .def_property_readonly("wheel_force_n", [](const Diagnostics& d) { return d.speed.wheel_force_n; }, "diag.speed.wheel_force_n")
      .def_property_readonly("drive_torque_nm", [](const Diagnostics& d) { return d.speed.drive_torque_nm; }, "diag.speed.drive_torque_nm")
      .def_property_readonly("drive_torque_max_nm", [](const Diagnostics& d) { return d.speed.drive_torque_max_nm; }, "diag.speed.drive_torque_max_nm")
      .def_property_readonly("throttle_fraction", [](const Diagnostics& d) { return d.speed.throttle_fraction; }, "diag.speed.throttle_fraction")
      .def_property_readonly("brake_torque_nm", [](const Diagnostics& d) { return d.speed.brake_torque_nm; }, "diag.speed.brake_torque_nm")
      .def_property_readonly("yaw_rate_meas_radps", [](const Diagnostics& d) { return d.measurements.speed.yaw_rate_radps; }, "diag.measurements.speed.yaw_rate_radps")
      .def_property_readonly("curvature_requested_1pm", [](const Diagnostics& d) { return d.steering.curvature_requested_1pm; }, "diag.steering.curvature_requested_1pm")
      .def_property_readonly("curvature_max_1pm", [](const Diagnostics& d) { return d.steering.curvature_max_1pm; }, "diag.steering.curvature_max_1pm")
      .def_property_readonly("curvature_limited_1pm", [](const Diagnostics& d) { return d.steering.curvature_limited_1pm; }, "diag.steering.curvature_limited_1pm")
      .def_property_readonly("curvature_ramped_1pm", [](const Diagnostics& d) { return d.steering.curvature_ramped_1pm; }, "diag.steering.curvature_ramped_1pm")
      .def_property_readonly("curvature_feedback_1pm", [](const Diagnostics& d) { return d.steering.curvature_feedback_1pm; }, "diag.steering.curvature_feedback_1pm")
      .def_property_readonly("curvature_cmd_1pm", [](const Diagnostics& d) { return d.steering.curvature_cmd_1pm; }, "diag.steering.curvature_cmd_1pm")
      .def_property_readonly("steering_wheel_angle_deg", [](const Diagnostics& d) { return d.steering.swa_deg; }, "diag.steering.swa_deg")
      .def_property_readonly("max_ang_deg", [](const Diagnostics& d) { return d.steering.max_ang_deg; }, "diag.steering.max_ang_deg")
      .def_property_readonly("max_rate_degps", [](const Diagnostics& d) { return d.steering.max_rate_degps; }, "diag.steering.max_rate_degps")
      .def_property_readonly("gear", [](const Diagnostics& d) { return d.measurements.gear; }, "diag.measurements.gear")
      .def_property_readonly("gear_target", [](const Diagnostics& d) { return d.gear.pending; }, "diag.gear.pending")
      .def_property_readonly("limits", [](const Diagnostics& d) {
        std::vector<std::string> acted;
        for (std::size_t i = 0; i < kLimitCount; ++i) {
          if (d.limits[static_cast<Limit>(i)]) acted.emplace_back(to_string(static_cast<Limit>(i)));
        }
        return acted;
      }, "the names of the limits that acted this step")
      .def_property_readonly("counters", [](const Diagnostics& d) { return counters_dict(d.counters); },
                             "totals since construction or reset(), as a dict");

  py::class_<Outputs>(m, "Outputs", "core::Outputs: the frames of one step and its diagnostics.")
      .def_readonly("steering", &Outputs::steering).def_readonly("send_steering", &Outputs::send_steering)
      .def_readonly("brake", &Outputs::brake).def_readonly("send_brake", &Outputs::send_brake)
      .def_readonly("throttle", &Outputs::throttle).def_readonly("send_throttle", &Outputs::send_throttle)
      .def_readonly("gear", &Outputs::gear).def_readonly("send_gear", &Outputs::send_gear)
      .def_readonly("report", &Outputs::report).def_readonly("diag", &Outputs::diag);

  py::class_<LatLonController>(m, "Controller",
                               "A lateral/longitudinal controller: 'ulc' (core::Controller) or "
                               "'baseline' (the twist controller).")
      .def(py::init(&make_controller), py::arg("kind") = "ulc", py::arg("vehicle_file") = py::none(),
           py::arg("controller_file") = py::none(), py::arg("overrides") = py::none(),
           "Parameters from the files (default: the params directory's pacifica.yaml and "
           "controller.yaml) with overrides {'vehicle.<field>' | 'controller.<field>': value}.")
      // A copy: the C++ step returns the controller's own Outputs, rewritten by the next step.
      .def("step", &LatLonController::step, py::arg("inputs"), py::arg("now_ns"),
           py::return_value_policy::copy,
           "One 20 ms control cycle at now_ns (monotonic nanoseconds, any epoch).")
      .def("reset", &LatLonController::reset)
      .def_property_readonly("name", &LatLonController::name);

  py::enum_<bridge::FrameUse>(m, "FrameUse")
      .value("USED", bridge::FrameUse::kUsed).value("REJECTED", bridge::FrameUse::kRejected)
      .value("IGNORED", bridge::FrameUse::kIgnored).value("OTHER_SOURCE", bridge::FrameUse::kOtherSource);

  py::class_<bridge::AssemblerBase>(m, "AssemblerBase",
                                    "What InputAssembler and DirectInputAssembler share: received "
                                    "frames into Inputs (bridge/input_assembler.hpp).")
      .def("accept", [](bridge::AssemblerBase& a, std::int64_t t_ns, std::uint32_t can_id, const py::bytes& data) {
        return a.accept(TimedFrame{t_ns, make_frame(can_id, data)});
      }, py::arg("t_ns"), py::arg("can_id"), py::arg("data"), "One received frame with its receive time.")
      .def("inputs", &bridge::AssemblerBase::inputs, py::arg("now_ns"),
           "The latest of every message with its age at now_ns.")
      .def("reset", &bridge::AssemblerBase::reset, "Forgets every message and count.")
      .def_property_readonly("counters", [](const bridge::AssemblerBase& a) {
        const bridge::AssemblerCounters& c = a.counters();
        py::dict d;
        d["frames"] = c.frames;
        d["used"] = c.used;
        d["rejected"] = c.rejected;
        d["ignored"] = c.ignored;
        d["other_source"] = c.other_source;
        return d;
      });
  py::class_<bridge::InputAssembler, bridge::AssemblerBase>(
      m, "InputAssembler", "Every message from the bus as frames, 0x076 and 0x077 included.")
      .def(py::init<>());
  py::class_<bridge::DirectInputAssembler, bridge::AssemblerBase>(
      m, "DirectInputAssembler",
      "The car's reports as frames; the ULC command and config given directly (put_command, "
      "put_config), always used. 0x076 / 0x077 frames are counted as OTHER_SOURCE and ignored.")
      .def(py::init<>())
      .def("put_command", &bridge::DirectInputAssembler::put_command, py::arg("command"),
           py::arg("received_ns"), "A UlcCmd received at received_ns: now the latest command.")
      .def("put_config", &bridge::DirectInputAssembler::put_config, py::arg("config"),
           py::arg("received_ns"), "A UlcCfg received at received_ns: now the latest config.");

  py::class_<bridge::OutputEncoder>(m, "OutputEncoder", "Outputs into frames, watchdog COUNT included.")
      .def(py::init<>())
      .def("encode", [](bridge::OutputEncoder& e, const Outputs& out) { return frames_of(e.encode(out)); },
           py::arg("outputs"), "The frames of one step as [(can_id, payload)].")
      .def("release", [](bridge::OutputEncoder& e) { return frames_of(e.release()); },
           "Disabled steering, brake and throttle commands for the axes sent so far.");
}

}  // namespace ulc::python

// ulc._ulc, sim part: the virtual Pacifica (ulc::sim::VirtualPacifica) behind CAN frames, with
// its truth, and the driver's hands and feet.
//
//   car = VirtualPacifica(seed=1)
//   car.receive(t_ns, can_id, data)      # a frame sent to the car
//   frames = car.advance_to(t_ns)        # [(t_ns, can_id, payload)] reports due by t_ns
//   car.truth.speed_mps

#include <pybind11/stl.h>

#include <memory>
#include <tuple>
#include <vector>

#include "python/src/bindings.hpp"
#include "ulc/sim/virtual_pacifica.hpp"

namespace ulc::python {
namespace {

using namespace ulc::sim;

/// Collects the car's reports for Python.
class ListSink final : public FrameSink {
 public:
  void push(const TimedFrame& f) override { frames.push_back(f); }
  std::vector<TimedFrame> frames;
};

std::unique_ptr<VirtualPacifica> make_car(std::uint64_t seed, const py::object& vehicle_file,
                                          const py::object& overrides) {
  const Loaded p = load_params(param_files(vehicle_file, py::none()), overrides_from(overrides), {"vehicle", "sim"});
  return std::make_unique<VirtualPacifica>(p.vehicle, p.sim, seed);
}

}  // namespace

void bind_sim(py::module_& m) {
  py::class_<ModuleTruth>(m, "ModuleTruth")
      .def_readonly("enabled", &ModuleTruth::enabled).def_readonly("override_latched", &ModuleTruth::override_latched)
      .def_readonly("timed_out", &ModuleTruth::timed_out).def_readonly("flt1", &ModuleTruth::flt1)
      .def_readonly("flt2", &ModuleTruth::flt2).def_readonly("fltpwr", &ModuleTruth::fltpwr)
      .def_readonly("fltcal", &ModuleTruth::fltcal);

  py::class_<Truth>(m, "Truth", "The simulator's ground truth after the last 1 ms step (SI units).")
      .def_readonly("t_ns", &Truth::t_ns).def_readonly("x_m", &Truth::x_m).def_readonly("y_m", &Truth::y_m)
      .def_readonly("yaw_rad", &Truth::yaw_rad).def_readonly("speed_mps", &Truth::speed_mps)
      .def_readonly("lateral_velocity_mps", &Truth::lateral_velocity_mps)
      .def_readonly("accel_mps2", &Truth::accel_mps2).def_readonly("yaw_rate_radps", &Truth::yaw_rate_radps)
      .def_readonly("lat_accel_mps2", &Truth::lat_accel_mps2).def_readonly("distance_m", &Truth::distance_m)
      .def_readonly("grade", &Truth::grade).def_readonly("stationary", &Truth::stationary)
      .def_readonly("steering_wheel_angle_deg", &Truth::steering_wheel_angle_deg)
      .def_readonly("steering_wheel_rate_degps", &Truth::steering_wheel_rate_degps)
      .def_readonly("road_wheel_angle_rad", &Truth::road_wheel_angle_rad)
      .def_readonly("driver_torque_nm", &Truth::driver_torque_nm)
      .def_readonly("wheel_speed_radps", &Truth::wheel_speed_radps)
      .def_readonly("gear", &Truth::gear).def_readonly("shifting", &Truth::shifting)
      .def_readonly("accelerator", &Truth::accelerator).def_readonly("axle_torque_nm", &Truth::axle_torque_nm)
      .def_readonly("axle_torque_demand_nm", &Truth::axle_torque_demand_nm)
      .def_readonly("brake_torque_nm", &Truth::brake_torque_nm)
      .def_readonly("brake_torque_demand_nm", &Truth::brake_torque_demand_nm)
      .def_readonly("steering", &Truth::steering).def_readonly("brake", &Truth::brake)
      .def_readonly("throttle", &Truth::throttle).def_readonly("gear_override", &Truth::gear_override)
      .def_readonly("gear_reject", &Truth::gear_reject).def_readonly("watchdog_fault", &Truth::watchdog_fault)
      .def_readonly("watchdog_braking", &Truth::watchdog_braking).def_readonly("chime", &Truth::chime)
      .def_readonly("turn_signal", &Truth::turn_signal);

  py::class_<VirtualPacifica>(m, "VirtualPacifica",
                              "The virtual Pacifica: vehicle dynamics and DBW modules behind CAN frames "
                              "(ulc/sim/virtual_pacifica.hpp). Deterministic for a seed.")
      .def(py::init(&make_car), py::arg("seed") = 1, py::arg("vehicle_file") = py::none(),
           py::arg("overrides") = py::none(),
           "Parameters from the vehicle file (default: the params directory's pacifica.yaml) with "
           "overrides {'vehicle.<field>' | 'sim.<path>': value}.")
      .def("receive", [](VirtualPacifica& car, std::int64_t t_ns, std::uint32_t can_id, const py::bytes& data) {
        car.receive(TimedFrame{t_ns, make_frame(can_id, data)});
      }, py::arg("t_ns"), py::arg("can_id"), py::arg("data"), "A frame sent to the car at t_ns.")
      .def("advance_to", [](VirtualPacifica& car, std::int64_t t_ns) {
        ListSink sink;
        {
          py::gil_scoped_release release;
          car.advance_to(t_ns, sink);
        }
        std::vector<std::tuple<std::int64_t, std::uint32_t, py::bytes>> out;
        out.reserve(sink.frames.size());
        for (const TimedFrame& f : sink.frames) out.emplace_back(f.t_ns, f.frame.id, payload(f.frame));
        return out;
      }, py::arg("t_ns"), "Runs the 1 ms steps up to t_ns; the reports due, as [(t_ns, can_id, payload)].")
      .def("reset", [](VirtualPacifica& car, double speed_mps, dbw::Gear gear, double steering_wheel_angle_deg) {
        InitialState s;
        s.speed_mps = speed_mps;
        s.gear = gear;
        s.steering_wheel_angle_deg = steering_wheel_angle_deg;
        car.reset(s);
      }, py::arg("speed_mps") = 0.0, py::arg("gear") = dbw::Gear::kPark, py::arg("steering_wheel_angle_deg") = 0.0,
         "Places the car at the origin with this speed, gear and wheel angle (ValueError for a moving car in Park).")
      .def("set_grade", &VirtualPacifica::set_grade, py::arg("grade"), "Road grade, rise over run, + uphill.")
      .def("power_cycle", &VirtualPacifica::power_cycle)
      .def("steering_torque", [](VirtualPacifica& car, std::int64_t t_ns, double torque_nm) {
        car.driver().steering_torque(t_ns, torque_nm);
      }, py::arg("t_ns"), py::arg("torque_nm"), "The driver holds this torque on the wheel from t_ns on.")
      .def("brake_pedal", [](VirtualPacifica& car, std::int64_t t_ns, double fraction) {
        car.driver().brake_pedal(t_ns, fraction);
      }, py::arg("t_ns"), py::arg("fraction"), "The driver presses the brake pedal from t_ns on.")
      .def("throttle_pedal", [](VirtualPacifica& car, std::int64_t t_ns, double fraction) {
        car.driver().throttle_pedal(t_ns, fraction);
      }, py::arg("t_ns"), py::arg("fraction"), "The driver presses the accelerator from t_ns on.")
      .def_property_readonly("now_ns", &VirtualPacifica::now_ns)
      .def_property_readonly("truth", &VirtualPacifica::truth)
      .def_property_readonly("counters", [](const VirtualPacifica& car) {
        const SimCounters& c = car.counters();
        py::dict d;
        d["frames_received"] = c.frames_received;
        d["frames_applied"] = c.frames_applied;
        d["frames_rejected"] = c.frames_rejected;
        d["frames_ignored"] = c.frames_ignored;
        d["rx_overflow"] = c.rx_overflow;
        d["tx_overflow"] = c.tx_overflow;
        d["frames_sent"] = c.frames_sent;
        d["encode_failures"] = c.encode_failures;
        return d;
      });
}

}  // namespace ulc::python

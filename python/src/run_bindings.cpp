// ulc._ulc, run part: one closed-loop scenario run (apps/ulc_scenarios' runner,
// ulc::runner::run_closed_loop) with its scores, checks and per-cycle trace as numpy arrays.
// The trace's columns are those of ulc_scenarios' CSV traces (docs/scenarios.md).

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "apps/ulc_scenarios/closed_loop.hpp"
#include "python/src/bindings.hpp"
#include "ulc/baseline/twist_controller.hpp"
#include "ulc/core/controller.hpp"
#include "ulc/scenario/load.hpp"

namespace ulc::python {
namespace {

using runner::TraceRow;

template <class T>
py::array_t<T> column(const std::vector<TraceRow>& trace, const std::function<T(const TraceRow&)>& f) {
  // Shape and strides spelled out: the array_t(count) constructor leaves a stride of 0 here.
  py::array_t<T> a(std::vector<py::ssize_t>{static_cast<py::ssize_t>(trace.size())},
                   std::vector<py::ssize_t>{static_cast<py::ssize_t>(sizeof(T))});
  auto v = a.template mutable_unchecked<1>();
  for (std::size_t i = 0; i < trace.size(); ++i) v(static_cast<py::ssize_t>(i)) = f(trace[i]);
  return a;
}

py::dict trace_arrays(const std::vector<TraceRow>& t) {
  using R = const TraceRow&;
  py::dict d;
  auto num = [&](const char* name, const std::function<double(R)>& f) { d[name] = column<double>(t, f); };
  auto flag = [&](const char* name, const std::function<bool(R)>& f) { d[name] = column<bool>(t, f); };
  auto code = [&](const char* name, const std::function<std::int64_t(R)>& f) { d[name] = column<std::int64_t>(t, f); };
  num("t_s", [](R r) { return static_cast<double>(r.sample.t_ns) * 1e-9; });
  num("lin_vel_mps", [](R r) { return r.reference.lin_vel_mps; });
  num("speed_ref_ideal_mps", [](R r) { return r.reference.speed_ref_mps; });
  num("speed_ref_reported_mps", [](R r) { return r.report.speed_ref_mps; });
  num("speed_mps", [](R r) { return r.sample.speed_mps; });
  num("accel_ref_ideal_mps2", [](R r) { return r.reference.accel_ref_mps2; });
  num("accel_mps2", [](R r) { return r.sample.accel_mps2; });
  num("yaw_rate_cmd_radps", [](R r) { return r.reference.yaw_rate_cmd_radps; });
  num("yaw_rate_ref_ideal_radps", [](R r) { return r.reference.yaw_rate_ref_radps; });
  num("yaw_rate_radps", [](R r) { return r.sample.yaw_rate_radps; });
  num("lat_accel_mps2", [](R r) { return r.sample.lat_accel_mps2; });
  num("steering_wheel_angle_deg", [](R r) { return r.sample.steering_wheel_angle_deg; });
  num("steering_cmd_deg", [](R r) { return r.steering_cmd_deg; });
  num("max_ang_deg", [](R r) { return r.report.max_ang_deg; });
  num("steering_wheel_rate_degps", [](R r) { return r.sample.steering_wheel_rate_degps; });
  num("max_rate_degps", [](R r) { return r.report.max_rate_degps; });
  num("throttle_cmd", [](R r) { return r.throttle_cmd; });
  num("brake_cmd_nm", [](R r) { return r.brake_cmd_nm; });
  code("gear", [](R r) { return static_cast<std::int64_t>(r.gear); });
  num("lin_accel_mps2", [](R r) { return r.reference.lin_accel_mps2; });
  num("lin_decel_mps2", [](R r) { return r.reference.lin_decel_mps2; });
  num("lat_accel_limit_mps2", [](R r) { return r.reference.lat_accel_mps2; });
  num("ang_accel_limit_radps2", [](R r) { return r.reference.ang_accel_radps2; });
  num("distance_m", [](R r) { return r.sample.distance_m; });
  flag("mode_tight", [](R r) { return r.report.mode; });
  flag("tmout", [](R r) { return r.report.tmout; });
  flag("pedals", [](R r) { return r.report.pedals; });
  flag("steer", [](R r) { return r.report.steer; });
  flag("override", [](R r) { return r.report.override; });
  flag("pre_st", [](R r) { return r.report.pre_st; });
  flag("pre_pd", [](R r) { return r.report.pre_pd; });
  flag("speed_scored", [](R r) { return r.reference.speed_scored; });
  flag("yaw_scored", [](R r) { return r.reference.yaw_scored; });
  flag("violation", [](R r) { return r.reference.violation; });
  flag("steering_enabled", [](R r) { return r.sample.steering_enabled; });
  flag("brake_enabled", [](R r) { return r.sample.brake_enabled; });
  flag("throttle_enabled", [](R r) { return r.sample.throttle_enabled; });
  code("diag_lon_state", [](R r) { return static_cast<std::int64_t>(r.lon_state); });
  code("diag_loose_reason", [](R r) { return static_cast<std::int64_t>(r.loose_reason); });
  num("diag_accel_feedback_mps2", [](R r) { return r.accel_feedback_mps2; });
  num("diag_integrator_mps2", [](R r) { return r.integrator_mps2; });
  num("diag_grade_accel_mps2", [](R r) { return r.grade_accel_mps2; });
  num("diag_accel_gain", [](R r) { return r.accel_gain; });
  return d;
}

py::dict scores_dict(const scenario::Scores& s) {
  py::dict d;
  for (const std::string& name : scenario::metric_names()) {
    double v = 0.0;
    d[name.c_str()] = scenario::metric_value(s, name, v) ? py::object(py::float_(v)) : py::object(py::none());
  }
  d["samples"] = s.samples;
  d["speed_samples"] = s.speed_samples;
  d["yaw_samples"] = s.yaw_samples;
  d["lat_accel_violations"] = s.lat_accel_violations;
  d["yaw_accel_violations"] = s.yaw_accel_violations;
  d["lon_accel_violations"] = s.lon_accel_violations;
  d["limit_violations"] = s.limit_violations();
  return d;
}

py::dict run(const std::string& scenario_name, const std::string& controller_kind, std::uint64_t seed,
             const py::object& overrides, const py::object& vehicle_file, const py::object& controller_file,
             const py::object& scenarios_dir, bool keep_trace, const py::object& duration_s) {
  const std::vector<Override> ov = overrides_from(overrides);
  const Loaded p = load_params(param_files(vehicle_file, controller_file), ov,
                               {"vehicle", "sim", "controller", "scenario", "config"});
  const std::string dir =
      scenarios_dir.is_none() ? std::string(default_params_dir()) + "/scenarios" : py::str(scenarios_dir).cast<std::string>();
  scenario::Scenario sc = load_scenario(scenario_name, dir, ov);
  if (!duration_s.is_none()) {
    const double d = duration_s.cast<double>();
    const double own = static_cast<double>(sc.duration_ns) * 1e-9;
    if (!(d > 0.0 && d <= own)) {
      throw py::value_error("duration_s = " + py::repr(duration_s).cast<std::string>() + " for scenario " + sc.name +
                            ": allowed (0, " + py::repr(py::float_(own)).cast<std::string>() + "] s");
    }
    sc.duration_ns = static_cast<std::int64_t>(std::llround(d * 1e9));
  }

  runner::RunSetup setup;
  setup.vehicle = p.vehicle;
  setup.sim = p.sim;
  setup.score.lin_accel_table = p.controller.defaults.lin_accel;
  setup.seed = seed;
  setup.keep_trace = keep_trace;
  std::unique_ptr<core::LatLonController> controller;
  if (controller_kind == "ulc") {
    controller = std::make_unique<core::Controller>(p.vehicle, p.controller);
  } else if (controller_kind == "baseline") {
    controller = std::make_unique<baseline::TwistController>(p.vehicle);
  } else {
    throw py::value_error("unknown controller '" + controller_kind + "' (known: ulc, baseline)");
  }

  runner::RunResult r;
  {
    py::gil_scoped_release release;
    r = runner::run_closed_loop(sc, *controller, setup);
  }

  py::dict out;
  out["scenario"] = r.scenario;
  out["description"] = r.description;
  out["controller"] = r.controller;
  out["seed"] = seed;
  out["simulated_s"] = r.simulated_s;
  out["scores"] = scores_dict(r.scores);
  py::list checks;
  for (const scenario::CheckResult& c : r.checks) {
    py::dict cd;
    cd["metric"] = c.check.metric;
    cd["min"] = c.check.has_min ? py::object(py::float_(c.check.min)) : py::object(py::none());
    cd["max"] = c.check.has_max ? py::object(py::float_(c.check.max)) : py::object(py::none());
    cd["value"] = c.has_value ? py::object(py::float_(c.value)) : py::object(py::none());
    cd["pass"] = c.pass;
    checks.append(cd);
  }
  out["checks"] = checks;
  out["checks_pass"] = r.checks_pass();
  py::dict counters;
  counters["frames_rejected_by_car"] = r.frames_rejected_by_car;
  counters["frames_rejected_by_controller"] = r.frames_rejected_by_controller;
  counters["frames_refused_by_encoder"] = r.frames_refused_by_encoder;
  counters["player_encode_errors"] = r.player_encode_errors;
  out["counters"] = counters;
  out["trace"] = trace_arrays(r.trace);
  return out;
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("run_scenario", &run, py::arg("scenario"), py::arg("controller") = "ulc", py::arg("seed") = 1,
        py::arg("overrides") = py::none(), py::arg("vehicle_file") = py::none(),
        py::arg("controller_file") = py::none(), py::arg("scenarios_dir") = py::none(),
        py::arg("keep_trace") = true, py::arg("duration_s") = py::none(),
        "One closed-loop run of a scenario (a name in the scenarios directory or a file), cut to "
        "duration_s if given (what would happen later does not), as a dict: "
        "scenario, description, controller, seed, simulated_s, scores, checks, checks_pass, "
        "counters, trace (column name -> numpy array, one row per 20 ms cycle).");
  m.def("scenario_names", [](const py::object& scenarios_dir) {
    const std::string dir =
        scenarios_dir.is_none() ? std::string(default_params_dir()) + "/scenarios" : py::str(scenarios_dir).cast<std::string>();
    return scenario::list_scenarios(dir);
  }, py::arg("scenarios_dir") = py::none(), "The scenarios in the directory (default: params/scenarios).");
}

}  // namespace ulc::python

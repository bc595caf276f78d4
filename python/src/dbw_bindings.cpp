// ulc._ulc, dbw part: the message structs as Python classes, and encode / decode by message
// name on top of ulc/dbw's public API (codec.hpp, signals.hpp, descriptors.hpp).
//
//   encode(name, fields: dict, saturate: bool) -> bytes
//   decode(name, data: bytes) -> dict          (the struct's fields)
//   decode_signals(can_id, data) -> dict       (the spec's signal names, decode_signals())
//   message_names() / message_fields(name) / message_id(name)

#include <pybind11/stl.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "python/src/bindings.hpp"
#include "ulc/dbw/codec.hpp"
#include "ulc/dbw/descriptors.hpp"
#include "ulc/dbw/messages.hpp"
#include "ulc/dbw/signals.hpp"

namespace ulc::python {
namespace {

using namespace ulc::dbw;

struct MessageEntry {
  std::uint32_t id = 0;
  std::vector<std::string> fields;
  py::object cls;
  std::function<py::bytes(const py::object& msg, bool saturate)> encode;
  std::function<py::object(const CanFrame& frame)> decode;
};

std::map<std::string, MessageEntry>& registry() {
  static std::map<std::string, MessageEntry> r;
  return r;
}

std::string hex_id(std::uint32_t id) { return py::str("0x{:03X}").format(id).cast<std::string>(); }

std::string issue_text(const FieldIssue& f) {
  return py::str("{}={} (allowed {}..{})").format(f.field, f.value, f.min, f.max).cast<std::string>();
}

/// Binds one message struct and registers its encode / decode by name.
template <class Msg>
class MessageBinder {
 public:
  MessageBinder(py::module_& m, const char* name) : cls_(m, name), name_(name) {
    cls_.def(py::init<>());
    MessageEntry& e = registry()[name_];
    e.id = MessageTraits<Msg>::kId;
    e.cls = cls_;
    const std::string msg_name = name_;
    e.encode = [msg_name](const py::object& obj, bool saturate) {
      const Msg msg = obj.cast<Msg>();
      CanFrame frame;
      const EncodeStatus st = dbw::encode(msg, frame);
      if (!st.ok()) {
        throw py::value_error(msg_name + ": cannot encode, " + to_string(st.error) + ": " +
                              issue_text(st.refused));
      }
      if (st.saturated() && !saturate) {
        throw py::value_error(msg_name + ": " + issue_text(st.first_saturated) + " is out of range (" +
                              std::to_string(st.saturated_count) +
                              " field(s) would saturate; pass saturate=True to allow)");
      }
      return payload(frame);
    };
    e.decode = [msg_name](const CanFrame& frame) {
      Msg msg{};
      const DecodeStatus st = dbw::decode(frame, msg);
      if (!st.ok()) {
        throw py::value_error(msg_name + " (" + hex_id(frame.id) + "): frame rejected, " + to_string(st.error) +
                              (st.field != nullptr ? std::string(" in field ") + st.field : std::string()));
      }
      return py::cast(msg);
    };
    cls_.def("__repr__", [msg_name](const py::object& self) {
      std::string s = msg_name + "(";
      bool first = true;
      for (const std::string& f : registry().at(msg_name).fields) {
        s.append(cat(first ? "" : ", ", f, "=", py::repr(self.attr(f.c_str())).cast<std::string>()));
        first = false;
      }
      return s + ")";
    });
  }

  template <class T>
  MessageBinder& field(const char* name, T Msg::*member, const char* doc = "") {
    cls_.def_readwrite(name, member, doc);
    registry()[name_].fields.emplace_back(name);
    return *this;
  }

 private:
  py::class_<Msg> cls_;
  std::string name_;
};

const MessageEntry& entry(const std::string& name) {
  const auto it = registry().find(name);
  if (it == registry().end()) {
    std::string known;
    for (const auto& [n, e] : registry()) known.append(cat(known.empty() ? "" : ", ", n));
    throw py::key_error("unknown message '" + name + "' (known: " + known + ")");
  }
  return it->second;
}

/// A message object from a dict of its fields; unknown fields are an error naming them.
py::object message_from(const std::string& name, const py::dict& fields) {
  const MessageEntry& e = entry(name);
  py::object msg = e.cls();
  for (const auto& [k, v] : fields) {
    const std::string key = py::str(k);
    bool known = false;
    for (const std::string& f : e.fields) known = known || f == key;
    if (!known) {
      std::string list;
      for (const std::string& f : e.fields) list.append(cat(list.empty() ? "" : ", ", f));
      throw py::key_error(cat(name, " has no field '", key, "' (fields: ", list, ")"));
    }
    try {
      msg.attr(key.c_str()) = v;
    } catch (py::error_already_set& err) {
      throw py::type_error(cat(name, ".", key, ": cannot take ", py::repr(v).cast<std::string>(), ": ", err.what()));
    }
  }
  return msg;
}

py::dict to_dict(const std::string& name, const py::object& msg) {
  py::dict d;
  for (const std::string& f : entry(name).fields) d[f.c_str()] = msg.attr(f.c_str());
  return d;
}

}  // namespace

void bind_dbw(py::module_& m) {
  py::enum_<BrakeCmdType>(m, "BrakeCmdType")
      .value("NONE", BrakeCmdType::kNone).value("PEDAL", BrakeCmdType::kPedal)
      .value("PERCENT", BrakeCmdType::kPercent).value("TORQUE", BrakeCmdType::kTorque)
      .value("TORQUE_RQ", BrakeCmdType::kTorqueRq).value("DECEL", BrakeCmdType::kDecel);
  py::enum_<ThrottleCmdType>(m, "ThrottleCmdType")
      .value("NONE", ThrottleCmdType::kNone).value("PEDAL", ThrottleCmdType::kPedal)
      .value("PERCENT", ThrottleCmdType::kPercent);
  py::enum_<SteerCmdType>(m, "SteerCmdType")
      .value("ANGLE", SteerCmdType::kAngle).value("TORQUE", SteerCmdType::kTorque);
  py::enum_<Gear>(m, "Gear")
      .value("NONE", Gear::kNone).value("PARK", Gear::kPark).value("REVERSE", Gear::kReverse)
      .value("NEUTRAL", Gear::kNeutral).value("DRIVE", Gear::kDrive).value("LOW", Gear::kLow);
  py::enum_<GearReject>(m, "GearReject")
      .value("NONE", GearReject::kNone).value("SHIFT_IN_PROGRESS", GearReject::kShiftInProgress)
      .value("OVERRIDE", GearReject::kOverride).value("VEHICLE", GearReject::kVehicle)
      .value("UNSUPPORTED", GearReject::kUnsupported).value("FAULT", GearReject::kFault);
  py::enum_<TurnSignal>(m, "TurnSignal")
      .value("NONE", TurnSignal::kNone).value("LEFT", TurnSignal::kLeft).value("RIGHT", TurnSignal::kRight)
      .value("NOT_USED", TurnSignal::kNotUsed);

  MessageBinder<BrakeCmd>(m, "BrakeCmd")
      .field("pcmd", &BrakeCmd::pcmd, "unit set by cmd_type: fraction 0..1, N-m, or m/s^2")
      .field("cmd_type", &BrakeCmd::cmd_type).field("en", &BrakeCmd::en).field("clear", &BrakeCmd::clear)
      .field("ignore", &BrakeCmd::ignore).field("count", &BrakeCmd::count);
  MessageBinder<BrakeReport>(m, "BrakeReport")
      .field("pi", &BrakeReport::pi).field("pc", &BrakeReport::pc).field("po", &BrakeReport::po)
      .field("btype", &BrakeReport::btype).field("wdcbrk", &BrakeReport::wdcbrk)
      .field("wdcsrc", &BrakeReport::wdcsrc).field("enabled", &BrakeReport::enabled)
      .field("override", &BrakeReport::override).field("driver", &BrakeReport::driver)
      .field("fltwdc", &BrakeReport::fltwdc).field("flt1", &BrakeReport::flt1).field("flt2", &BrakeReport::flt2)
      .field("fltpwr", &BrakeReport::fltpwr).field("tmout", &BrakeReport::tmout);
  MessageBinder<ThrottleCmd>(m, "ThrottleCmd")
      .field("pcmd", &ThrottleCmd::pcmd, "fraction 0..1").field("cmd_type", &ThrottleCmd::cmd_type)
      .field("en", &ThrottleCmd::en).field("clear", &ThrottleCmd::clear).field("ignore", &ThrottleCmd::ignore)
      .field("count", &ThrottleCmd::count);
  MessageBinder<ThrottleReport>(m, "ThrottleReport")
      .field("pi", &ThrottleReport::pi).field("pc", &ThrottleReport::pc).field("po", &ThrottleReport::po)
      .field("wdcsrc", &ThrottleReport::wdcsrc).field("enabled", &ThrottleReport::enabled)
      .field("override", &ThrottleReport::override).field("driver", &ThrottleReport::driver)
      .field("fltwdc", &ThrottleReport::fltwdc).field("flt1", &ThrottleReport::flt1)
      .field("flt2", &ThrottleReport::flt2).field("fltpwr", &ThrottleReport::fltpwr)
      .field("tmout", &ThrottleReport::tmout);
  MessageBinder<SteeringCmd>(m, "SteeringCmd")
      .field("scmd", &SteeringCmd::scmd, "deg (angle mode) or N-m (torque mode), left positive")
      .field("en", &SteeringCmd::en).field("clear", &SteeringCmd::clear).field("ignore", &SteeringCmd::ignore)
      .field("quiet", &SteeringCmd::quiet).field("cmd_type", &SteeringCmd::cmd_type)
      .field("svel_degps", &SteeringCmd::svel_degps).field("count", &SteeringCmd::count);
  MessageBinder<SteeringReport>(m, "SteeringReport")
      .field("angle_deg", &SteeringReport::angle_deg).field("cmd", &SteeringReport::cmd)
      .field("tmode", &SteeringReport::tmode).field("speed_kph", &SteeringReport::speed_kph)
      .field("torque_nm", &SteeringReport::torque_nm).field("en", &SteeringReport::en)
      .field("override", &SteeringReport::override).field("fltpwr", &SteeringReport::fltpwr)
      .field("fltwdc", &SteeringReport::fltwdc).field("flt1", &SteeringReport::flt1)
      .field("flt2", &SteeringReport::flt2).field("fltcal", &SteeringReport::fltcal)
      .field("tmout", &SteeringReport::tmout);
  MessageBinder<GearCmd>(m, "GearCmd").field("gcmd", &GearCmd::gcmd).field("clear", &GearCmd::clear);
  MessageBinder<GearReport>(m, "GearReport")
      .field("state", &GearReport::state).field("override", &GearReport::override)
      .field("cmd", &GearReport::cmd).field("fltbus", &GearReport::fltbus)
      .field("reject", &GearReport::reject).field("ready", &GearReport::ready);
  MessageBinder<TurnSignalCmd>(m, "TurnSignalCmd").field("trncmd", &TurnSignalCmd::trncmd);
  MessageBinder<MiscReport>(m, "MiscReport")
      .field("trnstat", &MiscReport::trnstat).field("res", &MiscReport::res).field("cncl", &MiscReport::cncl)
      .field("onoff", &MiscReport::onoff).field("sinc", &MiscReport::sinc).field("sdec", &MiscReport::sdec)
      .field("ginc", &MiscReport::ginc).field("gdec", &MiscReport::gdec).field("fltbus", &MiscReport::fltbus)
      .field("ldok", &MiscReport::ldok).field("ldup", &MiscReport::ldup).field("lddwn", &MiscReport::lddwn)
      .field("ldlft", &MiscReport::ldlft).field("ldrht", &MiscReport::ldrht)
      .field("ccmode", &MiscReport::ccmode);
  MessageBinder<WheelSpeedReport>(m, "WheelSpeedReport")
      .field("fl_radps", &WheelSpeedReport::fl_radps).field("fr_radps", &WheelSpeedReport::fr_radps)
      .field("rl_radps", &WheelSpeedReport::rl_radps).field("rr_radps", &WheelSpeedReport::rr_radps);
  MessageBinder<WheelPositionReport>(m, "WheelPositionReport")
      .field("fl", &WheelPositionReport::fl).field("fr", &WheelPositionReport::fr)
      .field("rl", &WheelPositionReport::rl).field("rr", &WheelPositionReport::rr);
  MessageBinder<BrakeInfoReport>(m, "BrakeInfoReport")
      .field("brktrqr_nm", &BrakeInfoReport::brktrqr_nm).field("brktrqr_valid", &BrakeInfoReport::brktrqr_valid)
      .field("brktrqa_nm", &BrakeInfoReport::brktrqa_nm).field("brktrqa_valid", &BrakeInfoReport::brktrqa_valid)
      .field("bpedpc_pct", &BrakeInfoReport::bpedpc_pct).field("brkprsr_bar", &BrakeInfoReport::brkprsr_bar)
      .field("statnry", &BrakeInfoReport::statnry);
  MessageBinder<ThrottleInfoReport>(m, "ThrottleInfoReport")
      .field("axltrq_nm", &ThrottleInfoReport::axltrq_nm).field("apedpc_pct", &ThrottleInfoReport::apedpc_pct);
  MessageBinder<UlcCmd>(m, "UlcCmd")
      .field("lin_vel_mps", &UlcCmd::lin_vel_mps)
      .field("yaw_cmd", &UlcCmd::yaw_cmd, "rad/s (curv False) or 1/m (curv True)")
      .field("curv", &UlcCmd::curv).field("park", &UlcCmd::park).field("shift", &UlcCmd::shift)
      .field("steer", &UlcCmd::steer).field("pedals", &UlcCmd::pedals).field("clear", &UlcCmd::clear);
  MessageBinder<UlcCfg>(m, "UlcCfg")
      .field("lin_accel_mps2", &UlcCfg::lin_accel_mps2).field("lin_decel_mps2", &UlcCfg::lin_decel_mps2)
      .field("lat_accel_mps2", &UlcCfg::lat_accel_mps2).field("ang_accel_radps2", &UlcCfg::ang_accel_radps2);
  MessageBinder<UlcReport>(m, "UlcReport")
      .field("speed_ref_mps", &UlcReport::speed_ref_mps).field("tmout", &UlcReport::tmout)
      .field("pedals", &UlcReport::pedals).field("mode", &UlcReport::mode)
      .field("speed_meas_mps", &UlcReport::speed_meas_mps).field("override", &UlcReport::override)
      .field("steer", &UlcReport::steer).field("curv", &UlcReport::curv)
      .field("accel_ref_mps2", &UlcReport::accel_ref_mps2).field("accel_meas_mps2", &UlcReport::accel_meas_mps2)
      .field("max_ang_deg", &UlcReport::max_ang_deg).field("max_rate_degps", &UlcReport::max_rate_degps)
      .field("pre_st", &UlcReport::pre_st).field("pre_pd", &UlcReport::pre_pd);
  MessageBinder<License>(m, "License")
      .field("mux", &License::mux).field("ready", &License::ready).field("trial", &License::trial)
      .field("expired", &License::expired).field("feature_enabled", &License::feature_enabled)
      .field("feature_trial", &License::feature_trial).field("trials_used", &License::trials_used)
      .field("trials_remaining", &License::trials_remaining).field("bytes", &License::bytes);
  MessageBinder<Version>(m, "Version")
      .field("module", &Version::module).field("platform", &Version::platform).field("major", &Version::major)
      .field("minor", &Version::minor).field("build", &Version::build);

  m.def("message_names", [] {
    std::vector<std::string> names;
    names.reserve(kDescriptors.size());
    for (const MessageDescriptor& d : kDescriptors) names.emplace_back(d.name);
    return names;
  }, "Every message name, in identifier order.");
  m.def("message_fields", [](const std::string& name) { return entry(name).fields; },
        py::arg("name"), "The fields of a message, as encode() takes them and decode() returns them.");
  m.def("message_id", [](const std::string& name) { return entry(name).id; }, py::arg("name"),
        "The 11-bit identifier of a message.");
  m.def("message_name", [](std::uint32_t can_id) -> py::object {
    const MessageDescriptor* d = find_descriptor(can_id);
    if (d == nullptr) return py::none();
    return py::str(d->name);
  }, py::arg("can_id"), "The message name of an identifier, or None when the protocol has none.");

  m.def("encode", [](const std::string& name, const py::dict& fields, bool saturate) {
    const MessageEntry& e = entry(name);
    return e.encode(message_from(name, fields), saturate);
  }, py::arg("name"), py::arg("fields"), py::arg("saturate") = false,
     "The payload of message `name` from a dict of its fields (the rest default to 0 / False). "
     "ValueError for a NaN, or a value outside its field's range unless saturate=True.");
  m.def("encode_message", [](const py::object& msg, bool saturate) {
    const std::string name = py::str(msg.get_type().attr("__name__"));
    const MessageEntry& e = entry(name);
    if (!py::isinstance(msg, e.cls)) throw py::type_error("not a message object: " + name);
    return e.encode(msg, saturate);
  }, py::arg("msg"), py::arg("saturate") = false, "The payload of a message object (e.g. ulc.UlcCmd()).");
  m.def("decode", [](const std::string& name, const py::bytes& data) {
    const MessageEntry& e = entry(name);
    return to_dict(name, e.decode(make_frame(e.id, data)));
  }, py::arg("name"), py::arg("data"),
     "The fields of message `name` decoded from its payload. ValueError naming the reason (and "
     "the field) when the codec rejects the frame.");
  m.def("decode_message", [](const std::string& name, const py::bytes& data) {
    const MessageEntry& e = entry(name);
    return e.decode(make_frame(e.id, data));
  }, py::arg("name"), py::arg("data"), "Like decode(), as a message object.");
  m.def("decode_signals", [](std::uint32_t can_id, const py::bytes& data) {
    const FrameSignals s = decode_signals(make_frame(can_id, data));
    if (!s.status.ok()) {
      throw py::value_error(hex_id(can_id) + ": frame rejected, " + to_string(s.status.error) +
                            (s.status.field != nullptr ? std::string(" in field ") + s.status.field : std::string()));
    }
    py::dict d;
    for (const Signal& x : s) d[x.name] = x.value;
    return py::make_tuple(s.descriptor->name, d);
  }, py::arg("can_id"), py::arg("data"),
     "(message name, {signal: value}) with the spec's signal names and units, as ulc_decode "
     "prints them. ValueError for an unknown id or a rejected frame.");
}

}  // namespace ulc::python

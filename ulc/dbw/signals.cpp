#include "ulc/dbw/signals.hpp"

#include <cstdint>
#include <type_traits>

#include "ulc/dbw/fields.hpp"

namespace ulc::dbw {

namespace {

namespace L = fields::layout;

/// Pedal fractions are unitless (0..1); the other brake command types have a unit.
const char* brake_pcmd_unit(BrakeCmdType t) {
  switch (t) {
    case BrakeCmdType::kTorque:
    case BrakeCmdType::kTorqueRq: return "N-m";
    case BrakeCmdType::kDecel: return "m/s^2";
    default: return "";
  }
}

const char* label(BrakeCmdType t) {
  switch (t) {
    case BrakeCmdType::kNone: return "NONE";
    case BrakeCmdType::kPedal: return "PEDAL";
    case BrakeCmdType::kPercent: return "PERCENT";
    case BrakeCmdType::kTorque: return "TORQUE";
    case BrakeCmdType::kTorqueRq: return "TORQUE_RQ";
    case BrakeCmdType::kDecel: return "DECEL";
  }
  return nullptr;
}
const char* label(ThrottleCmdType t) {
  switch (t) {
    case ThrottleCmdType::kNone: return "NONE";
    case ThrottleCmdType::kPedal: return "PEDAL";
    case ThrottleCmdType::kPercent: return "PERCENT";
  }
  return nullptr;
}
const char* label(SteerCmdType t) { return t == SteerCmdType::kAngle ? "ANGLE" : "TORQUE"; }
const char* label(Gear g) {
  switch (g) {
    case Gear::kNone: return "NONE";
    case Gear::kPark: return "PARK";
    case Gear::kReverse: return "REVERSE";
    case Gear::kNeutral: return "NEUTRAL";
    case Gear::kDrive: return "DRIVE";
    case Gear::kLow: return "LOW";
  }
  return nullptr;
}
const char* label(GearReject r) {
  switch (r) {
    case GearReject::kNone: return "NONE";
    case GearReject::kShiftInProgress: return "SHIFT_IN_PROGRESS";
    case GearReject::kOverride: return "OVERRIDE";
    case GearReject::kVehicle: return "VEHICLE";
    case GearReject::kUnsupported: return "UNSUPPORTED";
    case GearReject::kFault: return "FAULT";
  }
  return nullptr;
}
const char* label(TurnSignal t) {
  switch (t) {
    case TurnSignal::kNone: return "NONE";
    case TurnSignal::kLeft: return "LEFT";
    case TurnSignal::kRight: return "RIGHT";
    case TurnSignal::kNotUsed: return "NOT_USED";
  }
  return nullptr;
}

class List {
 public:
  explicit List(FrameSignals& out) : out_(out) {}
  void add(const char* name, double value, const char* unit, const char* note = nullptr) {
    push(Signal{name, value, unit, false, note});
  }
  template <class B>
  void add_flag(const char* name, B value) {
    static_assert(std::is_same_v<B, bool>, "only one-bit signals are flags");
    push(Signal{name, value ? 1.0 : 0.0, "", true, nullptr});
  }
  void add_int(const char* name, std::int64_t value) { add(name, static_cast<double>(value), ""); }
  template <class E>
  void add_enum(const char* name, E value) {
    push(Signal{name, static_cast<double>(static_cast<std::uint8_t>(value)), "", false, nullptr, label(value)});
  }

 private:
  void push(const Signal& s) {
    if (out_.count < kMaxSignals) out_.signals[out_.count++] = s;
  }

  FrameSignals& out_;
};

void list(List& l, const CanFrame&, const BrakeCmd& m) {
  if (m.cmd_type != BrakeCmdType::kNone) l.add("PCMD", m.pcmd, brake_pcmd_unit(m.cmd_type));
  l.add_enum("CMD_TYPE", m.cmd_type);
  l.add_flag("EN", m.en);
  l.add_flag("CLEAR", m.clear);
  l.add_flag("IGNORE", m.ignore);
  l.add_int("COUNT", m.count);
}

void list(List& l, const CanFrame&, const BrakeReport& m) {
  l.add("PI", m.pi, m.btype == 0 ? "" : "N-m");
  l.add("PC", m.pc, m.btype == 0 ? "" : "m/s^2");
  l.add("PO", m.po, m.btype == 0 ? "" : "m/s^2");
  l.add_int("BTYPE", m.btype);
  l.add_flag("WDCBRK", m.wdcbrk);
  l.add_int("WDCSRC", m.wdcsrc);
  l.add_flag("ENABLED", m.enabled);
  l.add_flag("OVERRIDE", m.override);
  l.add_flag("DRIVER", m.driver);
  l.add_flag("FLTWDC", m.fltwdc);
  l.add_flag("FLT1", m.flt1);
  l.add_flag("FLT2", m.flt2);
  l.add_flag("FLTPWR", m.fltpwr);
  l.add_flag("TMOUT", m.tmout);
}

void list(List& l, const CanFrame&, const ThrottleCmd& m) {
  if (m.cmd_type != ThrottleCmdType::kNone) l.add("PCMD", m.pcmd, "");
  l.add_enum("CMD_TYPE", m.cmd_type);
  l.add_flag("EN", m.en);
  l.add_flag("CLEAR", m.clear);
  l.add_flag("IGNORE", m.ignore);
  l.add_int("COUNT", m.count);
}

void list(List& l, const CanFrame&, const ThrottleReport& m) {
  l.add("PI", m.pi, "");
  l.add("PC", m.pc, "");
  l.add("PO", m.po, "");
  l.add_int("WDCSRC", m.wdcsrc);
  l.add_flag("ENABLED", m.enabled);
  l.add_flag("OVERRIDE", m.override);
  l.add_flag("DRIVER", m.driver);
  l.add_flag("FLTWDC", m.fltwdc);
  l.add_flag("FLT1", m.flt1);
  l.add_flag("FLT2", m.flt2);
  l.add_flag("FLTPWR", m.fltpwr);
  l.add_flag("TMOUT", m.tmout);
}

void list(List& l, const CanFrame& f, const SteeringCmd& m) {
  l.add("SCMD", m.scmd, m.cmd_type == SteerCmdType::kAngle ? "deg" : "N-m");
  l.add_flag("EN", m.en);
  l.add_flag("CLEAR", m.clear);
  l.add_flag("IGNORE", m.ignore);
  l.add_flag("QUIET", m.quiet);
  l.add_enum("CMD_TYPE", m.cmd_type);
  const bool no_limit = fields::get(fields::load(f), L::kSvel.bits) == 0;
  l.add("SVEL", m.svel_degps, "deg/s", no_limit ? "no limit" : nullptr);
  l.add_int("COUNT", m.count);
}

void list(List& l, const CanFrame&, const SteeringReport& m) {
  l.add("ANGLE", m.angle_deg, "deg");
  l.add("CMD", m.cmd, m.tmode ? "N-m" : "deg");
  l.add_flag("TMODE", m.tmode);
  l.add("SPEED", m.speed_kph, "km/h");
  l.add("TORQUE", m.torque_nm, "N-m");
  l.add_flag("EN", m.en);
  l.add_flag("OVERRIDE", m.override);
  l.add_flag("FLTPWR", m.fltpwr);
  l.add_flag("FLTWDC", m.fltwdc);
  l.add_flag("FLT1", m.flt1);
  l.add_flag("FLT2", m.flt2);
  l.add_flag("FLTCAL", m.fltcal);
  l.add_flag("TMOUT", m.tmout);
}

void list(List& l, const CanFrame&, const GearCmd& m) {
  l.add_enum("GCMD", m.gcmd);
  l.add_flag("CLEAR", m.clear);
}

void list(List& l, const CanFrame&, const GearReport& m) {
  l.add_enum("STATE", m.state);
  l.add_flag("OVERRIDE", m.override);
  l.add_enum("CMD", m.cmd);
  l.add_flag("FLTBUS", m.fltbus);
  l.add_enum("REJECT", m.reject);
  l.add_flag("READY", m.ready);
}

void list(List& l, const CanFrame&, const TurnSignalCmd& m) { l.add_enum("TRNCMD", m.trncmd); }

void list(List& l, const CanFrame&, const MiscReport& m) {
  l.add_enum("TRNSTAT", m.trnstat);
  l.add_flag("RES", m.res);
  l.add_flag("CNCL", m.cncl);
  l.add_flag("ONOFF", m.onoff);
  l.add_flag("SINC", m.sinc);
  l.add_flag("SDEC", m.sdec);
  l.add_flag("GINC", m.ginc);
  l.add_flag("GDEC", m.gdec);
  l.add_flag("FLTBUS", m.fltbus);
  l.add_flag("LDOK", m.ldok);
  l.add_flag("LDUP", m.ldup);
  l.add_flag("LDDWN", m.lddwn);
  l.add_flag("LDLFT", m.ldlft);
  l.add_flag("LDRHT", m.ldrht);
  l.add_flag("CCMODE", m.ccmode);
}

void list(List& l, const CanFrame&, const WheelSpeedReport& m) {
  l.add("FL", m.fl_radps, "rad/s");
  l.add("FR", m.fr_radps, "rad/s");
  l.add("RL", m.rl_radps, "rad/s");
  l.add("RR", m.rr_radps, "rad/s");
}

void list(List& l, const CanFrame&, const WheelPositionReport& m) {
  l.add_int("FL", m.fl);
  l.add_int("FR", m.fr);
  l.add_int("RL", m.rl);
  l.add_int("RR", m.rr);
}

void list(List& l, const CanFrame&, const BrakeInfoReport& m) {
  // An invalid torque lists the wire's 0xFFF times its scale, marked invalid.
  const double invalid_nm = L::kBrktrqr.scale.value(L::kBrakeTorqueInvalid);
  l.add("BRKTRQR", m.brktrqr_valid ? m.brktrqr_nm : invalid_nm, "N-m", m.brktrqr_valid ? nullptr : "invalid");
  l.add("BRKTRQA", m.brktrqa_valid ? m.brktrqa_nm : invalid_nm, "N-m", m.brktrqa_valid ? nullptr : "invalid");
  l.add("BPEDPC", m.bpedpc_pct, "%");
  l.add("BRKPRSR", m.brkprsr_bar, "bar");
  l.add_flag("STATNRY", m.statnry);
}

void list(List& l, const CanFrame&, const ThrottleInfoReport& m) {
  l.add("AXLTRQ", m.axltrq_nm, "N-m");
  l.add("APEDPC", m.apedpc_pct, "%");
}

void list(List& l, const CanFrame&, const UlcCmd& m) {
  l.add("LIN_VEL", m.lin_vel_mps, "m/s");
  l.add("YAW_CMD", m.yaw_cmd, m.curv ? "1/m" : "rad/s");
  l.add_flag("CURV", m.curv);
  l.add_flag("PARK", m.park);
  l.add_flag("SHIFT", m.shift);
  l.add_flag("STEER", m.steer);
  l.add_flag("PEDALS", m.pedals);
  l.add_flag("CLEAR", m.clear);
}

void list(List& l, const CanFrame&, const UlcCfg& m) {
  l.add("LIN_ACCEL", m.lin_accel_mps2, "m/s^2");
  l.add("LIN_DECEL", m.lin_decel_mps2, "m/s^2");
  l.add("LAT_ACCEL", m.lat_accel_mps2, "m/s^2");
  l.add("ANG_ACCEL", m.ang_accel_radps2, "rad/s^2");
}

void list(List& l, const CanFrame&, const UlcReport& m) {
  l.add("SPEED_REF", m.speed_ref_mps, "m/s");
  l.add_flag("TMOUT", m.tmout);
  l.add_flag("PEDALS", m.pedals);
  l.add_flag("MODE", m.mode);
  l.add("SPEED_MEAS", m.speed_meas_mps, "m/s");
  l.add_flag("OVERRIDE", m.override);
  l.add_flag("STEER", m.steer);
  l.add_flag("CURV", m.curv);
  l.add("ACCEL_REF", m.accel_ref_mps2, "m/s^2");
  l.add("ACCEL_MEAS", m.accel_meas_mps2, "m/s^2");
  l.add("MAX_ANG", m.max_ang_deg, "deg");
  l.add("MAX_RATE", m.max_rate_degps, "deg/s");
  l.add_flag("PRE_ST", m.pre_st);
  l.add_flag("PRE_PD", m.pre_pd);
}

constexpr const char* kMacNames[] = {"MAC0", "MAC1", "MAC2", "MAC3", "MAC4", "MAC5"};
constexpr const char* kDateNames[] = {"DATE0", "DATE1", "DATE2", "DATE3", "DATE4",
                                      "DATE5", "DATE6", "DATE7", "DATE8", "DATE9"};
constexpr const char* kVinNames[] = {"VIN00", "VIN01", "VIN02", "VIN03", "VIN04", "VIN05",
                                     "VIN06", "VIN07", "VIN08", "VIN09", "VIN10", "VIN11",
                                     "VIN12", "VIN13", "VIN14", "VIN15", "VIN16"};

void list(List& l, const CanFrame&, const License& m) {
  l.add_int("MUX", m.mux);
  l.add_flag("READY", m.ready);
  l.add_flag("TRIAL", m.trial);
  l.add_flag("EXPIRED", m.expired);
  const char* const* names = nullptr;
  const char* unit = "char";  // VIN and date characters; MAC bytes are plain numbers
  unsigned first = 0;
  switch (m.mux) {
    case license_mux::kFeatureBase:
      l.add_flag("ENABLED", m.feature_enabled);
      l.add_flag("FEATURE_TRIAL", m.feature_trial);
      l.add_int("TRIALS_USED", m.trials_used);
      l.add_int("TRIALS_REMAINING", m.trials_remaining);
      return;
    case license_mux::kMac: names = kMacNames; unit = ""; break;
    case license_mux::kDate0: names = kDateNames; break;
    case license_mux::kDate1: names = kDateNames; first = 6; break;
    case license_mux::kVin0: names = kVinNames; break;
    case license_mux::kVin1: names = kVinNames; first = 6; break;
    case license_mux::kVin2: names = kVinNames; first = 12; break;
    default: return;
  }
  const fields::LicensePage* page = fields::license_page_layout(m.mux);
  if (page == nullptr) return;  // decode() accepts only MUX values that have a layout
  for (unsigned i = 0; i < page->count; ++i) l.add(names[first + i], static_cast<double>(m.bytes[i]), unit);
}

void list(List& l, const CanFrame&, const Version& m) {
  l.add_int("MODULE", m.module);
  l.add_int("PLATFORM", m.platform);
  l.add_int("MAJOR", m.major);
  l.add_int("MINOR", m.minor);
  l.add_int("BUILD", m.build);
}

template <class Msg>
void decode_into(const CanFrame& frame, FrameSignals& out) {
  Msg m;
  out.status = decode(frame, m);
  if (!out.status.ok()) return;
  List l(out);
  list(l, frame, m);
}

}  // namespace

FrameSignals decode_signals(const CanFrame& frame) {
  FrameSignals out;
  if (frame.error) {
    out.status.error = DecodeError::kErrorFrame;
    return out;
  }
  if (frame.extended) {
    out.status.error = DecodeError::kExtendedFrame;
    return out;
  }
  out.descriptor = find_descriptor(frame.id);
  if (out.descriptor == nullptr) {
    out.status.error = DecodeError::kUnknownId;
    return out;
  }
  switch (frame.id) {
    case id::kBrakeCmd: decode_into<BrakeCmd>(frame, out); break;
    case id::kBrakeReport: decode_into<BrakeReport>(frame, out); break;
    case id::kThrottleCmd: decode_into<ThrottleCmd>(frame, out); break;
    case id::kThrottleReport: decode_into<ThrottleReport>(frame, out); break;
    case id::kSteeringCmd: decode_into<SteeringCmd>(frame, out); break;
    case id::kSteeringReport: decode_into<SteeringReport>(frame, out); break;
    case id::kGearCmd: decode_into<GearCmd>(frame, out); break;
    case id::kGearReport: decode_into<GearReport>(frame, out); break;
    case id::kTurnSignalCmd: decode_into<TurnSignalCmd>(frame, out); break;
    case id::kMiscReport: decode_into<MiscReport>(frame, out); break;
    case id::kWheelSpeedReport: decode_into<WheelSpeedReport>(frame, out); break;
    case id::kWheelPositionReport: decode_into<WheelPositionReport>(frame, out); break;
    case id::kBrakeInfoReport: decode_into<BrakeInfoReport>(frame, out); break;
    case id::kThrottleInfoReport: decode_into<ThrottleInfoReport>(frame, out); break;
    case id::kUlcCmd: decode_into<UlcCmd>(frame, out); break;
    case id::kUlcCfg: decode_into<UlcCfg>(frame, out); break;
    case id::kUlcReport: decode_into<UlcReport>(frame, out); break;
    case id::kLicense: decode_into<License>(frame, out); break;
    case id::kVersion: decode_into<Version>(frame, out); break;
    default: out.status.error = DecodeError::kUnknownId; break;
  }
  return out;
}

}  // namespace ulc::dbw

#include "ulc/dbw/signals.hpp"

#include "ulc/dbw/fields.hpp"

namespace ulc::dbw {

namespace {

namespace L = fields::layout;

class List {
 public:
  explicit List(FrameSignals& out) : out_(out) {}
  void add(const char* name, double value, const char* note = nullptr) {
    if (out_.count < kMaxSignals) out_.signals[out_.count++] = Signal{name, value, note};
  }
  void add(const char* name, bool value) { add(name, value ? 1.0 : 0.0); }
  template <class E>
  void add_enum(const char* name, E value) {
    add(name, static_cast<double>(static_cast<std::uint8_t>(value)));
  }

 private:
  FrameSignals& out_;
};

void list(List& l, const CanFrame&, const BrakeCmd& m) {
  if (m.cmd_type != BrakeCmdType::kNone) l.add("PCMD", m.pcmd);
  l.add_enum("CMD_TYPE", m.cmd_type);
  l.add("EN", m.en);
  l.add("CLEAR", m.clear);
  l.add("IGNORE", m.ignore);
  l.add("COUNT", static_cast<double>(m.count));
}

void list(List& l, const CanFrame&, const BrakeReport& m) {
  l.add("PI", m.pi);
  l.add("PC", m.pc);
  l.add("PO", m.po);
  l.add("BTYPE", static_cast<double>(m.btype));
  l.add("WDCBRK", m.wdcbrk);
  l.add("WDCSRC", static_cast<double>(m.wdcsrc));
  l.add("ENABLED", m.enabled);
  l.add("OVERRIDE", m.override);
  l.add("DRIVER", m.driver);
  l.add("FLTWDC", m.fltwdc);
  l.add("FLT1", m.flt1);
  l.add("FLT2", m.flt2);
  l.add("FLTPWR", m.fltpwr);
  l.add("TMOUT", m.tmout);
}

void list(List& l, const CanFrame&, const ThrottleCmd& m) {
  if (m.cmd_type != ThrottleCmdType::kNone) l.add("PCMD", m.pcmd);
  l.add_enum("CMD_TYPE", m.cmd_type);
  l.add("EN", m.en);
  l.add("CLEAR", m.clear);
  l.add("IGNORE", m.ignore);
  l.add("COUNT", static_cast<double>(m.count));
}

void list(List& l, const CanFrame&, const ThrottleReport& m) {
  l.add("PI", m.pi);
  l.add("PC", m.pc);
  l.add("PO", m.po);
  l.add("WDCSRC", static_cast<double>(m.wdcsrc));
  l.add("ENABLED", m.enabled);
  l.add("OVERRIDE", m.override);
  l.add("DRIVER", m.driver);
  l.add("FLTWDC", m.fltwdc);
  l.add("FLT1", m.flt1);
  l.add("FLT2", m.flt2);
  l.add("FLTPWR", m.fltpwr);
  l.add("TMOUT", m.tmout);
}

void list(List& l, const CanFrame& f, const SteeringCmd& m) {
  l.add("SCMD", m.scmd);
  l.add("EN", m.en);
  l.add("CLEAR", m.clear);
  l.add("IGNORE", m.ignore);
  l.add("QUIET", m.quiet);
  l.add_enum("CMD_TYPE", m.cmd_type);
  const bool no_limit = fields::get(fields::load(f), L::kSvel.bits) == 0;
  l.add("SVEL", m.svel_degps, no_limit ? "no limit" : nullptr);
  l.add("COUNT", static_cast<double>(m.count));
}

void list(List& l, const CanFrame&, const SteeringReport& m) {
  l.add("ANGLE", m.angle_deg);
  l.add("CMD", m.cmd);
  l.add("TMODE", m.tmode);
  l.add("SPEED", m.speed_kph);
  l.add("TORQUE", m.torque_nm);
  l.add("EN", m.en);
  l.add("OVERRIDE", m.override);
  l.add("FLTPWR", m.fltpwr);
  l.add("FLTWDC", m.fltwdc);
  l.add("FLT1", m.flt1);
  l.add("FLT2", m.flt2);
  l.add("FLTCAL", m.fltcal);
  l.add("TMOUT", m.tmout);
}

void list(List& l, const CanFrame&, const GearCmd& m) {
  l.add_enum("GCMD", m.gcmd);
  l.add("CLEAR", m.clear);
}

void list(List& l, const CanFrame&, const GearReport& m) {
  l.add_enum("STATE", m.state);
  l.add("OVERRIDE", m.override);
  l.add_enum("CMD", m.cmd);
  l.add("FLTBUS", m.fltbus);
  l.add_enum("REJECT", m.reject);
  l.add("READY", m.ready);
}

void list(List& l, const CanFrame&, const TurnSignalCmd& m) { l.add_enum("TRNCMD", m.trncmd); }

void list(List& l, const CanFrame&, const MiscReport& m) {
  l.add_enum("TRNSTAT", m.trnstat);
  l.add("RES", m.res);
  l.add("CNCL", m.cncl);
  l.add("ONOFF", m.onoff);
  l.add("SINC", m.sinc);
  l.add("SDEC", m.sdec);
  l.add("GINC", m.ginc);
  l.add("GDEC", m.gdec);
  l.add("FLTBUS", m.fltbus);
  l.add("LDOK", m.ldok);
  l.add("LDUP", m.ldup);
  l.add("LDDWN", m.lddwn);
  l.add("LDLFT", m.ldlft);
  l.add("LDRHT", m.ldrht);
  l.add("CCMODE", m.ccmode);
}

void list(List& l, const CanFrame&, const WheelSpeedReport& m) {
  l.add("FL", m.fl_radps);
  l.add("FR", m.fr_radps);
  l.add("RL", m.rl_radps);
  l.add("RR", m.rr_radps);
}

void list(List& l, const CanFrame&, const WheelPositionReport& m) {
  l.add("FL", static_cast<double>(m.fl));
  l.add("FR", static_cast<double>(m.fr));
  l.add("RL", static_cast<double>(m.rl));
  l.add("RR", static_cast<double>(m.rr));
}

void list(List& l, const CanFrame&, const BrakeInfoReport& m) {
  // An invalid torque lists the wire's 0xFFF times its scale, marked invalid.
  const double invalid_nm = L::kBrktrqr.scale.value(L::kBrakeTorqueInvalid);
  l.add("BRKTRQR", m.brktrqr_valid ? m.brktrqr_nm : invalid_nm, m.brktrqr_valid ? nullptr : "invalid");
  l.add("BRKTRQA", m.brktrqa_valid ? m.brktrqa_nm : invalid_nm, m.brktrqa_valid ? nullptr : "invalid");
  l.add("BPEDPC", m.bpedpc_pct);
  l.add("BRKPRSR", m.brkprsr_bar);
  l.add("STATNRY", m.statnry);
}

void list(List& l, const CanFrame&, const ThrottleInfoReport& m) {
  l.add("AXLTRQ", m.axltrq_nm);
  l.add("APEDPC", m.apedpc_pct);
}

void list(List& l, const CanFrame&, const UlcCmd& m) {
  l.add("LIN_VEL", m.lin_vel_mps);
  l.add("YAW_CMD", m.yaw_cmd);
  l.add("CURV", m.curv);
  l.add("PARK", m.park);
  l.add("SHIFT", m.shift);
  l.add("STEER", m.steer);
  l.add("PEDALS", m.pedals);
  l.add("CLEAR", m.clear);
}

void list(List& l, const CanFrame&, const UlcCfg& m) {
  l.add("LIN_ACCEL", m.lin_accel_mps2);
  l.add("LIN_DECEL", m.lin_decel_mps2);
  l.add("LAT_ACCEL", m.lat_accel_mps2);
  l.add("ANG_ACCEL", m.ang_accel_radps2);
}

void list(List& l, const CanFrame&, const UlcReport& m) {
  l.add("SPEED_REF", m.speed_ref_mps);
  l.add("TMOUT", m.tmout);
  l.add("PEDALS", m.pedals);
  l.add("MODE", m.mode);
  l.add("SPEED_MEAS", m.speed_meas_mps);
  l.add("OVERRIDE", m.override);
  l.add("STEER", m.steer);
  l.add("CURV", m.curv);
  l.add("ACCEL_REF", m.accel_ref_mps2);
  l.add("ACCEL_MEAS", m.accel_meas_mps2);
  l.add("MAX_ANG", m.max_ang_deg);
  l.add("MAX_RATE", m.max_rate_degps);
  l.add("PRE_ST", m.pre_st);
  l.add("PRE_PD", m.pre_pd);
}

constexpr const char* kMacNames[] = {"MAC0", "MAC1", "MAC2", "MAC3", "MAC4", "MAC5"};
constexpr const char* kDateNames[] = {"DATE0", "DATE1", "DATE2", "DATE3", "DATE4",
                                      "DATE5", "DATE6", "DATE7", "DATE8", "DATE9"};
constexpr const char* kVinNames[] = {"VIN00", "VIN01", "VIN02", "VIN03", "VIN04", "VIN05",
                                     "VIN06", "VIN07", "VIN08", "VIN09", "VIN10", "VIN11",
                                     "VIN12", "VIN13", "VIN14", "VIN15", "VIN16"};

void list(List& l, const CanFrame&, const License& m) {
  l.add("MUX", static_cast<double>(m.mux));
  l.add("READY", m.ready);
  l.add("TRIAL", m.trial);
  l.add("EXPIRED", m.expired);
  const char* const* names = nullptr;
  unsigned first = 0;
  switch (m.mux) {
    case license_mux::kFeatureBase:
      l.add("ENABLED", m.feature_enabled);
      l.add("FEATURE_TRIAL", m.feature_trial);
      l.add("TRIALS_USED", static_cast<double>(m.trials_used));
      l.add("TRIALS_REMAINING", static_cast<double>(m.trials_remaining));
      return;
    case license_mux::kMac: names = kMacNames; break;
    case license_mux::kDate0: names = kDateNames; break;
    case license_mux::kDate1: names = kDateNames; first = 6; break;
    case license_mux::kVin0: names = kVinNames; break;
    case license_mux::kVin1: names = kVinNames; first = 6; break;
    case license_mux::kVin2: names = kVinNames; first = 12; break;
    default: return;
  }
  const fields::LicensePage* page = fields::license_page_layout(m.mux);
  for (unsigned i = 0; i < page->count; ++i) l.add(names[first + i], static_cast<double>(m.bytes[i]));
}

void list(List& l, const CanFrame&, const Version& m) {
  l.add("MODULE", static_cast<double>(m.module));
  l.add("PLATFORM", static_cast<double>(m.platform));
  l.add("MAJOR", static_cast<double>(m.major));
  l.add("MINOR", static_cast<double>(m.minor));
  l.add("BUILD", static_cast<double>(m.build));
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

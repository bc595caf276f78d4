// Encode and decode of every DBW message. The rules (rejection order, reserved-bits policy,
// rounding, saturation) are stated in codec.hpp; the layouts in docs/protocol.md.
//
// Each message's fields are listed once, as constexpr field descriptions, and both directions
// use them. Payloads are handled as one little-endian 64-bit word: bit n of the word is bit
// (n % 8) of byte (n / 8), which is how the datasheet numbers bits.

#include "ulc/dbw/codec.hpp"

#include <cmath>
#include <cstdint>

#include "ulc/dbw/fields.hpp"

namespace ulc::dbw {

const char* to_string(DecodeError error) {
  switch (error) {
    case DecodeError::kNone: return "ok";
    case DecodeError::kUnknownId: return "unknown id";
    case DecodeError::kErrorFrame: return "error frame";
    case DecodeError::kExtendedFrame: return "extended frame";
    case DecodeError::kRemoteFrame: return "remote frame";
    case DecodeError::kWrongId: return "wrong id";
    case DecodeError::kBadDlc: return "DLC above 8";
    case DecodeError::kShortLength: return "short length";
    case DecodeError::kUndefinedValue: return "undefined value";
    case DecodeError::kUnknownMux: return "unknown MUX";
    case DecodeError::kReservedBitsSet: return "reserved bits set";
  }
  return "invalid DecodeError";
}

const char* to_string(EncodeError error) {
  switch (error) {
    case EncodeError::kNone: return "ok";
    case EncodeError::kNotANumber: return "not a number";
    case EncodeError::kUndefinedValue: return "undefined value";
  }
  return "invalid EncodeError";
}

namespace {

using fields::Bits;
using fields::Scaled;

// ---------------------------------------------------------------------------------------------
// Decoding helpers

/// Checks everything that does not depend on the message's content and loads the payload.
/// `reserved_mask` marks the message's reserved bits within its length; bytes past the length
/// are reserved as well.
DecodeStatus open_frame(const CanFrame& f, const MessageDescriptor& d, std::uint64_t reserved_mask,
                        std::uint64_t& payload) {
  DecodeStatus s;
  if (f.error) {
    s.error = DecodeError::kErrorFrame;
  } else if (f.extended) {
    s.error = DecodeError::kExtendedFrame;
  } else if (f.remote) {
    s.error = DecodeError::kRemoteFrame;
  } else if (f.id != d.id) {
    s.error = DecodeError::kWrongId;
  } else if (f.len > 8) {
    s.error = DecodeError::kBadDlc;
  } else if (f.len < d.length) {
    s.error = DecodeError::kShortLength;
  }
  if (!s.ok()) return s;
  payload = fields::load(f);
  s.reserved_bits = payload & (reserved_mask | fields::beyond(d.length));
  return s;
}

DecodeStatus undefined(DecodeStatus s, const char* field) {
  s.error = DecodeError::kUndefinedValue;
  s.field = field;
  return s;
}

// ---------------------------------------------------------------------------------------------
// Encoding helpers

/// Accumulates one frame's payload and the status of its encoding. After the first refusal
/// it stops writing; the caller then leaves the output frame untouched.
class Writer {
 public:
  explicit Writer(const EncodeOptions& options) : options_(options) {}

  /// An engineering value: NaN is refused; otherwise value / step, rounded, saturated to the
  /// field's encode range.
  void scaled(const Scaled& f, double value) {
    if (!status_.ok()) return;
    if (std::isnan(value)) {
      status_.error = EncodeError::kNotANumber;
      status_.refused = {f.name, value, f.min_value(), f.max_value()};
      return;
    }
    const double ratio = value / f.scale.step();
    const double r = options_.rounding == Rounding::kNearest ? std::round(ratio) : std::trunc(ratio);
    std::int64_t raw = 0;
    if (r < static_cast<double>(f.raw_min)) {
      raw = f.raw_min;
      saturated(f, value);
    } else if (r > static_cast<double>(f.raw_max)) {
      raw = f.raw_max;
      saturated(f, value);
    } else {
      raw = static_cast<std::int64_t>(r);
    }
    put(f.bits, static_cast<std::uint64_t>(raw));
  }

  /// An unsigned integer, saturated to [0, max].
  void integer(const char* name, Bits b, std::uint64_t value, std::uint64_t max) {
    if (!status_.ok()) return;
    if (value > max) {
      ++status_.saturated_count;
      if (status_.first_saturated.field == nullptr) {
        status_.first_saturated = {name, static_cast<double>(value), 0.0, static_cast<double>(max)};
      }
      value = max;
    }
    put(b, value);
  }

  /// An enumerated value, refused unless `defined`.
  void enumerated(const char* name, Bits b, std::uint64_t value, bool defined, std::uint64_t max) {
    if (!status_.ok()) return;
    if (!defined) {
      status_.error = EncodeError::kUndefinedValue;
      status_.refused = {name, static_cast<double>(value), 0.0, static_cast<double>(max)};
      return;
    }
    put(b, value);
  }

  void flag(unsigned bit, bool on) {
    if (on) payload_ |= std::uint64_t{1} << bit;
  }

  void put(Bits b, std::uint64_t raw) { payload_ |= (raw & fields::mask(b.len)) << b.start; }

  /// Finishes: writes the frame when nothing was refused.
  EncodeStatus finish(const MessageDescriptor& d, CanFrame& out) const {
    if (status_.ok()) {
      CanFrame f;
      f.id = d.id;
      f.len = d.length;
      fields::store(payload_, d.length, f);
      out = f;
    }
    return status_;
  }

 private:
  void saturated(const Scaled& f, double value) {
    ++status_.saturated_count;
    if (status_.first_saturated.field == nullptr) {
      status_.first_saturated = {f.name, value, f.min_value(), f.max_value()};
    }
  }

  const EncodeOptions& options_;
  EncodeStatus status_;
  std::uint64_t payload_ = 0;
};

namespace L = fields::layout;

bool defined(BrakeCmdType t) {
  switch (t) {
    case BrakeCmdType::kNone:
    case BrakeCmdType::kPedal:
    case BrakeCmdType::kPercent:
    case BrakeCmdType::kTorque:
    case BrakeCmdType::kTorqueRq:
    case BrakeCmdType::kDecel: return true;
  }
  return false;
}
bool defined(ThrottleCmdType t) { return static_cast<std::uint8_t>(t) <= 2; }
bool defined(Gear g) { return static_cast<std::uint8_t>(g) <= 5; }
bool defined(GearReject r) {
  switch (r) {
    case GearReject::kNone:
    case GearReject::kShiftInProgress:
    case GearReject::kOverride:
    case GearReject::kVehicle:
    case GearReject::kUnsupported:
    case GearReject::kFault: return true;
  }
  return false;
}

/// The PCMD field of 0x060 for a command type; nullptr for kNone (no value).
const Scaled* brake_pcmd(BrakeCmdType t) {
  switch (t) {
    case BrakeCmdType::kNone: return nullptr;
    case BrakeCmdType::kPedal: return &L::kBrakePcmdPedal;
    case BrakeCmdType::kPercent: return &L::kBrakePcmdPercent;
    case BrakeCmdType::kTorque: return &L::kBrakePcmdTorque;
    case BrakeCmdType::kTorqueRq: return &L::kBrakePcmdTorqueRq;
    case BrakeCmdType::kDecel: return &L::kBrakePcmdDecel;
  }
  return nullptr;
}

const Scaled* throttle_pcmd(ThrottleCmdType t) {
  switch (t) {
    case ThrottleCmdType::kNone: return nullptr;
    case ThrottleCmdType::kPedal: return &L::kThrottlePcmdPedal;
    case ThrottleCmdType::kPercent: return &L::kThrottlePcmdPercent;
  }
  return nullptr;
}

}  // namespace

// =============================================================================================
// 0x060 Brake command

DecodeStatus decode(const CanFrame& frame, BrakeCmd& out) {
  std::uint64_t p = 0;
  DecodeStatus s = open_frame(frame, descriptor_of<BrakeCmd>(), L::kBrakeCmdReserved, p);
  if (!s.ok()) return s;
  const auto type = static_cast<BrakeCmdType>(fields::get(p, L::kBrakeCmdType));
  if (!defined(type)) return undefined(s, "CMD_TYPE");
  BrakeCmd m;
  m.cmd_type = type;
  if (const Scaled* f = brake_pcmd(type)) {
    m.pcmd = f->decode(p);
  } else {
    s.reserved_bits |= p & fields::mask_of(L::kBrakePcmdPedal.bits);  // kNone: PCMD carries nothing
  }
  m.en = fields::bit(p, L::kBrakeCmdEn);
  m.clear = fields::bit(p, L::kBrakeCmdClear);
  m.ignore = fields::bit(p, L::kBrakeCmdIgnore);
  m.count = static_cast<std::uint8_t>(fields::get(p, L::kCount));
  out = m;
  return s;
}

EncodeStatus encode(const BrakeCmd& m, CanFrame& out, const EncodeOptions& options) {
  Writer w(options);
  w.enumerated("CMD_TYPE", L::kBrakeCmdType, static_cast<std::uint8_t>(m.cmd_type), defined(m.cmd_type), 15);
  if (const Scaled* f = brake_pcmd(m.cmd_type)) w.scaled(*f, m.pcmd);
  w.flag(L::kBrakeCmdEn, m.en);
  w.flag(L::kBrakeCmdClear, m.clear);
  w.flag(L::kBrakeCmdIgnore, m.ignore);
  w.put(L::kCount, m.count);
  return w.finish(descriptor_of<BrakeCmd>(), out);
}

// =============================================================================================
// 0x061 Brake report

DecodeStatus decode(const CanFrame& frame, BrakeReport& out) {
  std::uint64_t p = 0;
  DecodeStatus s = open_frame(frame, descriptor_of<BrakeReport>(), L::kBrakeReportReserved, p);
  if (!s.ok()) return s;
  const auto btype = static_cast<std::uint8_t>(fields::get(p, L::kBrakeReportBtype));
  if (btype > 1) return undefined(s, "BTYPE");
  BrakeReport m;
  m.btype = btype;
  if (btype == 0) {
    m.pi = L::kBrakePiPedal.decode(p);
    m.pc = L::kBrakePcPedal.decode(p);
    m.po = L::kBrakePoPedal.decode(p);
  } else {
    m.pi = L::kBrakePiTorque.decode(p);
    m.pc = L::kBrakePcDecel.decode(p);
    m.po = L::kBrakePoDecel.decode(p);
  }
  m.wdcbrk = fields::bit(p, L::kBrakeReportWdcbrk);
  m.wdcsrc = static_cast<std::uint8_t>(fields::get(p, L::kWdcsrc));
  m.enabled = fields::bit(p, 56);
  m.override = fields::bit(p, 57);
  m.driver = fields::bit(p, 58);
  m.fltwdc = fields::bit(p, 59);
  m.flt1 = fields::bit(p, 60);
  m.flt2 = fields::bit(p, 61);
  m.fltpwr = fields::bit(p, 62);
  m.tmout = fields::bit(p, 63);
  out = m;
  return s;
}

EncodeStatus encode(const BrakeReport& m, CanFrame& out, const EncodeOptions& options) {
  Writer w(options);
  w.enumerated("BTYPE", L::kBrakeReportBtype, m.btype, m.btype <= 1, 1);
  if (m.btype == 0) {
    w.scaled(L::kBrakePiPedal, m.pi);
    w.scaled(L::kBrakePcPedal, m.pc);
    w.scaled(L::kBrakePoPedal, m.po);
  } else {
    w.scaled(L::kBrakePiTorque, m.pi);
    w.scaled(L::kBrakePcDecel, m.pc);
    w.scaled(L::kBrakePoDecel, m.po);
  }
  w.flag(L::kBrakeReportWdcbrk, m.wdcbrk);
  w.integer("WDCSRC", L::kWdcsrc, m.wdcsrc, 15);
  w.flag(56, m.enabled);
  w.flag(57, m.override);
  w.flag(58, m.driver);
  w.flag(59, m.fltwdc);
  w.flag(60, m.flt1);
  w.flag(61, m.flt2);
  w.flag(62, m.fltpwr);
  w.flag(63, m.tmout);
  return w.finish(descriptor_of<BrakeReport>(), out);
}

// =============================================================================================
// 0x062 Throttle command

DecodeStatus decode(const CanFrame& frame, ThrottleCmd& out) {
  std::uint64_t p = 0;
  DecodeStatus s = open_frame(frame, descriptor_of<ThrottleCmd>(), L::kThrottleCmdReserved, p);
  if (!s.ok()) return s;
  const auto type = static_cast<ThrottleCmdType>(fields::get(p, L::kThrottleCmdType));
  if (!defined(type)) return undefined(s, "CMD_TYPE");
  ThrottleCmd m;
  m.cmd_type = type;
  if (const Scaled* f = throttle_pcmd(type)) {
    m.pcmd = f->decode(p);
  } else {
    s.reserved_bits |= p & fields::mask_of(L::kThrottlePcmdPedal.bits);
  }
  m.en = fields::bit(p, L::kThrottleCmdEn);
  m.clear = fields::bit(p, L::kThrottleCmdClear);
  m.ignore = fields::bit(p, L::kThrottleCmdIgnore);
  m.count = static_cast<std::uint8_t>(fields::get(p, L::kCount));
  out = m;
  return s;
}

EncodeStatus encode(const ThrottleCmd& m, CanFrame& out, const EncodeOptions& options) {
  Writer w(options);
  w.enumerated("CMD_TYPE", L::kThrottleCmdType, static_cast<std::uint8_t>(m.cmd_type), defined(m.cmd_type), 2);
  if (const Scaled* f = throttle_pcmd(m.cmd_type)) w.scaled(*f, m.pcmd);
  w.flag(L::kThrottleCmdEn, m.en);
  w.flag(L::kThrottleCmdClear, m.clear);
  w.flag(L::kThrottleCmdIgnore, m.ignore);
  w.put(L::kCount, m.count);
  return w.finish(descriptor_of<ThrottleCmd>(), out);
}

// =============================================================================================
// 0x063 Throttle report

DecodeStatus decode(const CanFrame& frame, ThrottleReport& out) {
  std::uint64_t p = 0;
  DecodeStatus s = open_frame(frame, descriptor_of<ThrottleReport>(), L::kThrottleReportReserved, p);
  if (!s.ok()) return s;
  ThrottleReport m;
  m.pi = L::kThrottlePi.decode(p);
  m.pc = L::kThrottlePc.decode(p);
  m.po = L::kThrottlePo.decode(p);
  m.wdcsrc = static_cast<std::uint8_t>(fields::get(p, L::kWdcsrc));
  m.enabled = fields::bit(p, 56);
  m.override = fields::bit(p, 57);
  m.driver = fields::bit(p, 58);
  m.fltwdc = fields::bit(p, 59);
  m.flt1 = fields::bit(p, 60);
  m.flt2 = fields::bit(p, 61);
  m.fltpwr = fields::bit(p, 62);
  m.tmout = fields::bit(p, 63);
  out = m;
  return s;
}

EncodeStatus encode(const ThrottleReport& m, CanFrame& out, const EncodeOptions& options) {
  Writer w(options);
  w.scaled(L::kThrottlePi, m.pi);
  w.scaled(L::kThrottlePc, m.pc);
  w.scaled(L::kThrottlePo, m.po);
  w.integer("WDCSRC", L::kWdcsrc, m.wdcsrc, 15);
  w.flag(56, m.enabled);
  w.flag(57, m.override);
  w.flag(58, m.driver);
  w.flag(59, m.fltwdc);
  w.flag(60, m.flt1);
  w.flag(61, m.flt2);
  w.flag(62, m.fltpwr);
  w.flag(63, m.tmout);
  return w.finish(descriptor_of<ThrottleReport>(), out);
}

// =============================================================================================
// 0x064 Steering command

DecodeStatus decode(const CanFrame& frame, SteeringCmd& out) {
  std::uint64_t p = 0;
  DecodeStatus s = open_frame(frame, descriptor_of<SteeringCmd>(), L::kSteeringCmdReserved, p);
  if (!s.ok()) return s;
  SteeringCmd m;
  m.cmd_type = fields::bit(p, L::kSteeringCmdType) ? SteerCmdType::kTorque : SteerCmdType::kAngle;
  m.scmd = m.cmd_type == SteerCmdType::kAngle ? L::kScmdAngle.decode(p) : L::kScmdTorque.decode(p);
  m.en = fields::bit(p, 16);
  m.clear = fields::bit(p, 17);
  m.ignore = fields::bit(p, 18);
  m.quiet = fields::bit(p, 20);
  const std::uint64_t svel = fields::get(p, L::kSvel.bits);
  m.svel_degps = svel == 0 ? L::kSvelNoLimitDegps : L::kSvel.decode(p);
  m.count = static_cast<std::uint8_t>(fields::get(p, L::kCount));
  out = m;
  return s;
}

EncodeStatus encode(const SteeringCmd& m, CanFrame& out, const EncodeOptions& options) {
  Writer w(options);
  const bool angle = m.cmd_type == SteerCmdType::kAngle;
  w.enumerated("CMD_TYPE", Bits{L::kSteeringCmdType, 1}, static_cast<std::uint8_t>(m.cmd_type),
               angle || m.cmd_type == SteerCmdType::kTorque, 1);
  w.scaled(angle ? L::kScmdAngle : L::kScmdTorque, m.scmd);
  w.flag(16, m.en);
  w.flag(17, m.clear);
  w.flag(18, m.ignore);
  w.flag(20, m.quiet);
  w.scaled(L::kSvel, m.svel_degps);
  w.put(L::kCount, m.count);
  return w.finish(descriptor_of<SteeringCmd>(), out);
}

// =============================================================================================
// 0x065 Steering report

DecodeStatus decode(const CanFrame& frame, SteeringReport& out) {
  std::uint64_t p = 0;
  DecodeStatus s = open_frame(frame, descriptor_of<SteeringReport>(), 0, p);
  if (!s.ok()) return s;
  SteeringReport m;
  m.angle_deg = L::kAngle.decode(p);
  m.tmode = fields::bit(p, L::kTmode);
  m.cmd = m.tmode ? L::kCmdTorque.decode(p) : L::kCmdAngle.decode(p);
  m.speed_kph = L::kSpeed.decode(p);
  m.torque_nm = L::kTorque.decode(p);
  m.en = fields::bit(p, 56);
  m.override = fields::bit(p, 57);
  m.fltpwr = fields::bit(p, 58);
  m.fltwdc = fields::bit(p, 59);
  m.flt1 = fields::bit(p, 60);
  m.flt2 = fields::bit(p, 61);
  m.fltcal = fields::bit(p, 62);
  m.tmout = fields::bit(p, 63);
  out = m;
  return s;
}

EncodeStatus encode(const SteeringReport& m, CanFrame& out, const EncodeOptions& options) {
  Writer w(options);
  w.scaled(L::kAngle, m.angle_deg);
  w.scaled(m.tmode ? L::kCmdTorque : L::kCmdAngle, m.cmd);
  w.flag(L::kTmode, m.tmode);
  w.scaled(L::kSpeed, m.speed_kph);
  w.scaled(L::kTorque, m.torque_nm);
  w.flag(56, m.en);
  w.flag(57, m.override);
  w.flag(58, m.fltpwr);
  w.flag(59, m.fltwdc);
  w.flag(60, m.flt1);
  w.flag(61, m.flt2);
  w.flag(62, m.fltcal);
  w.flag(63, m.tmout);
  return w.finish(descriptor_of<SteeringReport>(), out);
}

// =============================================================================================
// 0x066 Gear command, 0x067 gear report

DecodeStatus decode(const CanFrame& frame, GearCmd& out) {
  std::uint64_t p = 0;
  DecodeStatus s = open_frame(frame, descriptor_of<GearCmd>(), L::kGearCmdReserved, p);
  if (!s.ok()) return s;
  const auto gear = static_cast<Gear>(fields::get(p, L::kGcmd));
  if (!defined(gear)) return undefined(s, "GCMD");
  GearCmd m;
  m.gcmd = gear;
  m.clear = fields::bit(p, 7);
  out = m;
  return s;
}

EncodeStatus encode(const GearCmd& m, CanFrame& out, const EncodeOptions& options) {
  Writer w(options);
  w.enumerated("GCMD", L::kGcmd, static_cast<std::uint8_t>(m.gcmd), defined(m.gcmd), 5);
  w.flag(7, m.clear);
  return w.finish(descriptor_of<GearCmd>(), out);
}

DecodeStatus decode(const CanFrame& frame, GearReport& out) {
  std::uint64_t p = 0;
  DecodeStatus s = open_frame(frame, descriptor_of<GearReport>(), L::kGearReportReserved, p);
  if (!s.ok()) return s;
  const auto state = static_cast<Gear>(fields::get(p, L::kGearState));
  const auto cmd = static_cast<Gear>(fields::get(p, L::kGearReportCmd));
  const auto reject = static_cast<GearReject>(fields::get(p, L::kGearReject));
  if (!defined(state)) return undefined(s, "STATE");
  if (!defined(cmd)) return undefined(s, "CMD");
  if (!defined(reject)) return undefined(s, "REJECT");
  GearReport m;
  m.state = state;
  m.override = fields::bit(p, 3);
  m.cmd = cmd;
  m.fltbus = fields::bit(p, 7);
  m.reject = reject;
  m.ready = fields::bit(p, 15);
  out = m;
  return s;
}

EncodeStatus encode(const GearReport& m, CanFrame& out, const EncodeOptions& options) {
  Writer w(options);
  w.enumerated("STATE", L::kGearState, static_cast<std::uint8_t>(m.state), defined(m.state), 5);
  w.flag(3, m.override);
  w.enumerated("CMD", L::kGearReportCmd, static_cast<std::uint8_t>(m.cmd), defined(m.cmd), 5);
  w.flag(7, m.fltbus);
  w.enumerated("REJECT", L::kGearReject, static_cast<std::uint8_t>(m.reject), defined(m.reject), 7);
  w.flag(15, m.ready);
  return w.finish(descriptor_of<GearReport>(), out);
}

// =============================================================================================
// 0x068 Turn signal command, 0x069 misc report

DecodeStatus decode(const CanFrame& frame, TurnSignalCmd& out) {
  std::uint64_t p = 0;
  DecodeStatus s = open_frame(frame, descriptor_of<TurnSignalCmd>(), L::kTurnSignalCmdReserved, p);
  if (!s.ok()) return s;
  TurnSignalCmd m;
  m.trncmd = static_cast<TurnSignal>(fields::get(p, L::kTurnSignal));
  out = m;
  return s;
}

EncodeStatus encode(const TurnSignalCmd& m, CanFrame& out, const EncodeOptions& options) {
  Writer w(options);
  const auto v = static_cast<std::uint8_t>(m.trncmd);
  w.enumerated("TRNCMD", L::kTurnSignal, v, v <= 3, 3);
  return w.finish(descriptor_of<TurnSignalCmd>(), out);
}

DecodeStatus decode(const CanFrame& frame, MiscReport& out) {
  std::uint64_t p = 0;
  DecodeStatus s = open_frame(frame, descriptor_of<MiscReport>(), L::kMiscReportReserved, p);
  if (!s.ok()) return s;
  MiscReport m;
  m.trnstat = static_cast<TurnSignal>(fields::get(p, L::kTurnSignal));
  m.res = fields::bit(p, 13);
  m.cncl = fields::bit(p, 14);
  m.onoff = fields::bit(p, 16);
  m.sinc = fields::bit(p, 18);
  m.sdec = fields::bit(p, 19);
  m.ginc = fields::bit(p, 20);
  m.gdec = fields::bit(p, 21);
  m.fltbus = fields::bit(p, 23);
  m.ldok = fields::bit(p, 34);
  m.ldup = fields::bit(p, 35);
  m.lddwn = fields::bit(p, 36);
  m.ldlft = fields::bit(p, 37);
  m.ldrht = fields::bit(p, 38);
  m.ccmode = fields::bit(p, 40);
  out = m;
  return s;
}

EncodeStatus encode(const MiscReport& m, CanFrame& out, const EncodeOptions& options) {
  Writer w(options);
  const auto v = static_cast<std::uint8_t>(m.trnstat);
  w.enumerated("TRNSTAT", L::kTurnSignal, v, v <= 3, 3);
  w.flag(13, m.res);
  w.flag(14, m.cncl);
  w.flag(16, m.onoff);
  w.flag(18, m.sinc);
  w.flag(19, m.sdec);
  w.flag(20, m.ginc);
  w.flag(21, m.gdec);
  w.flag(23, m.fltbus);
  w.flag(34, m.ldok);
  w.flag(35, m.ldup);
  w.flag(36, m.lddwn);
  w.flag(37, m.ldlft);
  w.flag(38, m.ldrht);
  w.flag(40, m.ccmode);
  return w.finish(descriptor_of<MiscReport>(), out);
}

// =============================================================================================
// 0x06A Wheel speed, 0x070 wheel position

DecodeStatus decode(const CanFrame& frame, WheelSpeedReport& out) {
  std::uint64_t p = 0;
  DecodeStatus s = open_frame(frame, descriptor_of<WheelSpeedReport>(), 0, p);
  if (!s.ok()) return s;
  WheelSpeedReport m;
  m.fl_radps = L::kWheelSpeed[0].decode(p);
  m.fr_radps = L::kWheelSpeed[1].decode(p);
  m.rl_radps = L::kWheelSpeed[2].decode(p);
  m.rr_radps = L::kWheelSpeed[3].decode(p);
  out = m;
  return s;
}

EncodeStatus encode(const WheelSpeedReport& m, CanFrame& out, const EncodeOptions& options) {
  Writer w(options);
  w.scaled(L::kWheelSpeed[0], m.fl_radps);
  w.scaled(L::kWheelSpeed[1], m.fr_radps);
  w.scaled(L::kWheelSpeed[2], m.rl_radps);
  w.scaled(L::kWheelSpeed[3], m.rr_radps);
  return w.finish(descriptor_of<WheelSpeedReport>(), out);
}

DecodeStatus decode(const CanFrame& frame, WheelPositionReport& out) {
  std::uint64_t p = 0;
  DecodeStatus s = open_frame(frame, descriptor_of<WheelPositionReport>(), 0, p);
  if (!s.ok()) return s;
  WheelPositionReport m;
  m.fl = static_cast<std::int16_t>(fields::get_signed(p, Bits{0, 16}));
  m.fr = static_cast<std::int16_t>(fields::get_signed(p, Bits{16, 16}));
  m.rl = static_cast<std::int16_t>(fields::get_signed(p, Bits{32, 16}));
  m.rr = static_cast<std::int16_t>(fields::get_signed(p, Bits{48, 16}));
  out = m;
  return s;
}

EncodeStatus encode(const WheelPositionReport& m, CanFrame& out, const EncodeOptions& options) {
  Writer w(options);
  w.put(Bits{0, 16}, static_cast<std::uint16_t>(m.fl));
  w.put(Bits{16, 16}, static_cast<std::uint16_t>(m.fr));
  w.put(Bits{32, 16}, static_cast<std::uint16_t>(m.rl));
  w.put(Bits{48, 16}, static_cast<std::uint16_t>(m.rr));
  return w.finish(descriptor_of<WheelPositionReport>(), out);
}

// =============================================================================================
// 0x074 Brake info, 0x075 throttle info

DecodeStatus decode(const CanFrame& frame, BrakeInfoReport& out) {
  std::uint64_t p = 0;
  DecodeStatus s = open_frame(frame, descriptor_of<BrakeInfoReport>(), L::kBrakeInfoReserved, p);
  if (!s.ok()) return s;
  BrakeInfoReport m;
  m.brktrqr_valid = fields::get(p, L::kBrktrqr.bits) != L::kBrakeTorqueInvalid;
  m.brktrqr_nm = m.brktrqr_valid ? L::kBrktrqr.decode(p) : 0.0;
  m.brktrqa_valid = fields::get(p, L::kBrktrqa.bits) != L::kBrakeTorqueInvalid;
  m.brktrqa_nm = m.brktrqa_valid ? L::kBrktrqa.decode(p) : 0.0;
  m.bpedpc_pct = L::kBpedpc.decode(p);
  m.brkprsr_bar = L::kBrkprsr.decode(p);
  m.statnry = fields::bit(p, 43);
  out = m;
  return s;
}

EncodeStatus encode(const BrakeInfoReport& m, CanFrame& out, const EncodeOptions& options) {
  Writer w(options);
  if (m.brktrqr_valid) {
    w.scaled(L::kBrktrqr, m.brktrqr_nm);
  } else {
    w.put(L::kBrktrqr.bits, L::kBrakeTorqueInvalid);
  }
  if (m.brktrqa_valid) {
    w.scaled(L::kBrktrqa, m.brktrqa_nm);
  } else {
    w.put(L::kBrktrqa.bits, L::kBrakeTorqueInvalid);
  }
  w.scaled(L::kBpedpc, m.bpedpc_pct);
  w.scaled(L::kBrkprsr, m.brkprsr_bar);
  w.flag(43, m.statnry);
  return w.finish(descriptor_of<BrakeInfoReport>(), out);
}

DecodeStatus decode(const CanFrame& frame, ThrottleInfoReport& out) {
  std::uint64_t p = 0;
  DecodeStatus s = open_frame(frame, descriptor_of<ThrottleInfoReport>(), L::kThrottleInfoReserved, p);
  if (!s.ok()) return s;
  ThrottleInfoReport m;
  m.axltrq_nm = L::kAxltrq.decode(p);
  m.apedpc_pct = L::kApedpc.decode(p);
  out = m;
  return s;
}

EncodeStatus encode(const ThrottleInfoReport& m, CanFrame& out, const EncodeOptions& options) {
  Writer w(options);
  w.scaled(L::kAxltrq, m.axltrq_nm);
  w.scaled(L::kApedpc, m.apedpc_pct);
  return w.finish(descriptor_of<ThrottleInfoReport>(), out);
}

// =============================================================================================
// 0x076 ULC command, 0x077 ULC config, 0x078 ULC report

DecodeStatus decode(const CanFrame& frame, UlcCmd& out) {
  std::uint64_t p = 0;
  DecodeStatus s = open_frame(frame, descriptor_of<UlcCmd>(), L::kUlcCmdReserved, p);
  if (!s.ok()) return s;
  if (s.reserved_set()) {
    s.error = DecodeError::kReservedBitsSet;
    s.field = "bits 38-63";
    return s;
  }
  UlcCmd m;
  m.lin_vel_mps = L::kLinVel.decode(p);
  m.curv = fields::bit(p, 32);
  m.yaw_cmd = m.curv ? L::kYawCmdCurvature.decode(p) : L::kYawCmdRate.decode(p);
  m.park = fields::bit(p, 33);
  m.shift = fields::bit(p, 34);
  m.steer = fields::bit(p, 35);
  m.pedals = fields::bit(p, 36);
  m.clear = fields::bit(p, 37);
  out = m;
  return s;
}

EncodeStatus encode(const UlcCmd& m, CanFrame& out, const EncodeOptions& options) {
  Writer w(options);
  w.scaled(L::kLinVel, m.lin_vel_mps);
  w.scaled(m.curv ? L::kYawCmdCurvature : L::kYawCmdRate, m.yaw_cmd);
  w.flag(32, m.curv);
  w.flag(33, m.park);
  w.flag(34, m.shift);
  w.flag(35, m.steer);
  w.flag(36, m.pedals);
  w.flag(37, m.clear);
  return w.finish(descriptor_of<UlcCmd>(), out);
}

DecodeStatus decode(const CanFrame& frame, UlcCfg& out) {
  std::uint64_t p = 0;
  DecodeStatus s = open_frame(frame, descriptor_of<UlcCfg>(), L::kUlcCfgReserved, p);
  if (!s.ok()) return s;
  UlcCfg m;
  m.lin_accel_mps2 = L::kLinAccel.decode(p);
  m.lin_decel_mps2 = L::kLinDecel.decode(p);
  m.lat_accel_mps2 = L::kLatAccel.decode(p);
  m.ang_accel_radps2 = L::kAngAccel.decode(p);
  out = m;
  return s;
}

EncodeStatus encode(const UlcCfg& m, CanFrame& out, const EncodeOptions& options) {
  Writer w(options);
  w.scaled(L::kLinAccel, m.lin_accel_mps2);
  w.scaled(L::kLinDecel, m.lin_decel_mps2);
  w.scaled(L::kLatAccel, m.lat_accel_mps2);
  w.scaled(L::kAngAccel, m.ang_accel_radps2);
  return w.finish(descriptor_of<UlcCfg>(), out);
}

DecodeStatus decode(const CanFrame& frame, UlcReport& out) {
  std::uint64_t p = 0;
  DecodeStatus s = open_frame(frame, descriptor_of<UlcReport>(), L::kUlcReportReserved, p);
  if (!s.ok()) return s;
  UlcReport m;
  m.speed_ref_mps = L::kSpeedRef.decode(p);
  m.tmout = fields::bit(p, 13);
  m.pedals = fields::bit(p, 14);
  m.mode = fields::bit(p, 15);
  m.speed_meas_mps = L::kSpeedMeas.decode(p);
  m.override = fields::bit(p, 29);
  m.steer = fields::bit(p, 30);
  m.curv = fields::bit(p, 31);
  m.accel_ref_mps2 = L::kAccelRef.decode(p);
  m.accel_meas_mps2 = L::kAccelMeas.decode(p);
  m.max_ang_deg = L::kMaxAng.decode(p);
  m.max_rate_degps = L::kMaxRate.decode(p);
  m.pre_st = fields::bit(p, 62);
  m.pre_pd = fields::bit(p, 63);
  out = m;
  return s;
}

EncodeStatus encode(const UlcReport& m, CanFrame& out, const EncodeOptions& options) {
  Writer w(options);
  w.scaled(L::kSpeedRef, m.speed_ref_mps);
  w.flag(13, m.tmout);
  w.flag(14, m.pedals);
  w.flag(15, m.mode);
  w.scaled(L::kSpeedMeas, m.speed_meas_mps);
  w.flag(29, m.override);
  w.flag(30, m.steer);
  w.flag(31, m.curv);
  w.scaled(L::kAccelRef, m.accel_ref_mps2);
  w.scaled(L::kAccelMeas, m.accel_meas_mps2);
  w.scaled(L::kMaxAng, m.max_ang_deg);
  w.scaled(L::kMaxRate, m.max_rate_degps);
  w.flag(62, m.pre_st);
  w.flag(63, m.pre_pd);
  return w.finish(descriptor_of<UlcReport>(), out);
}

// =============================================================================================
// 0x07E License, 0x07F version

DecodeStatus decode(const CanFrame& frame, License& out) {
  std::uint64_t p = 0;
  DecodeStatus s = open_frame(frame, descriptor_of<License>(), L::kLicenseCommonReserved, p);
  if (!s.ok()) return s;
  License m;
  m.mux = static_cast<std::uint8_t>(fields::get(p, Bits{0, 8}));
  const fields::LicensePage* page = fields::license_page_layout(m.mux);
  if (page == nullptr) {
    s.error = DecodeError::kUnknownMux;
    s.field = "MUX";
    return s;
  }
  s.reserved_bits |= p & page->reserved;
  m.ready = fields::bit(p, 8);
  m.trial = fields::bit(p, 9);
  m.expired = fields::bit(p, 10);
  if (m.mux == license_mux::kFeatureBase) {
    m.feature_enabled = fields::bit(p, 16);
    m.feature_trial = fields::bit(p, 17);
    m.trials_used = static_cast<std::uint16_t>(fields::get(p, Bits{32, 16}));
    m.trials_remaining = static_cast<std::uint16_t>(fields::get(p, Bits{48, 16}));
  } else {
    for (unsigned i = 0; i < page->count; ++i) {
      m.bytes[i] = static_cast<std::uint8_t>(fields::get(p, Bits{16 + 8 * i, 8}));
    }
  }
  out = m;
  return s;
}

EncodeStatus encode(const License& m, CanFrame& out, const EncodeOptions& options) {
  Writer w(options);
  const fields::LicensePage* page = fields::license_page_layout(m.mux);
  w.enumerated("MUX", Bits{0, 8}, m.mux, page != nullptr, 0x85);
  w.flag(8, m.ready);
  w.flag(9, m.trial);
  w.flag(10, m.expired);
  if (page != nullptr) {
    if (m.mux == license_mux::kFeatureBase) {
      w.flag(16, m.feature_enabled);
      w.flag(17, m.feature_trial);
      w.put(Bits{32, 16}, m.trials_used);
      w.put(Bits{48, 16}, m.trials_remaining);
    } else {
      for (unsigned i = 0; i < page->count; ++i) w.put(Bits{16 + 8 * i, 8}, m.bytes[i]);
    }
  }
  return w.finish(descriptor_of<License>(), out);
}

DecodeStatus decode(const CanFrame& frame, Version& out) {
  std::uint64_t p = 0;
  DecodeStatus s = open_frame(frame, descriptor_of<Version>(), 0, p);
  if (!s.ok()) return s;
  Version m;
  m.module = static_cast<std::uint8_t>(fields::get(p, Bits{0, 8}));
  m.platform = static_cast<std::uint8_t>(fields::get(p, Bits{8, 8}));
  m.major = static_cast<std::uint16_t>(fields::get(p, Bits{16, 16}));
  m.minor = static_cast<std::uint16_t>(fields::get(p, Bits{32, 16}));
  m.build = static_cast<std::uint16_t>(fields::get(p, Bits{48, 16}));
  out = m;
  return s;
}

EncodeStatus encode(const Version& m, CanFrame& out, const EncodeOptions& options) {
  Writer w(options);
  w.put(Bits{0, 8}, m.module);
  w.put(Bits{8, 8}, m.platform);
  w.put(Bits{16, 16}, m.major);
  w.put(Bits{32, 16}, m.minor);
  w.put(Bits{48, 16}, m.build);
  return w.finish(descriptor_of<Version>(), out);
}

}  // namespace ulc::dbw

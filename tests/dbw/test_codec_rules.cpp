// The codec's rules: rounding, saturation, NaN and undefined-value refusal, every decode
// rejection reason, the reserved-bits policy, sign extension at the edges, and randomized
// decode/encode round trips of every message.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "tests/dbw/frames.hpp"
#include "ulc/dbw/codec.hpp"


namespace ulc::dbw {
namespace {

using test::at;
using test::frame_of;
using test::payload_of;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

template <class Msg>
std::uint64_t encode_payload(const Msg& m, EncodeOptions o = {}) {
  CanFrame f;
  const EncodeStatus s = encode(m, f, o);
  EXPECT_TRUE(s.ok()) << to_string(s.error);
  return payload_of(f);
}

// ---------------------------------------------------------------------------------------------
// Rounding

EncodeOptions toward_zero() {
  EncodeOptions o;
  o.rounding = Rounding::kTowardZero;
  return o;
}

TEST(Rounding, TowardZeroMatchesTheDataspeedRosDriverUlcCommand) {
  UlcCmd c;
  c.lin_vel_mps = 22.3;
  c.yaw_cmd = 0.567;
  EXPECT_EQ(encode_payload(c, toward_zero()), 8920u | at(16, 2267));
  c.curv = true;
  c.yaw_cmd = 0.0789;
  EXPECT_EQ(encode_payload(c, toward_zero()), 8920u | at(16, 12934) | at(32, 1));
}

TEST(Rounding, TowardZeroMatchesTheDataspeedRosDriverUlcConfig) {
  UlcCfg c;
  c.lin_accel_mps2 = 1.23;
  c.lin_decel_mps2 = 3.45;
  c.lat_accel_mps2 = 5.43;
  c.ang_accel_radps2 = 3.21;
  EXPECT_EQ(encode_payload(c, toward_zero()), 49u | at(8, 138) | at(16, 108) | at(24, 160));
}

TEST(Rounding, NearestIsTheDefaultAndRoundsHalfAwayFromZero) {
  UlcCmd c;
  c.yaw_cmd = 0.567;  // 2267.9999999999995 LSB
  EXPECT_EQ(encode_payload(c) >> 16, 2268u);
  UlcCfg g;
  g.lat_accel_mps2 = 5.43;   // 108.6 LSB
  g.ang_accel_radps2 = 3.21;  // 160.5 LSB
  EXPECT_EQ(encode_payload(g), at(16, 109) | at(24, 161));
  SteeringCmd s;
  s.scmd = -0.05;  // -0.5 LSB rounds away from zero
  s.svel_degps = 2.0;
  EXPECT_EQ(encode_payload(s) & 0xFFFF, 0xFFFFu);
}

TEST(Rounding, TowardZeroTruncatesNegativeValuesUp) {
  SteeringCmd s;
  s.scmd = -0.19;  // -1.9 LSB
  s.svel_degps = 2.0;
  EXPECT_EQ(encode_payload(s, toward_zero()) & 0xFFFF, 0xFFFFu);  // -1
  EXPECT_EQ(encode_payload(s) & 0xFFFF, 0xFFFEu);                 // -2
}

// ---------------------------------------------------------------------------------------------
// Saturation

TEST(Saturation, SteeringAngleIsHeldToPlusMinus550DegAndNamed) {
  SteeringCmd c;
  c.scmd = 600.0;
  CanFrame f;
  const EncodeStatus s = encode(c, f);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.saturated_count, 1);
  ASSERT_NE(s.first_saturated.field, nullptr);
  EXPECT_STREQ(s.first_saturated.field, "SCMD");
  EXPECT_EQ(s.first_saturated.value, 600.0);
  EXPECT_EQ(s.first_saturated.min, -550.0);
  EXPECT_EQ(s.first_saturated.max, 550.0);
  EXPECT_EQ(payload_of(f) & 0xFFFF, 0x157Cu);
  c.scmd = -kInf;
  EXPECT_EQ(encode_payload(c) & 0xFFFF, 0xEA84u);
}

TEST(Saturation, SteeringTorqueIsHeldToPlusMinus5Nm) {
  SteeringCmd c;
  c.cmd_type = SteerCmdType::kTorque;
  c.scmd = -9.0;
  EXPECT_EQ(encode_payload(c) & 0xFFFF, 0xFD80u);
  c.scmd = 5.0;
  CanFrame f;
  EXPECT_FALSE(encode(c, f).saturated());
}

TEST(Saturation, SvelIsHeldTo2To500DegPerSecond) {
  SteeringCmd c;
  c.svel_degps = 0.0;
  EXPECT_EQ(encode_payload(c) >> 24 & 0xFF, 0x01u);
  c.svel_degps = 1000.0;
  CanFrame f;
  const EncodeStatus s = encode(c, f);
  EXPECT_EQ(s.saturated_count, 1);
  EXPECT_STREQ(s.first_saturated.field, "SVEL");
  EXPECT_EQ(payload_of(f) >> 24 & 0xFF, 0xFAu);
}

TEST(Saturation, LinVelIsHeldOnlyToWhatTheWireCarries) {
  UlcCmd c;
  c.lin_vel_mps = 50.0;  // beyond the receiver's 45 m/s, but representable: sent as is
  CanFrame f;
  EXPECT_FALSE(encode(c, f).saturated());
  EXPECT_EQ(payload_of(f) & 0xFFFF, 20000u);
  c.lin_vel_mps = 100.0;
  const EncodeStatus s = encode(c, f);
  EXPECT_EQ(s.saturated_count, 1);
  EXPECT_STREQ(s.first_saturated.field, "LIN_VEL");
  EXPECT_DOUBLE_EQ(s.first_saturated.max, 81.9175);
  EXPECT_EQ(payload_of(f) & 0xFFFF, 0x7FFFu);
}

TEST(Saturation, CountsEverySaturatedFieldAndNamesTheFirst) {
  UlcCfg c;
  c.lin_accel_mps2 = -1.0;
  c.lin_decel_mps2 = 10.0;
  c.lat_accel_mps2 = 2.0;
  c.ang_accel_radps2 = kInf;
  CanFrame f;
  const EncodeStatus s = encode(c, f);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.saturated_count, 3);
  EXPECT_STREQ(s.first_saturated.field, "LIN_ACCEL");
  EXPECT_EQ(s.first_saturated.min, 0.0);
  EXPECT_EQ(s.first_saturated.max, 6.375);
  EXPECT_EQ(payload_of(f), 0u | at(8, 255) | at(16, 40) | at(24, 255));
}

TEST(Saturation, PercentagesStopAt100AndBrakeTorqueAt12282Nm) {
  BrakeInfoReport b;
  b.bpedpc_pct = 101.0;
  b.brktrqr_nm = 20000.0;
  b.brktrqa_nm = -5.0;
  CanFrame f;
  const EncodeStatus s = encode(b, f);
  EXPECT_EQ(s.saturated_count, 3);
  EXPECT_STREQ(s.first_saturated.field, "BRKTRQR");
  EXPECT_EQ(payload_of(f), 0xFFEu | at(12, 0) | at(24, 0xFA));
  ThrottleInfoReport t;
  t.apedpc_pct = 250.0;
  EXPECT_EQ(encode_payload(t) >> 16 & 0xFF, 0xFAu);
}

TEST(Saturation, BrakeDecelIsHeldTo10Mps2) {
  BrakeCmd c;
  c.cmd_type = BrakeCmdType::kDecel;
  c.pcmd = 12.0;
  EXPECT_EQ(encode_payload(c) & 0xFFFF, 10000u);
}

TEST(Saturation, ThirteenBitSpeedsStopAtTheirEdges) {
  UlcReport r;
  r.speed_ref_mps = 90.0;
  r.speed_meas_mps = -90.0;
  const std::uint64_t p = encode_payload(r);
  EXPECT_EQ(p & 0x1FFF, 0x0FFFu);
  EXPECT_EQ(p >> 16 & 0x1FFF, 0x1000u);
  EXPECT_EQ(p & at(13, 7), 0u);  // neighbours untouched
  EXPECT_EQ(p & at(29, 7), 0u);
}

TEST(Saturation, IntegerFieldsAreHeldTooAndReported) {
  BrakeReport r;
  r.wdcsrc = 20;
  CanFrame f;
  const EncodeStatus s = encode(r, f);
  EXPECT_EQ(s.saturated_count, 1);
  EXPECT_STREQ(s.first_saturated.field, "WDCSRC");
  EXPECT_EQ(payload_of(f) >> 52 & 0xF, 15u);
}

// ---------------------------------------------------------------------------------------------
// Refusals: NaN and undefined values produce no frame

TEST(Refusal, NanIsRefusedWithTheFieldNamedAndNoFrame) {
  CanFrame f = frame_of(0x123, 3, 0xABCDEF);
  const CanFrame before = f;
  UlcCmd c;
  c.yaw_cmd = kNaN;
  const EncodeStatus s = encode(c, f);
  EXPECT_EQ(s.error, EncodeError::kNotANumber);
  EXPECT_STREQ(s.refused.field, "YAW_CMD");
  EXPECT_TRUE(std::isnan(s.refused.value));
  EXPECT_DOUBLE_EQ(s.refused.min, -8.192);
  EXPECT_DOUBLE_EQ(s.refused.max, 8.19175);
  EXPECT_EQ(f, before);
  EXPECT_STREQ(to_string(s.error), "not a number");
}

TEST(Refusal, NanIsRefusedInEveryScaledMessage) {
  CanFrame f;
  SteeringCmd sc;
  sc.svel_degps = kNaN;
  EXPECT_STREQ(encode(sc, f).refused.field, "SVEL");
  SteeringReport sr;
  sr.torque_nm = kNaN;
  EXPECT_STREQ(encode(sr, f).refused.field, "TORQUE");
  BrakeCmd bc;
  bc.cmd_type = BrakeCmdType::kPedal;
  bc.pcmd = kNaN;
  EXPECT_STREQ(encode(bc, f).refused.field, "PCMD");
  BrakeReport br;
  br.po = kNaN;
  EXPECT_STREQ(encode(br, f).refused.field, "PO");
  ThrottleCmd tc;
  tc.cmd_type = ThrottleCmdType::kPercent;
  tc.pcmd = kNaN;
  EXPECT_STREQ(encode(tc, f).refused.field, "PCMD");
  ThrottleReport tr;
  tr.pc = kNaN;
  EXPECT_STREQ(encode(tr, f).refused.field, "PC");
  WheelSpeedReport ws;
  ws.rr_radps = kNaN;
  EXPECT_STREQ(encode(ws, f).refused.field, "RR");
  BrakeInfoReport bi;
  bi.brkprsr_bar = kNaN;
  EXPECT_STREQ(encode(bi, f).refused.field, "BRKPRSR");
  ThrottleInfoReport ti;
  ti.axltrq_nm = kNaN;
  EXPECT_STREQ(encode(ti, f).refused.field, "AXLTRQ");
  UlcCfg cfg;
  cfg.ang_accel_radps2 = kNaN;
  EXPECT_STREQ(encode(cfg, f).refused.field, "ANG_ACCEL");
  UlcReport ur;
  ur.max_rate_degps = kNaN;
  EXPECT_STREQ(encode(ur, f).refused.field, "MAX_RATE");
  EXPECT_EQ(f, CanFrame{});
}

TEST(Refusal, BrakeTorqueMarkedInvalidIgnoresItsValue) {
  BrakeInfoReport b;
  b.brktrqr_valid = false;
  b.brktrqr_nm = kNaN;
  EXPECT_EQ(encode_payload(b) & 0xFFF, 0xFFFu);
}

TEST(Refusal, UndefinedEnumValuesAreRefused) {
  CanFrame f;
  BrakeCmd bc;
  bc.cmd_type = static_cast<BrakeCmdType>(5);
  EncodeStatus s = encode(bc, f);
  EXPECT_EQ(s.error, EncodeError::kUndefinedValue);
  EXPECT_STREQ(s.refused.field, "CMD_TYPE");
  EXPECT_EQ(s.refused.value, 5.0);
  ThrottleCmd tc;
  tc.cmd_type = static_cast<ThrottleCmdType>(3);
  EXPECT_STREQ(encode(tc, f).refused.field, "CMD_TYPE");
  GearCmd gc;
  gc.gcmd = static_cast<Gear>(6);
  EXPECT_STREQ(encode(gc, f).refused.field, "GCMD");
  GearReport gr;
  gr.reject = static_cast<GearReject>(3);
  EXPECT_STREQ(encode(gr, f).refused.field, "REJECT");
  BrakeReport br;
  br.btype = 2;
  EXPECT_STREQ(encode(br, f).refused.field, "BTYPE");
  SteeringCmd sc;
  sc.cmd_type = static_cast<SteerCmdType>(2);
  EXPECT_STREQ(encode(sc, f).refused.field, "CMD_TYPE");
  License lic;
  lic.mux = 0x01;
  EXPECT_STREQ(encode(lic, f).refused.field, "MUX");
  TurnSignalCmd ts;
  ts.trncmd = static_cast<TurnSignal>(4);
  EXPECT_STREQ(encode(ts, f).refused.field, "TRNCMD");
  EXPECT_EQ(f, CanFrame{});
}

TEST(Refusal, BrakeCmdTypeNoneSendsNoPcmd) {
  BrakeCmd c;
  c.pcmd = 0.7;  // meaningless without a type; not sent
  EXPECT_EQ(encode_payload(c), 0u);
}

// ---------------------------------------------------------------------------------------------
// Decode rejection reasons, in their order of precedence

TEST(DecodeRejects, ErrorExtendedRemoteWrongIdBadDlcAndShortLength) {
  const SteeringReport sentinel{123.0};
  auto check = [&](CanFrame f, DecodeError want) {
    SteeringReport out = sentinel;
    const DecodeStatus s = decode(f, out);
    EXPECT_EQ(s.error, want) << to_string(s.error);
    EXPECT_EQ(out.angle_deg, 123.0) << "output must stay untouched";
  };
  const CanFrame good = frame_of(0x065, 8, 0x0102030405060708ull);
  CanFrame f = good;
  f.error = true;
  f.extended = true;
  check(f, DecodeError::kErrorFrame);
  f = good;
  f.extended = true;
  f.remote = true;
  check(f, DecodeError::kExtendedFrame);
  f = good;
  f.remote = true;
  f.id = 0x064;
  check(f, DecodeError::kRemoteFrame);
  f = good;
  f.id = 0x064;
  f.len = 2;
  check(f, DecodeError::kWrongId);
  f = good;
  f.len = 9;
  check(f, DecodeError::kBadDlc);
  f = good;
  f.len = 7;
  check(f, DecodeError::kShortLength);
  f.len = 0;
  check(f, DecodeError::kShortLength);
}

TEST(DecodeRejects, UndefinedEnumValuesNameTheField) {
  auto field_of = [](auto msg, CanFrame f) {
    const DecodeStatus s = decode(f, msg);
    EXPECT_EQ(s.error, DecodeError::kUndefinedValue);
    return std::string(s.field ? s.field : "");
  };
  for (unsigned t : {5u, 7u, 15u}) EXPECT_EQ(field_of(BrakeCmd{}, frame_of(0x060, 8, at(20, t))), "CMD_TYPE");
  for (unsigned t : {3u, 8u, 15u}) EXPECT_EQ(field_of(ThrottleCmd{}, frame_of(0x062, 8, at(20, t))), "CMD_TYPE");
  for (unsigned t : {2u, 3u}) EXPECT_EQ(field_of(BrakeReport{}, frame_of(0x061, 8, at(48, t))), "BTYPE");
  EXPECT_EQ(field_of(GearCmd{}, frame_of(0x066, 1, 6)), "GCMD");
  EXPECT_EQ(field_of(GearCmd{}, frame_of(0x066, 1, 7)), "GCMD");
  EXPECT_EQ(field_of(GearReport{}, frame_of(0x067, 2, 7)), "STATE");
  EXPECT_EQ(field_of(GearReport{}, frame_of(0x067, 2, at(4, 6))), "CMD");
  EXPECT_EQ(field_of(GearReport{}, frame_of(0x067, 2, at(8, 3))), "REJECT");
  EXPECT_EQ(field_of(GearReport{}, frame_of(0x067, 2, at(8, 4))), "REJECT");
}

TEST(DecodeRejects, LicensePagesOutsideTheSpecAsUnknownMux) {
  for (unsigned mux : {0x01u, 0x7Fu, 0x86u, 0xFFu}) {
    License out;
    out.ready = true;
    const DecodeStatus s = decode(frame_of(0x07E, 8, mux), out);
    EXPECT_EQ(s.error, DecodeError::kUnknownMux) << mux;
    EXPECT_STREQ(s.field, "MUX");
    EXPECT_TRUE(out.ready);
  }
}

TEST(DecodeRejects, EveryReasonHasADistinctName) {
  const DecodeError all[] = {DecodeError::kNone,          DecodeError::kUnknownId,      DecodeError::kErrorFrame,
                             DecodeError::kExtendedFrame, DecodeError::kRemoteFrame,    DecodeError::kWrongId,
                             DecodeError::kBadDlc,        DecodeError::kShortLength,    DecodeError::kUndefinedValue,
                             DecodeError::kUnknownMux,    DecodeError::kReservedBitsSet};
  for (DecodeError a : all) {
    for (DecodeError b : all) {
      if (a != b) {
        EXPECT_STRNE(to_string(a), to_string(b));
      }
    }
  }
  EXPECT_STREQ(to_string(DecodeError::kShortLength), "short length");
  EXPECT_STREQ(to_string(static_cast<DecodeError>(200)), "invalid DecodeError");
}

TEST(Refusal, EveryEncodeErrorHasADistinctName) {
  EXPECT_STREQ(to_string(EncodeError::kNone), "ok");
  EXPECT_STREQ(to_string(EncodeError::kNotANumber), "not a number");
  EXPECT_STREQ(to_string(EncodeError::kUndefinedValue), "undefined value");
  EXPECT_STREQ(to_string(static_cast<EncodeError>(200)), "invalid EncodeError");
}

// ---------------------------------------------------------------------------------------------
// Reserved bits

TEST(ReservedBits, ReportsAreAcceptedAndTheBitsReported) {
  // 0x075 bits 24-30: gear_num / ign_stat, filled by real firmware.
  ThrottleInfoReport t;
  const DecodeStatus s = decode(frame_of(0x075, 8, 0x0001 | at(16, 0xFA) | at(24, 0x7F)), t);
  EXPECT_TRUE(s.ok());
  EXPECT_EQ(s.reserved_bits, at(24, 0x7F));
  EXPECT_DOUBLE_EQ(t.axltrq_nm, 1.5625);
  EXPECT_DOUBLE_EQ(t.apedpc_pct, 100.0);
  // 0x075 bit 15 is reserved and must not become AXLTRQ's sign.
  const DecodeStatus s15 = decode(frame_of(0x075, 8, 0x8001), t);
  EXPECT_EQ(s15.reserved_bits, at(15, 1));
  EXPECT_DOUBLE_EQ(t.axltrq_nm, 1.5625);
}

TEST(ReservedBits, SteeringCmdAlertBitIsAcceptedAndFlagged) {
  SteeringCmd c;
  const DecodeStatus s = decode(frame_of(0x064, 8, at(16, 1) | at(22, 1) | at(24, 0xFA)), c);
  EXPECT_TRUE(s.ok());
  EXPECT_TRUE(s.reserved_set());
  EXPECT_EQ(s.reserved_bits, at(22, 1));
  EXPECT_TRUE(c.en);  // a foreign enabled steering command is still seen (preemption)
  for (unsigned b : {19u, 21u, 32u, 40u, 55u}) {
    EXPECT_EQ(decode(frame_of(0x064, 8, at(b, 1)), c).reserved_bits, at(b, 1)) << b;
  }
}

TEST(ReservedBits, UlcCmdWithAccelModeOrAnyBitAbove37IsRejected) {
  UlcCmd out;
  out.lin_vel_mps = 1.0;
  for (unsigned b = 38; b < 64; ++b) {
    const DecodeStatus s = decode(frame_of(0x076, 8, 2000 | at(b, 1)), out);
    EXPECT_EQ(s.error, DecodeError::kReservedBitsSet) << b;
    EXPECT_EQ(s.reserved_bits, at(b, 1));
    EXPECT_EQ(out.lin_vel_mps, 1.0);
  }
  EXPECT_TRUE(decode(frame_of(0x076, 8, 2000 | at(37, 1)), out).ok());
}

TEST(ReservedBits, UlcCfgJerkLimitsAreAcceptedAndFlagged) {
  UlcCfg c;
  const DecodeStatus s = decode(frame_of(0x077, 8, 40 | at(32, 10) | at(40, 10)), c);
  EXPECT_TRUE(s.ok());
  EXPECT_EQ(s.reserved_bits, at(32, 10) | at(40, 10));
  EXPECT_DOUBLE_EQ(c.lin_accel_mps2, 1.0);
}

TEST(ReservedBits, BytesBeyondTheMessageLengthAreReserved) {
  GearCmd g;
  CanFrame f = frame_of(0x066, 3, 0x04 | at(8, 0xAB));
  const DecodeStatus s = decode(f, g);
  EXPECT_TRUE(s.ok());
  EXPECT_EQ(s.reserved_bits, at(8, 0xAB));
  EXPECT_EQ(g.gcmd, Gear::kDrive);
}

TEST(ReservedBits, BytesPastTheDlcAreIgnoredEvenIfTheFrameHoldsThem) {
  CanFrame f = frame_of(0x066, 8, 0x03 | at(8, 0xFF));
  f.len = 1;  // data[1] still holds 0xFF
  GearCmd g;
  const DecodeStatus s = decode(f, g);
  EXPECT_TRUE(s.ok());
  EXPECT_EQ(s.reserved_bits, 0u);
}

TEST(ReservedBits, BrakeCmdTypeNonePcmdBitsAreReserved) {
  BrakeCmd c;
  const DecodeStatus s = decode(frame_of(0x060, 8, 0x1234), c);
  EXPECT_TRUE(s.ok());
  EXPECT_EQ(s.reserved_bits, 0x1234u);
  EXPECT_EQ(c.pcmd, 0.0);
}

TEST(ReservedBits, LicensePageReservedBitsDependOnMux) {
  License l;
  EXPECT_EQ(decode(frame_of(0x07E, 8, 0x82 | at(48, 0xFFFF)), l).reserved_bits, at(48, 0xFFFF));
  EXPECT_EQ(decode(frame_of(0x07E, 8, 0x85 | at(56, 0x01)), l).reserved_bits, at(56, 0x01));
  EXPECT_EQ(decode(frame_of(0x07E, 8, 0x83 | at(56, 0x01)), l).reserved_bits, 0u);
  EXPECT_EQ(decode(frame_of(0x07E, 8, 0x00 | at(18, 1) | at(11, 1)), l).reserved_bits, at(18, 1) | at(11, 1));
}

TEST(ReservedBits, EncodersAlwaysWriteThemAsZero) {
  UlcReport r;
  r.max_ang_deg = 635.0;
  r.max_rate_degps = 504.0;
  EXPECT_EQ(encode_payload(r) & at(55, 1), 0u);
}

// ---------------------------------------------------------------------------------------------
// Randomized round trips: every legal frame decodes and re-encodes to the same bytes

template <class Msg>
class RoundTrip : public ::testing::Test {};

/// The datasheet's reserved ("Unimplemented") bits, written out by hand from the spec tables:
/// an independent witness of the reserved bits the codec derives from its descriptions.
constexpr std::uint64_t span(unsigned first, unsigned last) {
  return ((last - first + 1 >= 64) ? ~std::uint64_t{0} : ((std::uint64_t{1} << (last - first + 1)) - 1)) << first;
}
constexpr std::uint64_t bit(unsigned n) { return std::uint64_t{1} << n; }
constexpr std::uint64_t beyond(unsigned length) { return length >= 8 ? 0 : ~std::uint64_t{0} << (8 * length); }

struct Page {
  std::uint8_t mux;
  std::uint64_t reserved;
};
constexpr Page kLicensePages[] = {{0x00, span(11, 15) | span(18, 31)}, {0x80, span(11, 15)}, {0x81, span(11, 15)},
                                  {0x82, span(11, 15) | span(48, 63)}, {0x83, span(11, 15)}, {0x84, span(11, 15)},
                                  {0x85, span(11, 15) | span(56, 63)}};

/// Makes a random payload legal for Msg: reserved bits cleared, enums defined, values inside
/// the encode range (SVEL raw 0 re-encodes as 0xFA, tested separately).
std::uint64_t legalize(std::uint32_t id, std::uint64_t p, std::mt19937_64& rng) {
  auto set = [&p](unsigned start, unsigned len, std::uint64_t v) { p = (p & ~span(start, start + len - 1)) | (v << start); };
  auto get = [&p](unsigned start, unsigned len) { return (p >> start) & ((std::uint64_t{1} << len) - 1); };
  auto pick = [&rng](std::initializer_list<std::uint64_t> v) { return *(v.begin() + rng() % v.size()); };
  switch (id) {
    case 0x060:
      p &= ~(span(16, 19) | span(27, 55));
      set(20, 4, pick({0, 1, 2, 3, 4, 6}));
      if (get(20, 4) == 0) set(0, 16, 0);
      if (get(20, 4) == 6) set(0, 16, rng() % 10001);
      break;
    case 0x061:
      p &= ~bit(50);
      set(48, 2, rng() % 2);
      break;
    case 0x062:
      p &= ~(span(16, 19) | span(27, 55));
      set(20, 4, rng() % 3);
      if (get(20, 4) == 0) set(0, 16, 0);
      break;
    case 0x063: p &= ~span(48, 51); break;
    case 0x064: {
      p &= ~(bit(19) | bit(21) | bit(22) | span(32, 55));
      const bool torque = get(23, 1) != 0;
      const std::int64_t lim = torque ? 640 : 5500;
      set(0, 16, static_cast<std::uint16_t>(static_cast<std::int64_t>(rng() % (2 * lim + 1)) - lim));
      set(24, 8, 1 + rng() % 250);
      break;
    }
    case 0x066: p &= ~span(3, 6); set(0, 3, rng() % 6); break;
    case 0x067:
      p &= ~span(11, 14);
      set(0, 3, rng() % 6);
      set(4, 3, rng() % 6);
      set(8, 3, pick({0, 1, 2, 5, 6, 7}));
      break;
    case 0x068: p &= ~span(2, 7); break;
    case 0x069:
      p &= ~(span(2, 12) | bit(15) | bit(17) | bit(22) | span(24, 33) | bit(39) | span(41, 47));
      break;
    case 0x074:
      p &= ~span(44, 63);
      set(24, 8, rng() % 0xFB);
      break;
    case 0x075:
      p &= ~(bit(15) | span(24, 63));
      set(16, 8, rng() % 0xFB);
      break;
    case 0x076: p &= ~span(38, 63); break;
    case 0x077: p &= ~span(32, 63); break;
    case 0x078: p &= ~bit(55); break;
    case 0x07E: {
      const Page& page = kLicensePages[rng() % std::size(kLicensePages)];
      set(0, 8, page.mux);
      p &= ~page.reserved;
      break;
    }
    default: break;
  }
  return p;
}

using AllMessages = ::testing::Types<BrakeCmd, BrakeReport, ThrottleCmd, ThrottleReport, SteeringCmd, SteeringReport,
                                     GearCmd, GearReport, TurnSignalCmd, MiscReport, WheelSpeedReport,
                                     WheelPositionReport, BrakeInfoReport, ThrottleInfoReport, UlcCmd, UlcCfg,
                                     UlcReport, License, Version>;
TYPED_TEST_SUITE(RoundTrip, AllMessages);

TYPED_TEST(RoundTrip, EveryLegalFrameReencodesToTheSameBytes) {
  const MessageDescriptor& d = descriptor_of<TypeParam>();
  std::mt19937_64 rng(0xD8A7u + d.id);
  for (int i = 0; i < 20000; ++i) {
    const std::uint64_t p = legalize(d.id, rng(), rng) & ~beyond(d.length);
    const CanFrame f = frame_of(d.id, d.length, p);
    TypeParam m;
    const DecodeStatus s = decode(f, m);
    ASSERT_TRUE(s.ok()) << std::hex << p << " " << to_string(s.error);
    ASSERT_EQ(s.reserved_bits, 0u) << std::hex << p;
    CanFrame g;
    const EncodeStatus e = encode(m, g);
    ASSERT_TRUE(e.ok()) << std::hex << p;
    ASSERT_FALSE(e.saturated()) << std::hex << p << " " << e.first_saturated.field;
    ASSERT_EQ(g, f) << std::hex << p << " -> " << payload_of(g);
  }
}

TYPED_TEST(RoundTrip, AnyPayloadDecodesOrIsRejectedWithoutTouchingTheOutput) {
  const MessageDescriptor& d = descriptor_of<TypeParam>();
  std::mt19937_64 rng(0x5EEDu + d.id);
  int accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    // Half fully random, half legal payloads with a random DLC (so short frames are seen).
    const std::uint64_t p = (i % 2) == 0 ? rng() : legalize(d.id, rng(), rng);
    CanFrame f = frame_of(d.id, static_cast<std::uint8_t>(rng() % 9), p);
    TypeParam m;
    CanFrame untouched;
    ASSERT_TRUE(encode(m, untouched).ok());
    const DecodeStatus s = decode(f, m);
    CanFrame g;
    ASSERT_TRUE(encode(m, g).ok());  // whatever decodes, encodes
    if (s.ok()) {
      ++accepted;
    } else {
      ASSERT_EQ(g, untouched) << "rejected (" << to_string(s.error) << ") but output changed";
    }
  }
  EXPECT_GT(accepted, 0);
}

TEST(RoundTrip, SvelRawZeroReencodesAs0xFAWhichMeansTheSame500DegPerSecond) {
  SteeringCmd c;
  ASSERT_TRUE(decode(frame_of(0x064, 8, 0), c).ok());
  EXPECT_EQ(encode_payload(c), at(24, 0xFA));
}

TEST(RoundTrip, EngineeringValuesSurviveEncodeThenDecodeWithinHalfAnLsb) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> vel(-81.9, 81.9), yaw(-8.19, 8.19), curv(-0.1998, 0.1998);
  for (int i = 0; i < 10000; ++i) {
    UlcCmd c;
    c.lin_vel_mps = vel(rng);
    c.curv = (i % 2) == 1;
    c.yaw_cmd = c.curv ? curv(rng) : yaw(rng);
    CanFrame f;
    ASSERT_TRUE(encode(c, f).ok());
    UlcCmd d;
    ASSERT_TRUE(decode(f, d).ok());
    EXPECT_NEAR(d.lin_vel_mps, c.lin_vel_mps, 0.0025 / 2 + 1e-12);
    EXPECT_NEAR(d.yaw_cmd, c.yaw_cmd, (c.curv ? 6.1e-6 : 2.5e-4) / 2 + 1e-12);
    EXPECT_EQ(d.curv, c.curv);
  }
}

// ---------------------------------------------------------------------------------------------
// Sign extension at the edges of every narrow signed field

TEST(SignExtension, NarrowSignedFieldsFlipAtTheirTopBit) {
  SteeringReport sr;
  ASSERT_TRUE(decode(frame_of(0x065, 8, at(16, 0x3FFF)), sr).ok());
  EXPECT_DOUBLE_EQ(sr.cmd, 1638.3);
  ASSERT_TRUE(decode(frame_of(0x065, 8, at(16, 0x4000)), sr).ok());
  EXPECT_DOUBLE_EQ(sr.cmd, -1638.4);
  ThrottleInfoReport ti;
  ASSERT_TRUE(decode(frame_of(0x075, 8, 0x3FFF), ti).ok());
  EXPECT_GT(ti.axltrq_nm, 0.0);
  ASSERT_TRUE(decode(frame_of(0x075, 8, 0x4000), ti).ok());
  EXPECT_LT(ti.axltrq_nm, 0.0);
  UlcReport ur;
  ASSERT_TRUE(decode(frame_of(0x078, 8, 0x0FFF | at(16, 0x1000) | at(32, 0x7F) | at(40, 0x80)), ur).ok());
  EXPECT_DOUBLE_EQ(ur.speed_ref_mps, 81.9);
  EXPECT_DOUBLE_EQ(ur.speed_meas_mps, -81.92);
  EXPECT_DOUBLE_EQ(ur.accel_ref_mps2, 6.35);
  EXPECT_DOUBLE_EQ(ur.accel_meas_mps2, -6.4);
}

TEST(SignExtension, NegativeValuesEncodeIntoTheirFieldOnly) {
  SteeringReport sr;
  sr.cmd = -0.1;
  sr.angle_deg = -0.1;
  sr.torque_nm = -0.0625;
  EXPECT_EQ(encode_payload(sr), 0xFFFFu | at(16, 0x7FFF) | at(48, 0xFF));  // TMODE (bit 31) clear
  ThrottleInfoReport ti;
  ti.axltrq_nm = -1.5625;
  EXPECT_EQ(encode_payload(ti), 0x7FFFu);  // bit 15 clear
  UlcReport ur;
  ur.speed_ref_mps = -0.02;
  ur.speed_meas_mps = -0.02;
  EXPECT_EQ(encode_payload(ur), 0x1FFFu | at(16, 0x1FFF));
}

}  // namespace
}  // namespace ulc::dbw

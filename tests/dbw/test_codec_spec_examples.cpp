// Every example value the datasheet (with NOTES.md) and the reference csv give, decoded and
// encoded both ways, bit for bit.

#include <gtest/gtest.h>

#include <cstdint>

#include "tests/dbw/frames.hpp"
#include "ulc/dbw/codec.hpp"

namespace ulc::dbw {
namespace {

using test::at;
using test::frame_of;
using test::payload_of;

template <class Msg>
Msg decode_ok(const CanFrame& f) {
  Msg m;
  const DecodeStatus s = decode(f, m);
  EXPECT_TRUE(s.ok()) << to_string(s.error) << " " << (s.field ? s.field : "");
  return m;
}

template <class Msg>
std::uint64_t encode_ok(const Msg& m) {
  CanFrame f;
  const EncodeStatus s = encode(m, f);
  EXPECT_TRUE(s.ok()) << to_string(s.error);
  EXPECT_FALSE(s.saturated()) << s.first_saturated.field;
  EXPECT_EQ(f.id, descriptor_of<Msg>().id);
  EXPECT_EQ(f.len, descriptor_of<Msg>().length);
  return payload_of(f);
}

// ---------------------------------------------------------------------------------------------
// 0x064 steering command

struct ScmdExample {
  std::uint16_t raw;
  SteerCmdType type;
  double value;
};

class SteeringCmdScmd : public ::testing::TestWithParam<ScmdExample> {};

TEST_P(SteeringCmdScmd, DecodesAndEncodesTheSpecExample) {
  const ScmdExample e = GetParam();
  const std::uint64_t p = e.raw | (e.type == SteerCmdType::kTorque ? at(23, 1) : 0);
  const auto m = decode_ok<SteeringCmd>(frame_of(0x064, 8, p));
  EXPECT_EQ(m.cmd_type, e.type);
  EXPECT_DOUBLE_EQ(m.scmd, e.value);
  SteeringCmd c;
  c.cmd_type = e.type;
  c.scmd = e.value;
  c.svel_degps = 2.0;
  EXPECT_EQ(encode_ok(c), p | at(24, 0x01));
}

INSTANTIATE_TEST_SUITE_P(
    Spec, SteeringCmdScmd,
    ::testing::Values(ScmdExample{0x157C, SteerCmdType::kAngle, 550.0},
                      ScmdExample{0x0001, SteerCmdType::kAngle, 0.1},
                      ScmdExample{0x0000, SteerCmdType::kAngle, 0.0},
                      ScmdExample{0xFFFF, SteerCmdType::kAngle, -0.1},
                      ScmdExample{0xEA84, SteerCmdType::kAngle, -550.0},
                      ScmdExample{0x0280, SteerCmdType::kTorque, 5.0},
                      ScmdExample{0x0001, SteerCmdType::kTorque, 0.0078125},
                      ScmdExample{0x0000, SteerCmdType::kTorque, 0.0},
                      ScmdExample{0xFFFF, SteerCmdType::kTorque, -0.0078125},
                      ScmdExample{0xFD80, SteerCmdType::kTorque, -5.0}));

TEST(SteeringCmd, SvelRawZeroMeansNoLimitOf500DegPerSecond) {
  EXPECT_DOUBLE_EQ(decode_ok<SteeringCmd>(frame_of(0x064, 8, at(24, 0x00))).svel_degps, 500.0);
  EXPECT_DOUBLE_EQ(decode_ok<SteeringCmd>(frame_of(0x064, 8, at(24, 0x01))).svel_degps, 2.0);
  EXPECT_DOUBLE_EQ(decode_ok<SteeringCmd>(frame_of(0x064, 8, at(24, 0x02))).svel_degps, 4.0);
  EXPECT_DOUBLE_EQ(decode_ok<SteeringCmd>(frame_of(0x064, 8, at(24, 0xFA))).svel_degps, 500.0);
}

TEST(SteeringCmd, Encodes500DegPerSecondAs0xFA) {
  SteeringCmd c;
  c.svel_degps = 500.0;
  EXPECT_EQ(encode_ok(c), at(24, 0xFA));
}

TEST(SteeringCmd, FlagsAndCountSitAtTheirSpecBits) {
  const auto m = decode_ok<SteeringCmd>(
      frame_of(0x064, 8, at(16, 1) | at(17, 1) | at(18, 1) | at(20, 1) | at(24, 0xFA) | at(56, 0xA5)));
  EXPECT_TRUE(m.en);
  EXPECT_TRUE(m.clear);
  EXPECT_TRUE(m.ignore);
  EXPECT_TRUE(m.quiet);
  EXPECT_EQ(m.count, 0xA5);
  for (unsigned b : {16u, 17u, 18u, 20u}) {
    const auto one = decode_ok<SteeringCmd>(frame_of(0x064, 8, at(b, 1) | at(24, 0xFA)));
    EXPECT_EQ(one.en, b == 16);
    EXPECT_EQ(one.clear, b == 17);
    EXPECT_EQ(one.ignore, b == 18);
    EXPECT_EQ(one.quiet, b == 20);
  }
  SteeringCmd c = m;
  EXPECT_EQ(encode_ok(c), at(16, 1) | at(17, 1) | at(18, 1) | at(20, 1) | at(24, 0xFA) | at(56, 0xA5));
}

// ---------------------------------------------------------------------------------------------
// 0x065 steering report

TEST(SteeringReport, AngleDecodesTheSpecExamples) {
  EXPECT_DOUBLE_EQ(decode_ok<SteeringReport>(frame_of(0x065, 8, 0x157C)).angle_deg, 550.0);
  EXPECT_DOUBLE_EQ(decode_ok<SteeringReport>(frame_of(0x065, 8, 0x0001)).angle_deg, 0.1);
  EXPECT_DOUBLE_EQ(decode_ok<SteeringReport>(frame_of(0x065, 8, 0x0000)).angle_deg, 0.0);
  EXPECT_DOUBLE_EQ(decode_ok<SteeringReport>(frame_of(0x065, 8, 0xFFFF)).angle_deg, -0.1);
  EXPECT_DOUBLE_EQ(decode_ok<SteeringReport>(frame_of(0x065, 8, 0xEA84)).angle_deg, -550.0);
}

struct CmdExample {
  std::uint16_t raw15;
  bool tmode;
  double value;
};

class SteeringReportCmd : public ::testing::TestWithParam<CmdExample> {};

TEST_P(SteeringReportCmd, Is15BitSignedAndScaledByTmode) {
  const CmdExample e = GetParam();
  const std::uint64_t p = at(16, e.raw15) | (e.tmode ? at(31, 1) : 0);
  const auto m = decode_ok<SteeringReport>(frame_of(0x065, 8, p));
  EXPECT_EQ(m.tmode, e.tmode);
  EXPECT_DOUBLE_EQ(m.cmd, e.value);
  SteeringReport r;
  r.tmode = e.tmode;
  r.cmd = e.value;
  EXPECT_EQ(encode_ok(r), p);
}

INSTANTIATE_TEST_SUITE_P(
    Spec, SteeringReportCmd,
    ::testing::Values(CmdExample{0x157C, false, 550.0}, CmdExample{0x0001, false, 0.1},
                      CmdExample{0x0000, false, 0.0}, CmdExample{0x7FFF, false, -0.1},
                      CmdExample{0x6A84, false, -550.0},  // NOTES: not the spec's 0xEA84
                      CmdExample{0x0280, true, 5.0}, CmdExample{0x0001, true, 0.0078125},
                      CmdExample{0x0000, true, 0.0}, CmdExample{0x7FFF, true, -0.0078125},
                      CmdExample{0x7D80, true, -5.0},
                      // the edges of 15 bits
                      CmdExample{0x3FFF, false, 1638.3}, CmdExample{0x4000, false, -1638.4},
                      CmdExample{0x3FFF, true, 127.9921875}, CmdExample{0x4000, true, -128.0}));

TEST(SteeringReport, TmodeBitDoesNotLeakIntoCmdSign) {
  // 0x80 in byte 3 is TMODE, not CMD's sign: CMD 0x0001 with TMODE set is +1/128 N-m.
  const auto m = decode_ok<SteeringReport>(frame_of(0x065, 8, at(16, 0x0001) | at(31, 1)));
  EXPECT_TRUE(m.tmode);
  EXPECT_DOUBLE_EQ(m.cmd, 0.0078125);
}

TEST(SteeringReport, SpeedIsUnsignedHundredthsOfKph) {
  EXPECT_DOUBLE_EQ(decode_ok<SteeringReport>(frame_of(0x065, 8, at(32, 0))).speed_kph, 0.0);
  EXPECT_DOUBLE_EQ(decode_ok<SteeringReport>(frame_of(0x065, 8, at(32, 1))).speed_kph, 0.01);
  EXPECT_DOUBLE_EQ(decode_ok<SteeringReport>(frame_of(0x065, 8, at(32, 65535))).speed_kph, 655.35);
}

TEST(SteeringReport, TorqueIsInt8SixteenthsOfNm) {
  EXPECT_DOUBLE_EQ(decode_ok<SteeringReport>(frame_of(0x065, 8, at(48, 0x7F))).torque_nm, 7.9375);
  EXPECT_DOUBLE_EQ(decode_ok<SteeringReport>(frame_of(0x065, 8, at(48, 0x01))).torque_nm, 0.0625);
  EXPECT_DOUBLE_EQ(decode_ok<SteeringReport>(frame_of(0x065, 8, at(48, 0x00))).torque_nm, 0.0);
  EXPECT_DOUBLE_EQ(decode_ok<SteeringReport>(frame_of(0x065, 8, at(48, 0xFF))).torque_nm, -0.0625);
  EXPECT_DOUBLE_EQ(decode_ok<SteeringReport>(frame_of(0x065, 8, at(48, 0x80))).torque_nm, -8.0);
}

TEST(SteeringReport, EachFlagHasItsOwnBit) {
  const unsigned bits[] = {56, 57, 58, 59, 60, 61, 62, 63};
  for (unsigned b : bits) {
    const auto m = decode_ok<SteeringReport>(frame_of(0x065, 8, at(b, 1)));
    const bool flags[] = {m.en, m.override, m.fltpwr, m.fltwdc, m.flt1, m.flt2, m.fltcal, m.tmout};
    for (unsigned i = 0; i < 8; ++i) EXPECT_EQ(flags[i], bits[i] == b) << "bit " << b;
    EXPECT_EQ(encode_ok(m), at(b, 1));
  }
}

// ---------------------------------------------------------------------------------------------
// 0x076 ULC command

TEST(UlcCmd, LinVelDecodesTheSpecSaturationLimits) {
  EXPECT_DOUBLE_EQ(decode_ok<UlcCmd>(frame_of(0x076, 8, 0xF510)).lin_vel_mps, -7.0);
  EXPECT_DOUBLE_EQ(decode_ok<UlcCmd>(frame_of(0x076, 8, 0x4650)).lin_vel_mps, 45.0);
  UlcCmd c;
  c.lin_vel_mps = -7.0;
  EXPECT_EQ(encode_ok(c), 0xF510u);
  c.lin_vel_mps = 45.0;
  EXPECT_EQ(encode_ok(c), 0x4650u);
}

TEST(UlcCmd, YawCmdIsYawRateWhenCurvIsClear) {
  EXPECT_DOUBLE_EQ(decode_ok<UlcCmd>(frame_of(0x076, 8, at(16, 0x8000))).yaw_cmd, -8.192);
  EXPECT_DOUBLE_EQ(decode_ok<UlcCmd>(frame_of(0x076, 8, at(16, 0x7FFF))).yaw_cmd, 8.19175);
  EXPECT_DOUBLE_EQ(decode_ok<UlcCmd>(frame_of(0x076, 8, at(16, 0x0001))).yaw_cmd, 2.5e-4);
}

TEST(UlcCmd, YawCmdIsCurvatureWhenCurvIsSet) {
  const auto max = decode_ok<UlcCmd>(frame_of(0x076, 8, at(16, 0x7FFF) | at(32, 1)));
  EXPECT_TRUE(max.curv);
  EXPECT_DOUBLE_EQ(max.yaw_cmd, 32767 * 6.1e-6);  // the spec's "0.1999 1/m"
  EXPECT_NEAR(max.yaw_cmd, 0.1999, 1e-4);
  const auto min = decode_ok<UlcCmd>(frame_of(0x076, 8, at(16, 0x8000) | at(32, 1)));
  EXPECT_DOUBLE_EQ(min.yaw_cmd, -32768 * 6.1e-6);
  EXPECT_NEAR(min.yaw_cmd, -0.1999, 1e-4);
}

TEST(UlcCmd, EnableBitsSitAt32To37) {
  const char* names[] = {"CURV", "PARK", "SHIFT", "STEER", "PEDALS", "CLEAR"};
  for (unsigned i = 0; i < 6; ++i) {
    const auto m = decode_ok<UlcCmd>(frame_of(0x076, 8, at(32 + i, 1)));
    const bool flags[] = {m.curv, m.park, m.shift, m.steer, m.pedals, m.clear};
    for (unsigned j = 0; j < 6; ++j) EXPECT_EQ(flags[j], i == j) << names[i];
    EXPECT_EQ(encode_ok(m), at(32 + i, 1));
  }
}

// ---------------------------------------------------------------------------------------------
// 0x077 ULC config

TEST(UlcCfg, DecodesTheSpecSaturationLimits) {
  const auto lo = decode_ok<UlcCfg>(frame_of(0x077, 8, 0x0C | at(8, 0x0C) | at(16, 0x14) | at(24, 0x19)));
  EXPECT_DOUBLE_EQ(lo.lin_accel_mps2, 0.3);
  EXPECT_DOUBLE_EQ(lo.lin_decel_mps2, 0.3);
  EXPECT_DOUBLE_EQ(lo.lat_accel_mps2, 1.0);
  EXPECT_DOUBLE_EQ(lo.ang_accel_radps2, 0.5);
  const auto hi = decode_ok<UlcCfg>(frame_of(0x077, 8, 0x78 | at(8, 0xF0) | at(16, 0xFF) | at(24, 0xFF)));
  EXPECT_DOUBLE_EQ(hi.lin_accel_mps2, 3.0);
  EXPECT_DOUBLE_EQ(hi.lin_decel_mps2, 6.0);
  EXPECT_DOUBLE_EQ(hi.lat_accel_mps2, 12.75);
  EXPECT_DOUBLE_EQ(hi.ang_accel_radps2, 5.1);
  EXPECT_EQ(encode_ok(lo), 0x0Cu | at(8, 0x0C) | at(16, 0x14) | at(24, 0x19));
  EXPECT_EQ(encode_ok(hi), 0x78u | at(8, 0xF0) | at(16, 0xFF) | at(24, 0xFF));
}

TEST(UlcCfg, ZeroMeansDefaultAndDecodesAsZero) {
  const auto m = decode_ok<UlcCfg>(frame_of(0x077, 8, 0));
  EXPECT_EQ(m.lin_accel_mps2, 0.0);
  EXPECT_EQ(m.lin_decel_mps2, 0.0);
  EXPECT_EQ(m.lat_accel_mps2, 0.0);
  EXPECT_EQ(m.ang_accel_radps2, 0.0);
}

// ---------------------------------------------------------------------------------------------
// 0x078 ULC report

TEST(UlcReport, SpeedFieldsAre13BitSigned) {
  EXPECT_DOUBLE_EQ(decode_ok<UlcReport>(frame_of(0x078, 8, 0x0FFF)).speed_ref_mps, 81.9);
  EXPECT_DOUBLE_EQ(decode_ok<UlcReport>(frame_of(0x078, 8, 0x1000)).speed_ref_mps, -81.92);
  EXPECT_DOUBLE_EQ(decode_ok<UlcReport>(frame_of(0x078, 8, 0x1FFF)).speed_ref_mps, -0.02);
  EXPECT_DOUBLE_EQ(decode_ok<UlcReport>(frame_of(0x078, 8, at(16, 0x0FFF))).speed_meas_mps, 81.9);
  EXPECT_DOUBLE_EQ(decode_ok<UlcReport>(frame_of(0x078, 8, at(16, 0x1000))).speed_meas_mps, -81.92);
  EXPECT_DOUBLE_EQ(decode_ok<UlcReport>(frame_of(0x078, 8, at(16, 0x1FFF))).speed_meas_mps, -0.02);
}

TEST(UlcReport, FlagsAboveThe13BitFieldsDoNotLeakIntoThem) {
  const auto m = decode_ok<UlcReport>(
      frame_of(0x078, 8, 0x0001 | at(13, 7) | at(16, 0x0001) | at(29, 7)));
  EXPECT_DOUBLE_EQ(m.speed_ref_mps, 0.02);
  EXPECT_DOUBLE_EQ(m.speed_meas_mps, 0.02);
  EXPECT_TRUE(m.tmout && m.pedals && m.mode && m.override && m.steer && m.curv);
  for (unsigned b : {13u, 14u, 15u, 29u, 30u, 31u, 62u, 63u}) {
    const auto one = decode_ok<UlcReport>(frame_of(0x078, 8, at(b, 1)));
    const bool flags[] = {one.tmout, one.pedals, one.mode, one.override, one.steer, one.curv, one.pre_st, one.pre_pd};
    const unsigned bits[] = {13, 14, 15, 29, 30, 31, 62, 63};
    for (unsigned i = 0; i < 8; ++i) EXPECT_EQ(flags[i], bits[i] == b) << "bit " << b;
    EXPECT_EQ(encode_ok(one), at(b, 1));
  }
}

TEST(UlcReport, AccelsAreInt8AndLimitsAreUnsigned) {
  const auto m = decode_ok<UlcReport>(
      frame_of(0x078, 8, at(32, 0x80) | at(40, 0x7F) | at(48, 0x7F) | at(56, 0x3F)));
  EXPECT_DOUBLE_EQ(m.accel_ref_mps2, -6.4);
  EXPECT_DOUBLE_EQ(m.accel_meas_mps2, 6.35);
  EXPECT_DOUBLE_EQ(m.max_ang_deg, 635.0);
  EXPECT_DOUBLE_EQ(m.max_rate_degps, 504.0);
  EXPECT_FALSE(m.pre_st);
  EXPECT_FALSE(m.pre_pd);
}

// ---------------------------------------------------------------------------------------------
// 0x068 turn signal, 0x069 misc

TEST(TurnSignalCmd, TrncmdIsBits0To1) {
  for (std::uint8_t v = 0; v < 4; ++v) {
    const auto m = decode_ok<TurnSignalCmd>(frame_of(0x068, 1, v));
    EXPECT_EQ(static_cast<std::uint8_t>(m.trncmd), v);
    EXPECT_EQ(encode_ok(m), v);
  }
}

TEST(MiscReport, EachButtonHasItsSpecBit) {
  const unsigned bits[] = {13, 14, 16, 18, 19, 20, 21, 23, 34, 35, 36, 37, 38, 40};
  for (unsigned b : bits) {
    const auto m = decode_ok<MiscReport>(frame_of(0x069, 6, at(b, 1)));
    const bool flags[] = {m.res,    m.cncl, m.onoff, m.sinc,  m.sdec,  m.ginc,  m.gdec,
                          m.fltbus, m.ldok, m.ldup,  m.lddwn, m.ldlft, m.ldrht, m.ccmode};
    for (unsigned i = 0; i < 14; ++i) EXPECT_EQ(flags[i], bits[i] == b) << "bit " << b;
    EXPECT_EQ(encode_ok(m), at(b, 1));
  }
  EXPECT_EQ(decode_ok<MiscReport>(frame_of(0x069, 6, 2)).trnstat, TurnSignal::kRight);
}

// ---------------------------------------------------------------------------------------------
// 0x06A wheel speed, 0x070 wheel position

TEST(WheelSpeedReport, EveryWheelDecodesTheSpecExamples) {
  const std::uint16_t raws[] = {0x7FFF, 0x0001, 0x0000, 0xFFFF, 0x8000};
  const double values[] = {327.67, 0.01, 0.0, -0.01, -327.68};
  for (unsigned w = 0; w < 4; ++w) {
    for (unsigned i = 0; i < 5; ++i) {
      const auto m = decode_ok<WheelSpeedReport>(frame_of(0x06A, 8, at(16 * w, raws[i])));
      const double got[] = {m.fl_radps, m.fr_radps, m.rl_radps, m.rr_radps};
      for (unsigned k = 0; k < 4; ++k) EXPECT_DOUBLE_EQ(got[k], k == w ? values[i] : 0.0);
      EXPECT_EQ(encode_ok(m), at(16 * w, raws[i]));
    }
  }
}

TEST(WheelPositionReport, EveryWheelIsASignedCount) {
  const std::uint16_t raws[] = {0x7FFF, 0x0001, 0x0000, 0xFFFF, 0x8000};
  const int values[] = {32767, 1, 0, -1, -32768};
  for (unsigned w = 0; w < 4; ++w) {
    for (unsigned i = 0; i < 5; ++i) {
      const auto m = decode_ok<WheelPositionReport>(frame_of(0x070, 8, at(16 * w, raws[i])));
      const int got[] = {m.fl, m.fr, m.rl, m.rr};
      for (unsigned k = 0; k < 4; ++k) EXPECT_EQ(got[k], k == w ? values[i] : 0);
      EXPECT_EQ(encode_ok(m), at(16 * w, raws[i]));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// 0x074 brake info, 0x075 throttle info

TEST(BrakeInfoReport, TorquesDecodeTheSpecExamples) {
  const auto a = decode_ok<BrakeInfoReport>(frame_of(0x074, 8, 0x001 | at(12, 0xFFE)));
  EXPECT_DOUBLE_EQ(a.brktrqr_nm, 3.0);
  EXPECT_TRUE(a.brktrqr_valid);
  EXPECT_DOUBLE_EQ(a.brktrqa_nm, 12282.0);
  EXPECT_TRUE(a.brktrqa_valid);
  EXPECT_EQ(encode_ok(a), 0x001u | at(12, 0xFFE));
}

TEST(BrakeInfoReport, TorqueOf0xFFFIsInvalidAndRoundTrips) {
  const auto m = decode_ok<BrakeInfoReport>(frame_of(0x074, 8, 0xFFF | at(12, 0xFFF)));
  EXPECT_FALSE(m.brktrqr_valid);
  EXPECT_FALSE(m.brktrqa_valid);
  EXPECT_EQ(m.brktrqr_nm, 0.0);
  EXPECT_EQ(m.brktrqa_nm, 0.0);
  EXPECT_EQ(encode_ok(m), 0xFFFu | at(12, 0xFFF));
}

TEST(BrakeInfoReport, PedalPressureAndStationaryDecodeTheSpecExamples) {
  EXPECT_DOUBLE_EQ(decode_ok<BrakeInfoReport>(frame_of(0x074, 8, at(24, 0x01))).bpedpc_pct, 0.4);
  EXPECT_DOUBLE_EQ(decode_ok<BrakeInfoReport>(frame_of(0x074, 8, at(24, 0xFA))).bpedpc_pct, 100.0);
  EXPECT_DOUBLE_EQ(decode_ok<BrakeInfoReport>(frame_of(0x074, 8, at(32, 0x001))).brkprsr_bar, 0.1);
  EXPECT_DOUBLE_EQ(decode_ok<BrakeInfoReport>(frame_of(0x074, 8, at(32, 0x7D0))).brkprsr_bar, 200.0);
  EXPECT_DOUBLE_EQ(decode_ok<BrakeInfoReport>(frame_of(0x074, 8, at(32, 0x7FF))).brkprsr_bar, 204.7);
  const auto s = decode_ok<BrakeInfoReport>(frame_of(0x074, 8, at(43, 1)));
  EXPECT_TRUE(s.statnry);
  EXPECT_EQ(s.brkprsr_bar, 0.0);
  EXPECT_EQ(encode_ok(s), at(43, 1));
}

TEST(ThrottleInfoReport, AxleTorqueIs15BitSignedInSteps_of1_5625Nm) {
  EXPECT_DOUBLE_EQ(decode_ok<ThrottleInfoReport>(frame_of(0x075, 8, 0x3FFF)).axltrq_nm, 25598.4375);
  EXPECT_DOUBLE_EQ(decode_ok<ThrottleInfoReport>(frame_of(0x075, 8, 0x0001)).axltrq_nm, 1.5625);
  EXPECT_DOUBLE_EQ(decode_ok<ThrottleInfoReport>(frame_of(0x075, 8, 0x0000)).axltrq_nm, 0.0);
  EXPECT_DOUBLE_EQ(decode_ok<ThrottleInfoReport>(frame_of(0x075, 8, 0x7FFF)).axltrq_nm, -1.5625);
  EXPECT_DOUBLE_EQ(decode_ok<ThrottleInfoReport>(frame_of(0x075, 8, 0x4000)).axltrq_nm, -25600.0);
  ThrottleInfoReport t;
  t.axltrq_nm = -25600.0;
  EXPECT_EQ(encode_ok(t), 0x4000u);
  t.axltrq_nm = -1.5625;
  EXPECT_EQ(encode_ok(t), 0x7FFFu);
}

TEST(ThrottleInfoReport, AcceleratorPedalDecodesTheSpecExamples) {
  EXPECT_DOUBLE_EQ(decode_ok<ThrottleInfoReport>(frame_of(0x075, 8, at(16, 0x00))).apedpc_pct, 0.0);
  EXPECT_DOUBLE_EQ(decode_ok<ThrottleInfoReport>(frame_of(0x075, 8, at(16, 0x01))).apedpc_pct, 0.4);
  EXPECT_DOUBLE_EQ(decode_ok<ThrottleInfoReport>(frame_of(0x075, 8, at(16, 0xFA))).apedpc_pct, 100.0);
}

// ---------------------------------------------------------------------------------------------
// 0x07E license, 0x07F version

TEST(License, CommonBitsAreReadyTrialExpiredAt8To10) {
  const auto m = decode_ok<License>(frame_of(0x07E, 8, 0x80 | at(8, 1) | at(10, 1)));
  EXPECT_EQ(m.mux, 0x80);
  EXPECT_TRUE(m.ready);
  EXPECT_FALSE(m.trial);
  EXPECT_TRUE(m.expired);
  EXPECT_TRUE(decode_ok<License>(frame_of(0x07E, 8, at(9, 1))).trial);
}

TEST(License, FeaturePageCarriesEnabledTrialAndCounts) {
  const auto m = decode_ok<License>(
      frame_of(0x07E, 8, 0x00 | at(16, 1) | at(17, 1) | at(32, 0x1234) | at(48, 0xBEEF)));
  EXPECT_TRUE(m.feature_enabled);
  EXPECT_TRUE(m.feature_trial);
  EXPECT_EQ(m.trials_used, 0x1234);
  EXPECT_EQ(m.trials_remaining, 0xBEEF);
  EXPECT_EQ(encode_ok(m), at(16, 1) | at(17, 1) | at(32, 0x1234) | at(48, 0xBEEF));
}

TEST(License, StringPagesCarryTheirBytesFromByte2) {
  const auto vin2 = decode_ok<License>(frame_of(0x07E, 8, 0x85 | at(16, 0x3534333231ull)));
  ASSERT_EQ(vin2.mux, 0x85);
  EXPECT_EQ(vin2.bytes[0], '1');
  EXPECT_EQ(vin2.bytes[4], '5');
  EXPECT_EQ(vin2.bytes[5], 0);
  const auto mac = decode_ok<License>(frame_of(0x07E, 8, 0x80 | at(16, 0x665544332211ull)));
  EXPECT_EQ(mac.bytes[0], 0x11);
  EXPECT_EQ(mac.bytes[5], 0x66);
  EXPECT_EQ(encode_ok(mac), 0x80u | at(16, 0x665544332211ull));
}

TEST(Version, DecodesSteeringModuleOnFcaRu) {
  const auto v = decode_ok<Version>(frame_of(0x07F, 8, 0x03 | at(8, 0x10) | at(16, 1) | at(32, 2) | at(48, 0xFFFF)));
  EXPECT_EQ(v.module, 0x03);
  EXPECT_EQ(v.platform, 0x10);
  EXPECT_EQ(v.major, 1);
  EXPECT_EQ(v.minor, 2);
  EXPECT_EQ(v.build, 0xFFFF);
  EXPECT_EQ(encode_ok(v), 0x03u | at(8, 0x10) | at(16, 1) | at(32, 2) | at(48, 0xFFFF));
}

// ---------------------------------------------------------------------------------------------
// Reference csv frames: 0x060..0x063, 0x066, 0x067

TEST(BrakeCmd, PcmdScaleFollowsCmdType) {
  const auto pedal = decode_ok<BrakeCmd>(frame_of(0x060, 8, 0xFFFF | at(20, 1)));
  EXPECT_EQ(pedal.cmd_type, BrakeCmdType::kPedal);
  EXPECT_DOUBLE_EQ(pedal.pcmd, 1.0);
  const auto percent = decode_ok<BrakeCmd>(frame_of(0x060, 8, 0x8000 | at(20, 2)));
  EXPECT_DOUBLE_EQ(percent.pcmd, 32768.0 / 65535.0);
  const auto torque = decode_ok<BrakeCmd>(frame_of(0x060, 8, 925 | at(20, 3)));
  EXPECT_DOUBLE_EQ(torque.pcmd, 925.0);
  const auto torque_rq = decode_ok<BrakeCmd>(frame_of(0x060, 8, 3412 | at(20, 4)));
  EXPECT_EQ(torque_rq.cmd_type, BrakeCmdType::kTorqueRq);
  EXPECT_DOUBLE_EQ(torque_rq.pcmd, 3412.0);
  const auto decel = decode_ok<BrakeCmd>(frame_of(0x060, 8, 10000 | at(20, 6)));
  EXPECT_DOUBLE_EQ(decel.pcmd, 10.0);
  EXPECT_EQ(encode_ok(decel), 10000u | at(20, 6));
  EXPECT_EQ(encode_ok(pedal), 0xFFFFu | at(20, 1));
}

TEST(BrakeCmd, FlagsAndCountSitAtTheirCsvBits) {
  const auto m = decode_ok<BrakeCmd>(frame_of(0x060, 8, at(24, 1) | at(25, 1) | at(26, 1) | at(56, 7)));
  EXPECT_TRUE(m.en && m.clear && m.ignore);
  EXPECT_EQ(m.count, 7);
  EXPECT_EQ(m.cmd_type, BrakeCmdType::kNone);
  EXPECT_EQ(encode_ok(m), at(24, 1) | at(25, 1) | at(26, 1) | at(56, 7));
}

TEST(BrakeReport, PedalEmulatorValuesAreFractions) {
  const auto m = decode_ok<BrakeReport>(frame_of(0x061, 8, 0xFFFF | at(16, 0) | at(32, 0xFFFF)));
  EXPECT_EQ(m.btype, 0);
  EXPECT_DOUBLE_EQ(m.pi, 1.0);
  EXPECT_DOUBLE_EQ(m.pc, 0.0);
  EXPECT_DOUBLE_EQ(m.po, 1.0);
}

TEST(BrakeReport, DecelBrakingValuesAreTorqueAndDecel) {
  const auto m = decode_ok<BrakeReport>(frame_of(0x061, 8, 1200 | at(16, 2500) | at(32, 2400) | at(48, 1)));
  EXPECT_EQ(m.btype, 1);
  EXPECT_DOUBLE_EQ(m.pi, 1200.0);
  EXPECT_DOUBLE_EQ(m.pc, 2.5);
  EXPECT_DOUBLE_EQ(m.po, 2.4);
  EXPECT_EQ(encode_ok(m), 1200u | at(16, 2500) | at(32, 2400) | at(48, 1));
}

TEST(BrakeReport, WatchdogAndFlagBitsFollowTheCsv) {
  const auto w = decode_ok<BrakeReport>(frame_of(0x061, 8, at(51, 1) | at(52, 0xF)));
  EXPECT_TRUE(w.wdcbrk);
  EXPECT_EQ(w.wdcsrc, 15);
  const unsigned bits[] = {56, 57, 58, 59, 60, 61, 62, 63};
  for (unsigned b : bits) {
    const auto m = decode_ok<BrakeReport>(frame_of(0x061, 8, at(b, 1)));
    const bool flags[] = {m.enabled, m.override, m.driver, m.fltwdc, m.flt1, m.flt2, m.fltpwr, m.tmout};
    for (unsigned i = 0; i < 8; ++i) EXPECT_EQ(flags[i], bits[i] == b) << "bit " << b;
    EXPECT_EQ(encode_ok(m), at(b, 1));
  }
}

TEST(ThrottleCmd, PcmdIsAFractionForPedalAndPercent) {
  const auto m = decode_ok<ThrottleCmd>(frame_of(0x062, 8, 0xFFFF | at(20, 2) | at(24, 1) | at(56, 3)));
  EXPECT_EQ(m.cmd_type, ThrottleCmdType::kPercent);
  EXPECT_DOUBLE_EQ(m.pcmd, 1.0);
  EXPECT_TRUE(m.en);
  EXPECT_EQ(m.count, 3);
  ThrottleCmd c;
  c.cmd_type = ThrottleCmdType::kPedal;
  c.pcmd = 0.15;
  EXPECT_EQ(encode_ok(c), 9830u | at(20, 1));  // 0.15 * 65535 = 9830.25
}

TEST(ThrottleReport, FlagBitsFollowTheCsv) {
  const unsigned bits[] = {56, 57, 58, 59, 60, 61, 62, 63};
  for (unsigned b : bits) {
    const auto m = decode_ok<ThrottleReport>(frame_of(0x063, 8, at(b, 1)));
    const bool flags[] = {m.enabled, m.override, m.driver, m.fltwdc, m.flt1, m.flt2, m.fltpwr, m.tmout};
    for (unsigned i = 0; i < 8; ++i) EXPECT_EQ(flags[i], bits[i] == b) << "bit " << b;
    EXPECT_EQ(encode_ok(m), at(b, 1));
  }
  const auto v = decode_ok<ThrottleReport>(frame_of(0x063, 8, 0xFFFF | at(16, 0x8000) | at(32, 1) | at(52, 9)));
  EXPECT_DOUBLE_EQ(v.pi, 1.0);
  EXPECT_DOUBLE_EQ(v.pc, 32768.0 / 65535.0);
  EXPECT_DOUBLE_EQ(v.po, 1.0 / 65535.0);
  EXPECT_EQ(v.wdcsrc, 9);
}

TEST(GearCmd, IsOneByteWithGcmdAndClear) {
  const auto m = decode_ok<GearCmd>(frame_of(0x066, 1, 0x04 | at(7, 1)));
  EXPECT_EQ(m.gcmd, Gear::kDrive);
  EXPECT_TRUE(m.clear);
  EXPECT_EQ(encode_ok(m), 0x84u);
}

TEST(GearReport, IsTwoBytesWithStateCmdRejectAndReady) {
  const auto m = decode_ok<GearReport>(frame_of(0x067, 2, 0x01 | at(3, 1) | at(4, 4) | at(7, 1) | at(8, 7) | at(15, 1)));
  EXPECT_EQ(m.state, Gear::kPark);
  EXPECT_TRUE(m.override);
  EXPECT_EQ(m.cmd, Gear::kDrive);
  EXPECT_TRUE(m.fltbus);
  EXPECT_EQ(m.reject, GearReject::kFault);
  EXPECT_TRUE(m.ready);
  EXPECT_EQ(encode_ok(m), 0x01u | at(3, 1) | at(4, 4) | at(7, 1) | at(8, 7) | at(15, 1));
}

}  // namespace
}  // namespace ulc::dbw

// The encoder's rules on every field of every message, mode by mode: each scaled field refuses
// NaN with its name, saturates far above and far below its range (counted, the frame still
// sent), rounds to nearest or toward zero as asked, and a refusal stops the fields after it;
// each integer field never wraps: what it cannot carry is saturated (counted) or refused.
// test_codec_rules.cpp has the rules on chosen examples; this file walks every field, since the
// encoder applies them field by field.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <string>

#include "ulc/dbw/codec.hpp"

namespace ulc::dbw {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One scaled member with its spec field name and a value inside its range that is not a whole
/// number of LSBs (rounded up to nearest, down toward zero).
template <class Msg>
struct Scaled {
  double Msg::*member;
  const char* field;
  double between;  ///< a value between two raw steps, closer to the upper one
};

template <class Msg>
void check_scaled_fields(const Msg& base, std::initializer_list<Scaled<Msg>> fields) {
  CanFrame frame;
  for (const Scaled<Msg>& s : fields) {
    SCOPED_TRACE(s.field);
    Msg m = base;
    m.*(s.member) = kNaN;
    EncodeStatus st = encode(m, frame);
    EXPECT_EQ(st.error, EncodeError::kNotANumber);
    ASSERT_NE(st.refused.field, nullptr);
    EXPECT_EQ(std::string(st.refused.field), s.field);

    for (const double far : {1e12, -1e12}) {
      m = base;
      m.*(s.member) = far;
      st = encode(m, frame);
      EXPECT_TRUE(st.ok()) << far;
      EXPECT_EQ(st.saturated_count, 1u) << far;
      ASSERT_NE(st.first_saturated.field, nullptr);
      EXPECT_EQ(std::string(st.first_saturated.field), s.field);
      Msg back;
      ASSERT_TRUE(decode(frame, back).ok());
      EXPECT_EQ(back.*(s.member), far > 0 ? st.first_saturated.max : st.first_saturated.min) << far;
    }

    // Between two steps: nearest takes the upper one, toward zero the lower one.
    m = base;
    m.*(s.member) = s.between;
    Msg nearest;
    Msg toward_zero;
    ASSERT_TRUE(encode(m, frame).ok());
    ASSERT_TRUE(decode(frame, nearest).ok());
    ASSERT_TRUE(encode(m, frame, EncodeOptions{Rounding::kTowardZero}).ok());
    ASSERT_TRUE(decode(frame, toward_zero).ok());
    EXPECT_GT(std::abs(nearest.*(s.member)), std::abs(toward_zero.*(s.member)));
    EXPECT_LE(std::abs(toward_zero.*(s.member)), std::abs(s.between));
  }
  // Every scaled field NaN: the first refuses and names itself; the others are not looked at.
  Msg all = base;
  for (const Scaled<Msg>& s : fields) all.*(s.member) = kNaN;
  const CanFrame untouched = frame;
  const EncodeStatus st = encode(all, frame);
  EXPECT_EQ(st.error, EncodeError::kNotANumber);
  EXPECT_EQ(st.saturated_count, 0u);
  EXPECT_EQ(frame.id, untouched.id);
  EXPECT_EQ(frame.data, untouched.data);
}

/// An integer member set to the extremes of its C++ type: it encodes to what it decodes back
/// as, or is saturated (counted) or refused; never a silently different value.
template <class Msg, class T>
void check_integer_field(const Msg& base, T Msg::*member, const char* field) {
  SCOPED_TRACE(field);
  for (const T v : {std::numeric_limits<T>::max(), std::numeric_limits<T>::min(), T{1}}) {
    Msg m = base;
    m.*member = v;
    CanFrame frame;
    const EncodeStatus st = encode(m, frame);
    if (!st.ok()) {
      EXPECT_EQ(st.error, EncodeError::kUndefinedValue);
      continue;
    }
    Msg back;
    ASSERT_TRUE(decode(frame, back).ok());
    if (st.saturated_count == 0) {
      EXPECT_EQ(back.*member, v) << +v;
    } else {
      ASSERT_NE(st.first_saturated.field, nullptr);
      EXPECT_EQ(std::string(st.first_saturated.field), field);
      EXPECT_NE(back.*member, v) << +v;
    }
  }
}

TEST(EveryField, BrakeCmdPcmdInEachCmdType) {
  for (const BrakeCmdType t : {BrakeCmdType::kPedal, BrakeCmdType::kPercent, BrakeCmdType::kTorque,
                               BrakeCmdType::kTorqueRq, BrakeCmdType::kDecel}) {
    SCOPED_TRACE(static_cast<int>(t));
    BrakeCmd m;
    m.cmd_type = t;
    const double between = t == BrakeCmdType::kDecel ? 0.0017 : t == BrakeCmdType::kTorque || t == BrakeCmdType::kTorqueRq ? 7.7 : (30000 + 0.7) / 65535;
    check_scaled_fields(m, {{&BrakeCmd::pcmd, "PCMD", between}});
    check_integer_field(m, &BrakeCmd::count, "COUNT");
  }
}

TEST(EveryField, ThrottleCmdPcmdInEachCmdType) {
  for (const ThrottleCmdType t : {ThrottleCmdType::kPedal, ThrottleCmdType::kPercent}) {
    SCOPED_TRACE(static_cast<int>(t));
    ThrottleCmd m;
    m.cmd_type = t;
    check_scaled_fields(m, {{&ThrottleCmd::pcmd, "PCMD", (30000 + 0.7) / 65535}});
    check_integer_field(m, &ThrottleCmd::count, "COUNT");
  }
}

TEST(EveryField, SteeringCmdInBothModes) {
  for (const SteerCmdType t : {SteerCmdType::kAngle, SteerCmdType::kTorque}) {
    SCOPED_TRACE(static_cast<int>(t));
    SteeringCmd m;
    m.cmd_type = t;
    check_scaled_fields(m, {{&SteeringCmd::scmd, "SCMD", t == SteerCmdType::kAngle ? 10.07 : 1.0 + 0.7 / 128},
                            {&SteeringCmd::svel_degps, "SVEL", 101.4}});
    check_integer_field(m, &SteeringCmd::count, "COUNT");
  }
}

TEST(EveryField, BrakeReportInBothBrakeTypes) {
  for (const std::uint8_t btype : {std::uint8_t{0}, std::uint8_t{1}}) {
    SCOPED_TRACE(+btype);
    BrakeReport m;
    m.btype = btype;
    // btype 0: fractions (1/65535); btype 1: PI in N-m, PC and PO decel (0.001 m/s^2 steps).
    const double frac = (30000 + 0.7) / 65535;
    check_scaled_fields(m, {{&BrakeReport::pi, "PI", btype == 0 ? frac : 7.7},
                            {&BrakeReport::pc, "PC", btype == 0 ? frac : 0.0017},
                            {&BrakeReport::po, "PO", btype == 0 ? frac : 0.0017}});
    check_integer_field(m, &BrakeReport::wdcsrc, "WDCSRC");
  }
}

TEST(EveryField, ThrottleReport) {
  const double frac = (30000 + 0.7) / 65535;
  check_scaled_fields(ThrottleReport{}, {{&ThrottleReport::pi, "PI", frac},
                                         {&ThrottleReport::pc, "PC", frac},
                                         {&ThrottleReport::po, "PO", frac}});
  check_integer_field(ThrottleReport{}, &ThrottleReport::wdcsrc, "WDCSRC");
}

TEST(EveryField, SteeringReportInBothModes) {
  for (const bool tmode : {false, true}) {
    SCOPED_TRACE(tmode);
    SteeringReport m;
    m.tmode = tmode;
    check_scaled_fields(m, {{&SteeringReport::angle_deg, "ANGLE", 10.07},
                            {&SteeringReport::cmd, "CMD", tmode ? 1.0 + 0.7 / 128 : 10.07},
                            {&SteeringReport::speed_kph, "SPEED", 10.007},
                            {&SteeringReport::torque_nm, "TORQUE", 1.0 + 0.7 * 0.0625}});
  }
}

TEST(EveryField, WheelReports) {
  check_scaled_fields(WheelSpeedReport{}, {{&WheelSpeedReport::fl_radps, "FL", 1.007},
                                           {&WheelSpeedReport::fr_radps, "FR", 1.007},
                                           {&WheelSpeedReport::rl_radps, "RL", 1.007},
                                           {&WheelSpeedReport::rr_radps, "RR", 1.007}});
  check_integer_field(WheelPositionReport{}, &WheelPositionReport::fl, "FL");
  check_integer_field(WheelPositionReport{}, &WheelPositionReport::fr, "FR");
  check_integer_field(WheelPositionReport{}, &WheelPositionReport::rl, "RL");
  check_integer_field(WheelPositionReport{}, &WheelPositionReport::rr, "RR");
}

TEST(EveryField, BrakeAndThrottleInfo) {
  check_scaled_fields(BrakeInfoReport{}, {{&BrakeInfoReport::brktrqr_nm, "BRKTRQR", 30.0 + 0.7 * 3},
                                          {&BrakeInfoReport::brktrqa_nm, "BRKTRQA", 30.0 + 0.7 * 3},
                                          {&BrakeInfoReport::bpedpc_pct, "BPEDPC", 10.0 + 0.7 * 0.4},
                                          {&BrakeInfoReport::brkprsr_bar, "BRKPRSR", 10.07}});
  check_scaled_fields(ThrottleInfoReport{}, {{&ThrottleInfoReport::axltrq_nm, "AXLTRQ", 15.625 + 0.7 * 1.5625},
                                             {&ThrottleInfoReport::apedpc_pct, "APEDPC", 10.0 + 0.7 * 0.4}});
}

TEST(EveryField, UlcCommandInBothYawModes) {
  for (const bool curv : {false, true}) {
    SCOPED_TRACE(curv);
    UlcCmd m;
    m.curv = curv;
    check_scaled_fields(m, {{&UlcCmd::lin_vel_mps, "LIN_VEL", 1.0 + 0.7 * 0.0025},
                            {&UlcCmd::yaw_cmd, "YAW_CMD", curv ? (1600 + 0.7) * 6.1e-6 : 0.1 + 0.7 * 2.5e-4}});
  }
}

TEST(EveryField, UlcConfigAndReport) {
  check_scaled_fields(UlcCfg{}, {{&UlcCfg::lin_accel_mps2, "LIN_ACCEL", 1.0 + 0.7 * 0.025},
                                 {&UlcCfg::lin_decel_mps2, "LIN_DECEL", 1.0 + 0.7 * 0.025},
                                 {&UlcCfg::lat_accel_mps2, "LAT_ACCEL", 2.0 + 0.7 * 0.05},
                                 {&UlcCfg::ang_accel_radps2, "ANG_ACCEL", 1.0 + 0.7 * 0.02}});
  check_scaled_fields(UlcReport{}, {{&UlcReport::speed_ref_mps, "SPEED_REF", 1.0 + 0.7 * 0.02},
                                    {&UlcReport::speed_meas_mps, "SPEED_MEAS", 1.0 + 0.7 * 0.02},
                                    {&UlcReport::accel_ref_mps2, "ACCEL_REF", 1.0 + 0.7 * 0.05},
                                    {&UlcReport::accel_meas_mps2, "ACCEL_MEAS", 1.0 + 0.7 * 0.05},
                                    {&UlcReport::max_ang_deg, "MAX_ANG", 100.0 + 0.7 * 5},
                                    {&UlcReport::max_rate_degps, "MAX_RATE", 80.0 + 0.7 * 8}});
}

TEST(EveryField, LicenseAndVersionIntegers) {
  License l;
  l.mux = 0x00;  // feature Base: the trial counts
  check_integer_field(l, &License::trials_used, "TRIALS_USED");
  check_integer_field(l, &License::trials_remaining, "TRIALS_REMAINING");
  check_integer_field(Version{}, &Version::module, "MODULE");
  check_integer_field(Version{}, &Version::platform, "PLATFORM");
  check_integer_field(Version{}, &Version::major, "MAJOR");
  check_integer_field(Version{}, &Version::minor, "MINOR");
  check_integer_field(Version{}, &Version::build, "BUILD");
}

}  // namespace
}  // namespace ulc::dbw

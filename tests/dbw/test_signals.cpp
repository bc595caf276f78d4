// The flat signal view used by ulc_decode and the cantools cross-check.

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>
#include <string>

#include "tests/dbw/frames.hpp"
#include "ulc/dbw/signals.hpp"

namespace ulc::dbw {
namespace {

using test::at;
using test::frame_of;

std::map<std::string, double> values(const FrameSignals& s) {
  std::map<std::string, double> m;
  for (const Signal& x : s) m[x.name] = x.value;
  return m;
}

const Signal* find(const FrameSignals& s, const std::string& name) {
  for (const Signal& x : s) {
    if (name == x.name) return &x;
  }
  return nullptr;
}

// The named signal; throws (so the test fails, naming it) when the frame lacks it.
const Signal& get(const FrameSignals& s, const std::string& name) {
  const Signal* x = find(s, name);
  if (x == nullptr) throw std::out_of_range("no signal " + name);
  return *x;
}

TEST(Signals, NamesFollowTheSpecTables) {
  const FrameSignals s = decode_signals(frame_of(0x064, 8, 0x157C | at(16, 1) | at(24, 0x10)));
  ASSERT_TRUE(s.status.ok());
  ASSERT_NE(s.descriptor, nullptr);
  EXPECT_STREQ(s.descriptor->name, "SteeringCmd");
  const auto v = values(s);
  EXPECT_EQ(v.size(), 8u);
  EXPECT_DOUBLE_EQ(v.at("SCMD"), 550.0);
  EXPECT_EQ(v.at("EN"), 1.0);
  EXPECT_EQ(v.at("CMD_TYPE"), 0.0);
  EXPECT_EQ(v.at("SVEL"), 32.0);
  for (const char* n : {"CLEAR", "IGNORE", "QUIET", "COUNT"}) EXPECT_EQ(v.count(n), 1u) << n;
}

TEST(Signals, SvelRawZeroIs500AndMarkedNoLimit) {
  const FrameSignals s = decode_signals(frame_of(0x064, 8, 0));
  const Signal* svel = find(s, "SVEL");
  ASSERT_NE(svel, nullptr);
  EXPECT_EQ(svel->value, 500.0);
  EXPECT_STREQ(svel->note, "no limit");
  EXPECT_EQ(get(decode_signals(frame_of(0x064, 8, at(24, 0xFA))), "SVEL").note, nullptr);
}

TEST(Signals, InvalidBrakeTorqueIsTheWireValueMarkedInvalid) {
  const FrameSignals s = decode_signals(frame_of(0x074, 8, 0xFFF | at(12, 0x001)));
  const Signal* r = find(s, "BRKTRQR");
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->value, 12285.0);
  EXPECT_STREQ(r->note, "invalid");
  EXPECT_EQ(get(s, "BRKTRQA").value, 3.0);
  EXPECT_EQ(get(s, "BRKTRQA").note, nullptr);
}

TEST(Signals, ModeDependentFieldsKeepOneName) {
  const auto torque = values(decode_signals(frame_of(0x065, 8, at(16, 0x7D80) | at(31, 1))));
  EXPECT_EQ(torque.at("CMD"), -5.0);
  EXPECT_EQ(torque.at("TMODE"), 1.0);
  const auto curv = values(decode_signals(frame_of(0x076, 8, at(16, 1) | at(32, 1))));
  EXPECT_DOUBLE_EQ(curv.at("YAW_CMD"), 6.1e-6);
  EXPECT_EQ(curv.at("CURV"), 1.0);
}

TEST(Signals, UnitsFollowTheModeAndOneBitSignalsAreFlags) {
  EXPECT_STREQ(get(decode_signals(frame_of(0x064, 8, 0)), "SCMD").unit, "deg");
  EXPECT_STREQ(get(decode_signals(frame_of(0x064, 8, at(23, 1))), "SCMD").unit, "N-m");
  EXPECT_STREQ(get(decode_signals(frame_of(0x065, 8, at(31, 1))), "CMD").unit, "N-m");
  EXPECT_STREQ(get(decode_signals(frame_of(0x076, 8, 0)), "YAW_CMD").unit, "rad/s");
  EXPECT_STREQ(get(decode_signals(frame_of(0x076, 8, at(32, 1))), "YAW_CMD").unit, "1/m");
  EXPECT_STREQ(get(decode_signals(frame_of(0x060, 8, at(20, 6))), "PCMD").unit, "m/s^2");
  EXPECT_STREQ(get(decode_signals(frame_of(0x061, 8, at(48, 1))), "PI").unit, "N-m");
  EXPECT_STREQ(get(decode_signals(frame_of(0x07E, 8, 0x83)), "VIN00").unit, "char");
  const FrameSignals r = decode_signals(frame_of(0x065, 8, at(56, 1)));
  EXPECT_TRUE(get(r, "EN").flag);
  EXPECT_EQ(get(r, "EN").value, 1.0);
  EXPECT_FALSE(get(r, "ANGLE").flag);
  EXPECT_EQ(get(decode_signals(frame_of(0x070, 8, 0xFFFF)), "FL").value, -1.0);
}

TEST(Signals, PcmdIsAbsentWhenCmdTypeIsNone) {
  EXPECT_EQ(find(decode_signals(frame_of(0x060, 8, 0x1234)), "PCMD"), nullptr);
  EXPECT_EQ(find(decode_signals(frame_of(0x062, 8, 0x1234)), "PCMD"), nullptr);
  EXPECT_NE(find(decode_signals(frame_of(0x062, 8, 0x1234 | at(20, 1))), "PCMD"), nullptr);
}

TEST(Signals, LicensePagesListTheirCharacters) {
  const auto vin = values(decode_signals(frame_of(0x07E, 8, 0x85 | at(16, 0x3534333231ull))));
  EXPECT_EQ(vin.at("MUX"), 0x85);
  EXPECT_EQ(vin.at("VIN12"), '1');
  EXPECT_EQ(vin.at("VIN16"), '5');
  EXPECT_EQ(vin.count("VIN17"), 0u);
  EXPECT_EQ(vin.size(), 4u + 5u);
  const auto feature = values(decode_signals(frame_of(0x07E, 8, at(9, 1) | at(17, 1))));
  EXPECT_EQ(feature.at("TRIAL"), 1.0);
  EXPECT_EQ(feature.at("FEATURE_TRIAL"), 1.0);
  EXPECT_EQ(feature.at("ENABLED"), 0.0);
  const auto date1 = values(decode_signals(frame_of(0x07E, 8, 0x82 | at(16, 0x35303131ull))));
  EXPECT_EQ(date1.at("DATE6"), '1');
  EXPECT_EQ(date1.at("DATE9"), '5');
}

TEST(Signals, TheLargestMessageFits) {
  const FrameSignals s = decode_signals(frame_of(0x069, 6, 0));
  EXPECT_EQ(s.count, 15);
  EXPECT_LE(s.count, kMaxSignals);
}

TEST(Signals, UnknownAndExtendedIdsAndRejectedFramesHaveAReasonAndNoSignals) {
  const FrameSignals unknown = decode_signals(frame_of(0x123, 8, 0));
  EXPECT_EQ(unknown.descriptor, nullptr);
  EXPECT_EQ(unknown.status.error, DecodeError::kUnknownId);
  EXPECT_EQ(unknown.count, 0);
  CanFrame ext = frame_of(0x065, 8, 0);
  ext.extended = true;
  EXPECT_EQ(decode_signals(ext).status.error, DecodeError::kExtendedFrame);
  CanFrame err = frame_of(0x065, 8, 0);
  err.error = true;
  EXPECT_EQ(decode_signals(err).status.error, DecodeError::kErrorFrame);
  const FrameSignals shortf = decode_signals(frame_of(0x065, 4, 0));
  ASSERT_NE(shortf.descriptor, nullptr);
  EXPECT_EQ(shortf.status.error, DecodeError::kShortLength);
  EXPECT_EQ(shortf.count, 0);
  CanFrame rtr = frame_of(0x076, 0, 0);
  rtr.remote = true;
  EXPECT_EQ(decode_signals(rtr).status.error, DecodeError::kRemoteFrame);
}

TEST(Signals, NoMessageHasAnIdBeyondElevenBits) {
  EXPECT_EQ(find_spec(0x800), nullptr);
  EXPECT_EQ(find_spec(0x12345678), nullptr);
}

}  // namespace
}  // namespace ulc::dbw

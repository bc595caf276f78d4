// Every one-bit flag of every message, alone: encoding it sets exactly its own bit (the bit the
// message's description gives, spec chapter 4) and nothing else, and decoding that frame gives
// back that flag and no other. Then all of a message's flags at once. A flag bound to the wrong
// field, or two flags sharing a bit, fails here.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "ulc/dbw/codec.hpp"
#include "ulc/dbw/pacifica.hpp"

namespace ulc::dbw {
namespace {

std::uint64_t payload(const CanFrame& f) {
  std::uint64_t p = 0;
  for (unsigned i = 0; i < 8; ++i) p |= std::uint64_t{f.data[i]} << (8 * i);
  return p;
}

/// The starting bits of the description's one-bit fields named `name` (one per mode at most).
std::vector<unsigned> flag_bits(const MessageSpec& spec, const char* name) {
  std::vector<unsigned> bits;
  for (std::uint8_t i = 0; i < spec.field_count; ++i) {
    if (std::strcmp(spec.fields[i].name, name) == 0 && spec.fields[i].len == 1) bits.push_back(spec.fields[i].start);
  }
  return bits;
}

template <class Msg>
using Flags = std::vector<std::pair<bool Msg::*, const char*>>;

template <class Msg>
void check_flags(const MessageSpec& spec, const Msg& base, const Flags<Msg>& flags) {
  CanFrame base_frame;
  ASSERT_TRUE(encode(base, base_frame).ok());
  const std::uint64_t base_payload = payload(base_frame);
  Msg all = base;
  for (const auto& [member, name] : flags) {
    SCOPED_TRACE(name);
    ASSERT_FALSE(base.*member) << "the base has every flag off";
    const std::vector<unsigned> bits = flag_bits(spec, name);
    ASSERT_FALSE(bits.empty()) << "no one-bit field of this name";
    Msg m = base;
    m.*member = true;
    all.*member = true;
    CanFrame f;
    ASSERT_TRUE(encode(m, f).ok());
    const std::uint64_t diff = payload(f) ^ base_payload;
    bool own_bit = false;
    for (const unsigned b : bits) own_bit = own_bit || diff == (std::uint64_t{1} << b);
    EXPECT_TRUE(own_bit) << std::hex << "changed bits 0x" << diff;
    Msg back;
    ASSERT_TRUE(decode(f, back).ok());
    for (const auto& [other, other_name] : flags) {
      EXPECT_EQ(back.*other, other == member) << other_name;
    }
  }
  CanFrame f;
  ASSERT_TRUE(encode(all, f).ok());
  Msg back;
  ASSERT_TRUE(decode(f, back).ok());
  for (const auto& [member, name] : flags) EXPECT_TRUE(back.*member) << name;
}

TEST(EveryFlag, PedalAndSteeringCommandsSetOnlyTheirOwnBit) {
  check_flags<BrakeCmd>(pacifica::kBrakeCmd, BrakeCmd{},
                        {{&BrakeCmd::en, "EN"}, {&BrakeCmd::clear, "CLEAR"}, {&BrakeCmd::ignore, "IGNORE"}});
  check_flags<ThrottleCmd>(pacifica::kThrottleCmd, ThrottleCmd{},
                           {{&ThrottleCmd::en, "EN"}, {&ThrottleCmd::clear, "CLEAR"}, {&ThrottleCmd::ignore, "IGNORE"}});
  for (const SteerCmdType t : {SteerCmdType::kAngle, SteerCmdType::kTorque}) {
    SteeringCmd s;
    s.cmd_type = t;
    check_flags<SteeringCmd>(pacifica::kSteeringCmd, s,
                             {{&SteeringCmd::en, "EN"}, {&SteeringCmd::clear, "CLEAR"},
                              {&SteeringCmd::ignore, "IGNORE"}, {&SteeringCmd::quiet, "QUIET"}});
  }
  check_flags<GearCmd>(pacifica::kGearCmd, GearCmd{}, {{&GearCmd::clear, "CLEAR"}});
}

TEST(EveryFlag, ModuleReportsSetOnlyTheirOwnBit) {
  for (const std::uint8_t btype : {std::uint8_t{0}, std::uint8_t{1}}) {
    BrakeReport b;
    b.btype = btype;
    check_flags<BrakeReport>(pacifica::kBrakeReport, b,
                             {{&BrakeReport::wdcbrk, "WDCBRK"}, {&BrakeReport::enabled, "ENABLED"},
                              {&BrakeReport::override, "OVERRIDE"}, {&BrakeReport::driver, "DRIVER"},
                              {&BrakeReport::fltwdc, "FLTWDC"}, {&BrakeReport::flt1, "FLT1"},
                              {&BrakeReport::flt2, "FLT2"}, {&BrakeReport::fltpwr, "FLTPWR"},
                              {&BrakeReport::tmout, "TMOUT"}});
  }
  check_flags<ThrottleReport>(pacifica::kThrottleReport, ThrottleReport{},
                              {{&ThrottleReport::enabled, "ENABLED"}, {&ThrottleReport::override, "OVERRIDE"},
                               {&ThrottleReport::driver, "DRIVER"}, {&ThrottleReport::fltwdc, "FLTWDC"},
                               {&ThrottleReport::flt1, "FLT1"}, {&ThrottleReport::flt2, "FLT2"},
                               {&ThrottleReport::fltpwr, "FLTPWR"}, {&ThrottleReport::tmout, "TMOUT"}});
  check_flags<SteeringReport>(pacifica::kSteeringReport, SteeringReport{},
                              {{&SteeringReport::tmode, "TMODE"}, {&SteeringReport::en, "EN"},
                               {&SteeringReport::override, "OVERRIDE"}, {&SteeringReport::fltpwr, "FLTPWR"},
                               {&SteeringReport::fltwdc, "FLTWDC"}, {&SteeringReport::flt1, "FLT1"},
                               {&SteeringReport::flt2, "FLT2"}, {&SteeringReport::fltcal, "FLTCAL"},
                               {&SteeringReport::tmout, "TMOUT"}});
  check_flags<GearReport>(pacifica::kGearReport, GearReport{},
                          {{&GearReport::override, "OVERRIDE"}, {&GearReport::fltbus, "FLTBUS"},
                           {&GearReport::ready, "READY"}});
  check_flags<MiscReport>(pacifica::kMiscReport, MiscReport{},
                          {{&MiscReport::res, "RES"}, {&MiscReport::cncl, "CNCL"}, {&MiscReport::onoff, "ONOFF"},
                           {&MiscReport::sinc, "SINC"}, {&MiscReport::sdec, "SDEC"}, {&MiscReport::ginc, "GINC"},
                           {&MiscReport::gdec, "GDEC"}, {&MiscReport::fltbus, "FLTBUS"}, {&MiscReport::ldok, "LDOK"},
                           {&MiscReport::ldup, "LDUP"}, {&MiscReport::lddwn, "LDDWN"}, {&MiscReport::ldlft, "LDLFT"},
                           {&MiscReport::ldrht, "LDRHT"}, {&MiscReport::ccmode, "CCMODE"}});
  check_flags<BrakeInfoReport>(pacifica::kBrakeInfoReport, BrakeInfoReport{},
                               {{&BrakeInfoReport::statnry, "STATNRY"}});
}

TEST(EveryFlag, UlcFramesSetOnlyTheirOwnBit) {
  check_flags<UlcCmd>(pacifica::kUlcCmd, UlcCmd{},
                      {{&UlcCmd::curv, "CURV"}, {&UlcCmd::park, "PARK"}, {&UlcCmd::shift, "SHIFT"},
                       {&UlcCmd::steer, "STEER"}, {&UlcCmd::pedals, "PEDALS"}, {&UlcCmd::clear, "CLEAR"}});
  check_flags<UlcReport>(pacifica::kUlcReport, UlcReport{},
                         {{&UlcReport::tmout, "TMOUT"}, {&UlcReport::pedals, "PEDALS"}, {&UlcReport::mode, "MODE"},
                          {&UlcReport::override, "OVERRIDE"}, {&UlcReport::steer, "STEER"}, {&UlcReport::curv, "CURV"},
                          {&UlcReport::pre_st, "PRE_ST"}, {&UlcReport::pre_pd, "PRE_PD"}});
}

TEST(EveryFlag, LicenseFeaturePageSetsOnlyTheirOwnBit) {
  License l;
  l.mux = license_mux::kFeatureBase;
  check_flags<License>(pacifica::kLicense, l,
                       {{&License::ready, "READY"}, {&License::trial, "TRIAL"}, {&License::expired, "EXPIRED"},
                        {&License::feature_enabled, "ENABLED"}, {&License::feature_trial, "FEATURE_TRIAL"}});
}

TEST(EveryFlag, AnInvalidBrakeTorqueIsItsOwnRawValueAndDecodesInvalid) {
  // Spec 4.7: BRKTRQR / BRKTRQA raw 0xFFF is "invalid"; the valid flag carries it.
  for (const bool requested : {true, false}) {
    SCOPED_TRACE(requested);
    BrakeInfoReport m;
    m.brktrqr_nm = 300.0;
    m.brktrqa_nm = 300.0;
    (requested ? m.brktrqr_valid : m.brktrqa_valid) = false;
    CanFrame f;
    ASSERT_TRUE(encode(m, f).ok());
    BrakeInfoReport back;
    ASSERT_TRUE(decode(f, back).ok());
    EXPECT_EQ(back.brktrqr_valid, !requested);
    EXPECT_EQ(back.brktrqa_valid, requested);
    EXPECT_DOUBLE_EQ(requested ? back.brktrqr_nm : back.brktrqa_nm, 0.0);
    EXPECT_DOUBLE_EQ(requested ? back.brktrqa_nm : back.brktrqr_nm, 300.0);
  }
}

}  // namespace
}  // namespace ulc::dbw

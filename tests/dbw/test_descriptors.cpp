// The descriptor table: one entry per message of the spec and the reference csv.

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "ulc/dbw/descriptors.hpp"

namespace ulc::dbw {
namespace {

TEST(Descriptors, CoverEveryMessageOnceWithUniqueIdsAndNames) {
  const std::set<std::uint32_t> want = {0x060, 0x061, 0x062, 0x063, 0x064, 0x065, 0x066, 0x067, 0x068, 0x069,
                                        0x06A, 0x070, 0x074, 0x075, 0x076, 0x077, 0x078, 0x07E, 0x07F};
  std::set<std::uint32_t> ids;
  std::set<std::string> names;
  for (const MessageDescriptor& d : kDescriptors) {
    ids.insert(d.id);
    names.insert(d.name);
    EXPECT_GE(d.length, 1);
    EXPECT_LE(d.length, 8);
  }
  EXPECT_EQ(ids, want);
  EXPECT_EQ(names.size(), kDescriptors.size());
}

TEST(Descriptors, LookUpByIdAndReturnNullForUnknownIds) {
  const MessageDescriptor* d = find_descriptor(0x076);
  ASSERT_NE(d, nullptr);
  EXPECT_STREQ(d->name, "UlcCmd");
  EXPECT_EQ(d->period_ms, 20);
  EXPECT_EQ(d->timeout_ms, 100);
  EXPECT_EQ(d->direction, Direction::kCommand);
  EXPECT_EQ(find_descriptor(0x071), nullptr);
  EXPECT_EQ(find_descriptor(0x7FF), nullptr);
  static_assert(find_descriptor(0x07F)->period_ms == 1000, "usable at compile time");
}

TEST(Descriptors, CarryTheSpecRatesAndTimeouts) {
  EXPECT_EQ(descriptor_of<SteeringCmd>().timeout_ms, 100);
  EXPECT_EQ(descriptor_of<SteeringReport>().period_ms, 20);
  EXPECT_EQ(descriptor_of<UlcCfg>().period_ms, 200);
  EXPECT_EQ(descriptor_of<UlcCfg>().timeout_ms, 1000);
  EXPECT_EQ(descriptor_of<UlcReport>().period_ms, 20);
  EXPECT_EQ(descriptor_of<UlcReport>().direction, Direction::kReport);
  EXPECT_EQ(descriptor_of<TurnSignalCmd>().period_ms, 50);
  EXPECT_EQ(descriptor_of<TurnSignalCmd>().timeout_ms, 200);
  EXPECT_EQ(descriptor_of<MiscReport>().period_ms, 50);
  EXPECT_EQ(descriptor_of<WheelSpeedReport>().period_ms, 10);
  EXPECT_EQ(descriptor_of<WheelPositionReport>().period_ms, 20);
  EXPECT_EQ(descriptor_of<BrakeInfoReport>().period_ms, 20);
  EXPECT_EQ(descriptor_of<ThrottleInfoReport>().period_ms, 10);
  EXPECT_EQ(descriptor_of<License>().period_ms, 250);
  EXPECT_EQ(descriptor_of<Version>().period_ms, 1000);
  EXPECT_EQ(descriptor_of<GearCmd>().length, 1);
  EXPECT_EQ(descriptor_of<GearReport>().length, 2);
}

}  // namespace
}  // namespace ulc::dbw

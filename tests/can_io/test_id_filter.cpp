#include <gtest/gtest.h>

#include <stdexcept>

#include "can_io/id_filter.hpp"

namespace ulc::can_io {
namespace {

TEST(IdFilter, DefaultAcceptsEverythingAndNeedsNoKernelFilter) {
  const IdFilter all;
  CanFrame f;
  f.id = 0x123;
  f.remote = true;
  EXPECT_TRUE(all.accepts_all());
  EXPECT_TRUE(all.accepts(f));
  EXPECT_TRUE(all.kernel_filters().empty());
  EXPECT_TRUE(IdFilter(std::vector<CanId>{}).accepts_all());
}

TEST(IdFilter, KernelFiltersMatchExactIdFormatAndExcludeRemoteFrames) {
  const IdFilter filter({{0x077, false}, {0x076, false}, {0x18DAF110, true}, {0x076, false}});
  const auto k = filter.kernel_filters();
  ASSERT_EQ(k.size(), 3u);  // sorted, duplicates merged
  EXPECT_EQ(k[0].can_id, 0x076u);
  EXPECT_EQ(k[0].can_mask, CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_SFF_MASK);
  EXPECT_EQ(k[1].can_id, 0x077u);
  EXPECT_EQ(k[2].can_id, 0x18DAF110u | CAN_EFF_FLAG);
  EXPECT_EQ(k[2].can_mask, CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_EFF_MASK);
}

// The user-space check must agree with what the kernel does with kernel_filters():
// a frame passes if (raw_can_id & mask) == (filter id & mask) for some filter.
TEST(IdFilter, UserSpaceCheckAgreesWithKernelMatchingRule) {
  const IdFilter filter({{0x065, false}, {0x7FF, false}, {0x000, false}, {0x00000065, true}, {0x1FFFFFFF, true}});
  const auto k = filter.kernel_filters();
  auto kernel_accepts = [&k](const CanFrame& f) {
    const canid_t raw = raw_can_id(f);
    for (const can_filter& c : k) {
      if ((raw & c.can_mask) == (c.can_id & c.can_mask)) return true;
    }
    return false;
  };
  const std::uint32_t ids[] = {0x0, 0x1, 0x64, 0x65, 0x66, 0x7FE, 0x7FF, 0x865, 0x1FFFFFFF, 0x1FFFFFFE, 0x10000065};
  for (const std::uint32_t id : ids) {
    for (const bool ext : {false, true}) {
      if (!ext && id > 0x7FF) continue;
      for (const bool rtr : {false, true}) {
        CanFrame f;
        f.id = id;
        f.extended = ext;
        f.remote = rtr;
        EXPECT_EQ(filter.accepts(f), kernel_accepts(f)) << std::hex << id << " ext " << ext << " rtr " << rtr;
      }
    }
  }
}

TEST(IdFilter, OutOfRangeIdIsRejectedWithItsValueAndLimit) {
  try {
    IdFilter({{0x800, false}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "receive filter: standard id 0x800 is over 0x7FF");
  }
  EXPECT_THROW(IdFilter({{0x20000000, true}}), std::invalid_argument);
}

TEST(IdFilter, RawCanIdCarriesTheKernelFlags) {
  CanFrame f;
  f.id = 0x123;
  EXPECT_EQ(raw_can_id(f), 0x123u);
  f.extended = true;
  f.remote = true;
  EXPECT_EQ(raw_can_id(f), 0x123u | CAN_EFF_FLAG | CAN_RTR_FLAG);
  f = CanFrame{};
  f.error = true;
  f.id = 0x40;
  EXPECT_EQ(raw_can_id(f), 0x40u | CAN_ERR_FLAG);
}

}  // namespace
}  // namespace ulc::can_io

#include <gtest/gtest.h>

#include "can_io/frame_check.hpp"

namespace ulc::can_io {
namespace {

TEST(CheckFrame, AcceptsTheLimitsOfEachFormat) {
  CanFrame f;
  f.id = 0x7FF;
  f.len = 8;
  EXPECT_EQ(check_frame(f), FrameFault::none);
  f.extended = true;
  f.id = 0x1FFFFFFF;
  EXPECT_EQ(check_frame(f), FrameFault::none);
  f = CanFrame{};
  f.error = true;
  f.id = 0x1FFFFFFF;
  EXPECT_EQ(check_frame(f), FrameFault::none);
}

TEST(CheckFrame, NamesTheFirstFault) {
  CanFrame f;
  f.len = 9;
  EXPECT_EQ(check_frame(f), FrameFault::length_over_8);
  f = CanFrame{};
  f.id = 0x800;
  EXPECT_EQ(check_frame(f), FrameFault::standard_id_over_11_bits);
  f.extended = true;
  f.id = 0x20000000;
  EXPECT_EQ(check_frame(f), FrameFault::id_over_29_bits);
  f = CanFrame{};
  f.error = true;
  f.remote = true;
  EXPECT_EQ(check_frame(f), FrameFault::remote_error_frame);
  f.remote = false;
  f.extended = true;
  EXPECT_EQ(check_frame(f), FrameFault::extended_error_frame);
  EXPECT_STREQ(describe(FrameFault::standard_id_over_11_bits), "standard (11-bit) identifier over 0x7FF");
}

}  // namespace
}  // namespace ulc::can_io

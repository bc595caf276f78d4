#include <gtest/gtest.h>

#include "can_io/frame_check.hpp"

#include <iterator>
#include <string>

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

namespace ulc::can_io {
namespace {

TEST(CheckFrame, DescribesEveryFaultWithItsOwnSentence) {
  const FrameFault all[] = {FrameFault::none,
                            FrameFault::length_over_8,
                            FrameFault::standard_id_over_11_bits,
                            FrameFault::id_over_29_bits,
                            FrameFault::remote_error_frame,
                            FrameFault::extended_error_frame};
  const std::string expected_words[] = {"valid", "length over 8", "0x7FF", "0x1FFFFFFF",
                                        "error and remote", "marked extended"};
  for (std::size_t i = 0; i < std::size(all); ++i) {
    const std::string text = describe(all[i]);
    EXPECT_NE(text.find(expected_words[i]), std::string::npos) << text;
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(text, describe(all[j]));
  }
  // A value no check returns (a corrupted enum) still gets a sentence, never null.
  EXPECT_STREQ(describe(static_cast<FrameFault>(200)), "unknown frame fault");
}

}  // namespace
}  // namespace ulc::can_io

#include <gtest/gtest.h>

#include <string>

#include "can_io/transport.hpp"

namespace ulc::can_io {
namespace {

// Every SendResult a transport can return is explained to the operator: what happened and that
// the frame did not go out, except for `sent`.
TEST(SendResult, EveryOutcomeSaysWhetherTheFrameWentOut) {
  EXPECT_STREQ(describe(SendResult::sent), "sent");
  const struct {
    SendResult result;
    const char* cause;
  } failures[] = {{SendResult::queue_full, "queue full"},
                  {SendResult::invalid_frame, "invalid frame"},
                  {SendResult::interface_down, "interface is down"},
                  {SendResult::failed, "send failed"}};
  for (const auto& f : failures) {
    const std::string text = describe(f.result);
    EXPECT_NE(text.find(f.cause), std::string::npos) << text;
    EXPECT_NE(text.find("not sent"), std::string::npos) << text;
  }
  EXPECT_STREQ(describe(static_cast<SendResult>(99)), "unknown send result");
}

}  // namespace
}  // namespace ulc::can_io

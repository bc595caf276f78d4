#include <gtest/gtest.h>
#include <poll.h>

#include <csignal>

#include "apps/ulc_node/shutdown_signals.hpp"

namespace ulc::node {
namespace {

TEST(ShutdownSignals, NothingPendingReadsAsZeroWithoutBlocking) {
  ShutdownSignals s;
  EXPECT_EQ(s.take(), 0);
}

TEST(ShutdownSignals, SigtermBecomesReadableOnTheDescriptorInsteadOfKilling) {
  ShutdownSignals s;
  ASSERT_EQ(raise(SIGTERM), 0);
  pollfd fd{s.fd(), POLLIN, 0};
  ASSERT_EQ(poll(&fd, 1, 1000), 1);
  EXPECT_EQ(s.take(), SIGTERM);
  EXPECT_EQ(s.take(), 0);
}

TEST(ShutdownSignals, SigintToo) {
  ShutdownSignals s;
  ASSERT_EQ(raise(SIGINT), 0);
  EXPECT_EQ(s.take(), SIGINT);
}

}  // namespace
}  // namespace ulc::node

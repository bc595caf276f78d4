#include <gtest/gtest.h>

#include "apps/ulc_node/realtime.hpp"

namespace ulc::node {
namespace {

// Whether SCHED_FIFO and mlockall are permitted depends on the machine; what the code decides
// on its own is the range check, tested here. The permitted/EPERM paths are exercised by
// ulc_node in the end-to-end tests.
TEST(Realtime, PriorityOutsideTheFifoRangeIsRefusedWithTheRange) {
  const RealtimeResult r = set_fifo_priority(0);
  EXPECT_FALSE(r.applied);
  EXPECT_NE(r.message.find("outside [1, 99]"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace ulc::node

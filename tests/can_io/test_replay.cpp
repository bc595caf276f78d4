#include <gtest/gtest.h>

#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "can_io/replay.hpp"
#include "can_io/virtual_bus.hpp"

namespace ulc::can_io {
namespace {

constexpr std::int64_t kMs = 1'000'000;

// A transport that takes `room` frames, then reports a full queue until given more room,
// and refuses error frames as SocketCAN does.
class ScriptedTransport final : public Transport {
 public:
  ScriptedTransport() : Transport("scripted") {}
  std::size_t receive(TimedFrame*, std::size_t) noexcept override { return 0; }
  SendResult send(const CanFrame& f) noexcept override {
    if (f.error) return SendResult::invalid_frame;
    if (room == 0) return SendResult::queue_full;
    --room;
    sent.push_back(f);
    return SendResult::sent;
  }
  int poll_fd() const noexcept override { return -1; }
  std::size_t room = 1000;
  std::vector<CanFrame> sent;
};

struct ReplayTest : ::testing::Test {
  std::int64_t now = 1'000 * kMs;
  VirtualBus bus{[this] { return now; }};
  VirtualBus::Endpoint& player = bus.attach("player");
  VirtualBus::Endpoint& node = bus.attach("node");

  std::vector<TimedFrame> at_node() {
    std::vector<TimedFrame> all;
    TimedFrame buf[16];
    std::size_t n = 0;
    while ((n = node.receive(buf, 16)) > 0) all.insert(all.end(), buf, buf + n);
    return all;
  }
};

std::istringstream log_of(const std::string& text) { return std::istringstream(text); }

TEST_F(ReplayTest, RecordedPaceSendsEachFrameWhenItsLoggedTimeComes) {
  auto in = log_of(
      "(1700000000.000000) can0 064#01\n"
      "(1700000000.010000) can0 064#02\n"
      "(1700000000.050000) can0 064#03\n");
  CandumpReplay replay(CandumpReader(in), {});
  EXPECT_EQ(replay.next_due_ns(), std::numeric_limits<std::int64_t>::min());
  const std::int64_t start = now;
  EXPECT_EQ(replay.send_due(player, now), 1u);
  EXPECT_EQ(replay.next_due_ns(), start + 10 * kMs);
  now = start + 9 * kMs;
  EXPECT_EQ(replay.send_due(player, now), 0u);
  now = start + 10 * kMs;
  EXPECT_EQ(replay.send_due(player, now), 1u);
  EXPECT_EQ(replay.next_due_ns(), start + 50 * kMs);
  EXPECT_FALSE(replay.finished());
  now = start + 80 * kMs;  // late: the frame goes at once
  EXPECT_EQ(replay.send_due(player, now), 1u);
  EXPECT_TRUE(replay.finished());
  EXPECT_EQ(replay.next_due_ns(), std::numeric_limits<std::int64_t>::max());

  const auto got = at_node();
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].t_ns, start);
  EXPECT_EQ(got[1].t_ns, start + 10 * kMs);
  EXPECT_EQ(got[2].frame.data[0], 3);
  EXPECT_EQ(replay.stats().frames_sent, 3u);
}

TEST_F(ReplayTest, SpeedScalesThePace) {
  auto in = log_of("(10.000000) can0 064#01\n(10.010000) can0 064#02\n");
  ReplayOptions opts;
  opts.speed = 2.0;
  CandumpReplay replay(CandumpReader(in), opts);
  const std::int64_t start = now;
  replay.send_due(player, now);
  EXPECT_EQ(replay.next_due_ns(), start + 5 * kMs);
}

TEST_F(ReplayTest, AsFastAsPossibleSendsEverythingInBoundedBatches) {
  auto in = log_of(
      "(1.000000) can0 064#01\n(2.000000) can0 064#02\n(3.000000) can0 064#03\n"
      "(4.000000) can0 064#04\n(5.000000) can0 064#05\n");
  ReplayOptions opts;
  opts.speed = 0.0;
  opts.max_frames_per_call = 2;
  CandumpReplay replay(CandumpReader(in), opts);
  EXPECT_EQ(replay.send_due(player, now), 2u);
  EXPECT_EQ(replay.next_due_ns(), std::numeric_limits<std::int64_t>::min());
  EXPECT_EQ(replay.send_due(player, now), 2u);
  EXPECT_EQ(replay.send_due(player, now), 1u);
  EXPECT_TRUE(replay.finished());
  EXPECT_EQ(at_node().size(), 5u);
}

TEST_F(ReplayTest, SkipsOtherInterfacesAndTransmittedLinesWhenAsked) {
  auto in = log_of(
      "(1.000000) can0 076#01 R\n"
      "(1.000000) can1 076#02 R\n"
      "(1.000000) can0 064#03 T\n"
      "(1.000000) can0 077#04\n");
  ReplayOptions opts;
  opts.interface = "can0";
  opts.skip_transmitted = true;
  CandumpReplay replay(CandumpReader(in), opts);
  EXPECT_EQ(replay.send_due(player, now), 2u);
  const auto got = at_node();
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].frame.data[0], 1);
  EXPECT_EQ(got[1].frame.data[0], 4);
  EXPECT_EQ(replay.stats().frames_skipped, 2u);
}

TEST_F(ReplayTest, MalformedLinesAreSkippedCountedAndNamed) {
  auto in = log_of("(1.000000) can0 064#01\n(1.000000) can0 064#0\n(1.000000) can0 064#03\n");
  CandumpReplay replay(CandumpReader(in), {});
  EXPECT_EQ(replay.send_due(player, now), 2u);
  EXPECT_EQ(replay.stats().lines_malformed, 1u);
  EXPECT_EQ(replay.reader().error_line(), 2u);
  EXPECT_TRUE(replay.finished());
  EXPECT_FALSE(replay.read_failed());
}

TEST_F(ReplayTest, BackwardJumpInLogTimeRestartsThePaceFromThatFrame) {
  auto in = log_of("(100.000000) can0 064#01\n(50.000000) can0 064#02\n(50.020000) can0 064#03\n");
  CandumpReplay replay(CandumpReader(in), {});
  const std::int64_t start = now;
  EXPECT_EQ(replay.send_due(player, now), 2u);  // the jumped-back frame is due at once
  EXPECT_EQ(replay.next_due_ns(), start + 20 * kMs);
}

TEST(Replay, FullQueueHoldsTheFrameBackAndKeepsOrder) {
  std::istringstream in("(1.000000) can0 064#01\n(1.000000) can0 064#02\n(1.000000) can0 064#03\n");
  CandumpReplay replay(CandumpReader(in), {});
  ScriptedTransport t;
  t.room = 1;
  EXPECT_EQ(replay.send_due(t, 0), 1u);
  EXPECT_EQ(replay.stats().queue_full, 1u);
  EXPECT_EQ(replay.next_due_ns(), 0);  // the held-back frame is already due
  t.room = 5;
  EXPECT_EQ(replay.send_due(t, 1), 2u);
  ASSERT_EQ(t.sent.size(), 3u);
  EXPECT_EQ(t.sent[0].data[0], 1);
  EXPECT_EQ(t.sent[1].data[0], 2);
  EXPECT_EQ(t.sent[2].data[0], 3);
  EXPECT_TRUE(replay.finished());
}

TEST(Replay, FramesTheTransportRefusesAreCountedAndPassed) {
  std::istringstream in("(1.000000) can0 20000040#0000000000000000\n(1.000000) can0 064#01\n");
  CandumpReplay replay(CandumpReader(in), {});
  ScriptedTransport t;
  EXPECT_EQ(replay.send_due(t, 0), 1u);
  EXPECT_EQ(replay.stats().frames_refused, 1u);
  EXPECT_EQ(replay.stats().frames_sent, 1u);
}

TEST(Replay, RejectsNonsenseOptions) {
  std::istringstream in("");
  ReplayOptions opts;
  opts.speed = -1.0;
  EXPECT_THROW(CandumpReplay(CandumpReader(in), opts), std::invalid_argument);
  opts.speed = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(CandumpReplay(CandumpReader(in), opts), std::invalid_argument);
  opts.speed = 1.0;
  opts.max_frames_per_call = 0;
  EXPECT_THROW(CandumpReplay(CandumpReader(in), opts), std::invalid_argument);
}

TEST(Replay, EmptyLogIsFinishedAfterTheFirstCall) {
  std::istringstream in("# nothing\n");
  CandumpReplay replay(CandumpReader(in), {});
  ScriptedTransport t;
  EXPECT_FALSE(replay.finished());
  EXPECT_EQ(replay.send_due(t, 0), 0u);
  EXPECT_TRUE(replay.finished());
}

}  // namespace
}  // namespace ulc::can_io

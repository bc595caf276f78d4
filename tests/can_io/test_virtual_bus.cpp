#include <gtest/gtest.h>

#include <poll.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include <linux/can/error.h>

#include "can_io/virtual_bus.hpp"

namespace ulc::can_io {
namespace {

CanFrame frame(std::uint32_t id, std::uint8_t first_byte = 0, bool extended = false) {
  CanFrame f;
  f.id = id;
  f.extended = extended;
  f.len = 1;
  f.data[0] = first_byte;
  return f;
}

bool readable(const Transport& t) {
  pollfd p{t.poll_fd(), POLLIN, 0};
  return ::poll(&p, 1, 0) == 1 && (p.revents & POLLIN) != 0;
}

std::vector<TimedFrame> drain(Transport& t) {
  std::vector<TimedFrame> all;
  TimedFrame buf[16];
  std::size_t n = 0;
  while ((n = t.receive(buf, 16)) > 0) all.insert(all.end(), buf, buf + n);
  return all;
}

struct BusFixture : ::testing::Test {
  std::int64_t now_ns = 0;
  VirtualBus bus{[this] { return now_ns; }};
};

using VirtualBusTest = BusFixture;

TEST_F(VirtualBusTest, FrameGoesToEveryOtherEndpointButNeverBackToItsSender) {
  auto& sim = bus.attach("sim");
  auto& node = bus.attach("node");
  auto& probe = bus.attach("probe");
  ASSERT_EQ(node.send(frame(0x064)), SendResult::sent);
  EXPECT_EQ(drain(node).size(), 0u);
  ASSERT_EQ(drain(sim).size(), 1u);
  ASSERT_EQ(drain(probe).size(), 1u);
  EXPECT_EQ(node.counters().tx_frames, 1u);
  EXPECT_EQ(sim.counters().rx_frames, 1u);
  EXPECT_EQ(node.counters().rx_frames, 0u);
}

TEST_F(VirtualBusTest, EveryEndpointSeesSendOrderStampedWithTheBusClockAtSend) {
  auto& a = bus.attach("a");
  auto& b = bus.attach("b");
  auto& c = bus.attach("c");
  now_ns = 1'000;
  a.send(frame(0x100, 1));
  now_ns = 2'000;
  b.send(frame(0x200, 2));
  now_ns = 3'000;
  a.send(frame(0x100, 3));
  now_ns = 9'000;  // receiving later does not change the stamps

  const auto at_c = drain(c);
  ASSERT_EQ(at_c.size(), 3u);
  EXPECT_EQ(at_c[0].t_ns, 1'000);
  EXPECT_EQ(at_c[0].frame, frame(0x100, 1));
  EXPECT_EQ(at_c[1].t_ns, 2'000);
  EXPECT_EQ(at_c[1].frame, frame(0x200, 2));
  EXPECT_EQ(at_c[2].t_ns, 3'000);
  const auto at_b = drain(b);
  ASSERT_EQ(at_b.size(), 2u);
  EXPECT_EQ(at_b[1].frame.data[0], 3);
  const auto at_a = drain(a);
  ASSERT_EQ(at_a.size(), 1u);
  EXPECT_EQ(at_a[0].frame, frame(0x200, 2));
}

TEST_F(VirtualBusTest, SendBatchSendsEveryFrameInOrderWithEachResult) {
  auto& node = bus.attach("node");
  auto& sim = bus.attach("sim");
  const CanFrame bad = frame(0x800);  // a standard id above 0x7FF: check_frame refuses it
  const CanFrame frames[] = {frame(0x064, 1), bad, frame(0x078, 3)};
  SendResult results[3] = {};
  EXPECT_EQ(node.send_batch(frames, 3, results), 2u);
  EXPECT_EQ(results[0], SendResult::sent);
  EXPECT_EQ(results[1], SendResult::invalid_frame);
  EXPECT_EQ(results[2], SendResult::sent);
  const auto got = drain(sim);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].frame.id, 0x064u);
  EXPECT_EQ(got[1].frame.id, 0x078u);
  EXPECT_EQ(node.counters().tx_frames, 2u);
}

TEST_F(VirtualBusTest, FullQueueDropsNewestFramesAndCountsThemAtTheReceiver) {
  auto& tx = bus.attach("tx");
  VirtualBus::EndpointOptions small;
  small.queue_capacity = 3;
  auto& rx = bus.attach("rx", small);
  for (std::uint8_t k = 0; k < 5; ++k) EXPECT_EQ(tx.send(frame(0x10, k)), SendResult::sent);
  EXPECT_EQ(rx.waiting(), 3u);
  const auto got = drain(rx);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].frame.data[0], 0);  // the oldest survive, as in a full socket buffer
  EXPECT_EQ(got[2].frame.data[0], 2);
  EXPECT_EQ(rx.counters().rx_dropped, 2u);
  EXPECT_EQ(tx.counters().tx_frames, 5u);
  // The queue has room again.
  tx.send(frame(0x10, 9));
  ASSERT_EQ(drain(rx).size(), 1u);
  EXPECT_EQ(rx.counters().rx_dropped, 2u);
}

TEST_F(VirtualBusTest, ReceiveFillsAtMostCapacityAndLeavesTheRestWaiting) {
  auto& tx = bus.attach("tx");
  auto& rx = bus.attach("rx");
  for (std::uint8_t k = 0; k < 5; ++k) tx.send(frame(0x10, k));
  TimedFrame buf[2];
  ASSERT_EQ(rx.receive(buf, 2), 2u);
  EXPECT_EQ(buf[1].frame.data[0], 1);
  EXPECT_TRUE(readable(rx));
  ASSERT_EQ(rx.receive(buf, 2), 2u);
  ASSERT_EQ(rx.receive(buf, 2), 1u);
  EXPECT_EQ(buf[0].frame.data[0], 4);
  EXPECT_EQ(rx.receive(buf, 2), 0u);
}

TEST_F(VirtualBusTest, PollFdIsReadableExactlyWhileFramesWait) {
  auto& tx = bus.attach("tx");
  auto& rx = bus.attach("rx");
  EXPECT_GE(rx.poll_fd(), 0);
  EXPECT_FALSE(readable(rx));
  tx.send(frame(0x1));
  tx.send(frame(0x2));
  EXPECT_TRUE(readable(rx));
  EXPECT_FALSE(readable(tx));  // own frames do not wake the sender
  drain(rx);
  EXPECT_FALSE(readable(rx));
  tx.send(frame(0x3));
  EXPECT_TRUE(readable(rx));
}

TEST_F(VirtualBusTest, FramesWaitingBeforeTheFirstPollFdCallMakeItReadableAtOnce) {
  auto& tx = bus.attach("tx");
  auto& rx = bus.attach("rx");
  tx.send(frame(0x1));  // rx is not armed yet: its eventfd is not signalled
  EXPECT_TRUE(readable(rx));  // poll_fd() arms it and signals the frame already waiting
  drain(rx);
  EXPECT_FALSE(readable(rx));
}

TEST_F(VirtualBusTest, AnEndpointNeverPolledStillReceivesEverythingInOrder) {
  auto& tx = bus.attach("tx");
  auto& rx = bus.attach("rx");
  for (std::uint32_t id = 1; id <= 3; ++id) tx.send(frame(id));
  TimedFrame buf[4];
  ASSERT_EQ(rx.receive(buf, 4), 3u);
  EXPECT_EQ(buf[0].frame.id, 0x1u);
  EXPECT_EQ(buf[2].frame.id, 0x3u);
  EXPECT_EQ(rx.waiting(), 0u);
}

TEST_F(VirtualBusTest, FilterPassesOnlyTheRequestedIdsAndFormats) {
  auto& tx = bus.attach("tx");
  VirtualBus::EndpointOptions opts;
  opts.filter = IdFilter({{0x076, false}, {0x077, false}, {0x18FF0001, true}});
  auto& rx = bus.attach("rx", opts);
  tx.send(frame(0x076));
  tx.send(frame(0x078));                // not requested
  tx.send(frame(0x076, 0, true));       // extended 0x00000076: other format
  CanFrame rtr = frame(0x077);
  rtr.remote = true;
  rtr.len = 0;
  rtr.data[0] = 0;
  tx.send(rtr);                         // remote frames never pass a filter
  tx.send(frame(0x18FF0001, 0, true));
  const auto got = drain(rx);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].frame, frame(0x076));
  EXPECT_EQ(got[1].frame, frame(0x18FF0001, 0, true));
  EXPECT_EQ(rx.counters().rx_dropped, 0u);  // filtered is not dropped
}

TEST_F(VirtualBusTest, ErrorFramesAreCountedAsBusErrorsNeverReceivedAsData) {
  auto& controller = bus.attach("controller");
  VirtualBus::EndpointOptions opts;
  opts.filter = IdFilter({{0x076, false}});  // filters do not hide errors
  auto& node = bus.attach("node", opts);
  CanFrame busoff;
  busoff.error = true;
  busoff.id = CAN_ERR_BUSOFF;
  busoff.len = 8;
  controller.send(busoff);
  controller.send(frame(0x076));
  const auto got = drain(node);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].frame.id, 0x076u);
  EXPECT_EQ(node.counters().error_frames, 1u);
  EXPECT_EQ(node.counters().rx_frames, 1u);
  EXPECT_EQ(node.bus_errors().bus_off, 1u);
  EXPECT_EQ(node.bus_errors().state, BusState::bus_off);
}

TEST_F(VirtualBusTest, InvalidFrameIsRefusedCountedAndNotDelivered) {
  auto& tx = bus.attach("tx");
  auto& rx = bus.attach("rx");
  CanFrame bad = frame(0x800);
  EXPECT_EQ(tx.send(bad), SendResult::invalid_frame);
  bad = frame(0x1);
  bad.len = 9;
  EXPECT_EQ(tx.send(bad), SendResult::invalid_frame);
  EXPECT_EQ(tx.counters().tx_invalid, 2u);
  EXPECT_EQ(tx.counters().tx_frames, 0u);
  EXPECT_EQ(drain(rx).size(), 0u);
}

TEST_F(VirtualBusTest, NamesAreKept) {
  EXPECT_EQ(bus.attach("sim").name(), "sim");
}

TEST(VirtualBus, RejectsEmptyClockAndZeroCapacity) {
  EXPECT_THROW(VirtualBus(VirtualBus::Clock{}), std::invalid_argument);
  VirtualBus bus([] { return std::int64_t{0}; });
  VirtualBus::EndpointOptions opts;
  opts.queue_capacity = 0;
  EXPECT_THROW(bus.attach("x", opts), std::invalid_argument);
}

TEST(VirtualBus, TwoThreadsLoseAndReorderNothingWhenTheQueueIsLargeEnough) {
  std::atomic<std::int64_t> clock{0};
  VirtualBus bus([&clock] { return clock.fetch_add(1); });
  auto& sim = bus.attach("sim");
  VirtualBus::EndpointOptions big;
  big.queue_capacity = 20000;
  auto& node = bus.attach("node", big);
  constexpr int kFrames = 20000;
  std::thread sender([&sim] {
    for (int k = 0; k < kFrames; ++k) {
      CanFrame f;
      f.id = 0x100;
      f.len = 4;
      f.data = {static_cast<std::uint8_t>(k), static_cast<std::uint8_t>(k >> 8), static_cast<std::uint8_t>(k >> 16), 0,
                0, 0, 0, 0};
      sim.send(f);
    }
  });
  int expected = 0;
  std::int64_t last_t = -1;
  TimedFrame buf[64];
  while (expected < kFrames) {
    pollfd p{node.poll_fd(), POLLIN, 0};
    ASSERT_GE(::poll(&p, 1, 1000), 1) << "no frame within 1 s after " << expected;
    const std::size_t n = node.receive(buf, 64);
    for (std::size_t k = 0; k < n; ++k) {
      const int v = buf[k].frame.data[0] | (buf[k].frame.data[1] << 8) | (buf[k].frame.data[2] << 16);
      ASSERT_EQ(v, expected);
      ASSERT_GT(buf[k].t_ns, last_t);
      last_t = buf[k].t_ns;
      ++expected;
    }
  }
  sender.join();
  EXPECT_EQ(node.counters().rx_dropped, 0u);
  EXPECT_EQ(node.counters().rx_frames, static_cast<std::uint64_t>(kFrames));
}

}  // namespace
}  // namespace ulc::can_io

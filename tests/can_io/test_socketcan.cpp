// SocketCAN transport. This machine's kernel has no AF_CAN, so the I/O path is tested through
// an AF_UNIX datagram socketpair, which carries struct can_frame datagrams exactly as a raw
// CAN socket does (one datagram per frame, SO_TIMESTAMPNS control messages). The setup path
// is tested for its errors here and for real against vcan0 where the kernel has CAN.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <memory>
#include <vector>

#include "can_io/socketcan.hpp"

namespace ulc::can_io {
namespace {

using ::testing::HasSubstr;

std::int64_t now_ns(clockid_t clock) {
  timespec ts{};
  ::clock_gettime(clock, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

CanFrame data_frame(std::uint32_t id, std::vector<std::uint8_t> bytes, bool extended = false) {
  CanFrame f;
  f.id = id;
  f.extended = extended;
  f.len = static_cast<std::uint8_t>(bytes.size());
  for (std::size_t k = 0; k < bytes.size(); ++k) f.data[k] = bytes[k];
  return f;
}

can_frame raw_frame(canid_t id, std::vector<std::uint8_t> bytes) {
  can_frame f{};
  f.can_id = id;
  f.can_dlc = static_cast<std::uint8_t>(bytes.size());
  for (std::size_t k = 0; k < bytes.size() && k < 8; ++k) f.data[k] = bytes[k];
  return f;
}

// One end goes to the transport (which owns it), the test keeps the other ("the bus").
struct Pair {
  int transport_end = -1;
  int bus = -1;
  Pair() {
    int fds[2];
    if (::socketpair(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0, fds) != 0) throw std::runtime_error("socketpair");
    transport_end = fds[0];
    bus = fds[1];
  }
  ~Pair() { ::close(bus); }
  void put(const can_frame& f) const { ASSERT_EQ(::send(bus, &f, sizeof f, MSG_DONTWAIT), static_cast<ssize_t>(sizeof f)); }
  void put_bytes(const void* p, std::size_t n) const { ASSERT_EQ(::send(bus, p, n, MSG_DONTWAIT), static_cast<ssize_t>(n)); }
  bool take(can_frame& f) const { return ::recv(bus, &f, sizeof f, MSG_DONTWAIT) == static_cast<ssize_t>(sizeof f); }
};

std::unique_ptr<SocketCanTransport> over(Pair& pair, SocketCanOptions options = {},
                                         SocketCanTransport::SendFunction send_fn = &::send, bool metadata = true) {
  if (metadata) enable_receive_metadata(pair.transport_end, "pair", 0);
  return std::make_unique<SocketCanTransport>(pair.transport_end, "pair", std::move(options), send_fn);
}

/// A transport over the pair whose sendmmsg is `send_many` (the system call, or a test's stand-in).
std::unique_ptr<SocketCanTransport> batching(Pair& pair, SocketCanTransport::SendManyFunction send_many) {
  return std::make_unique<SocketCanTransport>(pair.transport_end, "pair", SocketCanOptions{}, &::send, send_many);
}

/// An error frame: the controller went bus-off.
CanFrame bus_off() {
  CanFrame err;
  err.error = true;
  err.id = CAN_ERR_BUSOFF;
  return err;
}

std::vector<TimedFrame> drain(Transport& t) {
  std::vector<TimedFrame> all;
  TimedFrame buf[8];
  std::size_t n = 0;
  while ((n = t.receive(buf, 8)) > 0) all.insert(all.end(), buf, buf + n);
  return all;
}

// --- struct can_frame conversion -------------------------------------------------------------

TEST(SocketCanFrame, ToKernelFrameSetsFlagsAndDlc) {
  can_frame r = to_can_frame(data_frame(0x065, {1, 2, 3}));
  EXPECT_EQ(r.can_id, 0x065u);
  EXPECT_EQ(r.can_dlc, 3);
  EXPECT_EQ(r.data[2], 3);
  EXPECT_EQ(r.data[3], 0);
  r = to_can_frame(data_frame(0x18DAF110, {}, true));
  EXPECT_EQ(r.can_id, 0x18DAF110u | CAN_EFF_FLAG);
  EXPECT_EQ(r.can_dlc, 0);
  CanFrame rtr = data_frame(0x123, {});
  rtr.remote = true;
  rtr.len = 4;
  r = to_can_frame(rtr);
  EXPECT_EQ(r.can_id, 0x123u | CAN_RTR_FLAG);
  EXPECT_EQ(r.can_dlc, 4);
}

TEST(SocketCanFrame, FromKernelFrameReadsFlagsAndKeepsBytesPastLenZero) {
  CanFrame f;
  can_frame r = raw_frame(0x065, {0xAA, 0xBB});
  r.data[5] = 0xEE;  // garbage past can_dlc must not leak into the frame
  ASSERT_TRUE(from_can_frame(r, f));
  EXPECT_EQ(f, data_frame(0x065, {0xAA, 0xBB}));
  ASSERT_TRUE(from_can_frame(raw_frame(0x1FFFFFFF | CAN_EFF_FLAG, {1}), f));
  EXPECT_EQ(f, data_frame(0x1FFFFFFF, {1}, true));
  ASSERT_TRUE(from_can_frame(raw_frame(0x7FF | CAN_RTR_FLAG, {9, 9}), f));
  EXPECT_TRUE(f.remote);
  EXPECT_EQ(f.len, 2);
  EXPECT_EQ(f.data[0], 0);
  ASSERT_TRUE(from_can_frame(raw_frame(CAN_ERR_FLAG | CAN_ERR_BUSOFF, {0, 0, 0, 0, 0, 0, 0, 0}), f));
  EXPECT_TRUE(f.error);
  EXPECT_EQ(f.id, CAN_ERR_BUSOFF);
}

TEST(SocketCanFrame, FromKernelFrameRejectsWhatClassicCanCannotBe) {
  CanFrame f;
  can_frame r = raw_frame(0x065, {});
  r.can_dlc = 9;
  EXPECT_FALSE(from_can_frame(r, f));
  EXPECT_FALSE(from_can_frame(raw_frame(0x865, {}), f));  // standard id with bit 11 set
  EXPECT_FALSE(from_can_frame(raw_frame(CAN_ERR_FLAG | CAN_EFF_FLAG | 1, {}), f));
  EXPECT_FALSE(from_can_frame(raw_frame(CAN_ERR_FLAG | CAN_RTR_FLAG | 1, {}), f));
}

// --- control messages ------------------------------------------------------------------------

// Builds the control messages a raw CAN socket attaches: the unix socketpair cannot produce
// SO_RXQ_OVFL, so the parser is tested on a hand-made msghdr.
struct ControlBuilder {
  alignas(cmsghdr) unsigned char buf[256] = {};
  msghdr msg{};
  cmsghdr* next = nullptr;
  ControlBuilder() {
    msg.msg_control = buf;
    msg.msg_controllen = sizeof buf;
    next = CMSG_FIRSTHDR(&msg);
  }
  template <typename T>
  void add(int level, int type, const T& value) {
    next->cmsg_level = level;
    next->cmsg_type = type;
    next->cmsg_len = CMSG_LEN(sizeof(T));
    std::memcpy(CMSG_DATA(next), &value, sizeof(T));
    used += CMSG_SPACE(sizeof(T));
    msg.msg_controllen = used;
    next = reinterpret_cast<cmsghdr*>(buf + used);
  }
  std::size_t used = 0;
};

TEST(SocketCanControl, ReadsTimestampNsAndDropCount) {
  ControlBuilder b;
  b.add(SOL_SOCKET, SO_TIMESTAMPNS, timespec{1699999999, 123456789});
  b.add(SOL_SOCKET, SO_RXQ_OVFL, std::uint32_t{42});
  const RxControl rc = parse_rx_control(b.msg);
  EXPECT_TRUE(rc.has_time);
  EXPECT_EQ(rc.time_ns, 1699999999123456789LL);
  EXPECT_TRUE(rc.has_drop_count);
  EXPECT_EQ(rc.drop_count, 42u);
}

TEST(SocketCanControl, ReadsMicrosecondTimestampAndSkipsForeignMessages) {
  ControlBuilder b;
  b.add(SOL_CAN_RAW, 1, std::uint32_t{7});  // another level: skipped
  b.add(SOL_SOCKET, SO_TIMESTAMP, timeval{12, 345678});
  const RxControl rc = parse_rx_control(b.msg);
  EXPECT_TRUE(rc.has_time);
  EXPECT_EQ(rc.time_ns, 12'345'678'000LL);
  EXPECT_FALSE(rc.has_drop_count);
}

TEST(SocketCanControl, MessageRunningPastTheControlLengthIsNotRead) {
  ControlBuilder b;
  b.add(SOL_SOCKET, SO_RXQ_OVFL, std::uint32_t{42});
  b.add(SOL_SOCKET, SO_TIMESTAMPNS, timespec{5, 6});
  b.msg.msg_controllen -= 8;  // the kernel truncated the timestamp (MSG_CTRUNC)
  const RxControl rc = parse_rx_control(b.msg);
  EXPECT_TRUE(rc.has_drop_count);
  EXPECT_EQ(rc.drop_count, 42u);
  EXPECT_FALSE(rc.has_time);
}

TEST(SocketCanControl, NoControlMessagesMeansNothingKnown) {
  msghdr m{};
  const RxControl rc = parse_rx_control(m);
  EXPECT_FALSE(rc.has_time);
  EXPECT_FALSE(rc.has_drop_count);
}

TEST(SocketCanControl, DropCounterCountsNewDropsAcrossWraparound) {
  DropCounter d;
  EXPECT_EQ(d.update(5), 5u);
  EXPECT_EQ(d.update(5), 0u);
  EXPECT_EQ(d.update(0xFFFFFFFEu), 0xFFFFFFF9u);
  EXPECT_EQ(d.update(3), 5u);  // 0xFFFFFFFE -> 3 wraps through 0
}

// --- receive ---------------------------------------------------------------------------------

TEST(SocketCanIo, ReceivesFramesInOrderStampedWithTheKernelReceiveTime) {
  Pair pair;
  SocketCanOptions opts;
  opts.time_base = TimeBase::realtime;
  auto t = over(pair, opts);
  const std::int64_t before = now_ns(CLOCK_REALTIME);
  pair.put(raw_frame(0x064, {1}));
  pair.put(raw_frame(0x065, {2}));
  const std::int64_t after = now_ns(CLOCK_REALTIME);
  const auto got = drain(*t);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].frame, data_frame(0x064, {1}));
  EXPECT_EQ(got[1].frame, data_frame(0x065, {2}));
  EXPECT_GE(got[0].t_ns, before);
  EXPECT_LE(got[1].t_ns, after);
  EXPECT_LE(got[0].t_ns, got[1].t_ns);
  EXPECT_EQ(t->counters().rx_frames, 2u);
  EXPECT_EQ(t->counters().rx_time_fallback, 0u);
}

TEST(SocketCanIo, MonotonicTimeBaseMovesKernelStampsOntoTheMonotonicClock) {
  Pair pair;
  auto t = over(pair);  // monotonic by default
  const std::int64_t before = now_ns(CLOCK_MONOTONIC);
  pair.put(raw_frame(0x064, {1}));
  const auto got = drain(*t);
  const std::int64_t after = now_ns(CLOCK_MONOTONIC);
  ASSERT_EQ(got.size(), 1u);
  // The shift reads the two clocks one after the other: allow 1 ms for that.
  EXPECT_GE(got[0].t_ns, before - 1'000'000);
  EXPECT_LE(got[0].t_ns, after);
  EXPECT_EQ(t->counters().rx_time_fallback, 0u);
}

TEST(SocketCanIo, WithoutKernelTimestampTheReceiveTimeIsUsedAndCounted) {
  Pair pair;
  auto t = over(pair, {}, &::send, /*metadata=*/false);
  const std::int64_t before = now_ns(CLOCK_MONOTONIC);
  pair.put(raw_frame(0x064, {}));
  const auto got = drain(*t);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_GE(got[0].t_ns, before);
  EXPECT_LE(got[0].t_ns, now_ns(CLOCK_MONOTONIC));
  EXPECT_EQ(t->counters().rx_time_fallback, 1u);
}

TEST(SocketCanIo, ReceiveStopsAtCapacityAndDrainsOverManyBatches) {
  Pair pair;
  auto t = over(pair);
  for (int k = 0; k < 100; ++k) pair.put(raw_frame(0x100, {static_cast<std::uint8_t>(k)}));
  TimedFrame buf[100];
  ASSERT_EQ(t->receive(buf, 3), 3u);
  EXPECT_EQ(buf[2].frame.data[0], 2);
  ASSERT_EQ(t->receive(buf, 100), 97u);  // > kBatch: several recvmmsg calls
  for (int k = 0; k < 97; ++k) ASSERT_EQ(buf[k].frame.data[0], k + 3);
  EXPECT_EQ(t->receive(buf, 100), 0u);
}

TEST(SocketCanIo, ErrorFramesAreCountedAndDecodedNotDeliveredAsData) {
  Pair pair;
  SocketCanOptions opts;
  opts.filter = IdFilter({{0x076, false}});
  auto t = over(pair, std::move(opts));
  pair.put(raw_frame(CAN_ERR_FLAG | CAN_ERR_CRTL, {0, CAN_ERR_CRTL_RX_PASSIVE, 0, 0, 0, 0, 0, 128}));
  pair.put(raw_frame(0x076, {1}));
  pair.put(raw_frame(CAN_ERR_FLAG | CAN_ERR_BUSOFF, {0, 0, 0, 0, 0, 0, 0, 0}));
  const auto got = drain(*t);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].frame.id, 0x076u);
  EXPECT_EQ(t->counters().error_frames, 2u);
  EXPECT_EQ(t->bus_errors().controller, 1u);
  EXPECT_EQ(t->bus_errors().bus_off, 1u);
  EXPECT_EQ(t->bus_errors().state, BusState::bus_off);
}

TEST(SocketCanIo, UserSpaceFilterDropsWhatTheKernelFilterWouldHave) {
  Pair pair;
  SocketCanOptions opts;
  opts.filter = IdFilter({{0x076, false}, {0x077, false}});
  auto t = over(pair, std::move(opts));
  pair.put(raw_frame(0x076, {1}));
  pair.put(raw_frame(0x078, {2}));
  pair.put(raw_frame(0x076 | CAN_EFF_FLAG, {3}));
  pair.put(raw_frame(0x077 | CAN_RTR_FLAG, {}));
  pair.put(raw_frame(0x077, {5}));
  const auto got = drain(*t);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].frame.data[0], 1);
  EXPECT_EQ(got[1].frame.data[0], 5);
  EXPECT_EQ(t->counters().rx_filtered, 3u);
}

TEST(SocketCanIo, MalformedDatagramsAreCountedNeverHalfUsed) {
  Pair pair;
  auto t = over(pair);
  const unsigned char short_dgram[10] = {0x65};
  pair.put_bytes(short_dgram, sizeof short_dgram);  // not a can_frame
  unsigned char fd_sized[72] = {0x65, 0, 0, 0, 8};
  pair.put_bytes(fd_sized, sizeof fd_sized);  // CAN FD sized: truncated into the 16-byte buffer
  can_frame bad_dlc = raw_frame(0x065, {});
  bad_dlc.can_dlc = 9;
  pair.put(bad_dlc);
  pair.put(raw_frame(0x065, {7}));
  const auto got = drain(*t);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].frame, data_frame(0x065, {7}));
  EXPECT_EQ(t->counters().rx_malformed, 3u);
}

TEST(SocketCanIo, FailingReceiveIsCountedWithItsErrno) {
  int p[2];
  ASSERT_EQ(::pipe(p), 0);
  SocketCanTransport t(p[0], "pipe", {});  // not a socket: recvmmsg fails with ENOTSOCK
  TimedFrame buf[4];
  EXPECT_EQ(t.receive(buf, 4), 0u);
  EXPECT_EQ(t.counters().rx_failed, 1u);
  EXPECT_EQ(t.counters().last_errno, ENOTSOCK);
  ::close(p[1]);
}

TEST(SocketCanIo, PollFdIsTheSocketAndReadableWhileFramesWait) {
  Pair pair;
  const int fd = pair.transport_end;
  auto t = over(pair);
  EXPECT_EQ(t->poll_fd(), fd);
  pollfd p{t->poll_fd(), POLLIN, 0};
  EXPECT_EQ(::poll(&p, 1, 0), 0);
  pair.put(raw_frame(0x1, {}));
  EXPECT_EQ(::poll(&p, 1, 0), 1);
  drain(*t);
  EXPECT_EQ(::poll(&p, 1, 0), 0);
}

// --- send ------------------------------------------------------------------------------------

TEST(SocketCanIo, SendWritesOneStructCanFrame) {
  Pair pair;
  auto t = over(pair);
  ASSERT_EQ(t->send(data_frame(0x18DAF110, {0xDE, 0xAD}, true)), SendResult::sent);
  can_frame r{};
  ASSERT_TRUE(pair.take(r));
  EXPECT_EQ(r.can_id, 0x18DAF110u | CAN_EFF_FLAG);
  EXPECT_EQ(r.can_dlc, 2);
  EXPECT_EQ(r.data[0], 0xDE);
  EXPECT_EQ(r.data[1], 0xAD);
  EXPECT_EQ(t->counters().tx_frames, 1u);
}

TEST(SocketCanIo, SendRefusesErrorFramesAndInvalidFrames) {
  Pair pair;
  auto t = over(pair);
  EXPECT_EQ(t->send(bus_off()), SendResult::invalid_frame);
  EXPECT_EQ(t->send(data_frame(0x800, {})), SendResult::invalid_frame);
  EXPECT_EQ(t->counters().tx_invalid, 2u);
  can_frame r{};
  EXPECT_FALSE(pair.take(r));
}

TEST(SocketCanIo, FullSocketBufferIsQueueFullNeverABlock) {
  Pair pair;
  auto t = over(pair);
  std::uint64_t sent = 0;
  SendResult last = SendResult::sent;
  for (int k = 0; k < 100000 && last == SendResult::sent; ++k) {
    last = t->send(data_frame(0x064, {1}));
    if (last == SendResult::sent) ++sent;
  }
  ASSERT_EQ(last, SendResult::queue_full) << "the socketpair never filled";
  EXPECT_EQ(t->counters().tx_queue_full, 1u);
  EXPECT_EQ(t->counters().last_errno, EAGAIN);
  EXPECT_EQ(t->counters().tx_frames, sent);
  // Once the bus side takes frames, sending works again.
  can_frame r{};
  std::uint64_t taken = 0;
  while (pair.take(r)) ++taken;
  EXPECT_EQ(taken, sent);
  EXPECT_EQ(t->send(data_frame(0x064, {2})), SendResult::sent);
}

int g_fake_errno = 0;
int g_fake_calls = 0;
ssize_t fake_send_fail(int, const void*, std::size_t, int) {
  ++g_fake_calls;
  errno = g_fake_errno;
  return -1;
}
ssize_t fake_send_short(int, const void*, std::size_t len, int) { return static_cast<ssize_t>(len) - 1; }
ssize_t fake_send_eintr_once(int fd, const void* buf, std::size_t len, int flags) {
  if (g_fake_calls++ == 0) {
    errno = EINTR;
    return -1;
  }
  return ::send(fd, buf, len, flags);
}

TEST(SocketCanIo, EnobufsFromAFullInterfaceQueueIsCountedAndSurvived) {
  Pair pair;
  auto t = over(pair, {}, &fake_send_fail);
  g_fake_errno = ENOBUFS;
  for (int k = 0; k < 3; ++k) EXPECT_EQ(t->send(data_frame(0x064, {})), SendResult::queue_full);
  EXPECT_EQ(t->counters().tx_queue_full, 3u);
  EXPECT_EQ(t->counters().tx_frames, 0u);
  EXPECT_EQ(t->counters().last_errno, ENOBUFS);
}

TEST(SocketCanIo, EnetdownIsInterfaceDownAndOtherErrorsAreFailed) {
  Pair pair;
  auto t = over(pair, {}, &fake_send_fail);
  g_fake_errno = ENETDOWN;
  EXPECT_EQ(t->send(data_frame(0x064, {})), SendResult::interface_down);
  g_fake_errno = EIO;
  EXPECT_EQ(t->send(data_frame(0x064, {})), SendResult::failed);
  EXPECT_EQ(t->counters().tx_failed, 2u);
  EXPECT_EQ(t->counters().last_errno, EIO);
}

TEST(SocketCanIo, ShortWriteIsAFailureNotASend) {
  Pair pair;
  auto t = over(pair, {}, &fake_send_short);
  EXPECT_EQ(t->send(data_frame(0x064, {})), SendResult::failed);
  EXPECT_EQ(t->counters().tx_frames, 0u);
  EXPECT_EQ(t->counters().last_errno, EMSGSIZE);
}

TEST(SocketCanIo, InterruptedSendIsRetriedOnce) {
  Pair pair;
  auto t = over(pair, {}, &fake_send_eintr_once);
  g_fake_calls = 0;
  EXPECT_EQ(t->send(data_frame(0x064, {})), SendResult::sent);
  EXPECT_EQ(g_fake_calls, 2);
}

// --- send_batch: the cycle's frames in one sendmmsg ----------------------------------------------

int g_many_calls = 0;
int count_sendmmsg(int fd, mmsghdr* msgs, unsigned int n, int flags) {
  ++g_many_calls;
  return ::sendmmsg(fd, msgs, n, flags);
}

std::vector<CanFrame> cycle_frames() {
  return {data_frame(0x064, {1}), data_frame(0x060, {2}), data_frame(0x062, {3}), data_frame(0x078, {4, 5})};
}

TEST(SocketCanIo, SendBatchPutsTheCycleFramesOnTheBusInOrderInOneSendmmsg) {
  Pair pair;
  auto t = batching(pair, &count_sendmmsg);
  const std::vector<CanFrame> frames = cycle_frames();
  std::vector<SendResult> results(frames.size(), SendResult::failed);
  g_many_calls = 0;
  EXPECT_EQ(t->send_batch(frames.data(), frames.size(), results.data()), 4u);
  EXPECT_EQ(g_many_calls, 1);
  for (const SendResult r : results) EXPECT_EQ(r, SendResult::sent);
  for (const CanFrame& f : frames) {
    can_frame r{};
    ASSERT_TRUE(pair.take(r));
    EXPECT_EQ(r.can_id, f.id);
    EXPECT_EQ(r.can_dlc, f.len);
    EXPECT_EQ(r.data[0], f.data[0]);
  }
  can_frame extra{};
  EXPECT_FALSE(pair.take(extra));
  EXPECT_EQ(t->counters().tx_frames, 4u);
}

TEST(SocketCanIo, SendBatchRefusesInvalidFramesAndSendsTheRest) {
  Pair pair;
  auto t = over(pair);
  const CanFrame frames[] = {data_frame(0x064, {1}), bus_off(), data_frame(0x800, {}), data_frame(0x078, {4})};
  SendResult results[4] = {};
  EXPECT_EQ(t->send_batch(frames, 4, results), 2u);
  EXPECT_EQ(results[0], SendResult::sent);
  EXPECT_EQ(results[1], SendResult::invalid_frame);
  EXPECT_EQ(results[2], SendResult::invalid_frame);
  EXPECT_EQ(results[3], SendResult::sent);
  EXPECT_EQ(t->counters().tx_invalid, 2u);
  can_frame r{};
  ASSERT_TRUE(pair.take(r));
  EXPECT_EQ(r.can_id, 0x064u);
  ASSERT_TRUE(pair.take(r));
  EXPECT_EQ(r.can_id, 0x078u);
  EXPECT_FALSE(pair.take(r));
}

// The kernel sends the first message, then the queue fills: sendmmsg returns 1, and every later
// call fails with ENOBUFS, as sendmmsg reports the error of the first message it could not send.
int g_many_sent_first = 0;
int first_then_enobufs(int fd, mmsghdr* msgs, unsigned int n, int flags) {
  ++g_many_calls;
  if (g_many_sent_first == 0) {
    g_many_sent_first = 1;
    return ::sendmmsg(fd, msgs, 1, flags);
  }
  (void)n;
  errno = ENOBUFS;
  return -1;
}

TEST(SocketCanIo, SendBatchGivesEachFrameTheResultOneSendWouldHave) {
  Pair pair;
  auto t = batching(pair, &first_then_enobufs);
  const std::vector<CanFrame> frames = cycle_frames();
  std::vector<SendResult> results(frames.size(), SendResult::sent);
  g_many_calls = 0;
  g_many_sent_first = 0;
  EXPECT_EQ(t->send_batch(frames.data(), frames.size(), results.data()), 1u);
  EXPECT_EQ(results[0], SendResult::sent);
  for (std::size_t k = 1; k < results.size(); ++k) EXPECT_EQ(results[k], SendResult::queue_full) << k;
  EXPECT_EQ(g_many_calls, 4);  // one that sent one, then one per frame left, as send() would
  EXPECT_EQ(t->counters().tx_frames, 1u);
  EXPECT_EQ(t->counters().tx_queue_full, 3u);
  EXPECT_EQ(t->counters().last_errno, ENOBUFS);
}

TEST(SocketCanIo, SendBatchToAFullSocketIsQueueFullNeverABlock) {
  Pair pair;
  auto t = over(pair);
  std::uint64_t sent = 0;
  while (t->send(data_frame(0x064, {1})) == SendResult::sent && sent < 100000) ++sent;
  ASSERT_LT(sent, 100000u) << "the socketpair never filled";
  const std::vector<CanFrame> frames = cycle_frames();
  std::vector<SendResult> results(frames.size(), SendResult::sent);
  EXPECT_EQ(t->send_batch(frames.data(), frames.size(), results.data()), 0u);
  for (const SendResult r : results) EXPECT_EQ(r, SendResult::queue_full);
  EXPECT_EQ(t->counters().last_errno, EAGAIN);
}

int g_many_eintr = 0;
int eintr_once_then_send(int fd, mmsghdr* msgs, unsigned int n, int flags) {
  ++g_many_calls;
  if (g_many_eintr++ == 0) {
    errno = EINTR;
    return -1;
  }
  return ::sendmmsg(fd, msgs, n, flags);
}
int short_first_message(int fd, mmsghdr* msgs, unsigned int n, int flags) {
  const int got = ::sendmmsg(fd, msgs, n, flags);
  if (got > 0) msgs[0].msg_len = sizeof(can_frame) - 1;
  return got;
}

TEST(SocketCanIo, SendBatchRetriesAnInterruptedCallOnceAndFailsAShortDatagram) {
  {
    Pair pair;
    auto t = batching(pair, &eintr_once_then_send);
    const std::vector<CanFrame> frames = cycle_frames();
    std::vector<SendResult> results(frames.size(), SendResult::failed);
    g_many_calls = 0;
    g_many_eintr = 0;
    EXPECT_EQ(t->send_batch(frames.data(), frames.size(), results.data()), 4u);
    EXPECT_EQ(g_many_calls, 2);
  }
  {
    Pair pair;
    auto t = batching(pair, &short_first_message);
    const std::vector<CanFrame> frames = cycle_frames();
    std::vector<SendResult> results(frames.size(), SendResult::sent);
    EXPECT_EQ(t->send_batch(frames.data(), frames.size(), results.data()), 3u);
    EXPECT_EQ(results[0], SendResult::failed);
    EXPECT_EQ(t->counters().last_errno, EMSGSIZE);
    EXPECT_EQ(t->counters().tx_frames, 3u);
  }
}

// --- setup -----------------------------------------------------------------------------------

// The node drains once per 20 ms cycle: the buffer must hold a full bus between two drains.
TEST(SocketCanReceiveBuffer, HoldsFiftyMillisecondsOfTheShortestFramesAFullBusCanCarry) {
  // 500 kbit/s, 47-bit frames (standard id, no data, no stuffing, intermission): 10,638 frames/s.
  EXPECT_EQ(kWorstCaseFramesPerSecond, 10'638);
  const std::int64_t in_one_cycle = (kWorstCaseFramesPerSecond * 20 + 999) / 1000;  // 213
  EXPECT_GE(frames_held(kReceiveBufferBytes), in_one_cycle * 5 / 2);
  EXPECT_GE(frames_held(kReceiveBufferBytes), 532);
  // A full bus of 8-byte frames (111 bits: 4,505 frames/s): over 100 ms of them.
  EXPECT_GE(frames_held(kReceiveBufferBytes), 4'505 / 10);
  // Within the kernel's default cap (rmem_max 212,992, doubled), so no privilege is needed.
  EXPECT_LE(kReceiveBufferBytes, 2 * 212'992);
  EXPECT_EQ(receive_buffer_for(20'000'000), 213 * static_cast<int>(kQueuedFrameBytes));
}

TEST(SocketCanReceiveBuffer, TheKernelGrantsTheSizeAskedForUpToItsCap) {
  Pair pair;
  enable_receive_metadata(pair.transport_end, "pair", kReceiveBufferBytes);
  SocketCanTransport t(pair.transport_end, "pair", SocketCanOptions{});
  int rmem_max = 0;
  if (std::FILE* f = std::fopen("/proc/sys/net/core/rmem_max", "r")) {
    if (std::fscanf(f, "%d", &rmem_max) != 1) rmem_max = 0;
    std::fclose(f);
  }
  if (rmem_max > 0 && 2 * rmem_max < kReceiveBufferBytes) {
    EXPECT_EQ(t.receive_buffer_bytes(), 2 * rmem_max);  // capped, and the node can tell
  } else {
    EXPECT_EQ(t.receive_buffer_bytes(), kReceiveBufferBytes);
  }
}

TEST(SocketCanSetup, BadInterfaceNamesAreRejectedBeforeAnySyscall) {
  for (const char* name : {"", "abcdefghijklmnop"}) {
    try {
      SocketCanTransport::open(name);
      FAIL() << name;
    } catch (const CanSetupError& e) {
      EXPECT_EQ(e.reason(), CanSetupError::Reason::bad_interface_name);
      EXPECT_THAT(e.what(), HasSubstr("must be 1 to 15 characters"));
    }
  }
}

TEST(SocketCanSetup, TooManyFilterIdsAreRejected) {
  std::vector<CanId> ids;
  for (std::uint32_t id = 0; id < 513; ++id) ids.push_back({id, false});
  SocketCanOptions opts;
  opts.filter = IdFilter(ids);
  try {
    SocketCanTransport::open("can0", opts);
    FAIL();
  } catch (const CanSetupError& e) {
    EXPECT_EQ(e.reason(), CanSetupError::Reason::too_many_filters);
  }
}

TEST(SocketCanSetup, MessagesNameTheInterfaceAndTheRemedy) {
  using R = CanSetupError::Reason;
  EXPECT_EQ(CanSetupError::message(R::no_socketcan, "can0", "socket(PF_CAN, SOCK_RAW, CAN_RAW)", EAFNOSUPPORT),
            "cannot open CAN interface 'can0': this kernel has no SocketCAN support (modprobe can can_raw; vcan "
            "for a virtual bus) [socket(PF_CAN, SOCK_RAW, CAN_RAW): Address family not supported by protocol]");
  EXPECT_EQ(CanSetupError::message(R::no_such_interface, "can7", "SIOCGIFINDEX", ENODEV),
            "CAN interface 'can7' does not exist (see 'ip link'; for a virtual bus: ip link add dev vcan0 type vcan "
            "&& ip link set up vcan0) [SIOCGIFINDEX: No such device]");
  EXPECT_EQ(CanSetupError::message(R::interface_down, "can0", "", 0),
            "CAN interface 'can0' is down (ip link set up can0; a hardware controller also needs a bitrate: ip "
            "link set can0 type can bitrate 500000)");
  EXPECT_EQ(CanSetupError::message(R::not_can_interface, "eth0", "", 0),
            "interface 'eth0' is not a CAN interface (its link type is not ARPHRD_CAN)");
  EXPECT_EQ(CanSetupError::message(R::system_call, "can0", "bind", EPERM),
            "CAN interface 'can0': setup failed [bind: Operation not permitted]");
}

bool kernel_has_can() {
  const int s = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (s >= 0) ::close(s);
  return s >= 0;
}

TEST(SocketCanSetup, OpeningAMissingInterfaceSaysWhy) {
  try {
    SocketCanTransport::open("ulcnosuch0");
    FAIL() << "opened an interface that does not exist";
  } catch (const CanSetupError& e) {
    if (kernel_has_can()) {
      EXPECT_EQ(e.reason(), CanSetupError::Reason::no_such_interface) << e.what();
      EXPECT_THAT(e.what(), HasSubstr("'ulcnosuch0' does not exist"));
    } else {  // this machine
      EXPECT_EQ(e.reason(), CanSetupError::Reason::no_socketcan) << e.what();
      EXPECT_THAT(e.what(), HasSubstr("this kernel has no SocketCAN support (modprobe can can_raw; vcan for a "
                                      "virtual bus)"));
    }
  }
}

// The one test of the real open path: two sockets on vcan0 see each other's frames, never
// their own, with monotonic receive times.
TEST(SocketCanVcan, TwoSocketsOnVcan0ExchangeFramesAndNeverSeeTheirOwn) {
  std::unique_ptr<SocketCanTransport> a;
  try {
    a = SocketCanTransport::open("vcan0");
  } catch (const CanSetupError& e) {
    if (e.reason() == CanSetupError::Reason::no_socketcan) {
      GTEST_SKIP() << "kernel has no CAN support (AF_CAN unavailable): " << e.what();
    }
    if (e.reason() == CanSetupError::Reason::no_such_interface || e.reason() == CanSetupError::Reason::interface_down) {
      GTEST_SKIP() << "no usable vcan0 (ip link add dev vcan0 type vcan && ip link set up vcan0): " << e.what();
    }
    throw;
  }
  SocketCanOptions only_064;
  only_064.filter = IdFilter({{0x064, false}});
  auto b = SocketCanTransport::open("vcan0", only_064);

  const std::int64_t before = now_ns(CLOCK_MONOTONIC);
  ASSERT_EQ(a->send(data_frame(0x065, {9})), SendResult::sent);  // b's kernel filter drops it
  ASSERT_EQ(a->send(data_frame(0x064, {1, 2, 3})), SendResult::sent);
  pollfd p{b->poll_fd(), POLLIN, 0};
  ASSERT_EQ(::poll(&p, 1, 1000), 1);
  TimedFrame buf[4];
  ASSERT_EQ(b->receive(buf, 4), 1u);
  EXPECT_EQ(buf[0].frame, data_frame(0x064, {1, 2, 3}));
  EXPECT_GE(buf[0].t_ns, before - 1'000'000);
  EXPECT_LE(buf[0].t_ns, now_ns(CLOCK_MONOTONIC));
  EXPECT_EQ(b->counters().rx_filtered, 0u);  // the kernel filter did the work

  ASSERT_EQ(b->send(data_frame(0x064, {4})), SendResult::sent);
  pollfd pa{a->poll_fd(), POLLIN, 0};
  ASSERT_EQ(::poll(&pa, 1, 1000), 1);
  ASSERT_EQ(a->receive(buf, 4), 1u);  // only b's frame: a's own two never come back
  EXPECT_EQ(buf[0].frame, data_frame(0x064, {4}));
  EXPECT_EQ(::poll(&pa, 1, 50), 0);
  EXPECT_EQ(b->receive(buf, 4), 0u);  // nor b's own
}

}  // namespace
}  // namespace ulc::can_io

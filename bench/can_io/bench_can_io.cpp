// Speed of the can_io hot paths: candump parse/format/read (ulc_decode aims at millions of
// frames per second) and one send+receive through the virtual bus and a SocketCAN socketpair.
#include <benchmark/benchmark.h>

#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "can_io/candump.hpp"
#include "can_io/socketcan.hpp"
#include "can_io/virtual_bus.hpp"

namespace {

using namespace ulc;
using namespace ulc::can_io;

std::vector<std::string> sample_lines(std::size_t count) {
  std::mt19937 rng(1);
  std::vector<std::string> lines;
  char buf[kCandumpLineMax];
  for (std::size_t k = 0; k < count; ++k) {
    TimedFrame tf;
    tf.t_ns = 1'700'000'000'000'000'000LL + static_cast<std::int64_t>(k) * 20'000'000;
    tf.frame.id = 0x060 + rng() % 0x20;
    tf.frame.len = 8;
    for (auto& b : tf.frame.data) b = static_cast<std::uint8_t>(rng());
    FormatFault why;
    const std::size_t n = format_candump_line(tf, "can0", Direction::rx, buf, why);
    lines.emplace_back(buf, n);
  }
  return lines;
}

void BM_ParseCandumpLine(benchmark::State& state) {
  const auto lines = sample_lines(1024);
  CandumpRecord rec;
  ParseError why;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(parse_candump_line(lines[k++ & 1023], rec, why));
    benchmark::DoNotOptimize(rec);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ParseCandumpLine);

void BM_FormatCandumpLine(benchmark::State& state) {
  TimedFrame tf;
  tf.t_ns = 1'700'000'000'123'456'000LL;
  tf.frame.id = 0x064;
  tf.frame.len = 8;
  char buf[kCandumpLineMax];
  FormatFault why;
  for (auto _ : state) {
    benchmark::DoNotOptimize(format_candump_line(tf, "can0", Direction::tx, buf, why));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FormatCandumpLine);

// Whole reader over an in-memory log of 100k lines: chunking, line splitting and parsing.
void BM_ReadCandumpLog(benchmark::State& state) {
  std::string text;
  for (const auto& l : sample_lines(100'000)) text += l;
  for (auto _ : state) {
    std::istringstream in(text);
    CandumpReader reader(in);
    CandumpRecord rec;
    std::size_t frames = 0;
    while (reader.next(rec) == CandumpReader::Status::frame) ++frames;
    benchmark::DoNotOptimize(frames);
  }
  state.SetItemsProcessed(state.iterations() * 100'000);
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
}
BENCHMARK(BM_ReadCandumpLog)->Unit(benchmark::kMillisecond);

// One frame through the virtual bus. Arg 0: the receiver is never polled (the simulator, ulc_node
// --sim): no system call. Arg 1: the receiver is armed (poll_fd() called): an eventfd write and
// read per frame.
void BM_VirtualBusSendReceive(benchmark::State& state) {
  std::int64_t now = 0;
  VirtualBus bus([&now] { return now; });
  auto& a = bus.attach("a");
  auto& b = bus.attach("b");
  if (state.range(0) == 1) benchmark::DoNotOptimize(b.poll_fd());
  CanFrame f;
  f.id = 0x064;
  f.len = 8;
  TimedFrame out[1];
  for (auto _ : state) {
    a.send(f);
    benchmark::DoNotOptimize(b.receive(out, 1));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_VirtualBusSendReceive)->ArgName("polled")->Arg(0)->Arg(1);

// SocketCAN I/O path (send syscall, recvmmsg, control messages) over an AF_UNIX socketpair.
void BM_SocketCanIoOverSocketpair(benchmark::State& state) {
  int fds[2];
  ::socketpair(AF_UNIX, SOCK_DGRAM, 0, fds);
  enable_receive_metadata(fds[0], "pair", 0);
  SocketCanTransport rx(fds[0], "pair", {});
  SocketCanTransport tx(fds[1], "pair", {});
  CanFrame f;
  f.id = 0x064;
  f.len = 8;
  TimedFrame out[1];
  for (auto _ : state) {
    tx.send(f);
    benchmark::DoNotOptimize(rx.receive(out, 1));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SocketCanIoOverSocketpair);

// The node's sends of one engaged cycle (0x064, 0x060, 0x062, 0x078) over the socketpair, then
// taken off the far end in one recvmmsg (the same in both): batch 0 = four send() calls (four
// sendto), batch 1 = one send_batch() (one sendmmsg), what UlcNode sends with. Items: frames.
void BM_SocketCanCycleSend(benchmark::State& state) {
  const bool batch = state.range(0) != 0;
  int fds[2];
  ::socketpair(AF_UNIX, SOCK_DGRAM, 0, fds);
  SocketCanTransport tx(fds[0], "pair", {});
  SocketCanTransport rx(fds[1], "pair", {});
  std::array<CanFrame, 4> frames{};
  const std::array<std::uint32_t, 4> ids{0x064, 0x060, 0x062, 0x078};
  for (std::size_t k = 0; k < frames.size(); ++k) {
    frames[k].id = ids[k];
    frames[k].len = 8;
  }
  std::array<SendResult, 4> results{};
  std::array<TimedFrame, 4> sink{};
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop
    if (batch) {
      benchmark::DoNotOptimize(tx.send_batch(frames.data(), frames.size(), results.data()));
    } else {
      for (const CanFrame& f : frames) benchmark::DoNotOptimize(tx.send(f));
    }
    benchmark::DoNotOptimize(rx.receive(sink.data(), sink.size()));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(frames.size()));
}
BENCHMARK(BM_SocketCanCycleSend)->Arg(0)->Arg(1)->ArgName("batch");

}  // namespace

BENCHMARK_MAIN();

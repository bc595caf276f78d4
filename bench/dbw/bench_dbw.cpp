// Speed of the protocol library and of ulc_decode's decode loop.
//
//   cmake --preset release && cmake --build --preset release --target bench_dbw
//   ./build/release/bench/dbw/bench_dbw
//
// Frames come from tests/data/sample_drive.log (realistic values for every message). The
// decode_log benchmarks decode that log repeated to 1,072,000 frames from memory; their
// items/s is frames per second. docs/protocol.md quotes the numbers.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "apps/ulc_decode/decode_log.hpp"
#include "can_io/candump.hpp"
#include "ulc/dbw/codec.hpp"
#include "ulc/dbw/signals.hpp"

namespace {

using namespace ulc;
using namespace ulc::dbw;

const std::string& sample_text() {
  static const std::string text = [] {
    std::ifstream in(ULC_SOURCE_DIR "/tests/data/sample_drive.log");
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }();
  return text;
}

const std::vector<CanFrame>& sample_frames() {
  static const std::vector<CanFrame> frames = [] {
    std::vector<CanFrame> v;
    std::istringstream in(sample_text());
    can_io::CandumpReader r(in);
    can_io::CandumpRecord rec;
    while (r.next(rec) == can_io::CandumpReader::Status::frame) v.push_back(rec.frame.frame);
    return v;
  }();
  return frames;
}

template <class Msg>
std::vector<CanFrame> frames_of() {
  std::vector<CanFrame> v;
  for (const CanFrame& f : sample_frames()) {
    if (f.id == descriptor_of<Msg>().id && !f.extended) v.push_back(f);
  }
  return v;
}

template <class Msg>
void BM_Decode(benchmark::State& state) {
  const std::vector<CanFrame> frames = frames_of<Msg>();
  std::size_t i = 0;
  for (auto _ : state) {
    Msg m;
    const DecodeStatus s = decode(frames[i], m);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(m);
    if (++i == frames.size()) i = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

template <class Msg>
void BM_Encode(benchmark::State& state) {
  std::vector<Msg> msgs;
  for (const CanFrame& f : frames_of<Msg>()) {
    Msg m;
    if (decode(f, m).ok()) msgs.push_back(m);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    CanFrame f;
    const EncodeStatus s = encode(msgs[i], f);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(f);
    if (++i == msgs.size()) i = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

#define ULC_BENCH_MESSAGE(Msg)          \
  BENCHMARK_TEMPLATE(BM_Decode, Msg);   \
  BENCHMARK_TEMPLATE(BM_Encode, Msg);
ULC_BENCH_MESSAGE(BrakeCmd)
ULC_BENCH_MESSAGE(BrakeReport)
ULC_BENCH_MESSAGE(ThrottleCmd)
ULC_BENCH_MESSAGE(ThrottleReport)
ULC_BENCH_MESSAGE(SteeringCmd)
ULC_BENCH_MESSAGE(SteeringReport)
ULC_BENCH_MESSAGE(GearCmd)
ULC_BENCH_MESSAGE(GearReport)
ULC_BENCH_MESSAGE(TurnSignalCmd)
ULC_BENCH_MESSAGE(MiscReport)
ULC_BENCH_MESSAGE(WheelSpeedReport)
ULC_BENCH_MESSAGE(WheelPositionReport)
ULC_BENCH_MESSAGE(BrakeInfoReport)
ULC_BENCH_MESSAGE(ThrottleInfoReport)
ULC_BENCH_MESSAGE(UlcCmd)
ULC_BENCH_MESSAGE(UlcCfg)
ULC_BENCH_MESSAGE(UlcReport)
ULC_BENCH_MESSAGE(License)
ULC_BENCH_MESSAGE(Version)

/// Any frame of the sample bus (incl. unknown ids) to its signal list.
void BM_DecodeSignals(benchmark::State& state) {
  const std::vector<CanFrame>& frames = sample_frames();
  std::size_t i = 0;
  for (auto _ : state) {
    const FrameSignals s = decode_signals(frames[i]);
    benchmark::DoNotOptimize(s);
    if (++i == frames.size()) i = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_DecodeSignals);

constexpr int kRepeats = 2000;  // 536 frames x 2000 = 1,072,000 frames

const std::string& large_log() {
  static const std::string text = [] {
    std::string s;
    s.reserve(sample_text().size() * kRepeats);
    for (int i = 0; i < kRepeats; ++i) s += sample_text();
    return s;
  }();
  return text;
}

/// ulc_decode's loop: candump parsing, decoding, counting, and printing in `format`.
void BM_DecodeLog(benchmark::State& state) {
  const auto format = static_cast<apps::OutputFormat>(state.range(0));
  std::FILE* sink = std::fopen("/dev/null", "w");
  std::uint64_t frames = 0;
  for (auto _ : state) {
    std::istringstream in(large_log());
    can_io::CandumpReader reader(in);
    const apps::DecodeLogSummary s = apps::decode_log(reader, format, sink, sink);
    frames += s.frames;
    benchmark::DoNotOptimize(s);
  }
  std::fclose(sink);
  state.SetItemsProcessed(static_cast<std::int64_t>(frames));
  state.SetLabel(format == apps::OutputFormat::kNone   ? "summary only"
                 : format == apps::OutputFormat::kText ? "text"
                                                       : "json");
}
BENCHMARK(BM_DecodeLog)
    ->Arg(static_cast<int>(apps::OutputFormat::kNone))
    ->Arg(static_cast<int>(apps::OutputFormat::kText))
    ->Arg(static_cast<int>(apps::OutputFormat::kJson))
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

#pragma once
// --record: every frame the node sends and receives, as a candump -L log with the direction
// flag of candump -x (R received, T sent), so canplayer replays it and ulc_decode reads it.
//
//   (1734187530.020000) can0 064#...  T
//
// Times: the node's clock plus a fixed offset, chosen at start: with --can the offset turns
// CLOCK_MONOTONIC into wall-clock seconds like candump's own logs; with --sim it is
// kSimRecordEpochNs, so the log starts at a realistic, fixed time (tools such as log2asc and
// Vector's read a time near 0 as "no time") and two runs of a scenario give identical logs.
//
// Real-time rules: record() formats into the stream's buffer (no allocation); the buffer
// reaches the kernel when it fills and at every flush(), which the node calls once per second
// and at shutdown. A frame the writer refuses is counted, never written half.

#include <cstdint>
#include <string>

#include "can_io/candump.hpp"

namespace ulc::node {

/// Where simulated time 0 lands in a --sim record: 1700000000 s after the Unix epoch,
/// 2023-11-14 22:13:20 UTC (fixed, not the wall clock, so records stay reproducible).
inline constexpr std::int64_t kSimRecordEpochNs = 1'700'000'000'000'000'000;

class FrameRecorder {
 public:
  /// Creates or truncates `path`; throws std::runtime_error naming it if that fails.
  FrameRecorder(const std::string& path, std::string iface, std::int64_t offset_ns);

  void received(const TimedFrame& f) noexcept { write(f, can_io::Direction::rx); }
  void sent(const TimedFrame& f) noexcept { write(f, can_io::Direction::tx); }

  /// Hands everything written so far to the kernel. False once the file has failed.
  bool flush() noexcept { return writer_.flush(); }
  bool good() const noexcept { return writer_.good(); }

  const std::string& path() const noexcept { return path_; }
  std::uint64_t frames_written() const noexcept { return writer_.lines_written(); }
  std::uint64_t frames_refused() const noexcept { return writer_.frames_refused(); }

 private:
  void write(const TimedFrame& f, can_io::Direction dir) noexcept;

  std::string path_;
  std::string iface_;
  std::int64_t offset_ns_;
  can_io::CandumpWriter writer_;
};

}  // namespace ulc::node

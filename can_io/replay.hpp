#pragma once
// Plays a candump log onto a transport, at the recorded pace (scaled by `speed`) or as fast
// as the transport takes frames. Made for a poll loop: send_due() sends what is due at the
// time the caller passes in and returns at once; next_due_ns() says when to call it again.
//
//   CandumpReplay replay(CandumpReader::open("drive.log"), {});
//   while (!replay.finished()) {
//     replay.send_due(bus, now_ns());
//     sleep_until(replay.next_due_ns());  // or fold it into the loop's poll timeout
//   }
//
// Pacing: the first frame goes out at the first send_due() call; a frame logged dt after it is
// due dt / speed later on the caller's clock. If the log's time jumps backwards (files joined
// together), the pace restarts from that frame, as canplayer does.
// A full transmit queue holds the frame back until the next call (order is kept). Malformed
// lines are skipped and counted (the reader keeps the last one's line number and reason).
// send_due() does not allocate or throw; construction may throw std::invalid_argument.

#include <cstddef>
#include <cstdint>
#include <string>

#include "can_io/candump.hpp"
#include "can_io/transport.hpp"

namespace ulc::can_io {

struct ReplayOptions {
  double speed = 1.0;                     ///< 1 = recorded pace, 2 = twice as fast; 0 = no pacing
  std::string interface;                  ///< replay only lines of this interface; empty = all
  bool skip_transmitted = false;          ///< skip lines flagged T (sent by the recording host)
  std::size_t max_frames_per_call = 256;  ///< bounds the work of one send_due() call (>= 1)
};

struct ReplayStats {
  std::uint64_t frames_sent = 0;      ///< accepted by the transport
  std::uint64_t frames_skipped = 0;   ///< other interface, or flagged T with skip_transmitted
  std::uint64_t frames_refused = 0;   ///< the transport said invalid_frame (e.g. an error frame on SocketCAN)
  std::uint64_t send_failures = 0;    ///< interface_down or failed: the frame is dropped, replay goes on
  std::uint64_t queue_full = 0;       ///< times a frame was held back for a full queue
  std::uint64_t lines_malformed = 0;  ///< skipped log lines
};

class CandumpReplay {
 public:
  /// Throws std::invalid_argument if speed is negative or not finite, or max_frames_per_call is 0.
  CandumpReplay(CandumpReader reader, ReplayOptions options);

  /// Sends the frames due at `now_ns` (at most max_frames_per_call). Returns how many were sent.
  std::size_t send_due(Transport& transport, std::int64_t now_ns) noexcept;

  /// True once the log is exhausted (or unreadable) and no frame is held back.
  bool finished() const noexcept { return done_ && !has_pending_; }
  /// True if the log stopped on a read error rather than at its end.
  bool read_failed() const noexcept { return read_failed_; }

  /// When the next frame is due on the caller's clock; INT64_MIN if one is due now (or
  /// nothing has been sent yet), INT64_MAX when finished().
  std::int64_t next_due_ns() const noexcept;

  const ReplayStats& stats() const noexcept { return stats_; }
  /// The reader, for the last malformed line's number and reason (error_message()).
  const CandumpReader& reader() const noexcept { return reader_; }

 private:
  bool load_next() noexcept;  ///< reads until a frame to replay; false at the end
  std::int64_t due(std::int64_t log_t_ns) const noexcept;

  CandumpReader reader_;
  ReplayOptions options_;
  ReplayStats stats_;
  TimedFrame pending_{};  ///< next frame to send, with its log time
  bool has_pending_ = false;
  bool done_ = false;
  bool read_failed_ = false;
  bool started_ = false;
  std::int64_t anchor_log_ns_ = 0;  ///< log time that maps to anchor_now_ns_
  std::int64_t anchor_now_ns_ = 0;
  std::int64_t last_log_ns_ = 0;
};

}  // namespace ulc::can_io

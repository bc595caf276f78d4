#include "can_io/replay.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace ulc::can_io {

CandumpReplay::CandumpReplay(CandumpReader reader, ReplayOptions options)
    : reader_(std::move(reader)), options_(std::move(options)) {
  if (!std::isfinite(options_.speed) || options_.speed < 0.0) {
    throw std::invalid_argument("replay speed must be a finite number >= 0 (0 = as fast as possible), got " +
                                std::to_string(options_.speed));
  }
  if (options_.max_frames_per_call == 0) throw std::invalid_argument("replay max_frames_per_call must be at least 1");
}

bool CandumpReplay::load_next() noexcept {
  CandumpRecord rec;
  for (;;) {
    switch (reader_.next(rec)) {
      case CandumpReader::Status::frame:
        if ((!options_.interface.empty() && rec.iface != options_.interface) ||
            (options_.skip_transmitted && rec.direction == Direction::tx)) {
          ++stats_.frames_skipped;
          continue;
        }
        pending_ = rec.frame;
        has_pending_ = true;
        return true;
      case CandumpReader::Status::malformed:
        ++stats_.lines_malformed;
        continue;
      case CandumpReader::Status::read_failed:
        read_failed_ = true;
        done_ = true;
        return false;
      case CandumpReader::Status::end:
        done_ = true;
        return false;
    }
  }
}

std::int64_t CandumpReplay::due(std::int64_t log_t_ns) const noexcept {
  const std::int64_t dt = log_t_ns - anchor_log_ns_;
  if (options_.speed == 1.0) return anchor_now_ns_ + dt;
  return anchor_now_ns_ + static_cast<std::int64_t>(static_cast<double>(dt) / options_.speed);
}

std::size_t CandumpReplay::send_due(Transport& transport, std::int64_t now_ns) noexcept {
  if (!has_pending_ && !done_) load_next();
  std::size_t sent = 0;
  while (has_pending_ && sent < options_.max_frames_per_call) {
    const std::int64_t t_log = pending_.t_ns;
    if (!started_ || t_log < last_log_ns_) {  // first frame, or the log jumped back: pace from here
      started_ = true;
      anchor_log_ns_ = t_log;
      anchor_now_ns_ = now_ns;
      last_log_ns_ = t_log;
    }
    if (options_.speed > 0.0 && due(t_log) > now_ns) break;
    const SendResult r = transport.send(pending_.frame);
    if (r == SendResult::queue_full) {
      ++stats_.queue_full;
      break;
    }
    if (r == SendResult::sent) {
      ++stats_.frames_sent;
      ++sent;
    } else if (r == SendResult::invalid_frame) {
      ++stats_.frames_refused;
    } else {
      ++stats_.send_failures;
    }
    last_log_ns_ = t_log;
    has_pending_ = false;
    load_next();
  }
  return sent;
}

std::int64_t CandumpReplay::next_due_ns() const noexcept {
  if (finished()) return std::numeric_limits<std::int64_t>::max();
  if (!started_ || !has_pending_ || options_.speed == 0.0 || pending_.t_ns < last_log_ns_) {
    return std::numeric_limits<std::int64_t>::min();
  }
  return due(pending_.t_ns);
}

}  // namespace ulc::can_io

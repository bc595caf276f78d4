#include "apps/ulc_node/frame_recorder.hpp"

#include <utility>

namespace ulc::node {

FrameRecorder::FrameRecorder(const std::string& path, std::string iface, std::int64_t offset_ns)
    : path_(path),
      iface_(std::move(iface)),
      offset_ns_(offset_ns),
      writer_(can_io::CandumpWriter::open(path)) {}

void FrameRecorder::write(const TimedFrame& f, can_io::Direction dir) noexcept {
  TimedFrame logged = f;
  logged.t_ns += offset_ns_;
  writer_.write(logged, iface_, dir);
}

}  // namespace ulc::node

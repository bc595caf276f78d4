#pragma once
// From the controller's Outputs to the frames to send this cycle, in id order (which is also
// bus priority order): 0x064 steering, 0x060 brake, 0x062 throttle, 0x066 gear, each only when
// the Outputs flag it, and the ULC report 0x078 every cycle.
//
// Fail-safe encoding: the core promises finite values, but if the codec ever refuses a command
// (a NaN, an undefined enum), the frame sent in its place is the same command disabled (EN=0,
// value 0, the core's COUNT), so the module lets go at once rather than after its 100 ms
// watchdog. Refusals and saturated fields are counted.
//
// release() gives, for every axis this encoder has ever sent, its last command disabled with the
// next COUNT: what ulc_node sends when it shuts down, so the modules see EN=0 from the ULC last.
//
// Pure and real-time safe: no allocation, no exceptions, no clock reads, no I/O.

#include <array>
#include <cstddef>
#include <cstdint>

#include "ulc/common/can_frame.hpp"
#include "ulc/core/io.hpp"
#include "ulc/dbw/codec.hpp"

namespace ulc::bridge {

/// 0x064, 0x060, 0x062, 0x066 and 0x078.
inline constexpr std::size_t kMaxFramesPerCycle = 5;

struct CycleFrames {
  std::array<CanFrame, kMaxFramesPerCycle> frames{};
  std::size_t count = 0;

  const CanFrame* begin() const noexcept { return frames.data(); }
  const CanFrame* end() const noexcept { return frames.data() + count; }
};

struct EncoderCounters {
  std::uint64_t frames = 0;     ///< frames produced
  std::uint64_t refused = 0;    ///< messages the codec refused (replaced by a disabled command,
                                ///< or, for gear and report, not sent)
  std::uint64_t saturated = 0;  ///< frames in which the codec saturated a field
  dbw::FieldIssue last_refused{};    ///< the field of the last refusal
  dbw::FieldIssue last_saturated{};  ///< the first saturated field of the last such frame
};

class OutputEncoder {
 public:
  CycleFrames encode(const core::Outputs& out) noexcept;

  /// The last steering, brake and throttle commands sent, each with EN, CLEAR and IGNORE off,
  /// value 0 and COUNT + 1 (mod 256). Axes never sent are left out. Each call advances COUNT.
  CycleFrames release() noexcept;

  const EncoderCounters& counters() const noexcept { return counters_; }

 private:
  template <class Cmd>
  void push_command(Cmd cmd, CycleFrames& out, bool& ever_sent, Cmd& last) noexcept;
  template <class Msg>
  void push_or_drop(const Msg& msg, CycleFrames& out) noexcept;
  void note(const dbw::EncodeStatus& status) noexcept;

  bool steering_sent_ = false;
  bool brake_sent_ = false;
  bool throttle_sent_ = false;
  dbw::SteeringCmd last_steering_{};
  dbw::BrakeCmd last_brake_{};
  dbw::ThrottleCmd last_throttle_{};
  EncoderCounters counters_{};
};

}  // namespace ulc::bridge

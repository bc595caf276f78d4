#pragma once
// From received CAN frames to the controller's Inputs.
//
// accept() takes each received frame (in bus order, with its receive time), decodes it with the
// dbw codec and keeps the latest of each message the controller uses, with its receive time
// and a frame count. A frame that fails to decode is counted against its id and dropped whole:
// the previous value stays, never a half-decoded one. inputs(now) then gives core::Inputs with
// every message's age at the step time.
//
// Foreign commands: the ULC's own transport never returns the frames it sent (a raw socket does
// not receive its own frames; the virtual bus behaves the same), so every 0x064, 0x060 and 0x062
// that arrives is another sender's and goes to Inputs::foreign, where the core sees preemption.
// Likewise every 0x078 ULC report that arrives is another ULC's (a module's firmware ULC):
// Inputs::foreign.ulc_report, which makes the core refuse to enable.
//
// Command source. The autonomy stack's command 0x076 and config 0x077 come from exactly one
// source, so two sources never fight over the controller. The source is the assembler's type,
// so a command can never be handed to an assembler that would not use it:
//   InputAssembler        0x076 / 0x077 frames through accept(), like every other message;
//                         it has no way to take a command in engineering units
//   DirectInputAssembler  put_command() / put_config(): messages already in engineering units
//                         (a stack that links the controller; ulc_node's LCM input), always
//                         used; 0x076 / 0x077 frames on the bus are ignored (not decoded) and
//                         counted as kOtherSource
// Both are an AssemblerBase (the car's frames in, Inputs out): code that only feeds frames and
// reads Inputs takes an AssemblerBase&.
// Either way the message lands in the same slot with its receive time, so the controller sees
// it exactly as it would a decoded frame: the same saturation, the same ages, the same command
// and config timeouts. put_*() take the values as given: a caller that can receive non-finite
// numbers checks them first (ulc_node's LCM input rejects them); one that slips through reaches
// the core, which treats it as an invalid command and drops its axes.
//
// Pure and real-time safe: no allocation, no exceptions, no clock reads, no I/O.

#include <array>
#include <cstddef>
#include <cstdint>

#include "ulc/common/can_frame.hpp"
#include "ulc/core/io.hpp"
#include "ulc/dbw/codec.hpp"

namespace ulc::bridge {

/// What accept() did with a frame.
enum class FrameUse : std::uint8_t {
  kUsed,      ///< decoded; now the latest of its message
  kRejected,  ///< one of the controller's ids, but it failed to decode: counted, not used
  kIgnored,   ///< an id (or format) the controller does not read
  /// a 0x076 / 0x077 frame offered to a DirectInputAssembler: counted, not used
  kOtherSource,
};

/// The messages the controller reads, one slot each.
enum class Slot : std::uint8_t {
  kUlcCmd = 0,        ///< 0x076
  kUlcCfg,            ///< 0x077
  kSteeringReport,    ///< 0x065
  kWheelSpeed,        ///< 0x06A
  kBrakeInfo,         ///< 0x074
  kThrottleInfo,      ///< 0x075
  kBrakeReport,       ///< 0x061
  kThrottleReport,    ///< 0x063
  kGearReport,        ///< 0x067
  kForeignSteering,   ///< 0x064 from another sender
  kForeignBrake,      ///< 0x060 from another sender
  kForeignThrottle,   ///< 0x062 from another sender
  kForeignUlcReport,  ///< 0x078 from another ULC
  kCount
};
inline constexpr std::size_t kSlotCount = static_cast<std::size_t>(Slot::kCount);

/// The CAN id of a slot.
std::uint32_t slot_id(Slot slot) noexcept;
/// The message's name, e.g. "SteeringReport 0x065".
const char* slot_name(Slot slot) noexcept;

/// Reception of one message.
struct SlotStats {
  std::uint64_t used = 0;            ///< frames decoded and kept
  std::uint64_t rejected = 0;        ///< frames that failed to decode
  std::uint64_t reserved_bits = 0;   ///< used frames with reserved bits set (accepted by policy)
  std::uint64_t other_source = 0;    ///< 0x076 / 0x077 frames to a DirectInputAssembler: ignored
  dbw::DecodeError last_error = dbw::DecodeError::kNone;  ///< why the last rejected one was
  const char* last_error_field = nullptr;                 ///< and which field, if one
};

/// What accept() did with the frames offered to it (DirectInputAssembler::put_command() and
/// put_config() are counted in the slots' SlotStats only).
struct AssemblerCounters {
  std::uint64_t frames = 0;    ///< frames offered to accept()
  std::uint64_t used = 0;
  std::uint64_t rejected = 0;
  std::uint64_t ignored = 0;
  std::uint64_t other_source = 0;  ///< 0x076 / 0x077 frames ignored: a DirectInputAssembler
};

/// What both assemblers share: received frames in, the latest messages with their ages out.
/// Not made on its own: an InputAssembler or a DirectInputAssembler is.
class AssemblerBase {
 public:
  FrameUse accept(const TimedFrame& frame) noexcept;

  /// The latest of every message with its age at now_ns (0 if it arrived after now_ns).
  core::Inputs inputs(std::int64_t now_ns) const noexcept;

  /// Forgets every message and count.
  void reset() noexcept;

  const AssemblerCounters& counters() const noexcept { return counters_; }
  const SlotStats& stats(Slot slot) const noexcept {
    return stats_[static_cast<std::size_t>(slot)];
  }

 protected:
  /// commands_direct: 0x076 / 0x077 come through keep_command() / keep_config(), not accept().
  explicit AssemblerBase(bool commands_direct) noexcept : commands_direct_(commands_direct) {}

  void keep_command(const dbw::UlcCmd& command, std::int64_t received_ns) noexcept;
  void keep_config(const dbw::UlcCfg& config, std::int64_t received_ns) noexcept;

 private:
  template <class Msg>
  FrameUse take(const TimedFrame& frame, Slot slot, core::Stamped<Msg>& latest) noexcept;
  template <class Msg>
  FrameUse take_command(const TimedFrame& frame, Slot slot, core::Stamped<Msg>& latest) noexcept;
  template <class Msg>
  void keep(const Msg& msg, std::int64_t received_ns, Slot slot,
            core::Stamped<Msg>& latest) noexcept;

  bool commands_direct_;
  core::Inputs latest_{};  // messages and counts; ages filled by inputs()
  std::array<std::int64_t, kSlotCount> received_ns_{};
  std::array<SlotStats, kSlotCount> stats_{};
  AssemblerCounters counters_{};
};

/// Every message from the bus, the ULC command 0x076 and config 0x077 included (ulc_node on
/// CAN, a stack that puts 0x076 on the bus itself).
class InputAssembler : public AssemblerBase {
 public:
  InputAssembler() noexcept : AssemblerBase(false) {}
};

/// The car's reports from the bus; the ULC command and config given directly, in engineering
/// units, by a stack that links the controller (or ulc_node's LCM input). Every command given
/// is used: there is no source to choose wrongly. 0x076 / 0x077 frames on the bus are counted
/// as kOtherSource and ignored.
class DirectInputAssembler : public AssemblerBase {
 public:
  DirectInputAssembler() noexcept : AssemblerBase(true) {}

  /// The ULC command received at received_ns: now the latest command.
  void put_command(const dbw::UlcCmd& command, std::int64_t received_ns) noexcept {
    keep_command(command, received_ns);
  }
  /// The ULC config received at received_ns: now the latest config.
  void put_config(const dbw::UlcCfg& config, std::int64_t received_ns) noexcept {
    keep_config(config, received_ns);
  }
};

}  // namespace ulc::bridge

#pragma once
// One descriptor per message of the Pacifica DBW protocol: identifier, name, length, period,
// timeout and direction. Periods and timeouts of 0x064..0x07F are the datasheet's
// (spec/pacifica-steer-by-wire.txt with NOTES.md); the pedal and gear frames 0x060..0x063,
// 0x066, 0x067 are not in the datasheet, and their rates are the Dataspeed DBW1 convention
// (commands every 20 ms with the module's 100 ms command watchdog, reports every 20 ms; the
// gear command is sent on demand). docs/protocol.md lists the sources.
//
// Header-only, constexpr, allocation-free.

#include <array>
#include <cstddef>
#include <cstdint>

#include "ulc/dbw/messages.hpp"

namespace ulc::dbw {

/// Direction as seen from the drive-by-wire modules (and the ULC, which lives with them):
/// commands go into the modules, reports come out of them.
enum class Direction : std::uint8_t { kCommand, kReport };

struct MessageDescriptor {
  std::uint32_t id;         ///< 11-bit identifier
  const char* name;         ///< the struct's name, e.g. "SteeringCmd"
  std::uint8_t length;      ///< data length in bytes (DLC)
  std::uint16_t period_ms;  ///< nominal transmit period; 0 = sent on demand
  std::uint16_t timeout_ms; ///< receiver's timeout; 0 = none specified
  Direction direction;
};

inline constexpr std::array<MessageDescriptor, 19> kDescriptors{{
    {id::kBrakeCmd, "BrakeCmd", 8, 20, 100, Direction::kCommand},
    {id::kBrakeReport, "BrakeReport", 8, 20, 0, Direction::kReport},
    {id::kThrottleCmd, "ThrottleCmd", 8, 20, 100, Direction::kCommand},
    {id::kThrottleReport, "ThrottleReport", 8, 20, 0, Direction::kReport},
    {id::kSteeringCmd, "SteeringCmd", 8, 20, 100, Direction::kCommand},
    {id::kSteeringReport, "SteeringReport", 8, 20, 0, Direction::kReport},
    {id::kGearCmd, "GearCmd", 1, 0, 0, Direction::kCommand},
    {id::kGearReport, "GearReport", 2, 20, 0, Direction::kReport},
    {id::kTurnSignalCmd, "TurnSignalCmd", 1, 50, 200, Direction::kCommand},
    {id::kMiscReport, "MiscReport", 6, 50, 0, Direction::kReport},
    {id::kWheelSpeedReport, "WheelSpeedReport", 8, 10, 0, Direction::kReport},
    {id::kWheelPositionReport, "WheelPositionReport", 8, 20, 0, Direction::kReport},
    {id::kBrakeInfoReport, "BrakeInfoReport", 8, 20, 0, Direction::kReport},
    {id::kThrottleInfoReport, "ThrottleInfoReport", 8, 10, 0, Direction::kReport},
    {id::kUlcCmd, "UlcCmd", 8, 20, 100, Direction::kCommand},
    {id::kUlcCfg, "UlcCfg", 8, 200, 1000, Direction::kCommand},
    {id::kUlcReport, "UlcReport", 8, 20, 0, Direction::kReport},
    {id::kLicense, "License", 8, 250, 0, Direction::kReport},
    {id::kVersion, "Version", 8, 1000, 0, Direction::kReport},
}};

inline constexpr std::uint32_t kMaxStandardId = 0x7FF;  ///< 11-bit identifiers

/// kDescriptors index + 1 of every standard id, 0 where no message has it: one load per lookup.
inline constexpr auto kSlotById = [] {
  std::array<std::uint8_t, std::size_t{kMaxStandardId} + 1> t{};
  std::uint8_t slot = 0;
  for (const MessageDescriptor& d : kDescriptors) t[d.id] = ++slot;
  return t;
}();

constexpr bool standard_ids_only() {
  for (const MessageDescriptor& d : kDescriptors) {
    if (d.id > kMaxStandardId) return false;
  }
  return kDescriptors.size() < 255;
}
static_assert(standard_ids_only(), "kSlotById covers every message id, and an index fits a byte");

/// The kDescriptors index of `can_id`, or kDescriptors.size() when no message has it.
constexpr std::size_t descriptor_index(std::uint32_t can_id) {
  const std::size_t slot = can_id <= kMaxStandardId ? kSlotById[can_id] : 0;
  return slot == 0 ? kDescriptors.size() : slot - 1;
}

/// The descriptor of `can_id`, or nullptr when the id is not one of this protocol's messages.
constexpr const MessageDescriptor* find_descriptor(std::uint32_t can_id) {
  const std::size_t i = descriptor_index(can_id);
  return i == kDescriptors.size() ? nullptr : &kDescriptors[i];
}

/// The descriptor of a message struct, e.g. descriptor_of<SteeringCmd>().
template <class Msg>
struct MessageTraits;

#define ULC_DBW_TRAITS(Msg, Id)                      \
  template <>                                        \
  struct MessageTraits<Msg> {                        \
    static constexpr std::uint32_t kId = Id;         \
  };
ULC_DBW_TRAITS(BrakeCmd, id::kBrakeCmd)
ULC_DBW_TRAITS(BrakeReport, id::kBrakeReport)
ULC_DBW_TRAITS(ThrottleCmd, id::kThrottleCmd)
ULC_DBW_TRAITS(ThrottleReport, id::kThrottleReport)
ULC_DBW_TRAITS(SteeringCmd, id::kSteeringCmd)
ULC_DBW_TRAITS(SteeringReport, id::kSteeringReport)
ULC_DBW_TRAITS(GearCmd, id::kGearCmd)
ULC_DBW_TRAITS(GearReport, id::kGearReport)
ULC_DBW_TRAITS(TurnSignalCmd, id::kTurnSignalCmd)
ULC_DBW_TRAITS(MiscReport, id::kMiscReport)
ULC_DBW_TRAITS(WheelSpeedReport, id::kWheelSpeedReport)
ULC_DBW_TRAITS(WheelPositionReport, id::kWheelPositionReport)
ULC_DBW_TRAITS(BrakeInfoReport, id::kBrakeInfoReport)
ULC_DBW_TRAITS(ThrottleInfoReport, id::kThrottleInfoReport)
ULC_DBW_TRAITS(UlcCmd, id::kUlcCmd)
ULC_DBW_TRAITS(UlcCfg, id::kUlcCfg)
ULC_DBW_TRAITS(UlcReport, id::kUlcReport)
ULC_DBW_TRAITS(License, id::kLicense)
ULC_DBW_TRAITS(Version, id::kVersion)
#undef ULC_DBW_TRAITS

template <class Msg>
constexpr const MessageDescriptor& descriptor_of() {
  return *find_descriptor(MessageTraits<Msg>::kId);
}

}  // namespace ulc::dbw

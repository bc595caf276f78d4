#pragma once
// --command-source: where ulc_node takes the ULC command (0x076) and config (0x077) from.
// Exactly one source feeds the controller, so two never fight over it; the other one's messages
// are counted and ignored (docs/node.md, "Command sources").

#include <cstdint>

namespace ulc::node {

enum class CommandSource : std::uint8_t {
  kCan,  ///< 0x076 / 0x077 frames on the CAN bus (the default)
  kLcm,  ///< ulc_lcm.ulc_command_t / ulc_config_t on LCM (apps/lcm/ulc_command.lcm)
};

constexpr const char* to_string(CommandSource s) noexcept {
  return s == CommandSource::kLcm ? "lcm" : "can";
}

}  // namespace ulc::node

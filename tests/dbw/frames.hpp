#pragma once
// Small helpers for building frames in the dbw tests.

#include <cstdint>

#include "ulc/common/can_frame.hpp"

namespace ulc::dbw::test {

/// A standard data frame whose payload is `payload` little-endian (byte 0 = low bits).
inline CanFrame frame_of(std::uint32_t id, std::uint8_t len, std::uint64_t payload) {
  CanFrame f;
  f.id = id;
  f.len = len;
  for (unsigned i = 0; i < len && i < 8; ++i) f.data[i] = static_cast<std::uint8_t>(payload >> (8 * i));
  return f;
}

inline std::uint64_t payload_of(const CanFrame& f) {
  std::uint64_t p = 0;
  for (unsigned i = 0; i < f.len && i < 8; ++i) p |= std::uint64_t{f.data[i]} << (8 * i);
  return p;
}

/// `raw` placed at bit `start` of a payload.
constexpr std::uint64_t at(unsigned start, std::uint64_t raw) { return raw << start; }

}  // namespace ulc::dbw::test

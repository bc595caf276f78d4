#pragma once
// The receive filter: which data frames a transport lets through. Given as a list of the ids
// the caller needs; empty means "everything". The same list becomes SocketCAN kernel filters
// (CAN_RAW_FILTER, see kernel_filters()) and a user-space check that every transport applies,
// so the virtual bus and a real socket deliver exactly the same frames.
//
// Matching is exact: an id matches data frames of that id and format (standard or extended)
// only. Remote frames never match a non-empty filter (the ULC has no use for them). Error
// frames are not data and are not filtered (they are counted, see can_error.hpp).

#include <bitset>
#include <cstdint>
#include <vector>

#include <linux/can.h>

#include "ulc/common/can_frame.hpp"

namespace ulc::can_io {

/// An identifier and its format.
struct CanId {
  std::uint32_t id = 0;
  bool extended = false;
};

/// The kernel's id word (struct can_frame::can_id): id bits plus CAN_EFF/RTR/ERR flags.
constexpr canid_t raw_can_id(const CanFrame& f) noexcept {
  canid_t raw = f.id;
  if (f.extended) raw |= CAN_EFF_FLAG;
  if (f.remote) raw |= CAN_RTR_FLAG;
  if (f.error) raw |= CAN_ERR_FLAG;
  return raw;
}

class IdFilter {
 public:
  /// Accepts everything.
  IdFilter() = default;
  /// Accepts data frames with these ids. Setup only (allocates). Throws std::invalid_argument
  /// naming the id if one is out of range for its format (standard > 0x7FF, extended > 0x1FFFFFFF).
  explicit IdFilter(const std::vector<CanId>& ids);

  bool accepts_all() const noexcept { return all_; }

  /// Whether a data frame passes. O(1) for standard ids, O(log n) for extended. No allocation.
  bool accepts(const CanFrame& f) const noexcept;

  /// The same rule as kernel CAN_RAW_FILTER entries (id and mask in can_id encoding), sorted.
  /// Empty when accepts_all(): the kernel's default filter already passes everything.
  std::vector<can_filter> kernel_filters() const;

 private:
  bool all_ = true;
  std::bitset<2048> standard_;
  std::vector<std::uint32_t> extended_;  ///< sorted, unique
};

}  // namespace ulc::can_io

#include "can_io/id_filter.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "can_io/frame_check.hpp"

namespace ulc::can_io {

IdFilter::IdFilter(const std::vector<CanId>& ids) : all_(ids.empty()) {
  for (const CanId& c : ids) {
    const std::uint32_t max = c.extended ? kExtendedIdMax : kStandardIdMax;
    if (c.id > max) {
      char text[96];
      (void)std::snprintf(text, sizeof text, "receive filter: %s id 0x%X is over 0x%X",  // fits: 57 characters at most
                    c.extended ? "extended" : "standard", static_cast<unsigned>(c.id),
                    static_cast<unsigned>(max));
      throw std::invalid_argument(text);
    }
    if (c.extended) {
      extended_.push_back(c.id);
    } else {
      standard_.set(c.id);
    }
  }
  std::sort(extended_.begin(), extended_.end());
  extended_.erase(std::unique(extended_.begin(), extended_.end()), extended_.end());
}

bool IdFilter::accepts(const CanFrame& f) const noexcept {
  if (all_) return true;
  if (f.remote) return false;
  if (f.extended) return std::binary_search(extended_.begin(), extended_.end(), f.id);
  return f.id <= kStandardIdMax && standard_.test(f.id);
}

std::vector<can_filter> IdFilter::kernel_filters() const {
  std::vector<can_filter> out;
  if (all_) return out;
  // The mask covers the format and RTR flags, so a filter for standard 0x065 passes neither
  // extended 0x00000065 nor a remote 0x065.
  constexpr canid_t kFlags = CAN_EFF_FLAG | CAN_RTR_FLAG;
  for (std::uint32_t id = 0; id <= kStandardIdMax; ++id) {
    if (standard_.test(id)) out.push_back(can_filter{id, kFlags | CAN_SFF_MASK});
  }
  for (const std::uint32_t id : extended_) {
    out.push_back(can_filter{id | CAN_EFF_FLAG, kFlags | CAN_EFF_MASK});
  }
  return out;
}

}  // namespace ulc::can_io

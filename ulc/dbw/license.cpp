#include "ulc/dbw/license.hpp"

#include <cstddef>

namespace ulc::dbw {

namespace {

template <std::size_t N, class Out>
void copy_into(std::array<Out, N>& dst, std::size_t offset, const License& page, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) dst[offset + i] = static_cast<Out>(page.bytes[i]);
}

}  // namespace

bool add_page(LicenseAssembler& a, const License& page) {
  switch (page.mux) {
    case license_mux::kMac:
      copy_into(a.mac, 0, page, 6);
      a.pages_seen |= license_page::kMac;
      return true;
    case license_mux::kDate0:
      copy_into(a.date, 0, page, 6);
      a.pages_seen |= license_page::kDate0;
      return true;
    case license_mux::kDate1:
      copy_into(a.date, 6, page, 4);
      a.pages_seen |= license_page::kDate1;
      return true;
    case license_mux::kVin0:
      copy_into(a.vin, 0, page, 6);
      a.pages_seen |= license_page::kVin0;
      return true;
    case license_mux::kVin1:
      copy_into(a.vin, 6, page, 6);
      a.pages_seen |= license_page::kVin1;
      return true;
    case license_mux::kVin2:
      copy_into(a.vin, 12, page, 5);
      a.pages_seen |= license_page::kVin2;
      return true;
    default:
      return false;
  }
}

}  // namespace ulc::dbw

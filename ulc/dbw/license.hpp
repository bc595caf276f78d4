#pragma once
// Reassembly of the strings the license message 0x07E spreads over its MUX pages:
// MAC address (page 0x80, 6 bytes), build date (0x81 chars 0-5, 0x82 chars 6-9) and
// VIN (0x83 chars 0-5, 0x84 chars 6-11, 0x85 chars 12-16).
//
//   LicenseAssembler a;                 // nothing known yet
//   add_page(a, page);                  // for every decoded 0x07E, in any order
//   if (vin_complete(a)) use(vin(a));   // 17 chars, not NUL-terminated
//
// Plain struct plus free functions; no allocation. A page seen again overwrites what the
// earlier copy said, so a module that changes its VIN (license manager resolving it) is
// followed.

#include <array>
#include <cstdint>
#include <string_view>

#include "ulc/dbw/messages.hpp"

namespace ulc::dbw {

/// Bits of LicenseAssembler::pages_seen, one per string page.
namespace license_page {
inline constexpr std::uint8_t kMac = 1u << 0;    ///< MUX 0x80
inline constexpr std::uint8_t kDate0 = 1u << 1;  ///< MUX 0x81
inline constexpr std::uint8_t kDate1 = 1u << 2;  ///< MUX 0x82
inline constexpr std::uint8_t kVin0 = 1u << 3;   ///< MUX 0x83
inline constexpr std::uint8_t kVin1 = 1u << 4;   ///< MUX 0x84
inline constexpr std::uint8_t kVin2 = 1u << 5;   ///< MUX 0x85
inline constexpr std::uint8_t kMacAll = kMac;
inline constexpr std::uint8_t kDateAll = kDate0 | kDate1;
inline constexpr std::uint8_t kVinAll = kVin0 | kVin1 | kVin2;
inline constexpr std::uint8_t kAll = kMacAll | kDateAll | kVinAll;
}  // namespace license_page

struct LicenseAssembler {
  std::array<std::uint8_t, 6> mac{};
  std::array<char, 10> date{};  ///< build date characters, as sent
  std::array<char, 17> vin{};   ///< VIN characters, as sent
  std::uint8_t pages_seen = 0;  ///< license_page bits of the pages received so far
};

/// Takes one decoded 0x07E page. Returns true when the page carried part of the MAC, date or
/// VIN (MUX 0x80..0x85), false for the feature page 0x00 (nothing to assemble).
bool add_page(LicenseAssembler& assembler, const License& page);

/// license_page bits of the pages still missing for everything (0 when all is known).
constexpr std::uint8_t missing_pages(const LicenseAssembler& a) {
  return static_cast<std::uint8_t>(license_page::kAll & ~a.pages_seen);
}
constexpr bool mac_complete(const LicenseAssembler& a) {
  return (a.pages_seen & license_page::kMacAll) == license_page::kMacAll;
}
constexpr bool date_complete(const LicenseAssembler& a) {
  return (a.pages_seen & license_page::kDateAll) == license_page::kDateAll;
}
constexpr bool vin_complete(const LicenseAssembler& a) {
  return (a.pages_seen & license_page::kVinAll) == license_page::kVinAll;
}

/// The 17 VIN characters; empty until vin_complete().
inline std::string_view vin(const LicenseAssembler& a) {
  return vin_complete(a) ? std::string_view(a.vin.data(), a.vin.size()) : std::string_view();
}
/// The 10 build-date characters; empty until date_complete().
inline std::string_view build_date(const LicenseAssembler& a) {
  return date_complete(a) ? std::string_view(a.date.data(), a.date.size()) : std::string_view();
}

}  // namespace ulc::dbw

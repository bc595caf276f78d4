// Reassembly of MAC, build date and VIN from 0x07E pages.

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>

#include "tests/dbw/frames.hpp"
#include "ulc/dbw/codec.hpp"
#include "ulc/dbw/license.hpp"

namespace ulc::dbw {
namespace {

/// A decoded page built from its wire form, so the test goes through the codec.
License page(std::uint8_t mux, const std::string& chars) {
  std::uint64_t p = mux | (std::uint64_t{1} << 8);
  for (std::size_t i = 0; i < chars.size(); ++i) p |= std::uint64_t{static_cast<std::uint8_t>(chars[i])} << (16 + 8 * i);
  License l;
  const DecodeStatus s = decode(test::frame_of(0x07E, 8, p), l);
  EXPECT_TRUE(s.ok()) << to_string(s.error);
  EXPECT_FALSE(s.reserved_set());
  return l;
}

const std::string kVin = "2C4RC1BG5HR123456";
const std::string kDate = "2018-11-05";

TEST(LicenseAssembler, StartsWithEverythingMissing) {
  const LicenseAssembler a;
  EXPECT_EQ(missing_pages(a), license_page::kAll);
  EXPECT_FALSE(vin_complete(a));
  EXPECT_FALSE(date_complete(a));
  EXPECT_FALSE(mac_complete(a));
  EXPECT_TRUE(vin(a).empty());
  EXPECT_TRUE(build_date(a).empty());
}

TEST(LicenseAssembler, AssemblesVinDateAndMacInOrder) {
  LicenseAssembler a;
  EXPECT_TRUE(add_page(a, page(0x80, std::string("\x00\x1B\x2C\x3D\x4E\xFF", 6))));
  EXPECT_TRUE(add_page(a, page(0x81, kDate.substr(0, 6))));
  EXPECT_TRUE(add_page(a, page(0x82, kDate.substr(6, 4))));
  EXPECT_TRUE(add_page(a, page(0x83, kVin.substr(0, 6))));
  EXPECT_TRUE(add_page(a, page(0x84, kVin.substr(6, 6))));
  EXPECT_TRUE(add_page(a, page(0x85, kVin.substr(12, 5))));
  EXPECT_EQ(missing_pages(a), 0);
  EXPECT_EQ(std::string(vin(a)), kVin);
  EXPECT_EQ(std::string(build_date(a)), kDate);
  EXPECT_TRUE(mac_complete(a));
  EXPECT_EQ(a.mac, (std::array<std::uint8_t, 6>{0x00, 0x1B, 0x2C, 0x3D, 0x4E, 0xFF}));
}

TEST(LicenseAssembler, AssemblesOutOfOrderPages) {
  LicenseAssembler a;
  add_page(a, page(0x85, kVin.substr(12, 5)));
  add_page(a, page(0x82, kDate.substr(6, 4)));
  add_page(a, page(0x83, kVin.substr(0, 6)));
  EXPECT_FALSE(vin_complete(a));
  add_page(a, page(0x81, kDate.substr(0, 6)));
  add_page(a, page(0x84, kVin.substr(6, 6)));
  EXPECT_EQ(std::string(vin(a)), kVin);
  EXPECT_EQ(std::string(build_date(a)), kDate);
  EXPECT_EQ(missing_pages(a), license_page::kMac);
}

TEST(LicenseAssembler, SaysWhichPagesAreStillMissing) {
  LicenseAssembler a;
  add_page(a, page(0x83, kVin.substr(0, 6)));
  add_page(a, page(0x85, kVin.substr(12, 5)));
  EXPECT_EQ(missing_pages(a) & license_page::kVinAll, license_page::kVin1);
  EXPECT_FALSE(vin_complete(a));
  EXPECT_TRUE(vin(a).empty());
}

TEST(LicenseAssembler, IgnoresTheFeaturePage) {
  LicenseAssembler a;
  License feature;
  feature.mux = license_mux::kFeatureBase;
  feature.feature_enabled = true;
  EXPECT_FALSE(add_page(a, feature));
  EXPECT_EQ(a.pages_seen, 0);
}

TEST(LicenseAssembler, ALaterPageReplacesTheEarlierCopy) {
  LicenseAssembler a;
  add_page(a, page(0x83, "000000"));
  add_page(a, page(0x84, kVin.substr(6, 6)));
  add_page(a, page(0x85, kVin.substr(12, 5)));
  add_page(a, page(0x83, kVin.substr(0, 6)));
  EXPECT_EQ(std::string(vin(a)), kVin);
}

}  // namespace
}  // namespace ulc::dbw

// ulc_decode's number printing from integers gives exactly the text std::to_chars gives for the
// double (the text and JSON output depend on it byte for byte).

#include <gtest/gtest.h>

#include <charconv>
#include <cstdint>
#include <initializer_list>
#include <random>
#include <string>

#include "apps/ulc_decode/decode_log.hpp"

namespace ulc::apps {
namespace {

std::string expected(std::int64_t n, std::int64_t den) {
  char buf[64];
  const double v = static_cast<double>(n) / static_cast<double>(den);
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6).ptr);
}

// Nullptr when unsure, else the to_chars text; how often unsure is counted by the caller.
bool same_as_to_chars(std::int64_t n, std::int64_t den, int& unsure) {
  char buf[64];
  const char* const end = put_general6(buf, n, den);
  if (end == nullptr) {
    ++unsure;
    return true;
  }
  EXPECT_LE(end - buf, 13) << n << " / " << den;
  const std::string got(static_cast<const char*>(buf), end);
  EXPECT_EQ(got, expected(n, den)) << n << " / " << den;
  return got == expected(n, den);
}

TEST(DecodeFormat, EveryPedalFractionPrintsAsToCharsWithSixDigitsAndNeverFallsBack) {
  int unsure = 0;
  for (std::int64_t raw = -65535; raw <= 65535; ++raw) {
    ASSERT_TRUE(same_as_to_chars(raw, 65535, unsure)) << raw;
  }
  EXPECT_EQ(unsure, 0);
}

TEST(DecodeFormat, AnyRatioPrintsAsToCharsOrIsLeftToIt) {
  std::mt19937_64 rng(12);
  int unsure = 0;
  for (int i = 0; i < 200000; ++i) {
    const int nbits = static_cast<int>(rng() % 52) + 1;
    const int dbits = static_cast<int>(rng() % 40) + 1;
    const auto n = static_cast<std::int64_t>(rng() >> (64 - nbits)) * (rng() % 2 == 0 ? 1 : -1);
    const auto den = static_cast<std::int64_t>(rng() >> (64 - dbits)) + 1;
    ASSERT_TRUE(same_as_to_chars(n, den, unsure));
  }
  EXPECT_LT(unsure, 2000);  // ties at the sixth digit only (80487.25: small denominators make them)
  // Exponents at the %g switches and beyond.
  for (const std::int64_t n : std::initializer_list<std::int64_t>{1, 9, 10, 99999, 100000, 999999, 1000000, 9999995, 123456789, 4503599627370495}) {
    for (const std::int64_t den : std::initializer_list<std::int64_t>{1, 10, 1000, 10000, 100000, 1000000, 65535, 1000000000000}) {
      ASSERT_TRUE(same_as_to_chars(n, den, unsure));
    }
  }
}

TEST(DecodeFormat, ADecimalTieIsLeftToToChars) {
  char buf[64];
  EXPECT_EQ(put_general6(buf, 1000005, 1000000), nullptr);  // 1.000005: the double's side decides
  EXPECT_EQ(put_general6(buf, 321949, 4), nullptr);        // 80487.25: an exact tie
  EXPECT_EQ(put_general6(buf, 1, 0), nullptr);
  EXPECT_EQ(put_general6(buf, std::int64_t{1} << 53, 1), nullptr);
  const char* const end = put_general6(buf, 0, 65535);
  ASSERT_NE(end, nullptr);
  EXPECT_EQ(std::string(static_cast<const char*>(buf), end), "0");
}

}  // namespace
}  // namespace ulc::apps

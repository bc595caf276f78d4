// ulc_decode's number printing from integers gives exactly the text std::to_chars gives for the
// double (the text and JSON output depend on it byte for byte), and its per-message formatters
// print exactly what the listing formatters print from decode_signals.

#include <gtest/gtest.h>

#include <charconv>
#include <cstdio>
#include <cstdint>
#include <initializer_list>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <utility>

#include "apps/ulc_decode/decode_log.hpp"
#include "can_io/candump.hpp"
#include "tests/dbw/frames.hpp"
#include "ulc/dbw/pacifica.hpp"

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


/// A payload of S's message with each field at an edge, its special value, a value of its table
/// or random bits, and now and then a reserved bit set.
std::uint64_t edgy_payload(const dbw::MessageSpec& m, std::mt19937_64& rng) {
  std::uint64_t p = 0;
  for (const dbw::FieldSpec& f : m) {
    const std::uint64_t mask = f.len >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << f.len) - 1;
    std::uint64_t raw = 0;
    switch (rng() % 7) {
      case 0: raw = 0; break;
      case 1: raw = mask; break;
      case 2: raw = static_cast<std::uint64_t>(f.special_raw); break;
      case 3: raw = f.value_count > 0 ? static_cast<std::uint64_t>(f.values[rng() % f.value_count].raw) : rng(); break;
      case 4: raw = static_cast<std::uint64_t>(f.raw_min); break;
      case 5: raw = static_cast<std::uint64_t>(f.raw_max); break;
      default: raw = rng(); break;
    }
    p = (p & ~(mask << f.start)) | ((raw & mask) << f.start);
  }
  if (rng() % 8 == 0) p |= std::uint64_t{1} << (rng() % 64);
  return p;
}

TEST(DecodeFormat, EveryMessageFormatterPrintsWhatTheListingPrints) {
  std::mt19937_64 rng(7);
  LineFormatter fast;
  LineFormatter listed;
  char a[kMaxLine];
  char b[kMaxLine];
  const char* const ifaces[] = {"can0", "vcan12", "a\"b\\c"};
  for (const dbw::MessageSpec* m : dbw::pacifica::kMessages) {
    int compared = 0;
    int listing_only = 0;
    for (int i = 0; i < 20000; ++i) {
      const std::uint64_t payload = i % 2 == 0 ? rng() : edgy_payload(*m, rng);
      can_io::CandumpRecord rec;
      const std::uint8_t dlc = m->descriptor->length;
      rec.frame.frame = dbw::test::frame_of(m->descriptor->id, static_cast<std::uint8_t>(i % 16 == 1 ? dlc - 1 : dlc), payload);  // some short
      rec.frame.t_ns = static_cast<std::int64_t>(rng() % 4'000'000'000'000'000'000);
      rec.iface = ifaces[i % 3];
      OpenedFrame o;
      ASSERT_TRUE(open_frame(rec.frame.frame, o));
      const dbw::FrameSignals s = dbw::decode_signals(rec.frame.frame);
      ASSERT_EQ(o.status.ok(), s.status.ok());
      for (const bool json : {false, true}) {
        const std::size_t n = json ? fast.json(rec, o, a) : fast.text(rec, o, a);
        if (n == 0) {
          ++listing_only;
          continue;
        }
        const std::size_t k = json ? listed.json(rec, s, b) : listed.text(rec, s, b);
        ASSERT_EQ(std::string(a, n), std::string(b, k)) << m->descriptor->name << " payload 0x" << std::hex << payload;
        ++compared;
      }
    }
    if (m->descriptor->id == dbw::id::kLicense) {
      EXPECT_EQ(compared, 0) << "License pages are printed from their listing";
    } else {
      EXPECT_GT(compared, 4000) << m->descriptor->name;  // frames that decode, both forms
    }
    EXPECT_GT(listing_only, 0) << m->descriptor->name;  // and frames that do not
  }
}

TEST(DecodeFormat, TheTimeIsPrintedFromTheNanosecondsWhateverTheLineWrote) {
  LineFormatter formatter;
  char buf[kMaxLine];
  const auto time_of = [&](const char* line, bool json) {
    can_io::CandumpRecord rec;
    can_io::ParseError why;
    EXPECT_EQ(can_io::parse_candump_line(line, rec, why), can_io::LineKind::frame) << line;
    OpenedFrame o;
    EXPECT_TRUE(open_frame(rec.frame.frame, o));
    const std::string text(buf, json ? formatter.json(rec, o, buf) : formatter.text(rec, o, buf));
    const std::size_t at = json ? text.find(' ') + 1 : 0;  // after "{\"t\": "
    return text.substr(at, text.find_first_of(" ,", at) - at);
  };
  for (const bool json : {false, true}) {
    EXPECT_EQ(time_of("(1700000000.000400) can0 077#283C283200000000", json), "1700000000.000400");  // copied as written
    EXPECT_EQ(time_of("(0999999999.500000) can0 077#283C283200000000", json), "999999999.500000");   // zero-padded
    EXPECT_EQ(time_of("(0000000001.000001) can0 077#283C283200000000", json), "1.000001");
    EXPECT_EQ(time_of("(12.000000) can0 077#283C283200000000", json), "12.000000");
    EXPECT_EQ(time_of("(999999999.999999) can0 077#283C283200000000 R", json), "999999999.999999");  // the general parser
  }
}

TEST(DecodeFormat, AFrameNoMessageHasIsNotOpened) {
  OpenedFrame o;
  CanFrame f = dbw::test::frame_of(0x06B, 8, 0);
  EXPECT_FALSE(open_frame(f, o));
  EXPECT_EQ(o.status.error, dbw::DecodeError::kUnknownId);
  f.id = 0x065;
  f.extended = true;
  EXPECT_FALSE(open_frame(f, o));
  EXPECT_EQ(o.status.error, dbw::DecodeError::kExtendedFrame);
  f.extended = false;
  f.error = true;
  EXPECT_FALSE(open_frame(f, o));
  EXPECT_EQ(o.status.error, dbw::DecodeError::kErrorFrame);
  f.error = false;
  f.len = 2;
  EXPECT_TRUE(open_frame(f, o));
  EXPECT_EQ(o.status.error, dbw::DecodeError::kShortLength);
}


TEST(DecodeFormat, TheRememberedShortestTextIsToCharsTextWhateverTheEntriesHeld) {
  ShortestMemo memo;
  std::mt19937_64 rng(3);
  for (int round = 0; round < 3; ++round) {  // rounds 2 and 3 meet what rounds 1 and 2 left
    for (std::int64_t raw = 0; raw <= 65535; raw += 1 + static_cast<std::int64_t>(rng() % 3)) {
      for (const double v : {static_cast<double>(raw) / 65535.0, -static_cast<double>(raw) / 65535.0, static_cast<double>(raw) * 1e300}) {
        char want[32];
        char got[64];
        const std::string expected(want, std::to_chars(want, want + sizeof want, v).ptr);
        ASSERT_EQ(std::string(got, memo.put(got, v)), expected) << raw;
      }
    }
  }
}

TEST(DecodeFormat, TheRememberedGeneral6TextIsPutGeneral6sWhateverTheEntriesHeld) {
  General6Memo memo;
  std::mt19937_64 rng(5);
  for (int round = 0; round < 3; ++round) {  // rounds 2 and 3 meet what rounds 1 and 2 left
    for (std::int64_t raw = 0; raw <= 65535; raw += 1 + static_cast<std::int64_t>(rng() % 3)) {
      // the pedal fractions, their negatives, other denominators, and pairs put_general6 gives up on
      const std::pair<std::int64_t, std::int64_t> pairs[] = {{raw, 65535}, {-raw, 65535}, {raw * 7, 4},
                                                              {raw, 0},     {321949, 4},  {1000005, 1000000}};
      for (const auto& [n, den] : pairs) {
        char want[32] = {};
        char got[32] = {};
        const char* const want_end = put_general6(want, n, den);
        const char* const got_end = memo.put(got, n, den);
        ASSERT_EQ(got_end == nullptr, want_end == nullptr) << n << " / " << den;
        if (want_end != nullptr) {
          ASSERT_EQ(std::string(static_cast<const char*>(got), got_end), std::string(static_cast<const char*>(want), want_end)) << n << " / " << den;
        }
      }
    }
  }
}


/// What a stream written by the code under test holds.
std::string contents(std::FILE* f) {
  std::string text;
  std::rewind(f);
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) != 0;) text.append(buf, n);
  return text;
}

/// decode_log in `format` on `log`: the summary as print_summary prints it, after what the run
/// wrote to its error stream (the malformed lines' reports).
std::string summary_of(const std::string& log, OutputFormat format) {
  std::istringstream in(log);
  can_io::CandumpReader reader(in);
  std::FILE* const out = std::tmpfile();
  std::FILE* const err = std::tmpfile();
  const DecodeLogSummary s = decode_log(reader, format, out, err);
  EXPECT_FALSE(s.write_failed);
  EXPECT_TRUE(print_summary(s, err));
  std::string text = contents(err);
  EXPECT_EQ(contents(out).empty(), format == OutputFormat::kNone);
  (void)std::fclose(out);
  (void)std::fclose(err);
  return text;
}

// --summary-only opens and counts frames without formatting them, its frames read in runs: its
// summary (and the reports of malformed lines before it) is the text and JSON runs' summary, on
// a log of every message (decoding or not, short, reserved bits, License pages), unknown,
// extended and error frames, comments, malformed lines and lines in other spellings.
TEST(DecodeFormat, TheSummaryOnlyRunCountsWhatTheFormattingRunsCount) {
  std::mt19937_64 rng(11);
  std::string log;
  char line[can_io::kCandumpLineMax];
  can_io::FormatFault why = can_io::FormatFault::none;
  for (int i = 0; i < 40000; ++i) {
    const dbw::MessageSpec& m = *dbw::pacifica::kMessages[rng() % std::size(dbw::pacifica::kMessages)];
    TimedFrame tf;
    tf.t_ns = 1'700'000'000'000'000'000 + static_cast<std::int64_t>(i) * 700'000;
    const std::uint8_t dlc = m.descriptor->length;
    tf.frame = dbw::test::frame_of(m.descriptor->id, static_cast<std::uint8_t>(i % 16 == 1 ? dlc - 1 : dlc),
                                   i % 2 == 0 ? rng() : edgy_payload(m, rng));
    switch (rng() % 64) {
      case 0: tf.frame.id = 0x06B; break;  // no message has it
      case 1: tf.frame.extended = true; tf.frame.id = 0x1234567; break;
      case 2: tf.frame.error = true; tf.frame.id = 0x4; break;
      case 3: log += "# a comment\n"; break;
      case 4: log += "(1700000000.000400) can0 076#001\n"; break;  // malformed
      default: break;
    }
    const std::size_t n = can_io::format_candump_line(tf, i % 5 == 0 ? "vcan12" : "can0",
                                                      i % 7 == 0 ? can_io::Direction::rx : can_io::Direction::unspecified, line, why);
    ASSERT_NE(n, 0U) << can_io::describe(why);
    log.append(line, n);
  }
  const std::string summary = summary_of(log, OutputFormat::kNone);
  EXPECT_NE(summary.find("malformed log line"), std::string::npos);
  EXPECT_NE(summary.find("(error frame)"), std::string::npos);
  EXPECT_NE(summary.find("license:"), std::string::npos);
  EXPECT_EQ(summary, summary_of(log, OutputFormat::kText));
  EXPECT_EQ(summary, summary_of(log, OutputFormat::kJson));
}

// open_frame is decode_signals without the list, for the counts and the per-message formatters:
// the same message and status on every frame (all ids 0..0x7FF and a few payload patterns,
// lengths 0..8).
TEST(DecodeFormat, OpeningAFrameGivesTheStatusDecodingGives) {
  const std::uint64_t patterns[] = {0, ~std::uint64_t{0}, 0x0123456789ABCDEFU, 0x8000000000000001U, 0x00FF00FF00FF00FFU};
  for (std::uint32_t id = 0; id <= 0x7FF; ++id) {
    for (const std::uint64_t p : patterns) {
      for (std::uint8_t len = 0; len <= 8; ++len) {
        const CanFrame f = dbw::test::frame_of(id, len, p);
        const dbw::FrameSignals full = dbw::decode_signals(f);
        OpenedFrame o;
        ASSERT_EQ(open_frame(f, o), full.descriptor != nullptr) << id;
        if (full.descriptor != nullptr) {
          ASSERT_EQ(&dbw::kDescriptors[o.message], full.descriptor) << id;
        }
        ASSERT_EQ(o.status.error, full.status.error) << id << " len " << int{len};
        ASSERT_EQ(o.status.reserved_bits, full.status.reserved_bits) << id << " len " << int{len};
      }
    }
  }
}

}  // namespace
}  // namespace ulc::apps

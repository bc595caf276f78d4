#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <utility>
#include <vector>

#include "can_io/candump.hpp"
#include "can_io/frame_check.hpp"

namespace ulc::can_io {
namespace {

CanFrame data_frame(std::uint32_t id, std::vector<std::uint8_t> bytes, bool extended = false) {
  CanFrame f;
  f.id = id;
  f.extended = extended;
  f.len = static_cast<std::uint8_t>(bytes.size());
  for (std::size_t k = 0; k < bytes.size(); ++k) f.data[k] = bytes[k];
  return f;
}

// Takes a view so that the record's iface, which points into the line, stays valid for the caller.
CandumpRecord parse_ok(std::string_view line) {
  CandumpRecord rec;
  ParseError why;
  const LineKind kind = parse_candump_line(line, rec, why);
  EXPECT_EQ(kind, LineKind::frame) << "line: '" << line << "': " << describe(why.fault)
                                   << " at column " << why.column;
  return rec;
}

ParseError parse_bad(const std::string& line) {
  CandumpRecord rec;
  ParseError why;
  EXPECT_EQ(parse_candump_line(line, rec, why), LineKind::malformed) << "line: '" << line << "'";
  return why;
}

std::string format(const TimedFrame& f, std::string_view iface, Direction dir = Direction::unspecified) {
  char buf[kCandumpLineMax];
  FormatFault why = FormatFault::none;
  const std::size_t n = format_candump_line(f, iface, dir, buf, why);
  EXPECT_EQ(why, FormatFault::none) << describe(why);
  return std::string(buf, n);
}

FormatFault format_fault(const TimedFrame& f, std::string_view iface) {
  char buf[kCandumpLineMax];
  FormatFault why = FormatFault::none;
  EXPECT_EQ(format_candump_line(f, iface, Direction::unspecified, buf, why), 0u);
  return why;
}

struct BadLine {
  const char* line;
  ParseFault fault;
  std::uint32_t column;
};

struct BadLineShort {
  const char* line;
  ParseFault fault;
};

// --- parsing valid lines ---------------------------------------------------------------------

TEST(CandumpParse, ReadsTheCandumpLExampleLine) {
  const CandumpRecord r = parse_ok("(1699999999.123456) can0 065#0011223344556677");
  EXPECT_EQ(r.frame.t_ns, 1699999999123456000LL);
  EXPECT_EQ(r.iface, "can0");
  EXPECT_EQ(r.direction, Direction::unspecified);
  EXPECT_EQ(r.frame.frame, data_frame(0x065, {0x00, 0x11, 0x22, 0x33, 0x44, 0x55, 0x66, 0x77}));
}

TEST(CandumpParse, EightDigitIdIsExtended) {
  const CandumpRecord r = parse_ok("(1.000000) can1 1FFFFFFF#AB");
  EXPECT_EQ(r.frame.frame, data_frame(0x1FFFFFFF, {0xAB}, true));
  // An extended id with a small value keeps its format: 8 digits mean extended.
  EXPECT_EQ(parse_ok("(1.000000) can1 00000065#").frame.frame, data_frame(0x65, {}, true));
}

TEST(CandumpParse, EmptyDataIsLengthZero) {
  const CandumpRecord r = parse_ok("(1699999999.000000) can0 065#");
  EXPECT_EQ(r.frame.frame, data_frame(0x065, {}));
}

TEST(CandumpParse, RemoteFramesWithAndWithoutLength) {
  CanFrame rtr;
  rtr.id = 0x065;
  rtr.remote = true;
  EXPECT_EQ(parse_ok("(1.000000) can0 065#R").frame.frame, rtr);
  EXPECT_EQ(parse_ok("(1.000000) can0 065#r").frame.frame, rtr);
  rtr.len = 5;
  EXPECT_EQ(parse_ok("(1.000000) can0 065#R5").frame.frame, rtr);
  rtr.len = 8;
  rtr.id = 0x12345678;
  rtr.extended = true;
  EXPECT_EQ(parse_ok("(1.000000) can0 12345678#R8").frame.frame, rtr);
}

TEST(CandumpParse, ErrorFlagInEightDigitIdMakesAnErrorFrameWithItsClass) {
  // CAN_ERR_FLAG | CAN_ERR_CRTL (0x4), controller problem byte 1 = 0x04 (rx error warning).
  const CandumpRecord r = parse_ok("(1.000000) can0 20000004#0004000000000000");
  EXPECT_TRUE(r.frame.frame.error);
  EXPECT_FALSE(r.frame.frame.extended);
  EXPECT_EQ(r.frame.frame.id, 0x4u);
  EXPECT_EQ(r.frame.frame.len, 8);
  EXPECT_EQ(r.frame.frame.data[1], 0x04);
}

TEST(CandumpParse, AcceptsOddButValidSpellings) {
  const CanFrame f = data_frame(0x7AB, {0xDE, 0xAD, 0xBE, 0xEF});
  for (const char* line : {
           "(1.000000) can0 7AB#DEADBEEF",
           "(1.000000) can0 7ab#deadbeef",             // lower-case hex
           "(1.000000) can0 7Ab#dEaDBeEf",             // mixed case
           "(1.000000) can0 7AB#DE.AD.BE.EF",          // cansend separators
           "(1.000000) can0 7AB#DEAD.BEEF",            // some separators
           "   (1.000000) can0 7AB#DEADBEEF",          // leading blanks
           "(1.000000) can0 7AB#DEADBEEF   ",          // trailing blanks
           "(1.000000) can0 7AB#DEADBEEF\r\n",         // CRLF line end
           "(1.000000) can0 7AB#DEADBEEF\n",           // LF kept
           "\t(1.000000)\tcan0\t7AB#DEADBEEF\t",       // tabs
           "(1.000000)     can0   7AB#DEADBEEF",       // candump pads names: %*s
           "(0000000001.000000) can0 7AB#DEADBEEF",    // candump's zero-padded seconds
       }) {
    const CandumpRecord r = parse_ok(line);
    EXPECT_EQ(r.frame.frame, f) << line;
    EXPECT_EQ(r.frame.t_ns, 1'000'000'000) << line;
    EXPECT_EQ(r.iface, "can0") << line;
  }
}

TEST(CandumpParse, KeepsTheTimestampAsTheLineWroteIt) {
  EXPECT_EQ(parse_ok("(1699999999.123456) can0 065#0011").time_text, "1699999999.123456");   // the one-pass form
  EXPECT_EQ(parse_ok("(0000000001.000000) can0 065#00").time_text, "0000000001.000000");     // zeros kept
  EXPECT_EQ(parse_ok("(1699999999.123456) can0 065#00 T").time_text, "1699999999.123456");   // the general parser
  EXPECT_EQ(parse_ok("\t(1.000000)\tcan0\t7AB#DEADBEEF\t").time_text, "1.000000");
  EXPECT_EQ(parse_ok("  can0  065   [1]  00").time_text, "");                                  // no timestamp
  // Read from a stream: the one pass straight from the reader's buffer, then its last line.
  std::istringstream in("(1699999999.123456) can0 065#0011223344556677\n(1699999999.223456) can0 065#00\n");
  CandumpReader reader(in);
  CandumpRecord r;
  ASSERT_EQ(reader.next(r), CandumpReader::Status::frame);
  EXPECT_EQ(r.time_text, "1699999999.123456");
  ASSERT_EQ(reader.next(r), CandumpReader::Status::frame);
  EXPECT_EQ(r.time_text, "1699999999.223456");
}

TEST(CandumpParse, ReadsTheDirectionFlagOfCandumpX) {
  EXPECT_EQ(parse_ok("(1.000000) can0 065#00 R").direction, Direction::rx);
  EXPECT_EQ(parse_ok("(1.000000) can0 065#00 T").direction, Direction::tx);
  EXPECT_EQ(parse_ok("(1.000000) can0 065#R T").direction, Direction::tx);  // remote frame, sent
  EXPECT_EQ(parse_ok("(1.000000) can0 065#00 T  \r").direction, Direction::tx);
}

TEST(CandumpParse, LargestTimestampThatFitsInt64Nanoseconds) {
  EXPECT_EQ(parse_ok("(9223372035.999999) can0 065#").frame.t_ns, 9223372035999999000LL);
  EXPECT_EQ(parse_ok("(0.000000) can0 065#").frame.t_ns, 0);
}

TEST(CandumpParse, InterfaceNameOfFifteenCharactersIsAccepted) {
  EXPECT_EQ(parse_ok("(1.000000) abcdefghijklmno 065#").iface, "abcdefghijklmno");
}

TEST(CandumpParse, LinesNotStartingWithParenthesisAreIgnoredLikeCanplayerDoes) {
  for (const char* line : {"", "   ", "\r\n", "# a comment", "DROPCOUNT: dropped 3 CAN frames on 'can0' socket (total drops 3)",
                           "# see [1]", "interface = can0 [8]"}) {
    CandumpRecord rec;
    ParseError why;
    EXPECT_EQ(parse_candump_line(line, rec, why), LineKind::ignored) << "'" << line << "'";
  }
}

TEST(CandumpParse, ReadsWhatPlainCandumpPrints) {
  // `candump can0`: no timestamp (t = 0), the length in brackets, bytes separated by blanks.
  CandumpRecord r = parse_ok("  can0  076   [8]  11 22 33 44 55 66 77 88");
  EXPECT_EQ(r.frame.t_ns, 0);
  EXPECT_EQ(r.iface, "can0");
  EXPECT_EQ(r.frame.frame, data_frame(0x076, {0x11, 0x22, 0x33, 0x44, 0x55, 0x66, 0x77, 0x88}));
  // `candump -ta can0` (and -td / -tz, whose times are taken as written).
  r = parse_ok("(1699999999.123456)  can0  065   [2]  0a FF");
  EXPECT_EQ(r.frame.t_ns, 1699999999123456000LL);
  EXPECT_EQ(r.frame.frame, data_frame(0x065, {0x0A, 0xFF}));
  EXPECT_EQ(parse_ok("(000.000120)  vcan1  12345678   [0] ").frame.frame, data_frame(0x12345678, {}, true));
  CanFrame remote = data_frame(0x078, {});
  remote.remote = true;
  remote.len = 2;
  EXPECT_EQ(parse_ok("  can0  078   [2]  remote request").frame.frame, remote);
  EXPECT_TRUE(parse_ok("  can0  20000004   [8]  00 04 00 00 00 00 00 00").frame.frame.error);
}

TEST(CandumpParse, PlainCandumpLinesThatAreWrongSayWhichFormIsExpected) {
  const BadLineShort cases[] = {
      {"  can0  076   [9]  11", ParseFault::bad_plain_length},
      {"  can0  076   [08]  11", ParseFault::bad_plain_length},
      {"  can0  076   [2]  11", ParseFault::plain_data_mismatch},
      {"  can0  076   [1]  11 22", ParseFault::plain_data_mismatch},
      {"  can0  076   [1]  1G", ParseFault::bad_data_digit},
      {"  can0  076   [1]  1", ParseFault::odd_data_digits},
      {"  can0  800   [1]  11", ParseFault::standard_id_over_7ff},
      {"  can0  076   [1]  11  '.'", ParseFault::trailing_text},
  };
  for (const BadLineShort& c : cases) {
    EXPECT_EQ(parse_bad(c.line).fault, c.fault) << "'" << c.line << "'";
  }
  EXPECT_NE(std::string(describe(ParseFault::bad_plain_length)).find("[2]"), std::string::npos);
}

TEST(CandumpParse, InterfaceNamesWithControlCharactersAreRefusedLikeTheWriterRefusesThem) {
  for (const char* line : {"(1.000000) can\x1b[2J0 065#00", "(1.000000) can\x7f 065#00", "  c\x1b]0;x\x07n  065   [1]  00",
                           "(1.000000) can\xc2\x9b 065#00"}) {
    const ParseError why = parse_bad(line);
    EXPECT_EQ(why.fault, ParseFault::bad_interface_char) << "'" << line << "'";
  }
  EXPECT_EQ(format_fault({0, data_frame(0x065, {})}, "can\x1b"), FormatFault::bad_interface);
}

// --- rejecting malformed lines ---------------------------------------------------------------


TEST(CandumpParse, RejectsEachMalformedLineWithItsReasonAndColumn) {
  const BadLine cases[] = {
      {"(", ParseFault::bad_timestamp, 2},
      {"() can0 065#", ParseFault::bad_timestamp, 2},
      {"(1699999999) can0 065#", ParseFault::bad_timestamp, 12},
      {"(1699999999.123456 can0 065#", ParseFault::bad_timestamp, 19},
      {"(16999x9999.123456) can0 065#", ParseFault::bad_timestamp, 7},
      {"(1699999999.12345) can0 065#", ParseFault::timestamp_fraction_digits, 13},
      {"(1699999999.1234567) can0 065#", ParseFault::timestamp_fraction_digits, 13},
      {"(1699999999.123456789) can0 065#", ParseFault::timestamp_fraction_digits, 13},
      {"(9223372036.000000) can0 065#", ParseFault::timestamp_out_of_range, 2},
      {"(99999999999999999999999.000000) can0 065#", ParseFault::timestamp_out_of_range, 2},
      {"(1.000000)can0 065#", ParseFault::bad_timestamp, 11},
      {"(1.000000)", ParseFault::missing_interface, 11},
      {"(1.000000)   ", ParseFault::missing_interface, 11},
      {"(1.000000) abcdefghijklmnop 065#", ParseFault::interface_too_long, 12},
      {"(1.000000) can0", ParseFault::missing_frame, 16},
      {"(1.000000) can0   ", ParseFault::missing_frame, 16},
      {"(1.000000) can0 65#00", ParseFault::bad_id, 17},
      {"(1.000000) can0 0065#00", ParseFault::bad_id, 17},
      {"(1.000000) can0 123456789#00", ParseFault::bad_id, 17},
      {"(1.000000) can0 06G#00", ParseFault::bad_id, 19},
      {"(1.000000) can0 065", ParseFault::bad_id, 17},
      {"(1.000000) can0 800#00", ParseFault::standard_id_over_7ff, 17},
      {"(1.000000) can0 FFF#00", ParseFault::standard_id_over_7ff, 17},
      {"(1.000000) can0 40000000#00", ParseFault::id_flag_bits, 17},
      {"(1.000000) can0 80000065#00", ParseFault::id_flag_bits, 17},
      {"(1.000000) can0 065##0112233", ParseFault::can_fd_unsupported, 21},
      {"(1.000000) can0 065#R9", ParseFault::bad_remote_length, 22},
      {"(1.000000) can0 065#R12", ParseFault::bad_remote_length, 23},
      {"(1.000000) can0 065#RX", ParseFault::bad_remote_length, 22},
      {"(1.000000) can0 065#R8_9", ParseFault::raw_dlc_unsupported, 23},
      {"(1.000000) can0 20000004#R", ParseFault::remote_error_frame, 26},
      {"(1.000000) can0 065#0G", ParseFault::bad_data_digit, 22},
      {"(1.000000) can0 065#G0", ParseFault::bad_data_digit, 21},
      {"(1.000000) can0 065#001", ParseFault::odd_data_digits, 23},
      {"(1.000000) can0 065#0.011", ParseFault::odd_data_digits, 21},
      {"(1.000000) can0 065#001122334455667788", ParseFault::data_over_8_bytes, 37},
      {"(1.000000) can0 065#.00", ParseFault::misplaced_separator, 21},
      {"(1.000000) can0 065#00.", ParseFault::misplaced_separator, 23},
      {"(1.000000) can0 065#00..11", ParseFault::misplaced_separator, 24},
      {"(1.000000) can0 065#0011223344556677_9", ParseFault::raw_dlc_unsupported, 37},
      {"(1.000000) can0 065#00 X", ParseFault::trailing_text, 24},
      {"(1.000000) can0 065#00 RT", ParseFault::trailing_text, 24},
      {"(1.000000) can0 065#00 r", ParseFault::trailing_text, 24},
      {"(1.000000) can0 065#00 R extra", ParseFault::trailing_text, 26},
  };
  for (const BadLine& c : cases) {
    const ParseError why = parse_bad(c.line);
    EXPECT_EQ(why.fault, c.fault) << "'" << c.line << "' gave: " << describe(why.fault);
    EXPECT_EQ(why.column, c.column) << "'" << c.line << "'";
  }
}

TEST(CandumpParse, EveryFaultHasItsOwnDescription) {
  std::vector<std::string> seen;
  for (int k = 0; k <= static_cast<int>(ParseFault::line_too_long); ++k) {
    const std::string d = describe(static_cast<ParseFault>(k));
    EXPECT_FALSE(d.empty());
    for (const auto& s : seen) EXPECT_NE(s, d);
    seen.push_back(d);
  }
}

TEST(CandumpParse, MalformedLineLeavesTheCallersRecordUntouched) {
  CandumpRecord rec;
  rec.frame.t_ns = 42;
  rec.frame.frame = data_frame(0x123, {1, 2, 3});
  rec.iface = "keep";
  const CandumpRecord before = rec;
  ParseError why;
  ASSERT_EQ(parse_candump_line("(1.000000) can0 065#0011223G", rec, why), LineKind::malformed);
  EXPECT_EQ(rec.frame.t_ns, before.frame.t_ns);
  EXPECT_EQ(rec.frame.frame, before.frame.frame);
  EXPECT_EQ(rec.iface, before.iface);
}

// --- formatting ------------------------------------------------------------------------------

TEST(CandumpFormat, WritesCandumpLForm) {
  EXPECT_EQ(format({1699999999123456000LL, data_frame(0x065, {0x00, 0x11, 0x22, 0x33, 0x44, 0x55, 0x66, 0x77})}, "can0"),
            "(1699999999.123456) can0 065#0011223344556677\n");
  EXPECT_EQ(format({1, data_frame(0x001, {})}, "vcan0"), "(0000000000.000000) vcan0 001#\n");
  EXPECT_EQ(format({0, data_frame(0x65, {0xab}, true)}, "can1"), "(0000000000.000000) can1 00000065#AB\n");
  CanFrame rtr;
  rtr.id = 0x7FF;
  rtr.remote = true;
  EXPECT_EQ(format({0, rtr}, "can0"), "(0000000000.000000) can0 7FF#R\n");
  rtr.len = 5;
  EXPECT_EQ(format({0, rtr}, "can0"), "(0000000000.000000) can0 7FF#R5\n");
  CanFrame err = data_frame(0x4, {0, 0x04, 0, 0, 0, 0, 0, 0});
  err.error = true;
  EXPECT_EQ(format({0, err}, "can0"), "(0000000000.000000) can0 20000004#0004000000000000\n");
  EXPECT_EQ(format({2'500'000'000LL, data_frame(0x078, {1})}, "can0", Direction::tx),
            "(0000000002.500000) can0 078#01 T\n");
  EXPECT_EQ(format({2'500'000'000LL, data_frame(0x078, {1})}, "can0", Direction::rx),
            "(0000000002.500000) can0 078#01 R\n");
}

TEST(CandumpFormat, TruncatesNanosecondsToMicrosecondsLikeTheKernelTimeval) {
  EXPECT_EQ(format({1'999, data_frame(0x1, {})}, "can0"), "(0000000000.000001) can0 001#\n");
  EXPECT_EQ(format({999'999'999, data_frame(0x1, {})}, "can0"), "(0000000000.999999) can0 001#\n");
}

TEST(CandumpFormat, LongestLineFitsTheBuffer) {
  const std::string line = format({9223372035999999000LL, data_frame(0x1FFFFFFF, {1, 2, 3, 4, 5, 6, 7, 8}, true)},
                                  "abcdefghijklmno", Direction::tx);
  EXPECT_EQ(line, "(9223372035.999999) abcdefghijklmno 1FFFFFFF#0102030405060708 T\n");
  EXPECT_LE(line.size(), kCandumpLineMax);
}

TEST(CandumpFormat, RefusesWhatCandumpCannotCarry) {
  EXPECT_EQ(format_fault({-1, data_frame(0x1, {})}, "can0"), FormatFault::negative_time);
  EXPECT_EQ(format_fault({0, data_frame(0x1, {})}, ""), FormatFault::bad_interface);
  EXPECT_EQ(format_fault({0, data_frame(0x1, {})}, "abcdefghijklmnop"), FormatFault::bad_interface);
  EXPECT_EQ(format_fault({0, data_frame(0x1, {})}, "can 0"), FormatFault::bad_interface);
  CanFrame f = data_frame(0x800, {});
  EXPECT_EQ(format_fault({0, f}, "can0"), FormatFault::invalid_frame);
  f = data_frame(0x1, {});
  f.len = 9;
  EXPECT_EQ(format_fault({0, f}, "can0"), FormatFault::invalid_frame);
  f = data_frame(0x1, {});
  f.error = true;
  f.remote = true;
  EXPECT_EQ(format_fault({0, f}, "can0"), FormatFault::invalid_frame);
}

// --- round trip ------------------------------------------------------------------------------

TimedFrame random_frame(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> kind(0, 9);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> len(0, 8);
  std::uniform_int_distribution<std::int64_t> us(0, 9223372035999999LL);
  TimedFrame tf;
  tf.t_ns = us(rng) * 1000;
  CanFrame& f = tf.frame;
  const int k = kind(rng);
  f.extended = k >= 5;
  f.id = static_cast<std::uint32_t>(rng()) & (f.extended ? kExtendedIdMax : kStandardIdMax);
  f.len = static_cast<std::uint8_t>(len(rng));
  if (k == 0 || k == 5) {
    f.remote = true;
  } else if (k == 9) {
    f.extended = false;
    f.error = true;
  }
  if (!f.remote) {
    for (std::uint8_t b = 0; b < f.len; ++b) f.data[b] = static_cast<std::uint8_t>(byte(rng));
  }
  return tf;
}

TEST(CandumpRoundTrip, RandomFramesSurviveFormatThenParse) {
  std::mt19937_64 rng(20240605);
  const char* ifaces[] = {"can0", "vcan0", "sim", "abcdefghijklmno"};
  const Direction dirs[] = {Direction::unspecified, Direction::rx, Direction::tx};
  for (int n = 0; n < 20000; ++n) {
    const TimedFrame tf = random_frame(rng);
    const char* iface = ifaces[n % 4];
    const Direction dir = dirs[n % 3];
    const std::string line = format(tf, iface, dir);
    const CandumpRecord r = parse_ok(line);
    ASSERT_EQ(r.frame.frame, tf.frame) << line;
    ASSERT_EQ(r.frame.t_ns, tf.t_ns) << line;
    ASSERT_EQ(r.iface, iface) << line;
    ASSERT_EQ(r.direction, dir) << line;
    ASSERT_EQ(format(r.frame, r.iface, r.direction), line);
  }
}

// --- reader ----------------------------------------------------------------------------------

TEST(CandumpReader, YieldsFramesSkipsCommentsAndReportsBadLinesWithTheirNumbers) {
  std::istringstream in(
      "# recorded by a test\n"                         // 1 ignored
      "(1.000000) can0 065#01\n"                       // 2 frame
      "\n"                                             // 3 ignored
      "(1.000100) can0 065#0\n"                        // 4 malformed: odd digits at column 21
      "(1.000200) can1 12345678#R T\r\n"               // 5 frame
      "DROPCOUNT: dropped 1 CAN frame on 'can0' socket (total drops 1)\n"  // 6 ignored
      "(1.000300) can0 800#\n"                         // 7 malformed: std id over 7FF
      "(1.000400) can0 066#AABB");                     // 8 frame, no final newline
  CandumpReader reader(in);
  CandumpRecord rec;

  ASSERT_EQ(reader.next(rec), CandumpReader::Status::frame);
  EXPECT_EQ(rec.frame.t_ns, 1'000'000'000);
  EXPECT_EQ(rec.frame.frame, data_frame(0x065, {0x01}));

  ASSERT_EQ(reader.next(rec), CandumpReader::Status::malformed);
  EXPECT_EQ(reader.error_line(), 4u);
  EXPECT_EQ(reader.error().fault, ParseFault::odd_data_digits);
  EXPECT_EQ(reader.error_message(),
            "line 4, column 21: data byte with one hex digit (bytes are two hex digits)");

  ASSERT_EQ(reader.next(rec), CandumpReader::Status::frame);
  EXPECT_EQ(rec.iface, "can1");
  EXPECT_EQ(rec.direction, Direction::tx);
  EXPECT_TRUE(rec.frame.frame.remote);
  EXPECT_EQ(rec.frame.t_ns, 1'000'200'000);

  ASSERT_EQ(reader.next(rec), CandumpReader::Status::malformed);
  EXPECT_EQ(reader.error_line(), 7u);
  EXPECT_EQ(reader.error_message(), "line 7, column 17: 3-digit (standard) CAN id over 7FF");

  ASSERT_EQ(reader.next(rec), CandumpReader::Status::frame);
  EXPECT_EQ(rec.frame.frame, data_frame(0x066, {0xAA, 0xBB}));

  EXPECT_EQ(reader.next(rec), CandumpReader::Status::end);
  EXPECT_EQ(reader.next(rec), CandumpReader::Status::end);
  EXPECT_EQ(reader.lines_read(), 8u);
  EXPECT_EQ(reader.frames_read(), 3u);
  EXPECT_EQ(reader.lines_ignored(), 3u);
  EXPECT_EQ(reader.lines_malformed(), 2u);
}

TEST(CandumpReader, EmptyInputEndsAtOnce) {
  std::istringstream in("");
  CandumpReader reader(in);
  CandumpRecord rec;
  EXPECT_EQ(reader.next(rec), CandumpReader::Status::end);
  EXPECT_EQ(reader.lines_read(), 0u);
}

TEST(CandumpReader, OverlongLineIsRejectedAndReadingResumesAfterIt) {
  const std::string longline(3 * CandumpReader::kChunkBytes, 'x');  // spans several chunks
  std::istringstream in("(1.000000) can0 001#\n(" + longline + "\n(2.000000) can0 002#\n" +
                        std::string(CandumpReader::kMaxLineLength + 1, '#') + "\n(3.000000) can0 003#");
  CandumpReader reader(in);
  CandumpRecord rec;
  ASSERT_EQ(reader.next(rec), CandumpReader::Status::frame);
  ASSERT_EQ(reader.next(rec), CandumpReader::Status::malformed);
  EXPECT_EQ(reader.error_line(), 2u);
  EXPECT_EQ(reader.error().fault, ParseFault::line_too_long);
  ASSERT_EQ(reader.next(rec), CandumpReader::Status::frame);
  EXPECT_EQ(rec.frame.frame.id, 0x002u);
  ASSERT_EQ(reader.next(rec), CandumpReader::Status::malformed);  // even an overlong comment
  EXPECT_EQ(reader.error_line(), 4u);
  ASSERT_EQ(reader.next(rec), CandumpReader::Status::frame);
  EXPECT_EQ(rec.frame.frame.id, 0x003u);
  EXPECT_EQ(reader.lines_read(), 5u);
  EXPECT_EQ(reader.next(rec), CandumpReader::Status::end);
}

TEST(CandumpReader, OverlongLastLineWithoutNewlineIsRejected) {
  std::istringstream in("(1.000000) can0 001#\n" + std::string(CandumpReader::kMaxLineLength + 10, 'y'));
  CandumpReader reader(in);
  CandumpRecord rec;
  ASSERT_EQ(reader.next(rec), CandumpReader::Status::frame);
  ASSERT_EQ(reader.next(rec), CandumpReader::Status::malformed);
  EXPECT_EQ(reader.error().fault, ParseFault::line_too_long);
  EXPECT_EQ(reader.next(rec), CandumpReader::Status::end);
}

TEST(CandumpReader, LineOfExactlyMaxLengthIsRead) {
  // A frame line padded with trailing blanks up to the limit is still a frame.
  std::string line = "(1.000000) can0 001#";
  line.resize(CandumpReader::kMaxLineLength, ' ');
  std::istringstream in(line + "\n" + line);
  CandumpReader reader(in);
  CandumpRecord rec;
  EXPECT_EQ(reader.next(rec), CandumpReader::Status::frame);
  EXPECT_EQ(reader.next(rec), CandumpReader::Status::frame);
  EXPECT_EQ(reader.next(rec), CandumpReader::Status::end);
}

TEST(CandumpReader, WriterOutputReadsBackAcrossChunkBoundaries) {
  std::mt19937_64 rng(7);
  std::vector<TimedFrame> frames;
  std::ostringstream out;
  CandumpWriter writer(out);
  for (int n = 0; n < 50000; ++n) {  // ~2.5 MB: dozens of 64 KiB chunks
    frames.push_back(random_frame(rng));
    ASSERT_EQ(writer.write(frames.back(), "can0", Direction::rx), FormatFault::none);
  }
  ASSERT_TRUE(writer.flush());
  EXPECT_EQ(writer.lines_written(), frames.size());

  std::istringstream in(out.str());
  CandumpReader reader(in);
  CandumpRecord rec;
  for (const TimedFrame& tf : frames) {
    ASSERT_EQ(reader.next(rec), CandumpReader::Status::frame) << reader.error_message();
    ASSERT_EQ(rec.frame.frame, tf.frame);
    ASSERT_EQ(rec.frame.t_ns, tf.t_ns);
  }
  EXPECT_EQ(reader.next(rec), CandumpReader::Status::end);
}

// A stream buffer that fails after its first bytes, like a disk read error.
class FailingBuf : public std::streambuf {
 public:
  explicit FailingBuf(std::string head) : head_(std::move(head)) {
    setg(head_.data(), head_.data(), head_.data() + head_.size());
  }

 protected:
  int_type underflow() override { throw std::runtime_error("EIO"); }

 private:
  std::string head_;
};

TEST(CandumpReader, StreamFailureIsReadFailedNotEndAndNeverYieldsTheTruncatedLine) {
  // 4000 lines of 21 bytes: the first 64 KiB chunk holds 3120 whole lines and the start of
  // line 3121; the read of the next chunk fails. That partial line must not become a frame.
  const std::string line = "(1.000000) can0 001#\n";
  std::string head;
  for (int n = 0; n < 4000; ++n) head += line;
  FailingBuf buf(head);
  std::istream in(&buf);
  CandumpReader reader(in);
  CandumpRecord rec;
  const std::size_t whole_lines = CandumpReader::kChunkBytes / line.size();
  for (std::size_t n = 0; n < whole_lines; ++n) {
    ASSERT_EQ(reader.next(rec), CandumpReader::Status::frame) << n;
  }
  EXPECT_EQ(reader.next(rec), CandumpReader::Status::read_failed);
  EXPECT_EQ(reader.error_message().rfind("cannot read 'input' after line " + std::to_string(whole_lines) + ": ", 0), 0u)
      << reader.error_message();
  EXPECT_EQ(reader.next(rec), CandumpReader::Status::read_failed);
}

TEST(CandumpReader, OpenMissingFileNamesPathAndReason) {
  try {
    CandumpReader::open("/nonexistent/dir/drive.log");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "cannot open candump log '/nonexistent/dir/drive.log' for reading: No such file or directory");
  }
}

// The reader parses a `candump -L` line in one pass straight from its buffer; every line it
// does not take there goes to the general parser. Whatever path a line takes, the result is the
// general parser's (a trailing blank sends a line to the general path).
/// Lines the one-pass reader must read as the general parser does: the data and the interface
/// are tested eight bytes at a time, so each neighbour of a digit range is among them.
const std::vector<std::string>& one_pass_lines() {
  static const std::vector<std::string> lines = {
      "(1700000000.000400) can0 076#A00F00001C000000",  // the common line
      "(1700000000.000400) can0 076#a00f00001c000000",  // lower case
      "(1.000000) can0 065#0011",                       // short seconds
      "(0000000001.000000) can0 065#",                  // zero-padded seconds, no data
      "(9223372035.999999) can0 7FF#00",                // the largest seconds
      "(9223372036.000000) can0 065#00",                // out of range
      "(12345678901.000000) can0 065#00",               // 11 digits
      "(1700000000.00040) can0 076#00",                 // 5 fraction digits
      "(1700000000.0004000) can0 076#00",               // 7 fraction digits
      "(1700000000.00a400) can0 076#00",                // a letter in the fraction
      "(17000a0000.000400) can0 076#00",                // a letter in the seconds
      "(.000400) can0 076#00",                          // no seconds
      // The fraction ".UUUUUU)" is tested as one word: each neighbour of '.', a digit and ')'.
      "(1700000000,000400) can0 076#00", "(1700000000/000400) can0 076#00",
      "(1700000000.0004/0) can0 076#00", "(1700000000.0004:0) can0 076#00",
      "(1700000000.000400( can0 076#00", "(1700000000.000400* can0 076#00",
      "(1700000000.\xB0" "0400) can0 076#00",            // '0' with the top bit set
      "(1700000000.000400) abcdefghijklmno 076#00",     // 15-character interface
      "(1700000000.000400) abcdefghijklmnop 076#00",    // 16 characters
      "(1700000000.000400)  can0 076#00",               // two blanks
      "(1700000000.000400) can0 800#00",                // id over 7FF
      "(1700000000.000400) can0 7G0#00",                // not hex
      "(1700000000.000400) can0 12345678#00",           // extended
      "(1700000000.000400) can0 076#0011223344556677",  // 8 bytes
      "(1700000000.000400) can0 076#001122334455667788",  // 9 bytes
      "(1700000000.000400) can0 076#001",               // odd digits
      "(1700000000.000400) can0 076#00G1",              // bad digit
      "(1700000000.000400) can0 076#00.11",             // separator
      "(1700000000.000400) can0 076#R",                 // remote
      "(1700000000.000400) can0 076#00 R",              // direction flag
      "(1700000000.000400) can0 076#00\r",              // CRLF
      // The data and the interface are tested eight bytes at a time: each neighbour of a digit
      // range, and bytes that would look like digits with a bit changed.
      "(1700000000.000400) can0 076#00112233445566",    // 7 bytes
      "(1700000000.000400) can0 076#0011223344556G",    // a letter past F in the second word
      "(1700000000.000400) can0 076#0/", "(1700000000.000400) can0 076#0:",
      "(1700000000.000400) can0 076#0@", "(1700000000.000400) can0 076#0G",
      "(1700000000.000400) can0 076#0`", "(1700000000.000400) can0 076#0g",
      "(1700000000.000400) can0 076#0\x15",            // 0x15 | 0x20 is '5'
      "(1700000000.000400) can0 076#0\xC1",            // 0xC1 & 0x7F is 'A'
      "(1700000000.000400) can0 076#aAbBcCdDeEfF0919",  // every letter, both cases
      "(1700000000.000400) ca\x1bn0 076#00",            // ESC in the interface
      "(1700000000.000400) can\xC3\xA9 076#00",          // UTF-8 in the interface
      "(1700000000.000400) a~ 076#00",                  // '~' is printable
  };
  return lines;
}

/// Reads `before` (whole frame lines), then `line` with enough lines after it that the reader
/// has a full window ahead, and expects what the general parser makes of `line`.
void expect_one_pass_agrees(const std::string& before, const std::string& line) {
  std::istringstream in(before + line + "\n" + std::string(200, '#') + "\n");
  CandumpReader reader(in);
  CandumpRecord got;
  for (std::size_t k = 0; k < static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n')); ++k) {
    ASSERT_EQ(reader.next(got), CandumpReader::Status::frame) << before;
  }
  const CandumpReader::Status st = reader.next(got);
  CandumpRecord want;
  ParseError why;
  const std::string general = line + " ";
  const LineKind kind = parse_candump_line(general, want, why);
  if (kind == LineKind::frame) {
    ASSERT_EQ(st, CandumpReader::Status::frame) << before << line;
    EXPECT_EQ(got.frame.t_ns, want.frame.t_ns) << before << line;
    EXPECT_EQ(got.frame.frame, want.frame.frame) << before << line;
    EXPECT_EQ(got.iface, want.iface) << before << line;
    EXPECT_EQ(got.direction, want.direction) << before << line;
    EXPECT_EQ(got.time_text, want.time_text) << before << line;
    CandumpRecord alone;
    ASSERT_EQ(parse_candump_line(line, alone, why), LineKind::frame) << line;
    EXPECT_EQ(alone.frame.t_ns, want.frame.t_ns) << line;
    EXPECT_EQ(alone.frame.frame, want.frame.frame) << line;
    EXPECT_EQ(alone.iface, want.iface) << line;
    EXPECT_EQ(alone.iface.data(), line.data() + (want.iface.data() - general.data())) << line;
    EXPECT_EQ(alone.time_text, want.time_text) << line;
    EXPECT_EQ(alone.time_text.data(), line.data() + (want.time_text.data() - general.data())) << line;
  } else {
    ASSERT_EQ(st, CandumpReader::Status::malformed) << before << line;
    EXPECT_EQ(reader.error().fault, why.fault) << before << line;
    EXPECT_EQ(reader.error().column, why.column) << before << line;
  }
}

TEST(CandumpReader, OnePassReadingAgreesWithTheGeneralParserOnEveryLine) {
  for (const std::string& line : one_pass_lines()) expect_one_pass_agrees("", line);
}

// next_frames (the frames of the lines ahead, for a caller that counts them) reads what next()
// reads, line for line, and leaves every line it does not take to next().
TEST(CandumpReader, FramesInRunsAreTheFramesNextReadsAndLeaveEveryOtherLineToIt) {
  std::string log;
  for (const std::string& line : one_pass_lines()) {
    log += "(1700000000.000400) can0 076#00\n" + line + "\n# a comment\n" + line + " \n";
  }
  log += "(1700000000.000400) can0 076#0011";  // the last line without its '\n'
  std::istringstream by_line(log);
  CandumpReader one(by_line);
  std::vector<std::pair<CandumpReader::Status, CanFrame>> want;
  CandumpRecord rec;
  for (CandumpReader::Status st; (st = one.next(rec)) != CandumpReader::Status::end;) {
    want.emplace_back(st, st == CandumpReader::Status::frame ? rec.frame.frame : CanFrame{});
  }
  std::istringstream in_runs(log);
  CandumpReader runs(in_runs);
  std::vector<std::pair<CandumpReader::Status, CanFrame>> got;
  std::array<CanFrame, 3> run;  // short runs: a run ends at the limit too
  std::size_t from_runs = 0;
  for (;;) {
    const std::size_t n = runs.next_frames(run.data(), run.size());
    for (std::size_t i = 0; i < n; ++i) got.emplace_back(CandumpReader::Status::frame, run[i]);
    from_runs += n;
    if (n != 0) continue;
    const CandumpReader::Status st = runs.next(rec);
    if (st == CandumpReader::Status::end) break;
    got.emplace_back(st, st == CandumpReader::Status::frame ? rec.frame.frame : CanFrame{});
  }
  EXPECT_GT(from_runs, one_pass_lines().size() / 2);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(got[i].first, want[i].first) << i;
    EXPECT_EQ(got[i].second, want[i].second) << i;
  }
  EXPECT_EQ(runs.lines_read(), one.lines_read());
  EXPECT_EQ(runs.frames_read(), one.frames_read());
  EXPECT_EQ(runs.lines_ignored(), one.lines_ignored());
  EXPECT_EQ(runs.lines_malformed(), one.lines_malformed());
}

// The reader remembers the seconds and the interface of the last line it read in one pass: a
// line that begins alike, or nearly so, reads as the general parser reads it all the same.
TEST(CandumpReader, OnePassReadingAgreesWithTheGeneralParserAfterALineThatBeganAlike) {
  const std::vector<std::string> befores = {
      "(1700000000.000400) can0 076#00\n",
      "(1700000000.999999) can0 076#00\n(1700000000.000000) can0 065#11\n",
      "(9223372035.000000) can0 7FF#00\n",
      "(1700000000.000400) abcdefg 076#00\n",          // the longest name remembered
      "(1700000000.000400) abcdefghijklmno 076#00\n",  // too long to remember
      "(1700000000.000400) abcdefghijklmn 076#00\n",
      "(1700000000.000400) a~ 076#00\n",
      "(1700000000.000400) ca 076#00\n",               // a prefix of can0
      "(1700000000.000400) can0x 076#00\n",            // can0 is a prefix of it
      "(1.000000) can0 065#0011\n",                    // short seconds are not remembered
  };
  for (const std::string& before : befores) {
    for (const std::string& line : one_pass_lines()) expect_one_pass_agrees(before, line);
    expect_one_pass_agrees(before, "(1700000000.000400) can 076#00");
    expect_one_pass_agrees(before, "(1700000000.000400) can00 076#00");
    expect_one_pass_agrees(before, "(1700000000.000400) abcdefgh 076#00");
    expect_one_pass_agrees(before, "(1700000001.000400) can0 076#00");
    expect_one_pass_agrees(before, "(0700000000.000400) can0 076#00");
  }
}

TEST(CandumpReader, OpeningADirectoryNamesItAndTheReason) {
  try {
    CandumpReader::open("/tmp");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "cannot open candump log '/tmp' for reading: Is a directory");
  }
}

TEST(CandumpReader, ReadErrorOnADescriptorNamesTheInputAndTheOsReason) {
  // A directory's descriptor fails every read with EISDIR.
  const int fd = ::open("/tmp", O_RDONLY | O_DIRECTORY);
  ASSERT_GE(fd, 0);
  {
    CandumpReader reader(fd, "somedir");
    CandumpRecord rec;
    EXPECT_EQ(reader.next(rec), CandumpReader::Status::read_failed);
    EXPECT_EQ(reader.error_message(), "cannot read 'somedir' after line 0: Is a directory");
  }
  ::close(fd);
}

TEST(CandumpReader, ReadsAFileThroughItsDescriptor) {
  const std::string path = ::testing::TempDir() + "candump_fd_read.log";
  {
    std::ofstream out(path);
    out << "(1.000000) can0 065#00\n  can0  066   [1]  04\n";
  }
  CandumpReader reader = CandumpReader::open(path);
  EXPECT_EQ(reader.name(), path);
  CandumpRecord rec;
  ASSERT_EQ(reader.next(rec), CandumpReader::Status::frame);
  EXPECT_EQ(rec.frame.frame.id, 0x065u);
  ASSERT_EQ(reader.next(rec), CandumpReader::Status::frame);
  EXPECT_EQ(rec.frame.frame, data_frame(0x066, {0x04}));
  EXPECT_EQ(reader.next(rec), CandumpReader::Status::end);
  std::remove(path.c_str());
}

// --- writer ----------------------------------------------------------------------------------

TEST(CandumpWriter, RefusedFramesAreCountedAndNotWritten) {
  std::ostringstream out;
  CandumpWriter writer(out);
  CanFrame bad = data_frame(0x900, {});
  EXPECT_EQ(writer.write({0, bad}, "can0"), FormatFault::invalid_frame);
  EXPECT_EQ(writer.write({0, data_frame(0x1, {})}, "can0"), FormatFault::none);
  EXPECT_EQ(writer.frames_refused(), 1u);
  EXPECT_EQ(writer.lines_written(), 1u);
  EXPECT_EQ(out.str(), "(0000000000.000000) can0 001#\n");
}

TEST(CandumpWriter, FileRoundTrip) {
  const std::string path = testing::TempDir() + "can_io_round_trip.log";
  {
    CandumpWriter w = CandumpWriter::open(path);
    EXPECT_EQ(w.write({1'000'000'000, data_frame(0x064, {1, 2})}, "can0", Direction::tx), FormatFault::none);
    EXPECT_EQ(w.write({1'000'020'000, data_frame(0x078, {3})}, "can0", Direction::rx), FormatFault::none);
    EXPECT_TRUE(w.flush());
    EXPECT_TRUE(w.good());
  }
  CandumpReader r = CandumpReader::open(path);
  CandumpRecord rec;
  ASSERT_EQ(r.next(rec), CandumpReader::Status::frame);
  EXPECT_EQ(rec.frame.frame, data_frame(0x064, {1, 2}));
  EXPECT_EQ(rec.direction, Direction::tx);
  ASSERT_EQ(r.next(rec), CandumpReader::Status::frame);
  EXPECT_EQ(rec.frame.t_ns, 1'000'020'000);
  EXPECT_EQ(r.next(rec), CandumpReader::Status::end);
  std::remove(path.c_str());
}

TEST(CandumpWriter, OpenInMissingDirectoryNamesPathAndReason) {
  try {
    CandumpWriter::open("/nonexistent/dir/out.log");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "cannot open candump log '/nonexistent/dir/out.log' for writing: No such file or directory");
  }
}

TEST(CandumpWriter, FailedStreamShowsInGood) {
  std::ostringstream out;
  out.setstate(std::ios::badbit);
  CandumpWriter writer(out);
  EXPECT_EQ(writer.write({0, data_frame(0x1, {})}, "can0"), FormatFault::none);
  EXPECT_FALSE(writer.good());
  EXPECT_FALSE(writer.flush());
  EXPECT_EQ(writer.lines_written(), 0u);
}

}  // namespace
}  // namespace ulc::can_io

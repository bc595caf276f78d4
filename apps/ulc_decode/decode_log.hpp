#pragma once
// The work of ulc_decode, as a library so tests and benchmarks can drive it: read a candump
// log, decode every frame with ulc::dbw, print one line per frame, count everything.
//
// Output per frame (stdout):
//   text:  "<t> <iface> <id> <Message>  NAME=value[unit] ... [FLAG FLAG]"
//          or "<t> <iface> <id> <Message|?>  ! <reason>" for a frame that does not decode
//   json:  {"t": <seconds>, "iface": "<name>", "id": <integer>, "name": "<message name>",
//           "signals": {"NAME": <number>, ...}}
//          or {"t": ..., "iface": ..., "id": ..., "name": "<message name>" | null,
//              "error": "<reason>"} for a frame that does not decode
// A malformed log line is not a frame: it is reported on the error stream with its line
// number and counted. The summary (per-message frame counts, rejection reasons, reserved-bit
// frames, the license VIN/date/MAC if seen) goes to the error stream at the end.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "can_io/candump.hpp"
#include "ulc/dbw/descriptors.hpp"
#include "ulc/dbw/license.hpp"
#include "ulc/dbw/signals.hpp"

namespace ulc::apps {

enum class OutputFormat : std::uint8_t {
  kText,  ///< one human-readable line per frame
  kJson,  ///< one JSON object per line
  kNone,  ///< no per-frame output (summary only)
};

/// Number of DecodeError values, for per-reason counters.
inline constexpr std::size_t kDecodeErrorCount = static_cast<std::size_t>(dbw::DecodeError::kReservedBitsSet) + 1;

struct DecodeLogSummary {
  std::uint64_t lines = 0;            ///< lines read
  std::uint64_t frames = 0;           ///< frame lines
  std::uint64_t decoded = 0;          ///< frames decoded into signals
  std::uint64_t ignored_lines = 0;    ///< blank or comment lines (not starting with '(')
  std::uint64_t malformed_lines = 0;  ///< lines that are not valid candump frames
  bool read_failed = false;           ///< the input reported an I/O error
  bool write_failed = false;          ///< writing a frame to the output failed; decoding stopped
  int write_errno = 0;                ///< errno of the failed write

  std::array<std::uint64_t, dbw::kDescriptors.size()> frames_per_message{};       ///< by descriptor
  std::array<std::uint64_t, dbw::kDescriptors.size()> undecodable_per_message{};  ///< by descriptor
  std::array<std::uint64_t, 2048> unknown_standard_ids{};  ///< frames of each unknown 11-bit id
  std::map<std::uint64_t, std::uint64_t> unknown_other_ids;  ///< the rest; key: id | extended << 32 | error << 33
  std::array<std::uint64_t, kDecodeErrorCount> rejected_by_reason{};
  std::uint64_t reserved_bits_frames = 0;  ///< decoded frames that had reserved bits set

  dbw::LicenseAssembler license;  ///< VIN, build date and MAC from the 0x07E pages seen
};

/// Reads `reader` to the end, printing each frame to `out` in `format` and each malformed line
/// to `err`. Returns the counts; does not print the summary. Stops at the first failed write
/// to `out` (write_failed, write_errno): output that cannot be written is not silently lost.
DecodeLogSummary decode_log(can_io::CandumpReader& reader, OutputFormat format, std::FILE* out, std::FILE* err);

/// Writes the summary of a run to `err` and flushes it; false when any write failed. VIN and
/// build-date bytes that are not printable ASCII are shown as \xNN, so no byte from the bus
/// reaches the terminal raw.
[[nodiscard]] bool print_summary(const DecodeLogSummary& summary, std::FILE* err);

/// `s` with every byte outside printable ASCII, and the backslash, written as \xNN.
std::string escaped(std::string_view s);

/// A frame opened by its message's frame rules (ulc/dbw/frame_rules.hpp), as the per-message
/// formatters print it.
struct OpenedFrame {
  std::size_t message = 0;      ///< kDescriptors index; kDescriptors.size() when no message has the id
  dbw::DecodeStatus status;     ///< why the frame does not decode, or ok with its reserved bits
  std::uint64_t payload = 0;    ///< the payload word (status ok)
  std::int64_t mode = dbw::kAnyMode;  ///< the mode field's value (status ok)
};

/// Opens `frame` as decode_signals would: true for a message's id (status: the message's
/// verdict), false for an error or extended frame or an unknown id (status says which).
bool open_frame(const CanFrame& frame, OpenedFrame& out);

/// std::to_chars(double)'s shortest text of the values it has printed, remembered by value:
/// the pedal fractions (1/65535 per LSB) have no short decimal form, and to_chars costs about
/// 230 instructions where a copy of the remembered text costs about 15. Direct-mapped, 4096
/// entries of 40 bytes (160 KiB, allocated once); a value that meets another in its entry
/// replaces it.
class ShortestMemo {
 public:
  ShortestMemo();
  /// Writes what std::to_chars(p, p + 32, v) writes (at most 24 characters, and up to 24 bytes
  /// of room used) and returns the end.
  char* put(char* p, double v);

 private:
  static constexpr int kEntryBits = 12;
  static constexpr std::size_t kEntries = std::size_t{1} << kEntryBits;
  struct Entry {
    std::uint64_t bits = 0;       ///< the value's bits
    std::array<char, 24> text{};  ///< its text (the longest double, -1.2345678901234567e-308, is 24)
    std::uint8_t len = 0;         ///< 0: empty
  };
  std::unique_ptr<Entry[]> entries_;
};

/// put_general6(p, n, den) remembered by (n, den): a pedal fraction's text costs about 175
/// instructions to make (two 64-bit divisions and the rounding check) and about 15 to copy.
/// Direct-mapped, 1024 entries of 32 bytes (32 KiB, allocated once); a pair that meets another
/// in its entry replaces it.
class General6Memo {
 public:
  General6Memo();
  /// What put_general6(p, n, den) writes and returns (nullptr, nothing written, when it gives
  /// up); up to 16 bytes of room used.
  char* put(char* p, std::int64_t n, std::int64_t den);

 private:
  static constexpr int kEntryBits = 10;
  static constexpr std::size_t kEntries = std::size_t{1} << kEntryBits;
  static constexpr std::uint8_t kEmpty = 0;      ///< len: nothing remembered
  static constexpr std::uint8_t kGaveUp = 0xFF;  ///< len: put_general6 returned nullptr
  struct Entry {
    std::int64_t n = 0;
    std::int64_t den = 0;
    std::array<char, 15> text{};  ///< put_general6's text (at most 13 characters)
    std::uint8_t len = kEmpty;
  };
  std::unique_ptr<Entry[]> entries_;
};

/// The remembered number texts the per-message formatters copy.
struct NumberMemos {
  ShortestMemo shortest;  ///< std::to_chars(double) by value
  General6Memo general6;  ///< put_general6 by (n, den)
};

/// Formats decoded (or rejected) frames as ulc_decode prints them, one line each without the
/// trailing newline: text() and json() return the length written into buf (at most
/// kMaxLine - 1; NUL-terminated). A log has thousands of lines a second: the text of the last
/// second seen is kept, so the seconds are formatted once per second of log.
inline constexpr std::size_t kMaxLine = 2048;
class LineFormatter {
 public:
  std::size_t text(const can_io::CandumpRecord& record, const dbw::FrameSignals& signals, char (&buf)[kMaxLine]);
  std::size_t json(const can_io::CandumpRecord& record, const dbw::FrameSignals& signals, char (&buf)[kMaxLine]);
  /// The same lines for a frame that decodes, written straight from its payload by its
  /// message's formatter (made when compiling from the message's description): no listing.
  /// Return 0, writing nothing, for a frame that does not decode or a License page (its
  /// characters are printed as runs from the listing): print those from decode_signals.
  std::size_t text(const can_io::CandumpRecord& record, const OpenedFrame& frame, char (&buf)[kMaxLine]);
  std::size_t json(const can_io::CandumpRecord& record, const OpenedFrame& frame, char (&buf)[kMaxLine]);

 private:
  /// "1700000000.000400": the record's time in seconds, microseconds as candump writes them.
  char* put_time(char* p, std::int64_t t_ns);
  /// The same for a record: its time_text copied when it is that text (no leading zero; the
  /// 9- and 10-digit seconds of candump -L), else put_time(p, record.frame.t_ns).
  char* put_time(char* p, const can_io::CandumpRecord& record);

  /// "\"can0\"": the interface name (at most 15 characters) as a JSON string.
  char* put_iface_json(char* p, std::string_view iface);

  /// The start (ns) of the second second_text_ holds; at first 3 * 2^62, which no |t_ns| is
  /// within a second of.
  std::uint64_t second_start_ = std::uint64_t{3} << 62;
  std::array<char, 32> second_text_{};   ///< its decimal digits (at most 10: |t_ns| <= 2^63)
  std::size_t second_len_ = 0;
  bool iface_known_ = false;             ///< iface_ and iface_json_ hold an interface
  std::array<char, 16> iface_{};         ///< the interface iface_json_ holds
  std::size_t iface_len_ = 0;
  std::array<char, 96> iface_json_{};    ///< it quoted and escaped: at most 2 + 6 * 15 characters
  std::size_t iface_json_len_ = 0;
  std::unique_ptr<NumberMemos> memo_ = std::make_unique<NumberMemos>();  ///< for the per-message formatters
};

/// Writes n / den as std::to_chars(double(n) / double(den), std::chars_format::general, 6)
/// does (what the text form prints for a pedal fraction), from the integers alone, and returns
/// the end; nullptr (nothing written) when it cannot be sure of the same text: a value within
/// the double's error of a rounding tie, |n| or den at or over 2^53, or den <= 0. Writes at
/// most 13 characters.
char* put_general6(char* p, std::int64_t n, std::int64_t den);

}  // namespace ulc::apps

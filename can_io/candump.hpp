#pragma once
// candump log files (can-utils `candump -L` / `candump -l`, replayed by `canplayer`):
//
//   (1699999999.123456) can0 065#0011223344556677
//   (1699999999.123500) can0 12345678#R
//   (1699999999.123600) can0 065#00.11.22 T
//
// One line per frame: "(SECONDS.MICROSECONDS)", the interface name, the frame in cansend
// syntax, and an optional direction flag (R received, T transmitted by this host) that
// `candump -x` appends.
//
// The reader also takes the form plain `candump can0` prints on a terminal, with or without
// the timestamp of `candump -ta` / `-td` / `-tz`:
//
//     can0  065   [8]  00 11 22 33 44 55 66 77
//     (1699999999.123456)  can0  065   [8]  00 11 22 33 44 55 66 77
//     can0  12345678   [2]  remote request
//
// the id as 3 or 8 hex digits, the length in brackets and exactly that many bytes (or "remote
// request"). A line without a timestamp gets t_ns = 0; with -td the time is the delta the line
// says. Other lines not beginning with '(' are not frames: canplayer skips them (candump itself
// writes "DROPCOUNT: ..." lines), and so do we, counting them.
//
// Accepted frame syntax (classic CAN only; see docs/can_io.md for the full grammar):
//   III#DD..        standard id, exactly 3 hex digits, <= 7FF; 0..8 data bytes as hex pairs,
//                   upper or lower case, optionally separated by single '.' between bytes
//   XXXXXXXX#DD..   extended id, exactly 8 hex digits, <= 1FFFFFFF
//   2XXXXXXX#DD..   an error frame: the 8-digit value has CAN_ERR_FLAG (0x20000000) set;
//                   CanFrame::error = true, CanFrame::id = the 29-bit error class
//   III#R, III#R5   remote frame, optional length digit 0..8 ('r' is accepted too)
//   III#            no data (len 0)
// Rejected, never half-parsed: CAN FD ("##"), raw DLC suffixes ("_9"), ids of other widths,
// 3-digit ids over 7FF, 8-digit values with bit 30/31 set, odd hex digits, more than 8 bytes,
// timestamps without exactly 6 fraction digits, interface names over 15 characters (IFNAMSIZ-1)
// or with a character outside printable ASCII (control characters such as ESC would reach a
// terminal), and any text after the frame other than the direction flag.
//
// Real-time and speed: parse_candump_line and format_candump_line are pure, noexcept and
// allocate nothing. CandumpReader reads in 64 KiB chunks and allocates only at construction;
// a line exactly as `candump -L` writes it is parsed in one pass straight from the chunk (its
// end found by parsing it), every other line by the general parser. next_frames gives the
// frames of such lines in runs, without their times and interfaces, to a caller that counts.

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ulc/common/can_frame.hpp"

namespace ulc::can_io {

/// The direction flag `candump -x` appends: T = sent by the logging host, R = received.
enum class Direction : std::uint8_t { unspecified, rx, tx };

/// What one log line says.
struct CandumpRecord {
  TimedFrame frame;        ///< t_ns = the log timestamp (seconds since the epoch, usually) in ns
  std::string_view iface;  ///< interface name; points into the parsed text
  Direction direction = Direction::unspecified;
  /// The timestamp as the line wrote it between its parentheses, "1699999999.123456" (the
  /// seconds' digits as written, leading zeros kept); empty for a line without one. Points
  /// into the parsed text, as iface does.
  std::string_view time_text;
};

/// Why a line was rejected.
enum class ParseFault : std::uint8_t {
  none,
  bad_timestamp,              ///< not "(DIGITS.DIGITS)"
  timestamp_fraction_digits,  ///< fraction is not exactly 6 digits (microseconds)
  timestamp_out_of_range,     ///< seconds beyond what int64 nanoseconds can hold
  missing_interface,          ///< nothing after the timestamp
  interface_too_long,         ///< more than 15 characters (IFNAMSIZ - 1)
  missing_frame,              ///< nothing after the interface name
  bad_id,                     ///< id is not 3 or 8 hex digits followed by '#'
  standard_id_over_7ff,       ///< 3-digit id > 0x7FF
  id_flag_bits,               ///< 8-digit value with bit 30 or 31 set
  can_fd_unsupported,         ///< "##": a CAN FD frame
  bad_remote_length,          ///< after 'R' something other than one digit 0..8
  remote_error_frame,         ///< error-flagged id with 'R'
  bad_data_digit,             ///< a data character that is not a hex digit
  odd_data_digits,            ///< the last data byte has one hex digit only
  data_over_8_bytes,          ///< more than 8 data bytes
  misplaced_separator,        ///< '.' not between two bytes
  raw_dlc_unsupported,        ///< "_X" DLC suffix (len8_dlc) is not representable in CanFrame
  trailing_text,              ///< text after the frame other than a lone R or T flag
  bad_interface_char,         ///< interface name with a blank-free but non-printable character
  bad_plain_length,           ///< plain candump form: not "[0]".."[8]" after the id
  plain_data_mismatch,        ///< plain candump form: bytes not as many as "[n]" says
  line_too_long,              ///< (reader only) a line longer than CandumpReader::kMaxLineLength
};

/// A sentence naming what was expected. Static storage; never null.
const char* describe(ParseFault fault) noexcept;

/// Where and why a line was rejected.
struct ParseError {
  ParseFault fault = ParseFault::none;
  std::uint32_t column = 0;  ///< 1-based column of the offending character
};

enum class LineKind : std::uint8_t {
  frame,      ///< `out` holds the frame
  ignored,    ///< blank, or not beginning with '(' (after leading whitespace): not a frame line
  malformed,  ///< `why` says what is wrong; `out` is left unspecified, do not use it
};

/// Parses one line (without or with its trailing '\n' / "\r\n"). Leading and trailing blanks
/// are accepted. Pure, noexcept, no allocation; `out.iface` points into `line`.
LineKind parse_candump_line(std::string_view line, CandumpRecord& out, ParseError& why) noexcept;

/// Longest line format_candump_line writes, including the '\n'.
inline constexpr std::size_t kCandumpLineMax = 72;

/// Why a frame could not be written.
enum class FormatFault : std::uint8_t {
  none,
  invalid_frame,     ///< check_frame() fails (see frame_check.hpp)
  negative_time,     ///< t_ns < 0: candump has no sign
  bad_interface,     ///< empty, over 15 characters, or not printable ASCII without blanks
};

const char* describe(FormatFault fault) noexcept;

/// Writes "(SSSSSSSSSS.UUUUUU) IFACE FRAME[ R|T]\n" into buf as `candump -L` does (seconds
/// zero-padded to 10 digits, microseconds truncated from t_ns, hex upper case, remote length
/// written as R<n> when n > 0). Returns the length written, or 0 and sets `why`.
std::size_t format_candump_line(const TimedFrame& f, std::string_view iface, Direction dir,
                                char (&buf)[kCandumpLineMax], FormatFault& why) noexcept;

/// What the last line CandumpReader parsed in one pass began with, so that the next line that
/// begins alike is not parsed again there: the ten digits of its seconds and their value, and
/// its interface name with the blank after it (a name of at most 7 characters).
struct CandumpLineCache {
  std::uint64_t sec_head = 0x3030303030303030U;  ///< the first eight digits, "00000000"
  std::uint16_t sec_tail = 0x3030U;              ///< the last two, "00"
  std::uint64_t sec = 0;                         ///< their value
  std::uint64_t iface_word = 1;                  ///< the name and ' ', first byte lowest
  std::uint64_t iface_mask = 0;                  ///< its bytes; 0: none (1 & 0 never matches)
  std::size_t iface_len = 0;
};

/// Reads a candump log frame by frame. The stream is read in chunks; `next` allocates nothing.
///
///   CandumpReader r = CandumpReader::open("drive.log");
///   CandumpRecord rec;
///   for (;;) {
///     auto s = r.next(rec);
///     if (s == CandumpReader::Status::end) break;
///     if (s == CandumpReader::Status::malformed) { report(r.error_message()); continue; }
///     if (s == CandumpReader::Status::read_failed) { report(r.error_message()); break; }
///     use(rec);  // rec.iface is valid until the next call to next()
///   }
///
/// After a malformed line the caller may go on: the next call reads the following line.
class CandumpReader {
 public:
  static constexpr std::size_t kMaxLineLength = 4096;  ///< longer lines are rejected
  static constexpr std::size_t kChunkBytes = std::size_t{64} * 1024;

  enum class Status : std::uint8_t { frame, malformed, end, read_failed };

  /// Reads from `in`, which must outlive the reader; `name` names it in error messages.
  explicit CandumpReader(std::istream& in, std::string name = "input");
  /// Reads from the open descriptor `fd` (not closed by the reader), e.g. 0 for stdin.
  CandumpReader(int fd, std::string name);
  /// Opens a file. Throws std::runtime_error naming the path and the OS reason if it cannot
  /// (a directory is refused here, not at the first read).
  static CandumpReader open(const std::string& path);

  CandumpReader(CandumpReader&&) noexcept;
  CandumpReader& operator=(CandumpReader&&) noexcept;
  CandumpReader(const CandumpReader&) = delete;
  CandumpReader& operator=(const CandumpReader&) = delete;
  ~CandumpReader();

  /// The next frame. On `malformed`, error()/error_message() describe the line; on `end`
  /// the input is exhausted; on `read_failed` the stream reported an I/O error.
  Status next(CandumpRecord& out) noexcept;

  /// For a caller that counts frames and reads neither their times nor their interfaces
  /// (ulc_decode --summary-only): up to `max` frames of the lines ahead, each checked as next()
  /// checks it, its time and interface not kept. Stops before a line that next() must read (any
  /// other form, a malformed or ignored line, the end of what is buffered) and returns the
  /// count; 0 means: call next(). Counted in lines_read() and frames_read() as next() counts.
  /// out[count] (when count < max) may have been written.
  std::size_t next_frames(CanFrame* out, std::size_t max) noexcept;

  /// The last malformed line: its 1-based number and what was wrong.
  std::uint64_t error_line() const noexcept { return error_line_; }
  const ParseError& error() const noexcept { return error_; }
  /// "line 12, column 21: <describe(fault)>"; for read_failed,
  /// "cannot read 'NAME' after line N: <OS reason>".
  std::string error_message() const;
  /// The name given at construction (the path for open()).
  const std::string& name() const noexcept { return name_; }

  std::uint64_t lines_read() const noexcept { return line_no_; }
  std::uint64_t frames_read() const noexcept { return frames_; }
  std::uint64_t lines_ignored() const noexcept { return ignored_; }
  std::uint64_t lines_malformed() const noexcept { return malformed_; }

 private:
  CandumpReader(int fd, std::string name, bool owned);
  /// next() for a line the one-pass scan does not take: out of line, so that the scan's
  /// path saves and restores no more registers than it uses.
  [[gnu::noinline]] Status next_general(CandumpRecord& out) noexcept;
  bool next_line(std::string_view& line, bool& too_long) noexcept;
  bool fill() noexcept;

  std::vector<char> buf_;
  std::size_t begin_ = 0;  ///< unconsumed bytes are buf_[begin_, end_)
  std::size_t end_ = 0;
  bool eof_ = false;
  bool read_error_ = false;
  bool read_failed_reported_ = false;  ///< the last non-frame status was read_failed
  std::uint64_t line_no_ = 0;
  std::uint64_t frames_ = 0;
  std::uint64_t ignored_ = 0;
  std::uint64_t malformed_ = 0;
  std::uint64_t error_line_ = 0;
  ParseError error_{};
  CandumpLineCache cache_{};
  /// A descriptor, closed on destruction when owned; moves hand the ownership over.
  struct Fd {
    int fd = -1;
    bool owned = false;
    Fd() = default;
    Fd(int d, bool own) noexcept : fd(d), owned(own) {}
    Fd(Fd&& o) noexcept;
    Fd& operator=(Fd&& o) noexcept;
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;
    ~Fd();
  };

  std::istream* in_ = nullptr;  ///< the stream, or nullptr when reading fd_
  Fd fd_;
  std::string name_;
  int read_errno_ = 0;  ///< errno of the failed read; 0 if the stream gave none
};

/// Writes a candump log that canplayer replays. Never throws on write; a refused frame is
/// counted and nothing is written for it; stream failures show in good().
class CandumpWriter {
 public:
  /// Writes to `out`, which must outlive the writer.
  explicit CandumpWriter(std::ostream& out) noexcept;
  /// Creates or truncates a file. Throws std::runtime_error naming the path and the OS reason.
  static CandumpWriter open(const std::string& path);

  CandumpWriter(CandumpWriter&&) noexcept;
  CandumpWriter& operator=(CandumpWriter&&) noexcept;
  CandumpWriter(const CandumpWriter&) = delete;
  CandumpWriter& operator=(const CandumpWriter&) = delete;
  ~CandumpWriter();

  /// Appends one line. Returns why the frame was refused (nothing written, frames_refused()
  /// counts it), or none; a failing stream is reported by good(), not here.
  FormatFault write(const TimedFrame& f, std::string_view iface,
                    Direction dir = Direction::unspecified) noexcept;
  /// Flushes the stream; false if the stream has failed.
  bool flush() noexcept;
  /// False once any write or flush to the stream has failed.
  bool good() const noexcept;

  std::uint64_t lines_written() const noexcept { return written_; }
  std::uint64_t frames_refused() const noexcept { return refused_; }

 private:
  explicit CandumpWriter(std::unique_ptr<std::ostream> owned) noexcept;

  std::unique_ptr<std::ostream> owned_;
  std::ostream* out_;
  std::uint64_t written_ = 0;
  std::uint64_t refused_ = 0;
};

}  // namespace ulc::can_io

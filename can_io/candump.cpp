#include "can_io/candump.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#if defined(__SSE2__) && defined(__x86_64__)
#include <emmintrin.h>
#endif

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <istream>
#include <ostream>
#include <stdexcept>

#include "can_io/frame_check.hpp"

namespace ulc::can_io {
namespace {

constexpr std::int64_t kNsPerSec = 1'000'000'000;
constexpr std::int64_t kNsPerUs = 1'000;
// INT64_MAX ns is 9223372036.854775807 s; below this every 6-digit fraction fits.
constexpr std::uint64_t kMaxSeconds = 9'223'372'035;
constexpr std::size_t kMaxIfaceLen = 15;  // IFNAMSIZ - 1
constexpr std::uint32_t kErrFlag = 0x20000000U;  // CAN_ERR_FLAG in the 8-digit id
constexpr std::uint32_t kEffRtrFlags = 0xC0000000U;  // CAN_EFF_FLAG | CAN_RTR_FLAG

// 0..15 for a hex digit, -1 otherwise.
constexpr std::array<std::int8_t, 256> make_hex_table() {
  std::array<std::int8_t, 256> t{};
  for (auto& v : t) v = -1;
  for (int c = '0'; c <= '9'; ++c) t[static_cast<std::size_t>(c)] = static_cast<std::int8_t>(c - '0');
  for (int c = 'a'; c <= 'f'; ++c) t[static_cast<std::size_t>(c)] = static_cast<std::int8_t>(c - 'a' + 10);
  for (int c = 'A'; c <= 'F'; ++c) t[static_cast<std::size_t>(c)] = static_cast<std::int8_t>(c - 'A' + 10);
  return t;
}
constexpr std::array<std::int8_t, 256> kHex = make_hex_table();

inline int hex_value(char c) noexcept { return kHex[static_cast<unsigned char>(c)]; }
inline bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }
inline bool is_blank(char c) noexcept {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

// Parses the cansend-syntax frame in line[b, e) into f. Columns in `why` index `line`.
bool parse_frame_token(std::string_view line, std::size_t b, std::size_t e, CanFrame& f,
                       ParseError& why) noexcept {
  auto fail = [&why](ParseFault fault, std::size_t index) {
    why.fault = fault;
    why.column = static_cast<std::uint32_t>(index + 1);
    return false;
  };
  const std::size_t n = e - b;
  std::size_t digits = 0;
  if (n >= 4 && line[b + 3] == '#') {
    digits = 3;
  } else if (n >= 9 && line[b + 8] == '#') {
    digits = 8;
  } else {
    return fail(ParseFault::bad_id, b);
  }
  std::uint32_t value = 0;
  for (std::size_t k = 0; k < digits; ++k) {
    const int h = hex_value(line[b + k]);
    if (h < 0) return fail(ParseFault::bad_id, b + k);
    value = (value << 4) | static_cast<std::uint32_t>(h);
  }
  f = CanFrame{};
  if (digits == 3) {
    if (value > kStandardIdMax) return fail(ParseFault::standard_id_over_7ff, b);
    f.id = value;
  } else if ((value & kEffRtrFlags) != 0) {
    return fail(ParseFault::id_flag_bits, b);
  } else if ((value & kErrFlag) != 0) {
    f.error = true;
    f.id = value & kExtendedIdMax;
  } else {
    f.extended = true;
    f.id = value;
  }

  std::size_t j = b + digits + 1;
  if (j == e) return true;  // "123#": no data
  if (line[j] == '#') return fail(ParseFault::can_fd_unsupported, j);
  if (line[j] == 'R' || line[j] == 'r') {
    if (f.error) return fail(ParseFault::remote_error_frame, j);
    f.remote = true;
    ++j;
    if (j == e) return true;
    if (line[j] >= '0' && line[j] <= '8') {
      f.len = static_cast<std::uint8_t>(line[j] - '0');
      ++j;
      if (j == e) return true;
    }
    return fail(line[j] == '_' ? ParseFault::raw_dlc_unsupported : ParseFault::bad_remote_length, j);
  }

  bool after_separator = false;
  while (j < e) {
    const char c = line[j];
    if (c == '.') {
      if (f.len == 0 || after_separator || j + 1 == e) return fail(ParseFault::misplaced_separator, j);
      after_separator = true;
      ++j;
      continue;
    }
    if (c == '_') return fail(ParseFault::raw_dlc_unsupported, j);
    const int hi = hex_value(c);
    if (hi < 0) return fail(ParseFault::bad_data_digit, j);
    if (f.len == kMaxDataLen) return fail(ParseFault::data_over_8_bytes, j);
    if (j + 1 == e || line[j + 1] == '.' || line[j + 1] == '_') {
      return fail(ParseFault::odd_data_digits, j);
    }
    const int lo = hex_value(line[j + 1]);
    if (lo < 0) return fail(ParseFault::bad_data_digit, j + 1);
    f.data[f.len++] = static_cast<std::uint8_t>((hi << 4) | lo);
    after_separator = false;
    j += 2;
  }
  return true;
}

char* put_fixed(char* p, std::uint64_t v, int width) noexcept {
  for (int k = width - 1; k >= 0; --k) {
    p[k] = static_cast<char>('0' + v % 10);
    v /= 10;
  }
  return p + width;
}

constexpr char kHexUpper[] = "0123456789ABCDEF";

char* put_hex(char* p, std::uint32_t v, int digits) noexcept {
  for (int k = digits - 1; k >= 0; --k) {
    p[k] = kHexUpper[v & 0xF];
    v >>= 4;
  }
  return p + digits;
}

/// Printable ASCII without the blank: what an interface name may hold, here and in the writer.
/// Control characters (ESC starts terminal escape sequences) and bytes >= 0x80 (C1 controls)
/// never reach a terminal through a name.
inline bool iface_char(char c) noexcept {
  const auto u = static_cast<unsigned char>(c);
  return u > ' ' && u < 0x7f;
}

bool valid_iface(std::string_view iface) noexcept {
  if (iface.empty() || iface.size() > kMaxIfaceLen) return false;
  for (const char c : iface) {
    if (!iface_char(c)) return false;
  }
  return true;
}

inline bool is_hex_token(std::string_view line, std::size_t b, std::size_t e) noexcept {
  if (e - b != 3 && e - b != 8) return false;
  for (std::size_t k = b; k < e; ++k) {
    if (hex_value(line[k]) < 0) return false;
  }
  return true;
}

/// The plain `candump can0` form after the interface name: "ID   [N]  B0 B1 .. or
/// "ID   [N]  remote request". `b` is the id's first column; n the trimmed line length.
bool parse_plain_frame(std::string_view line, std::size_t b, std::size_t n, CanFrame& f,
                       ParseError& why) noexcept {
  auto fail = [&why](ParseFault fault, std::size_t index) {
    why.fault = fault;
    why.column = static_cast<std::uint32_t>(index + 1);
    return false;
  };
  std::size_t i = b;
  while (i < n && !is_blank(line[i])) ++i;
  const std::size_t digits = i - b;
  if (!is_hex_token(line, b, i)) return fail(ParseFault::bad_id, b);
  std::uint32_t value = 0;
  for (std::size_t k = b; k < i; ++k) value = (value << 4) | static_cast<std::uint32_t>(hex_value(line[k]));
  f = CanFrame{};
  if (digits == 3) {
    if (value > kStandardIdMax) return fail(ParseFault::standard_id_over_7ff, b);
    f.id = value;
  } else if ((value & kEffRtrFlags) != 0) {
    return fail(ParseFault::id_flag_bits, b);
  } else if ((value & kErrFlag) != 0) {
    f.error = true;
    f.id = value & kExtendedIdMax;
  } else {
    f.extended = true;
    f.id = value;
  }
  while (i < n && is_blank(line[i])) ++i;
  if (i + 3 > n || line[i] != '[' || line[i + 1] < '0' || line[i + 1] > '8' || line[i + 2] != ']') {
    return fail(ParseFault::bad_plain_length, i);
  }
  const auto len = static_cast<std::uint8_t>(line[i + 1] - '0');
  i += 3;
  if (i < n && !is_blank(line[i])) return fail(ParseFault::bad_plain_length, i);
  while (i < n && is_blank(line[i])) ++i;
  constexpr std::string_view kRemote = "remote request";
  if (line.substr(i, n - i) == kRemote) {
    if (f.error) return fail(ParseFault::remote_error_frame, i);
    f.remote = true;
    f.len = len;
    return true;
  }
  while (f.len < len) {
    if (i == n) return fail(ParseFault::plain_data_mismatch, i);
    const int hi = hex_value(line[i]);
    if (hi < 0) return fail(ParseFault::bad_data_digit, i);
    if (i + 1 == n || is_blank(line[i + 1])) return fail(ParseFault::odd_data_digits, i);
    const int lo = hex_value(line[i + 1]);
    if (lo < 0) return fail(ParseFault::bad_data_digit, i + 1);
    f.data[f.len++] = static_cast<std::uint8_t>((hi << 4) | lo);
    i += 2;
    if (i < n && !is_blank(line[i])) return fail(ParseFault::bad_data_digit, i);
    while (i < n && is_blank(line[i])) ++i;
  }
  if (i != n) return fail(hex_value(line[i]) >= 0 ? ParseFault::plain_data_mismatch : ParseFault::trailing_text, i);
  return true;
}

}  // namespace

const char* describe(ParseFault fault) noexcept {
  switch (fault) {
    case ParseFault::none:
      return "no fault";
    case ParseFault::bad_timestamp:
      return "timestamp must be (SECONDS.MICROSECONDS) followed by a blank";
    case ParseFault::timestamp_fraction_digits:
      return "timestamp fraction must have exactly 6 digits (microseconds)";
    case ParseFault::timestamp_out_of_range:
      return "timestamp seconds out of range (0..9223372035)";
    case ParseFault::missing_interface:
      return "missing interface name after the timestamp";
    case ParseFault::interface_too_long:
      return "interface name longer than 15 characters (IFNAMSIZ - 1)";
    case ParseFault::missing_frame:
      return "missing frame after the interface name";
    case ParseFault::bad_id:
      return "CAN id must be 3 (standard) or 8 (extended) hex digits followed by '#'";
    case ParseFault::standard_id_over_7ff:
      return "3-digit (standard) CAN id over 7FF";
    case ParseFault::id_flag_bits:
      return "8-digit CAN id has bit 30 or 31 set (allowed: up to 1FFFFFFF, or 2xxxxxxx for an error frame)";
    case ParseFault::can_fd_unsupported:
      return "CAN FD frame ('##') not supported: classic CAN only";
    case ParseFault::bad_remote_length:
      return "remote frame 'R' may be followed only by one length digit 0..8";
    case ParseFault::remote_error_frame:
      return "error frame (id 2xxxxxxx) cannot be a remote frame";
    case ParseFault::bad_data_digit:
      return "data must be hex digits 0-9, a-f, A-F";
    case ParseFault::odd_data_digits:
      return "data byte with one hex digit (bytes are two hex digits)";
    case ParseFault::data_over_8_bytes:
      return "more than 8 data bytes (classic CAN)";
    case ParseFault::misplaced_separator:
      return "'.' separator allowed only between two data bytes";
    case ParseFault::raw_dlc_unsupported:
      return "raw DLC suffix '_' not supported";
    case ParseFault::trailing_text:
      return "unexpected text after the frame (only a direction flag R or T may follow)";
    case ParseFault::bad_interface_char:
      return "interface name must be printable ASCII (no control characters)";
    case ParseFault::bad_plain_length:
      return "candump form 'can0  123   [2]  11 22' needs the length [0]..[8] after the id";
    case ParseFault::plain_data_mismatch:
      return "candump form 'can0  123   [2]  11 22' needs exactly as many bytes as [n] says";
    case ParseFault::line_too_long:
      return "line longer than 4096 characters";
  }
  return "unknown parse fault";
}

const char* describe(FormatFault fault) noexcept {
  switch (fault) {
    case FormatFault::none:
      return "no fault";
    case FormatFault::invalid_frame:
      return "frame is not a valid classic CAN frame";
    case FormatFault::negative_time:
      return "negative timestamp (candump times are unsigned)";
    case FormatFault::bad_interface:
      return "interface name must be 1..15 printable ASCII characters without blanks";
  }
  return "unknown format fault";
}

/// Eight bytes from p, the first in the lowest byte (the decimal and hex helpers below read
/// them as a little-endian word).
inline std::uint64_t load8(const char* p) noexcept {
  std::uint64_t v = 0;
  std::memcpy(&v, p, sizeof v);
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
  v = __builtin_bswap64(v);
#endif
  return v;
}

/// True when all eight bytes of v are '0'..'9'.
inline bool eight_digits(std::uint64_t v) noexcept {
  constexpr std::uint64_t kHigh = 0xF0F0F0F0F0F0F0F0U;
  constexpr std::uint64_t kThree = 0x3030303030303030U;
  return (v & kHigh) == kThree && ((v + 0x0606060606060606U) & kHigh) == kThree;
}

/// The eight decimal digits of v (first byte most significant) as a number: three multiplies
/// instead of eight (the SWAR reduction of simdjson / fast_float).
inline std::uint32_t eight_digits_value(std::uint64_t v) noexcept {
  constexpr std::uint64_t kMask = 0x000000FF000000FFU;
  constexpr std::uint64_t kMul1 = 100 + (std::uint64_t{1000000} << 32);
  constexpr std::uint64_t kMul2 = 1 + (std::uint64_t{10000} << 32);
  v -= 0x3030303030303030U;
  v = (v * 10) + (v >> 8);
  v = (((v & kMask) * kMul1) + (((v >> 16) & kMask) * kMul2)) >> 32;
  return static_cast<std::uint32_t>(v);
}

/// Writes v's bytes to p, the lowest first (load8's inverse).
inline void store8(std::uint8_t* p, std::uint64_t v) noexcept {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
  v = __builtin_bswap64(v);
#endif
  std::memcpy(p, &v, sizeof v);
}

// Sixteen characters at once (GCC/Clang vector extensions: SSE2 on x86-64, NEON on ARM).
// A comparison gives 0xFF in each byte where it holds; marks() reads those bytes as two words,
// the first character in the lowest byte of the first word, as load8 does.
using Bytes16 = std::uint8_t __attribute__((vector_size(16)));

inline Bytes16 load16(const char* p) noexcept {
  Bytes16 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <class Mask>
inline void marks(Mask m, std::uint64_t& first8, std::uint64_t& next8) noexcept {
  static_assert(sizeof m == 16, "sixteen byte marks");
  char bytes[16];
  std::memcpy(bytes, &m, sizeof bytes);
  first8 = load8(bytes);
  next8 = load8(bytes + 8);
}

/// The number of leading characters (0..16) left unmarked by a mask's two words.
inline std::size_t leading_unmarked(std::uint64_t first8, std::uint64_t next8) noexcept {
  if (first8 != 0) return static_cast<std::size_t>(__builtin_ctzll(first8)) / 8;
  if (next8 != 0) return 8 + static_cast<std::size_t>(__builtin_ctzll(next8)) / 8;
  return 16;
}

/// The number of interface-name characters (printable ASCII other than the blank, as
/// iface_char) at p before the first other byte; 16 when p[0..15] are all such characters.
inline std::size_t iface_length(const char* p) noexcept {
  const Bytes16 c = load16(p);
  std::uint64_t first8 = 0;
  std::uint64_t next8 = 0;
  marks(c - '!' >= 0x7F - '!', first8, next8);  // below '!' or from 0x7F: not in a name
  return leading_unmarked(first8, next8);
}

/// The data "DDDD..\n" at p: up to 16 hex digits (either case), then the '\n'. Writes the
/// bytes (those past the length zero) and returns the digit count, or -1 when p does not hold
/// an even count of digits followed by '\n'.
#if defined(__SSE2__) && defined(__x86_64__)
// SSE2 (every x86-64): unsigned comparisons as min-and-compare, the digit mask as one movemask,
// the pairs joined in their 16-bit lanes and packed to eight bytes at once: half the
// instructions of the portable form below.
inline int parse_data(const char* p, std::array<std::uint8_t, 8>& data) noexcept {
  const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
  const __m128i d = _mm_sub_epi8(c, _mm_set1_epi8('0'));
  const __m128i digit = _mm_cmpeq_epi8(_mm_min_epu8(d, _mm_set1_epi8(9)), d);  // d <= 9
  const __m128i l = _mm_sub_epi8(_mm_or_si128(c, _mm_set1_epi8(0x20)), _mm_set1_epi8('a'));
  const __m128i letter = _mm_cmpeq_epi8(_mm_min_epu8(l, _mm_set1_epi8(5)), l);  // a-f or A-F
  const auto hex = static_cast<unsigned>(_mm_movemask_epi8(_mm_or_si128(digit, letter)));  // 16 bits
  const auto count = static_cast<std::size_t>(__builtin_ctz(~hex));  // 0..16
  if (count % 2 != 0 || p[count] != '\n') return -1;
  // A digit's value is its low four bits, plus 9 for a letter (0x41 'A' -> 1 + 9); lane i of
  // the values is value[2i] | value[2i + 1] << 8, its low byte made value[2i] << 4 | value[2i + 1].
  const __m128i value = _mm_add_epi8(_mm_and_si128(c, _mm_set1_epi8(0x0F)), _mm_and_si128(letter, _mm_set1_epi8(9)));
  const __m128i pairs = _mm_or_si128(_mm_and_si128(_mm_slli_epi16(value, 4), _mm_set1_epi16(0xF0)), _mm_srli_epi16(value, 8));
  const auto bytes = static_cast<std::uint64_t>(_mm_cvtsi128_si64(_mm_packus_epi16(pairs, pairs)));
  const std::size_t len = count / 2;
  store8(data.data(), len == kMaxDataLen ? bytes : bytes & ((std::uint64_t{1} << (8 * len)) - 1));
  return static_cast<int>(count);
}
#else
/// Sixteen hex-digit values (one per byte, 0..15) as the eight bytes they spell, the first pair
/// in the lowest byte: byte i = value[2i] << 4 | value[2i + 1]. Each pair is joined in its
/// 16-bit lane at once; the lanes' low bytes are then gathered from the two words.
inline std::uint64_t pack_pairs(Bytes16 value) noexcept {
  using Lanes = std::uint16_t __attribute__((vector_size(16)));
  Lanes w;
  std::memcpy(&w, &value, sizeof w);
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
  const Lanes pairs = ((w >> 4) & 0xF0) | (w & 0x0F);  // w's lane i: value[2i] << 8 | value[2i + 1]
  constexpr unsigned kLow = 8;                        // a lane's low byte is its second
#else
  const Lanes pairs = ((w << 4) & 0xF0) | (w >> 8);  // w's lane i: value[2i] | value[2i + 1] << 8
  constexpr unsigned kLow = 0;
#endif
  std::uint64_t first8 = 0;
  std::uint64_t next8 = 0;
  marks(pairs, first8, next8);
  const auto gather = [](std::uint64_t b) {  // bytes 0, 2, 4, 6 to 0, 1, 2, 3
    b = (b | (b >> 8)) & 0x0000FFFF0000FFFFU;
    return (b | (b >> 16)) & 0x00000000FFFFFFFFU;
  };
  return gather(first8 >> kLow) | (gather(next8 >> kLow) << 32);
}

inline int parse_data(const char* p, std::array<std::uint8_t, 8>& data) noexcept {
  const Bytes16 c = load16(p);
  const auto digit = (c - '0') < 10;
  const auto letter = ((c | 0x20) - 'a') < 6;  // bit 5 set turns only A-F into a-f
  std::uint64_t first8 = 0;
  std::uint64_t next8 = 0;
  marks(~(digit | letter), first8, next8);
  const std::size_t count = leading_unmarked(first8, next8);
  if (count % 2 != 0 || p[count] != '\n') return -1;
  // A digit's value is its low four bits, plus 9 for a letter (0x41 'A' -> 1 + 9).
  const std::uint64_t bytes = pack_pairs((c & 0x0F) + (letter & 9));
  const std::size_t len = count / 2;
  store8(data.data(), len == kMaxDataLen ? bytes : bytes & ((std::uint64_t{1} << (8 * len)) - 1));
  return static_cast<int>(count);
}
#endif

/// How many bytes scan_canonical may read from its start.
constexpr std::size_t kCanonicalScan = 64;

/// The seconds "SSSSSSSSSS" (1 to 10 digits) at q as scan_canonical reads them: their value,
/// or false. Ten digits are remembered in `cache`; the same ten again are not parsed again.
inline bool scan_seconds(const char*& q, std::uint64_t& sec, CandumpLineCache& cache) noexcept {
  const std::uint64_t w = load8(q);
  std::uint16_t tail = 0;
  std::memcpy(&tail, q + 8, sizeof tail);  // byte order does not matter: compared only
  if (w == cache.sec_head && tail == cache.sec_tail) {
    sec = cache.sec;
    q += 10;
    return true;
  }
  sec = 0;
  if (eight_digits(w) && is_digit(q[8]) && is_digit(q[9])) {
    sec = std::uint64_t{eight_digits_value(w)} * 100 + static_cast<std::uint64_t>(q[8] - '0') * 10 +
          static_cast<std::uint64_t>(q[9] - '0');
    q += 10;
    if (sec > kMaxSeconds) return false;
    cache.sec_head = w;
    cache.sec_tail = tail;
    cache.sec = sec;
    return true;
  }
  int k = 0;
  for (; k < 11 && is_digit(q[k]); ++k) sec = sec * 10 + static_cast<std::uint64_t>(q[k] - '0');
  if (k == 0 || k > 10) return false;
  q += k;
  return sec <= kMaxSeconds;
}

/// The length of the interface name at q (printable ASCII other than the blank), followed by
/// a blank; 0 when there is none or it is longer than 15. A name of at most 7 characters is
/// remembered in `cache`, and the same name and blank again are found by one comparison.
inline std::size_t scan_iface(const char* q, CandumpLineCache& cache) noexcept {
  const std::uint64_t w = load8(q);
  if ((w & cache.iface_mask) == cache.iface_word) return cache.iface_len;
  const std::size_t len = iface_length(q);  // 16 when none of 16 bytes ends it
  if (len == 0 || len > kMaxIfaceLen || q[len] != ' ') return 0;
  if (len < 8) {
    cache.iface_mask = len == 7 ? ~std::uint64_t{0} : (std::uint64_t{1} << (8 * (len + 1))) - 1;
    cache.iface_word = w & cache.iface_mask;
    cache.iface_len = len;
  }
  return len;
}

/// True when the word w (first character lowest) is ".UUUUUU)": '.', six digits, ')'. Each
/// byte XOR what it should be: the digits become 0..9, '.' and ')' 0; then a per-byte add
/// carries into the byte's top bit exactly when it is over 9 (over 0 at the ends).
inline bool is_fraction(std::uint64_t w) noexcept {
  const std::uint64_t x = w ^ 0x293030303030302EU;  // ')' '0' x6 '.', the last byte highest
  constexpr std::uint64_t kOver = 0x7F7676767676767FU;
  constexpr std::uint64_t kTop = 0x8080808080808080U;
  return ((x | (x + kOver)) & kTop) == 0;  // a carry into the next byte only adds to a failure
}

/// One pass over a line exactly as `candump -L` writes it, "(SSSSSSSSSS.UUUUUU) IFACE
/// III#DD..\n": standard id, data, nothing else, ended by '\n'. Reads at most kCanonicalScan
/// bytes from p (the caller guarantees they are readable) and returns the position of the
/// '\n', or nullptr for anything else (other forms, blanks, flags, errors, '\r'): the general
/// parser then decides, so this accepts exactly what the general parser accepts, with the same
/// result. The longest line it accepts (10-digit seconds, 15-character interface, 8 bytes) is
/// 58 bytes with its '\n'. `cache` holds what the last line began with. The frame goes to
/// `frame`, the time to `t_ns`, the interface to `iface` (a caller that reads neither the time
/// nor the interface passes locals, and the inlined scan computes neither). When it returns
/// nullptr, `frame` may hold part of the line's data.
__attribute__((always_inline)) inline const char* scan_canonical(const char* p, CanFrame& frame, std::int64_t& t_ns,
                                                                 std::string_view& iface, CandumpLineCache& cache) noexcept {
  if (*p != '(') return nullptr;
  const char* q = p + 1;  // seconds
  std::uint64_t sec = 0;
  if (!scan_seconds(q, sec, cache)) return nullptr;
  const std::uint64_t w = load8(q);
  if (!is_fraction(w)) return nullptr;
  // The six digits with '0' in place of '.' and ')', as eight digits: ten times the microseconds.
  const std::uint64_t usec = eight_digits_value((w & 0x00FFFFFFFFFFFF00U) | 0x3000000000000030U) / 10;
  q += 8;
  if (*q++ != ' ') return nullptr;
  const char* const if_begin = q;
  const std::size_t if_len = scan_iface(q, cache);
  if (if_len == 0) return nullptr;
  q += if_len + 1;
  const int h0 = hex_value(q[0]);
  const int h1 = hex_value(q[1]);
  const int h2 = hex_value(q[2]);
  if ((h0 | h1 | h2) < 0 || h0 > 7 || q[3] != '#') return nullptr;
  q += 4;
  const int hex_count = parse_data(q, frame.data);  // the frame is written only from here on
  if (hex_count < 0) return nullptr;
  q += hex_count;
  frame.id = static_cast<std::uint32_t>((h0 << 8) | (h1 << 4) | h2);
  frame.len = static_cast<std::uint8_t>(hex_count / 2);
  frame.extended = false;
  frame.remote = false;
  frame.error = false;
  t_ns = static_cast<std::int64_t>(sec) * kNsPerSec + static_cast<std::int64_t>(usec) * kNsPerUs;
  iface = std::string_view(if_begin, if_len);
  return q;
}

/// scan_canonical into a record, written only when the line is one (a malformed line leaves
/// the caller's record as it was). The record's views point into `origin`, the line's text
/// from its first byte, of which the scanned bytes at p are a copy (or p itself).
__attribute__((always_inline)) inline const char* scan_canonical(const char* p, std::string_view origin, CandumpRecord& out,
                                                                 CandumpLineCache& cache) noexcept {
  CanFrame f;
  std::int64_t t_ns = 0;
  std::string_view iface;
  const char* const nl = scan_canonical(p, f, t_ns, iface, cache);
  if (nl == nullptr) return nullptr;
  out.frame.frame = f;
  out.frame.t_ns = t_ns;
  const auto iface_at = static_cast<std::size_t>(iface.data() - p);
  out.iface = std::string_view(origin.data() + iface_at, iface.size());
  out.direction = Direction::unspecified;
  out.time_text = std::string_view(origin.data() + 1, iface_at - 3);  // "S.UUUUUU" between '(' and ") "
  return nl;
}

/// scan_canonical on a line given alone (without or with its '\n'): copied into a padded
/// buffer so the scan never reads past it; the record's views point into `line`.
inline bool parse_canonical(std::string_view line, CandumpRecord& out) noexcept {
  if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
  if (line.size() >= kCanonicalScan - 1) return false;
  char buf[kCanonicalScan] = {};
  std::memcpy(buf, line.data(), line.size());
  buf[line.size()] = '\n';
  CandumpLineCache cache;
  return scan_canonical(buf, line, out, cache) == buf + line.size();
}

LineKind parse_candump_line(std::string_view line, CandumpRecord& out, ParseError& why) noexcept {
  if (parse_canonical(line, out)) {
    why = ParseError{};
    return LineKind::frame;
  }
  auto fail = [&why](ParseFault fault, std::size_t index) {
    why.fault = fault;
    why.column = static_cast<std::uint32_t>(index + 1);
    return LineKind::malformed;
  };
  std::size_t n = line.size();
  while (n > 0 && is_blank(line[n - 1])) --n;
  std::size_t i = 0;
  while (i < n && is_blank(line[i])) ++i;
  if (i == n) return LineKind::ignored;

  std::uint64_t sec = 0;
  std::uint64_t usec = 0;
  std::string_view time_text;
  if (line[i] == '(') {
    ++i;
    // (SECONDS.MICROSECONDS)
    const std::size_t sec_begin = i;
    while (i < n && is_digit(line[i])) {
      if (sec > kMaxSeconds) return fail(ParseFault::timestamp_out_of_range, sec_begin);
      sec = sec * 10 + static_cast<std::uint64_t>(line[i] - '0');
      ++i;
    }
    if (sec > kMaxSeconds) return fail(ParseFault::timestamp_out_of_range, sec_begin);
    if (i == sec_begin || i == n || line[i] != '.') return fail(ParseFault::bad_timestamp, i);
    ++i;
    const std::size_t frac_begin = i;
    while (i < n && is_digit(line[i])) {
      if (i - frac_begin < 6) usec = usec * 10 + static_cast<std::uint64_t>(line[i] - '0');
      ++i;
    }
    if (i == n || line[i] != ')') return fail(ParseFault::bad_timestamp, i);
    if (i - frac_begin != 6) return fail(ParseFault::timestamp_fraction_digits, frac_begin);
    time_text = line.substr(sec_begin, i - sec_begin);
    ++i;
    if (i == n) return fail(ParseFault::missing_interface, i);
    if (!is_blank(line[i])) return fail(ParseFault::bad_timestamp, i);
    while (i < n && is_blank(line[i])) ++i;
  } else {
    // No timestamp: a frame only in the plain candump form (third token "[n]"); anything else
    // is not a frame line, as canplayer sees it.
    std::size_t k = i;
    while (k < n && !is_blank(line[k])) ++k;
    while (k < n && is_blank(line[k])) ++k;
    const std::size_t id_begin = k;
    while (k < n && !is_blank(line[k])) ++k;
    const std::size_t id_end = k;
    while (k < n && is_blank(line[k])) ++k;
    if (k == n || line[k] != '[' || !is_hex_token(line, id_begin, id_end)) return LineKind::ignored;
  }

  // Interface name.
  const std::size_t if_begin = i;
  while (i < n && !is_blank(line[i])) {
    if (!iface_char(line[i])) return fail(ParseFault::bad_interface_char, i);
    ++i;
  }
  if (i - if_begin > kMaxIfaceLen) return fail(ParseFault::interface_too_long, if_begin);
  const std::string_view iface = line.substr(if_begin, i - if_begin);
  while (i < n && is_blank(line[i])) ++i;
  if (i == n) return fail(ParseFault::missing_frame, i);

  // Frame: cansend syntax "ID#DATA" (candump -L), or the plain form "ID  [N]  DATA".
  const std::size_t fr_begin = i;
  while (i < n && !is_blank(line[i])) ++i;
  std::size_t next = i;
  while (next < n && is_blank(line[next])) ++next;
  CanFrame frame;
  Direction dir = Direction::unspecified;
  if (next < n && line[next] == '[' && is_hex_token(line, fr_begin, i)) {
    if (!parse_plain_frame(line, fr_begin, n, frame, why)) return LineKind::malformed;
  } else {
    if (!parse_frame_token(line, fr_begin, i, frame, why)) return LineKind::malformed;
    i = next;
    // Optional direction flag, then nothing.
    if (i < n) {
      const bool lone = (i + 1 == n) || is_blank(line[i + 1]);
      if (lone && line[i] == 'R') {
        dir = Direction::rx;
      } else if (lone && line[i] == 'T') {
        dir = Direction::tx;
      } else {
        return fail(ParseFault::trailing_text, i);
      }
      ++i;
      while (i < n && is_blank(line[i])) ++i;
      if (i < n) return fail(ParseFault::trailing_text, i);
    }
  }

  out.frame.t_ns = static_cast<std::int64_t>(sec) * kNsPerSec + static_cast<std::int64_t>(usec) * kNsPerUs;
  out.frame.frame = frame;
  out.iface = iface;
  out.direction = dir;
  out.time_text = time_text;
  why = ParseError{};
  return LineKind::frame;
}

std::size_t format_candump_line(const TimedFrame& tf, std::string_view iface, Direction dir,
                                char (&buf)[kCandumpLineMax], FormatFault& why) noexcept {
  if (tf.t_ns < 0) {
    why = FormatFault::negative_time;
    return 0;
  }
  if (!valid_iface(iface)) {
    why = FormatFault::bad_interface;
    return 0;
  }
  const CanFrame& f = tf.frame;
  if (check_frame(f) != FrameFault::none) {
    why = FormatFault::invalid_frame;
    return 0;
  }
  char* p = buf;
  *p++ = '(';
  p = put_fixed(p, static_cast<std::uint64_t>(tf.t_ns / kNsPerSec), 10);
  *p++ = '.';
  p = put_fixed(p, static_cast<std::uint64_t>((tf.t_ns % kNsPerSec) / kNsPerUs), 6);
  *p++ = ')';
  *p++ = ' ';
  std::memcpy(p, iface.data(), iface.size());
  p += iface.size();
  *p++ = ' ';
  if (f.error) {
    p = put_hex(p, f.id | kErrFlag, 8);
  } else if (f.extended) {
    p = put_hex(p, f.id, 8);
  } else {
    p = put_hex(p, f.id, 3);
  }
  *p++ = '#';
  if (f.remote) {
    *p++ = 'R';
    if (f.len > 0) *p++ = static_cast<char>('0' + f.len);
  } else {
    for (std::uint8_t k = 0; k < f.len; ++k) {
      *p++ = kHexUpper[f.data[k] >> 4];
      *p++ = kHexUpper[f.data[k] & 0xF];
    }
  }
  if (dir != Direction::unspecified) {
    *p++ = ' ';
    *p++ = dir == Direction::tx ? 'T' : 'R';
  }
  *p++ = '\n';
  why = FormatFault::none;
  return static_cast<std::size_t>(p - buf);
}

// ---------------------------------------------------------------------------------------------
// CandumpReader

CandumpReader::CandumpReader(std::istream& in, std::string name)
    : buf_(kChunkBytes), in_(&in), name_(std::move(name)) {}

CandumpReader::CandumpReader(int fd, std::string name) : CandumpReader(fd, std::move(name), false) {}

CandumpReader::CandumpReader(int fd, std::string name, bool owned)
    : buf_(kChunkBytes), fd_(fd, owned), name_(std::move(name)) {}

CandumpReader::Fd::Fd(Fd&& o) noexcept : fd(o.fd), owned(o.owned) { o.owned = false; }

CandumpReader::Fd& CandumpReader::Fd::operator=(Fd&& o) noexcept {
  if (this != &o) {
    if (owned) ::close(fd);
    fd = o.fd;
    owned = o.owned;
    o.owned = false;
  }
  return *this;
}

CandumpReader::Fd::~Fd() {
  if (owned) ::close(fd);
}

CandumpReader::CandumpReader(CandumpReader&&) noexcept = default;
CandumpReader& CandumpReader::operator=(CandumpReader&&) noexcept = default;
CandumpReader::~CandumpReader() = default;

CandumpReader CandumpReader::open(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  int err = fd < 0 ? errno : 0;
  struct stat st {};
  if (fd >= 0 && ::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) err = EISDIR;
  if (err != 0) {
    if (fd >= 0) ::close(fd);
    throw std::runtime_error("cannot open candump log '" + path + "' for reading: " + std::strerror(err));
  }
  return CandumpReader(fd, path, true);
}

bool CandumpReader::fill() noexcept {
  if (begin_ > 0) {
    std::memmove(buf_.data(), buf_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  std::size_t got = 0;
  if (in_ == nullptr) {
    for (;;) {
      const ssize_t r = ::read(fd_.fd, buf_.data() + end_, buf_.size() - end_);
      if (r >= 0) {
        got = static_cast<std::size_t>(r);
        break;
      }
      if (errno == EINTR) continue;
      read_errno_ = errno;
      read_error_ = true;
      break;
    }
  } else {
    errno = 0;
    try {
      in_->read(buf_.data() + end_, static_cast<std::streamsize>(buf_.size() - end_));
      got = static_cast<std::size_t>(in_->gcount());
      if (in_->bad()) {
        read_error_ = true;
        read_errno_ = errno;
      }
    } catch (...) {  // only if the caller enabled stream exceptions
      read_error_ = true;
    }
  }
  end_ += got;
  if (got == 0 || read_error_) eof_ = true;
  return got > 0;
}

bool CandumpReader::next_line(std::string_view& line, bool& too_long) noexcept {
  for (;;) {
    const char* base = buf_.data();
    const void* nl = std::memchr(base + begin_, '\n', end_ - begin_);
    if (nl != nullptr) {
      const auto pos = static_cast<std::size_t>(static_cast<const char*>(nl) - base);
      line = std::string_view(base + begin_, pos - begin_);
      begin_ = pos + 1;
      ++line_no_;
      too_long = line.size() > kMaxLineLength;
      return true;
    }
    if (end_ - begin_ > kMaxLineLength) {
      // Report the overlong line now, then drop everything up to its end.
      ++line_no_;
      too_long = true;
      for (;;) {
        begin_ = end_ = 0;
        if (eof_ || !fill()) return true;
        const void* end_nl = std::memchr(buf_.data(), '\n', end_);
        if (end_nl != nullptr) {
          begin_ = static_cast<std::size_t>(static_cast<const char*>(end_nl) - buf_.data()) + 1;
          return true;
        }
      }
    }
    if (eof_) {
      // A tail without '\n' is the last line of a complete input, but after a read error it
      // may be a line cut short: never parse it.
      if (begin_ == end_ || read_error_) return false;
      line = std::string_view(base + begin_, end_ - begin_);  // last line, no '\n'
      begin_ = end_;
      ++line_no_;
      too_long = false;
      return true;
    }
    fill();
  }
}

CandumpReader::Status CandumpReader::next(CandumpRecord& out) noexcept {
  // The common line in one pass straight from the buffer, its end found by parsing it; any
  // other line (or the last bytes of a chunk) takes the general path below.
  if (end_ - begin_ >= kCanonicalScan) {
    const char* const base = buf_.data();
    if (const char* const nl = scan_canonical(base + begin_, std::string_view(base + begin_, end_ - begin_), out, cache_);
        nl != nullptr) {
      begin_ = static_cast<std::size_t>(nl + 1 - base);
      ++line_no_;
      ++frames_;
      return Status::frame;
    }
  }
  return next_general(out);
}

std::size_t CandumpReader::next_frames(CanFrame* out, std::size_t max) noexcept {
  // Locals: the frames' bytes written may alias any member.
  const char* const base = buf_.data();
  const std::size_t end = end_;
  std::size_t at = begin_;
  std::size_t n = 0;
  CandumpLineCache cache = cache_;
  std::int64_t t_ns = 0;   // never read: not computed
  std::string_view iface;  // never read
  for (; n < max && end - at >= kCanonicalScan; ++n) {
    const char* const nl = scan_canonical(base + at, out[n], t_ns, iface, cache);  // out[n] past the count is not the caller's
    if (nl == nullptr) break;
    at = static_cast<std::size_t>(nl + 1 - base);
  }
  cache_ = cache;
  begin_ = at;
  line_no_ += n;
  frames_ += n;
  return n;
}

CandumpReader::Status CandumpReader::next_general(CandumpRecord& out) noexcept {
  std::string_view line;
  bool too_long = false;
  while (next_line(line, too_long)) {
    LineKind kind = LineKind::malformed;
    if (too_long) {
      error_ = ParseError{ParseFault::line_too_long, static_cast<std::uint32_t>(kMaxLineLength + 1)};
    } else {
      kind = parse_candump_line(line, out, error_);
    }
    switch (kind) {
      case LineKind::frame:
        ++frames_;
        return Status::frame;
      case LineKind::ignored:
        ++ignored_;
        continue;
      case LineKind::malformed:
        ++malformed_;
        read_failed_reported_ = false;
        error_line_ = line_no_;
        return Status::malformed;
    }
  }
  if (!read_error_) return Status::end;
  read_failed_reported_ = true;
  return Status::read_failed;
}

std::string CandumpReader::error_message() const {
  if (read_failed_reported_) {
    return "cannot read '" + name_ + "' after line " + std::to_string(line_no_) + ": " +
           (read_errno_ != 0 ? std::strerror(read_errno_) : "the stream reported an I/O error");
  }
  return "line " + std::to_string(error_line_) + ", column " + std::to_string(error_.column) +
         ": " + describe(error_.fault);
}

// ---------------------------------------------------------------------------------------------
// CandumpWriter

CandumpWriter::CandumpWriter(std::ostream& out) noexcept : out_(&out) {}

CandumpWriter::CandumpWriter(std::unique_ptr<std::ostream> owned) noexcept
    : owned_(std::move(owned)), out_(owned_.get()) {}

CandumpWriter::CandumpWriter(CandumpWriter&&) noexcept = default;
CandumpWriter& CandumpWriter::operator=(CandumpWriter&&) noexcept = default;
CandumpWriter::~CandumpWriter() = default;

CandumpWriter CandumpWriter::open(const std::string& path) {
  errno = 0;
  auto file = std::make_unique<std::ofstream>(path, std::ios::binary | std::ios::trunc);
  if (!file->is_open()) {
    const int err = errno;
    throw std::runtime_error("cannot open candump log '" + path +
                             "' for writing: " + (err != 0 ? std::strerror(err) : "unknown error"));
  }
  return CandumpWriter(std::unique_ptr<std::ostream>(std::move(file)));
}

FormatFault CandumpWriter::write(const TimedFrame& f, std::string_view iface, Direction dir) noexcept {
  char buf[kCandumpLineMax];
  FormatFault why = FormatFault::none;
  const std::size_t n = format_candump_line(f, iface, dir, buf, why);
  if (n == 0) {
    ++refused_;
    return why;
  }
  try {
    out_->write(buf, static_cast<std::streamsize>(n));
  } catch (...) {  // only if the caller enabled stream exceptions; good() reports it
    return FormatFault::none;
  }
  if (!out_->fail()) ++written_;
  return FormatFault::none;
}

bool CandumpWriter::flush() noexcept {
  try {
    out_->flush();
  } catch (...) {
    return false;
  }
  return !out_->fail();
}

bool CandumpWriter::good() const noexcept { return !out_->fail(); }

}  // namespace ulc::can_io

#include "apps/ulc_decode/decode_log.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>

#include "ulc/dbw/frame_rules.hpp"
#include "ulc/dbw/pacifica.hpp"

namespace ulc::apps {

namespace {

/// "00" "01" .. "99": two decimal digits per lookup.
constexpr std::array<char, 200> kDigitPairs = [] {
  std::array<char, 200> t{};
  for (std::size_t i = 0; i < 100; ++i) {
    t[2 * i] = static_cast<char>('0' + i / 10);
    t[2 * i + 1] = static_cast<char>('0' + i % 10);
  }
  return t;
}();

constexpr std::array<std::uint64_t, 20> kPow10 = [] {
  std::array<std::uint64_t, 20> t{};
  std::uint64_t p = 1;
  for (auto& x : t) {
    x = p;
    p *= 10;
  }
  return t;
}();

/// The number of decimal digits of v (1..20), from its bit length (1233 / 4096 ~ log10 2).
inline int decimal_length(std::uint64_t v) {
  const std::uint64_t w = v | 1;  // the same length; 0 has one digit
  const int t = ((64 - __builtin_clzll(w)) * 1233) >> 12;  // the length, or one more
  return t + (w >= kPow10[static_cast<std::size_t>(t)] ? 1 : 0);
}

/// Writes the n = decimal_length(v) digits of v at d, two per step from the end.
inline void put_digits(std::uint64_t v, char* d, int n) {
  char* p = d + n;
  while (v >= 100) {
    const std::uint64_t r = v % 100;
    v /= 100;
    p -= 2;
    std::memcpy(p, &kDigitPairs[2 * r], 2);
  }
  if (v >= 10) {
    std::memcpy(p - 2, &kDigitPairs[2 * v], 2);
  } else {
    p[-1] = static_cast<char>('0' + v);
  }
}

/// Writes |v| in decimal; returns the number of digits written into d (at most 20).
inline int digits_of(std::uint64_t v, char (&d)[20]) {
  const int n = decimal_length(v);
  put_digits(v, d, n);
  return n;
}

/// put_decimal for 0.001 <= v / 10^k < 100000, where the fixed form is never longer than the
/// scientific one: the integer part, then the k fraction digits without their trailing zeros.
char* put_fixed_decimal(char* p, std::uint64_t v, int k) {
  const std::uint64_t ip = v / kPow10[static_cast<std::size_t>(k)];
  std::uint64_t fp = v % kPow10[static_cast<std::size_t>(k)];
  const int il = decimal_length(ip);
  put_digits(ip, p, il);
  p += il;
  if (fp == 0) return p;
  while (fp % 10 == 0) {  // trailing zeros of the fraction are not printed
    fp /= 10;
    --k;
  }
  *p++ = '.';
  const int fl = decimal_length(fp);
  for (int i = fl; i < k; ++i) *p++ = '0';
  put_digits(fp, p, fl);
  return p + fl;
}

/// The exact decimal scaled / 10^k in the form std::to_chars(double) writes for the double
/// nearest it: the shortest round-trip digits (the exact ones: at most 15 significant), fixed
/// or scientific, whichever is shorter (fixed on a tie). Returns the end.
char* put_decimal(char* p, std::int64_t scaled, int k) {
  if (scaled == 0) {
    *p++ = '0';
    return p;
  }
  const bool neg = scaled < 0;
  const std::uint64_t v = neg ? 0 - static_cast<std::uint64_t>(scaled) : static_cast<std::uint64_t>(scaled);
  if (k >= 0 && k < 17) {
    const std::uint64_t unit = kPow10[static_cast<std::size_t>(k)];
    if (v / unit < 100000 && (k < 3 || v >= kPow10[static_cast<std::size_t>(k) - 3])) {
      if (neg) *p++ = '-';
      return put_fixed_decimal(p, v, k);
    }
  }
  char d[20];
  const int nd = digits_of(v, d);
  int ns = nd;  // significant digits: trailing zeros dropped
  while (ns > 1 && d[ns - 1] == '0') --ns;
  const int e = nd - 1 - k;  // decimal exponent of the first digit
  const int fixed_len = e >= 0 ? (e + 1) + (ns > e + 1 ? 1 + ns - (e + 1) : 0) : 2 + (-e - 1) + ns;
  const int ae = e < 0 ? -e : e;
  const int exp_digits = ae >= 100 ? 3 : 2;
  const int sci_len = ns + (ns > 1 ? 1 : 0) + 2 + exp_digits;
  if (neg) *p++ = '-';
  if (sci_len < fixed_len) {
    *p++ = d[0];
    if (ns > 1) {
      *p++ = '.';
      for (int i = 1; i < ns; ++i) *p++ = d[i];
    }
    *p++ = 'e';
    *p++ = e < 0 ? '-' : '+';
    if (exp_digits == 3) *p++ = static_cast<char>('0' + ae / 100);
    *p++ = static_cast<char>('0' + (ae / 10) % 10);
    *p++ = static_cast<char>('0' + ae % 10);
    return p;
  }
  if (e >= 0) {
    for (int i = 0; i <= e; ++i) *p++ = d[i];
    if (ns > e + 1) {
      *p++ = '.';
      for (int i = e + 1; i < ns; ++i) *p++ = d[i];
    }
  } else {
    *p++ = '0';
    *p++ = '.';
    for (int i = 0; i < -e - 1; ++i) *p++ = '0';
    for (int i = 0; i < ns; ++i) *p++ = d[i];
  }
  return p;
}

// Lines are written through a bare cursor (p = put(p, ...)) that stays in a register. Room is
// checked once per piece (the header, one signal, one flag, the reason) against kPieceRoom
// instead of at every byte: every piece is bounded by construction (names at most kMaxName
// characters, units kMaxUnit, labels and notes kMaxWord, numbers 32: "  NAME=value unit (note)"
// is 2 + 40 + 1 + 64 + 1 + 16 + 2 + 64 + 1 = 191), and a line that would pass kMaxLine ends at
// the last piece that fits. No name, unit, label or note of the protocol comes near the bounds.
constexpr std::size_t kPieceRoom = 192;
constexpr std::size_t kMaxName = 40;
constexpr std::size_t kMaxUnit = 16;
constexpr std::size_t kMaxWord = 64;
static_assert(2 + kMaxName + 1 + kMaxWord + 1 + kMaxUnit + 2 + kMaxWord + 1 <= kPieceRoom, "a signal fits a piece");
static_assert(2 + 2 * kMaxName + 4 + 4 * dbw::kMaxSignals + 1 <= kPieceRoom, "a run of characters fits a piece");


/// Copies len bytes (at most kPieceRoom) to p; short ones, names and units, as two overlapping
/// word copies instead of a call.
inline char* put(char* p, const char* s, std::size_t len) {
  if (len >= 8 && len <= 16) {
    std::memcpy(p, s, 8);
    std::memcpy(p + len - 8, s + len - 8, 8);
  } else if (len >= 4 && len < 8) {
    std::memcpy(p, s, 4);
    std::memcpy(p + len - 4, s + len - 4, 4);
  } else if (len > 0 && len < 4) {
    p[0] = s[0];
    p[len / 2] = s[len / 2];
    p[len - 1] = s[len - 1];
  } else if (len != 0) {
    std::memcpy(p, s, len);
  }
  return p + len;
}
inline char* put(char* p, std::string_view s) { return put(p, s.data(), s.size()); }

/// a[0, n) == b[0, n) for n <= 16, as two overlapping word comparisons instead of a call.
inline bool same_bytes(const char* a, const char* b, std::size_t n) {
  const auto word = [](const char* s, std::size_t at, auto zero) {
    decltype(zero) w = 0;
    std::memcpy(&w, s + at, sizeof w);
    return w;
  };
  if (n >= 8) return word(a, 0, std::uint64_t{}) == word(b, 0, std::uint64_t{}) && word(a, n - 8, std::uint64_t{}) == word(b, n - 8, std::uint64_t{});
  if (n >= 4) return word(a, 0, std::uint32_t{}) == word(b, 0, std::uint32_t{}) && word(a, n - 4, std::uint32_t{}) == word(b, n - 4, std::uint32_t{});
  return n == 0 || (a[0] == b[0] && a[n / 2] == b[n / 2] && a[n - 1] == b[n - 1]);
}
/// A literal, its length known when compiling.
template <std::size_t N>
inline char* put_lit(char* p, const char (&s)[N]) {
  std::memcpy(p, s, N - 1);
  return p + N - 1;
}
/// A string of unknown length, at most `room` bytes of it.
inline char* put_cstr(char* p, const char* s, std::size_t room = kPieceRoom) {
  return put(p, s, std::min(std::strlen(s), room));
}

inline void put_pair(char* d, std::uint64_t two) { std::memcpy(d, &kDigitPairs[2 * two], 2); }

/// v < 10^4 in decimal, by its magnitude: one division by a constant at most, no loop.
[[gnu::always_inline]] inline char* put_below_10k(char* p, std::uint64_t v) {
  if (v < 10) {
    *p = static_cast<char>('0' + v);
    return p + 1;
  }
  if (v < 100) {
    put_pair(p, v);
    return p + 2;
  }
  const std::uint64_t hi = v / 100;
  if (v < 1000) {
    *p = static_cast<char>('0' + hi);
    put_pair(p + 1, v % 100);
    return p + 3;
  }
  put_pair(p, hi);
  put_pair(p + 2, v % 100);
  return p + 4;
}

/// v in decimal: below 10^8 (every value of the protocol's integer fields but the widest) as
/// one or two groups of four digits at most, no length computed; above by put_digits.
[[gnu::always_inline]] inline char* put_uint(char* p, std::uint64_t v) {
  if (v < 10'000) return put_below_10k(p, v);
  if (v < 100'000'000) {
    const std::uint64_t lo = v % 10'000;
    char* const q = put_below_10k(p, v / 10'000);
    put_pair(q, lo / 100);
    put_pair(q + 2, lo % 100);
    return q + 4;
  }
  const int n = decimal_length(v);
  put_digits(v, p, n);
  return p + n;
}

inline char* put_hex(char* p, std::uint64_t v, int digits) {
  static constexpr char kDigits[] = "0123456789ABCDEF";
  for (int i = digits - 1; i >= 0; --i) *p++ = kDigits[(v >> (4 * i)) & 0xF];
  return p;
}

/// The four digits of v < 10000, zero-padded.
inline void put4(char* p, std::uint32_t v) {
  std::memcpy(p, &kDigitPairs[std::size_t{2} * (v / 100)], 2);
  std::memcpy(p + 2, &kDigitPairs[std::size_t{2} * (v % 100)], 2);
}

}  // namespace

char* put_general6(char* p, std::int64_t n, std::int64_t den) {
  if (n == 0) {
    *p = '0';
    return p + 1;
  }
  constexpr std::uint64_t kExact = std::uint64_t{1} << 53;  // n and den convert to double exactly
  const std::uint64_t big = n < 0 ? 0 - static_cast<std::uint64_t>(n) : static_cast<std::uint64_t>(n);
  if (den <= 0 || big >= kExact || static_cast<std::uint64_t>(den) >= kExact) return nullptr;
  const auto d0 = static_cast<std::uint64_t>(den);
  // q = round(|n| / den * 10^(5 - e)) with 10^5 <= q < 10^6: e is the decimal exponent.
  int e = decimal_length(big) - decimal_length(d0);
  std::uint64_t q = 0;
  std::uint64_t r = 0;
  std::uint64_t d = 0;
  for (int tries = 0;; ++tries) {
    const int s = 5 - e;
    if (s < -19 || s > 19 || tries == 3) return nullptr;
    const std::uint64_t scale = kPow10[static_cast<std::size_t>(s < 0 ? -s : s)];
    std::uint64_t num = big;
    d = d0;
    if (s >= 0) {
      if (big > (std::uint64_t{1} << 62) / scale) return nullptr;
      num = big * scale;
    } else {
      if (d0 > (std::uint64_t{1} << 62) / scale) return nullptr;
      d = d0 * scale;
    }
    q = num / d;
    r = num % d;
    if (q >= 1'000'000) {
      ++e;
    } else if (q < 100'000) {
      --e;
    } else {
      break;
    }
  }
  // Round to nearest. The double to_chars sees is within 3 ulp of |n| / den: 3.4e-10 of a
  // unit of q. Nearer than that to a tie (2r = d) the double's side is unknown: give up.
  const std::uint64_t two_r = 2 * r;
  const std::uint64_t off = two_r > d ? two_r - d : d - two_r;
  if (off <= (d >> 28)) return nullptr;
  if (two_r > d && ++q == 1'000'000) {
    q = 100'000;
    ++e;
  }
  char digits[6];
  put_digits(q, digits, 6);
  int nd = 6;
  while (nd > 1 && digits[nd - 1] == '0') --nd;
  if (n < 0) *p++ = '-';
  if (e < -4 || e >= 6) {  // %g: scientific below 1e-4 and from 1e6 (precision 6)
    *p++ = digits[0];
    if (nd > 1) {
      *p++ = '.';
      p = put(p, digits + 1, static_cast<std::size_t>(nd) - 1);
    }
    *p++ = 'e';
    *p++ = e < 0 ? '-' : '+';
    const int ae = e < 0 ? -e : e;
    if (ae >= 100) *p++ = static_cast<char>('0' + ae / 100);
    std::memcpy(p, &kDigitPairs[2 * static_cast<std::size_t>(ae % 100)], 2);
    return p + 2;
  }
  if (e >= 0) {
    p = put(p, digits, static_cast<std::size_t>(e) + 1);
    if (nd > e + 1) {
      *p++ = '.';
      p = put(p, digits + e + 1, static_cast<std::size_t>(nd) - static_cast<std::size_t>(e) - 1);
    }
    return p;
  }
  *p++ = '0';
  *p++ = '.';
  for (int i = 0; i < -e - 1; ++i) *p++ = '0';
  return put(p, digits, static_cast<std::size_t>(nd));
}

ShortestMemo::ShortestMemo() : entries_(std::make_unique<Entry[]>(kEntries)) {}

char* ShortestMemo::put(char* p, double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  Entry& e = entries_[((bits ^ (bits >> 29)) * 0x9E3779B97F4A7C15U) >> (64 - kEntryBits)];
  if (e.bits != bits || e.len == 0) {
    e.bits = bits;
    e.len = static_cast<std::uint8_t>(std::to_chars(e.text.data(), e.text.data() + e.text.size(), v).ptr - e.text.data());
  }
  std::memcpy(p, e.text.data(), e.text.size());
  return p + e.len;
}

General6Memo::General6Memo() : entries_(std::make_unique<Entry[]>(kEntries)) {}

char* General6Memo::put(char* p, std::int64_t n, std::int64_t den) {
  const auto key = static_cast<std::uint64_t>(n) ^ (static_cast<std::uint64_t>(den) << 20);
  Entry& e = entries_[(key * 0x9E3779B97F4A7C15U) >> (64 - kEntryBits)];
  if (e.n != n || e.den != den || e.len == kEmpty) {
    e.n = n;
    e.den = den;
    char text[16] = {};
    const char* const end = put_general6(text, n, den);
    e.len = end == nullptr ? kGaveUp : static_cast<std::uint8_t>(end - text);
    std::memcpy(e.text.data(), text, e.text.size());
  }
  if (e.len == kGaveUp) return nullptr;
  std::memcpy(p, e.text.data(), 16);  // the text and its length byte: the room has 16
  return p + e.len;
}

namespace {

/// The shortest round-trip form of a signal's value (what std::to_chars(double) writes),
/// made from the raw integer when the field's scale is decimal.
char* put_number(char* p, const dbw::Signal& x) {
  if (const dbw::FieldSpec* f = x.field; f != nullptr && !(x.special && f->special == dbw::Special::kNoLimit)) {
    if (f->kind != dbw::FieldKind::kValue) {
      if (x.raw >= 0 && x.raw < 10) {  // flags, most counts and enums: one digit
        *p = static_cast<char>('0' + x.raw);
        return p + 1;
      }
      return put_decimal(p, x.raw, 0);
    }
    if (f->decimal_digits >= 0) return put_decimal(p, x.raw * f->decimal_mult, f->decimal_digits);
  }
  return std::to_chars(p, p + 32, x.value).ptr;
}

/// The exact shortest form when it is short (at most 10 characters: 0.0078125, 25598.4375,
/// -0.1998848), otherwise 6 significant digits (a pedal fraction at 1/65535 per LSB, whose
/// shortest form is short only at k/5, where 6 digits give the same text).
char* put_readable(char* p, const dbw::Signal& x) {
  const dbw::FieldSpec* f = x.field;
  const bool decimal = f != nullptr && (f->kind != dbw::FieldKind::kValue || f->decimal_digits >= 0) &&
                       !(x.special && f->special == dbw::Special::kNoLimit);
  if (decimal || x.special) {
    char* const end = put_number(p, x);
    if (end - p <= 10) return end;
  }
  if (f != nullptr && !x.special) {  // the value is raw * num / den exactly: no double needed
    const bool scaled = f->kind == dbw::FieldKind::kValue;
    if (char* const end = put_general6(p, scaled ? x.raw * f->scale.num : x.raw, scaled ? f->scale.den : 1)) return end;
  }
  return std::to_chars(p, p + 32, x.value, std::chars_format::general, 6).ptr;
}

inline char* put_json_string(char* p, std::string_view s) {
  *p++ = '"';
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      *p++ = '\\';
      *p++ = c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      p = put_lit(p, "\\u00");
      p = put_hex(p, static_cast<unsigned char>(c), 2);
    } else {
      *p++ = c;
    }
  }
  *p++ = '"';
  return p;
}

inline char* put_id(char* p, const CanFrame& f) { return put_hex(p, f.id, f.extended || f.error ? 8 : 3); }

// What every line of a message and every listing of a field prints the same way, made once
// when compiling: the id and the padded name, "  NAME=" with its unit " km/h", the JSON
// header and ", \"NAME\": ". A frame's line is then copies of these with its numbers between.
// Each piece is copied whole (kPieceCopy bytes at once, as two 16-byte moves); the bytes past
// its length land where the next piece goes, inside the kPieceRoom a piece has.
constexpr std::size_t kPieceCopy = 32;
using Piece = std::array<char, 64>;  // 64: a copy from [2] stays inside; the JSON header uses 48
// A signal's copies: its name piece, a number (at most 32), then the unit piece whole.
static_assert(2 + kMaxName + 1 + 32 + kPieceCopy <= kPieceRoom, "a signal's copies stay in its room");

constexpr std::size_t kMaxFields = [] {
  std::size_t n = 0;
  for (const dbw::MessageSpec* m : dbw::pacifica::kMessages) n = std::max<std::size_t>(n, m->field_count);
  return n;
}();

constexpr std::size_t text_length(const char* s) {
  std::size_t n = 0;
  while (s[n] != '\0') ++n;
  return n;
}

/// Appends s to piece at n, returns the new length.
constexpr std::size_t append(Piece& piece, std::size_t n, const char* s) {
  for (std::size_t i = 0; s[i] != '\0'; ++i) piece[n++] = s[i];
  return n;
}

/// No name needs JSON escaping; every piece is at most kPieceCopy long, and no name or unit is
/// cut (names at most kMaxName, units kMaxUnit, as the line's room assumes).
constexpr bool plain_names() {
  for (const dbw::MessageSpec* m : dbw::pacifica::kMessages) {
    if (24 + text_length(m->descriptor->name) > 48 || 4 + 19 > kPieceCopy || 4 + text_length(m->descriptor->name) > kPieceCopy) return false;
    for (const dbw::FieldSpec& f : *m) {
      if (text_length(f.name) > kMaxName || text_length(f.unit) > kMaxUnit) return false;
      if (6 + text_length(f.name) > kPieceCopy || 1 + text_length(f.unit) > kPieceCopy) return false;
      for (const char* c = f.name; *c != '\0'; ++c) {
        if (*c == '"' || *c == '\\' || *c < 0x20) return false;
      }
    }
  }
  return true;
}
static_assert(plain_names(), "names are plain and short: their pieces are made without escaping");

struct alignas(64) FieldText {  // 256 bytes: an index is a shift
  Piece text{};       ///< "  NAME=" (the first value of a line starts at [1])
  Piece json{};       ///< ", \"NAME\": " (the first signal starts at [2])
  Piece unit{};       ///< " UNIT" for a value with a unit, else empty
  std::uint8_t text_len = 0;
  std::uint8_t json_len = 0;
  std::uint8_t unit_len = 0;
};

struct MessageText {
  Piece text{};  ///< "076 UlcCmd              ": id, blank, name padded to 19 (WheelPositionReport)
  Piece json{};  ///< ", \"id\": 118, \"name\": \"UlcCmd\"" (copied as 48 bytes)
  std::uint8_t text_len = 0;
  std::uint8_t json_len = 0;
  std::array<FieldText, kMaxFields> fields{};
};

constexpr MessageText message_text(const dbw::MessageSpec& m) {
  MessageText t;
  const dbw::MessageDescriptor& d = *m.descriptor;
  constexpr char kHex[] = "0123456789ABCDEF";
  std::size_t n = 0;
  for (int shift = 8; shift >= 0; shift -= 4) t.text[n++] = kHex[(d.id >> static_cast<unsigned>(shift)) & 0xFU];
  t.text[n++] = ' ';
  n = append(t.text, n, d.name);
  while (n < 4 + 19) t.text[n++] = ' ';
  t.text_len = static_cast<std::uint8_t>(n);
  n = append(t.json, 0, ", \"id\": ");
  char digits[10] = {};
  std::size_t nd = 0;
  for (std::uint32_t v = d.id; nd == 0 || v != 0; v /= 10) digits[nd++] = static_cast<char>('0' + v % 10);
  while (nd > 0) t.json[n++] = digits[--nd];
  n = append(t.json, n, ", \"name\": \"");
  n = append(t.json, n, d.name);
  t.json[n++] = '"';
  t.json_len = static_cast<std::uint8_t>(n);
  for (std::size_t i = 0; i < m.field_count; ++i) {
    const dbw::FieldSpec& f = m.fields[i];
    FieldText& ft = t.fields[i];
    ft.text_len = static_cast<std::uint8_t>(append(ft.text, append(ft.text, append(ft.text, 0, "  "), f.name), "="));
    ft.json_len = static_cast<std::uint8_t>(append(ft.json, append(ft.json, append(ft.json, 0, ", \""), f.name), "\": "));
    if (f.kind == dbw::FieldKind::kValue && f.unit[0] != '\0') {
      ft.unit_len = static_cast<std::uint8_t>(append(ft.unit, append(ft.unit, 0, " "), f.unit));
    }
  }
  return t;
}

template <std::size_t... I>
constexpr std::array<MessageText, sizeof...(I)> message_texts(std::index_sequence<I...>) {
  return {{message_text(*dbw::pacifica::kMessages[I])...}};
}
/// kTexts[i] for kDescriptors[i].
constexpr auto kTexts = message_texts(std::make_index_sequence<std::size(dbw::pacifica::kMessages)>{});

/// Copies a piece whole; returns the end of its `len` characters.
inline char* put_piece(char* p, const Piece& piece, std::size_t from, std::size_t len) {
  if (len <= 16) {  // most pieces (a constant in the per-message formatters): one 16-byte move
    std::memcpy(p, piece.data() + from, 16);
  } else {
    std::memcpy(p, piece.data() + from, kPieceCopy);  // from <= 2
  }
  return p + (len - from);
}

// Called only for a frame whose message was found, so descriptor points into kDescriptors;
// clang-tidy-22's analyzer cannot see that through the callers and flags a null subtraction.
inline const MessageText& texts_of(const dbw::FrameSignals& s) {
  return kTexts[static_cast<std::size_t>(s.descriptor - dbw::kDescriptors.data())];  // NOLINT(clang-analyzer-core.NullPointerArithm)
}
/// The pieces of signal x of a frame of m's message (spec: the message's description).
inline const FieldText& text_of(const MessageText& m, const dbw::MessageSpec& spec, const dbw::Signal& x) {
  return m.fields[static_cast<std::size_t>(x.field - spec.fields)];
}

/// "short length (4 of 8 bytes)", "undefined value in CMD_TYPE", ... (at most kPieceRoom).
char* put_reason(char* p, const dbw::FrameSignals& s, const CanFrame& f) {
  p = put_cstr(p, dbw::to_string(s.status.error), 64);
  switch (s.status.error) {
    case dbw::DecodeError::kShortLength:
      p = put_lit(p, " (");
      p = put_uint(p, f.len);
      p = put_lit(p, " of ");
      p = put_uint(p, s.descriptor->length);
      p = put_lit(p, " bytes)");
      break;
    case dbw::DecodeError::kUndefinedValue:
    case dbw::DecodeError::kUnknownMux:
      p = put_lit(p, " in ");
      p = put_cstr(p, s.status.field, 64);
      break;
    case dbw::DecodeError::kReservedBitsSet:
      p = put_lit(p, " (");
      p = put_cstr(p, s.status.field, 64);
      p = put_lit(p, ": 0x");
      p = put_hex(p, s.status.reserved_bits, 16);
      p = put_lit(p, ")");
      break;
    default: break;
  }
  return p;
}

/// The header both forms share the room of: time, interface (<= 15), id, name; < kPieceRoom.
static_assert(20 + 1 + 15 + 1 + 8 + 1 + kMaxName + 3 < kPieceRoom, "the header fits one piece");

}  // namespace

namespace {

/// A run of VIN or date characters as one string: "VIN00..16=\"1C4RC...\"" (at most kPieceRoom).
/// Returns the last signal of the run.
const dbw::Signal* put_chars(char*& p, const dbw::Signal* x, const dbw::Signal* end) {
  const dbw::Signal* last = x;
  while (last + 1 != end && (last + 1)->kind == dbw::FieldKind::kChar) ++last;
  p = put(p, x->name, std::min<std::size_t>(x->field->name_len, kMaxName));
  if (last != x) {
    p = put_lit(p, "..");
    const std::size_t prefix = std::strspn(last->name, "ABCDEFGHIJKLMNOPQRSTUVWXYZ");
    p = put(p, last->name + prefix, std::min<std::size_t>(last->field->name_len - prefix, kMaxName));
  }
  p = put_lit(p, "=\"");
  for (const dbw::Signal* c = x; c <= last; ++c) {
    if (c->raw >= 0x20 && c->raw < 0x7F) {
      *p++ = static_cast<char>(c->raw);
    } else {
      p = put_lit(p, "\\x");
      p = put_hex(p, static_cast<std::uint64_t>(c->raw), 2);
    }
  }
  *p++ = '"';
  return last;
}

/// "=value unit (note)" after a value's name: its label, its note alone ("invalid"), or the
/// number with the field's unit piece and the note.
char* put_value_text(char* p, const dbw::Signal& x, const FieldText& t) {
  if (x.label != nullptr) return put_cstr(p, x.label, kMaxWord);
  if (x.special && x.field->special == dbw::Special::kInvalid) return put_cstr(p, x.note, kMaxWord);
  p = put_readable(p, x);
  p = put_piece(p, t.unit, 0, t.unit_len);
  if (x.note != nullptr) {
    p = put_lit(p, " (");
    p = put_cstr(p, x.note, kMaxWord);
    *p++ = ')';
  }
  return p;
}

/// The interface, then the message's piece or, for an id no message has, the id and "?" padded
/// alike.
char* put_text_header(char* p, const can_io::CandumpRecord& record, const dbw::FrameSignals& s) {
  p = put(p, record.iface.substr(0, 15));
  *p++ = ' ';
  if (s.descriptor != nullptr) {
    const MessageText& m = texts_of(s);
    return put_piece(p, m.text, 0, m.text_len);
  }
  p = put_id(p, record.frame.frame);
  *p++ = ' ';
  *p++ = '?';
  std::memset(p, ' ', 18);  // "?" padded to 19, as a message name
  return p + 18;
}

}  // namespace

namespace {

// Per-message formatters, made when compiling from each message's description: a frame that
// decodes is printed straight from its payload word, every field's bits, scale, pieces and
// value names being constants, with no signal listing in between. They write what the listing
// formatters (text() and json() of a FrameSignals) write, byte for byte; tests/dbw's
// test_decode_format compares the two on random frames of every message. The License pages,
// whose characters are listed as runs, keep the listing path. The description's properties
// are read as dbw::detail::kConst constants, never as local `constexpr` variables, so that
// clang's static analyzer sees numbers and does not split its paths on them (frame_rules.hpp).

using dbw::detail::kConst;

/// The kDescriptors index of S.
template <const dbw::MessageSpec& S>
constexpr std::size_t kIndexOf = [] {
  std::size_t i = 0;
  while (i < dbw::kDescriptors.size() && &dbw::kDescriptors[i] != S.descriptor) ++i;
  return i;
}();

/// The K digits of v < 10^K, zero-padded, at p.
template <int K>
inline void put_padded(char* p, std::uint64_t v) {
  for (int i = K; i >= 2; i -= 2) {
    std::memcpy(p + i - 2, &kDigitPairs[2 * (v % 100)], 2);
    v /= 100;
  }
  if constexpr (K % 2 == 1) p[0] = static_cast<char>('0' + v);
}

/// put_decimal(p, scaled, K) with K a constant: the fixed form as the integer part, then the
/// K fraction digits zero-padded less their trailing zeros; any other form by put_decimal.
template <int K>
[[gnu::always_inline]] inline char* put_decimal_k(char* p, std::int64_t scaled) {
  if constexpr (K >= 17) {
    return put_decimal(p, scaled, K);
  } else {
    if (scaled == 0) {
      *p = '0';
      return p + 1;
    }
    const std::uint64_t v = scaled < 0 ? 0 - static_cast<std::uint64_t>(scaled) : static_cast<std::uint64_t>(scaled);
    constexpr std::uint64_t kUnit = kPow10[static_cast<std::size_t>(K)];
    constexpr std::uint64_t kSmallest = kPow10[static_cast<std::size_t>(K < 3 ? 0 : K - 3)];  // 0.001
    if (v / kUnit >= 100000 || (K >= 3 && v < kSmallest)) return put_decimal(p, scaled, K);
    *p = '-';
    p += scaled < 0 ? 1 : 0;
    p = put_uint(p, v / kUnit);
    if constexpr (K > 0) {
      if (const std::uint64_t fp = v % kUnit; fp != 0) {
        *p = '.';
        put_padded<K>(p + 1, fp);
        p += 1 + K;
        while (p[-1] == '0') --p;  // fp != 0: a digit other than '0' stops it
      }
    }
    return p;
  }
}

/// put_number for field I of S holding `raw` (`special`: the field's special raw value).
template <const dbw::MessageSpec& S, std::size_t I>
inline char* put_field_number(char* p, std::int64_t raw, bool special, NumberMemos& memo) {
  constexpr const dbw::FieldSpec& f = S.fields[I];
  if constexpr (f.special == dbw::Special::kNoLimit) {
    if (special) return std::to_chars(p, p + 32, f.special_value).ptr;
  }
  if constexpr (f.kind != dbw::FieldKind::kValue) {
    if (raw >= 0 && raw < 10) {
      *p = static_cast<char>('0' + raw);
      return p + 1;
    }
    return put_decimal_k<0>(p, raw);
  } else if constexpr (f.decimal_digits >= 0) {
    return put_decimal_k<f.decimal_digits>(p, raw * kConst<f.decimal_mult>);
  } else {
    return memo.shortest.put(p, f.scale.value(raw));
  }
}

/// put_readable for field I of S holding `raw`.
template <const dbw::MessageSpec& S, std::size_t I>
inline char* put_field_readable(char* p, std::int64_t raw, bool special, NumberMemos& memo) {
  constexpr const dbw::FieldSpec& f = S.fields[I];
  constexpr bool kValue = kConst<f.kind == dbw::FieldKind::kValue>;
  if (!kValue || kConst<(f.decimal_digits >= 0)> || special) {
    char* const end = put_field_number<S, I>(p, raw, special, memo);
    if (end - p <= 10) return end;
  }
  if (!special) {
    if (char* const end = memo.general6.put(p, kValue ? raw * kConst<f.scale.num> : raw, kValue ? kConst<f.scale.den> : 1)) return end;
  }
  const double value = special && kConst<f.special == dbw::Special::kNoLimit> ? f.special_value
                       : kValue                                       ? f.scale.value(raw)
                                                                      : static_cast<double>(raw);
  return std::to_chars(p, p + 32, value, std::chars_format::general, 6).ptr;
}

/// A value's name and its length as the listing prints it (at most kMaxWord characters).
struct Label {
  const char* name = nullptr;
  std::size_t len = 0;
};

/// An enum field's names by raw value (enums are at most 8 bits wide).
template <const dbw::MessageSpec& S, std::size_t I>
constexpr auto kLabels = [] {
  constexpr const dbw::FieldSpec& f = S.fields[I];
  static_assert(f.kind != dbw::FieldKind::kEnum || f.len <= 8, "an enum's names fit a table by raw value");
  std::array<Label, f.kind == dbw::FieldKind::kEnum ? (std::size_t{1} << f.len) : 1> t{};
  for (std::uint8_t k = 0; k < f.value_count; ++k) {
    const auto raw = static_cast<std::size_t>(f.values[k].raw);
    if (raw < t.size() && t[raw].name == nullptr) t[raw] = Label{f.values[k].name, std::min(text_length(f.values[k].name), kMaxWord)};
  }
  return t;
}();

/// kLabels holds every name value_name finds (the first of a raw value, as value_name does).
constexpr bool enum_values_in_range() {
  for (const dbw::MessageSpec* m : dbw::pacifica::kMessages) {
    for (const dbw::FieldSpec& f : *m) {
      if (f.kind != dbw::FieldKind::kEnum) continue;
      for (std::uint8_t k = 0; k < f.value_count; ++k) {
        if (f.values[k].raw < 0 || f.values[k].raw >= (std::int64_t{1} << f.len)) return false;
      }
    }
  }
  return true;
}
static_assert(enum_values_in_range(), "every enum value of the tables is a raw value of its field");

/// put_value_text for field I of S: its label, its note alone, or the number, unit and note.
template <const dbw::MessageSpec& S, std::size_t I>
inline char* put_field_text(char* p, std::int64_t raw, NumberMemos& memo) {
  constexpr const dbw::FieldSpec& f = S.fields[I];
  if constexpr (f.kind == dbw::FieldKind::kEnum) {
    if (const Label& l = kLabels<S, I>[static_cast<std::size_t>(raw)]; l.name != nullptr) return put(p, l.name, l.len);
  }
  const bool special = kConst<f.special != dbw::Special::kNone> && raw == kConst<f.special_raw>;
  constexpr std::size_t kNoteLen = kConst<f.special_note == nullptr ? 0 : std::min(text_length(f.special_note), kMaxWord)>;
  if constexpr (f.special == dbw::Special::kInvalid) {
    if (special) return put(p, f.special_note, kNoteLen);
  }
  p = put_field_readable<S, I>(p, raw, special, memo);
  constexpr const FieldText& t = kTexts[kIndexOf<S>].fields[I];
  if constexpr (t.unit_len != 0) p = put_piece(p, t.unit, 0, kConst<t.unit_len>);
  if constexpr (f.special != dbw::Special::kNone) {
    if (special) {
      p = put_lit(p, " (");
      p = put(p, f.special_note, kNoteLen);
      *p++ = ')';
    }
  }
  return p;
}

/// Field I of S in the text form's values ("  NAME=value unit"; `from` 1 for the first).
template <const dbw::MessageSpec& S, std::size_t I>
inline char* put_text_value(char* p, std::uint64_t payload, std::int64_t mode, std::size_t& from, NumberMemos& memo) {
  constexpr const dbw::FieldSpec& f = S.fields[I];
  static_assert(f.kind != dbw::FieldKind::kChar, "character runs are listed, not formatted here");
  if constexpr (f.kind == dbw::FieldKind::kFlag) {
    return p;  // listed after the values
  } else {
    if constexpr (f.mode != dbw::kAnyMode) {
      if (mode != kConst<static_cast<std::int64_t>(f.mode)>) return p;
    }
    constexpr const FieldText& t = kTexts[kIndexOf<S>].fields[I];
    p = put_piece(p, t.text, from, kConst<t.text_len>);
    from = 0;
    return put_field_text<S, I>(p, dbw::detail::raw_at<S, I>(payload), memo);
  }
}

/// Field I of S in the text form's flags ("  [NAME" for the first set one, " NAME" after).
template <const dbw::MessageSpec& S, std::size_t I>
inline char* put_text_flag(char* p, std::uint64_t payload, std::int64_t mode, bool& listed) {
  constexpr const dbw::FieldSpec& f = S.fields[I];
  if constexpr (f.kind == dbw::FieldKind::kFlag) {
    if constexpr (f.mode != dbw::kAnyMode) {
      if (mode != kConst<static_cast<std::int64_t>(f.mode)>) return p;
    }
    if (dbw::detail::raw_at<S, I>(payload) == 0) return p;
    constexpr const FieldText& t = kTexts[kIndexOf<S>].fields[I];
    p = listed ? put_piece(p, t.text, 1, kConst<t.text_len - 1u>) : put_piece(put_lit(p, "  ["), t.text, 2, kConst<t.text_len - 1u>);
    listed = true;
  }
  return p;
}

template <const dbw::MessageSpec& S, std::size_t... I>
char* put_text_fields(char* p, const OpenedFrame& o, NumberMemos& memo, std::index_sequence<I...>) {
  std::size_t from = 1;
  ((p = put_text_value<S, I>(p, o.payload, o.mode, from, memo)), ...);
  bool listed = false;
  ((p = put_text_flag<S, I>(p, o.payload, o.mode, listed)), ...);
  if (listed) *p++ = ']';
  if (o.status.reserved_set()) {
    p = put_lit(p, "  reserved bits 0x");
    p = put_hex(p, o.status.reserved_bits, 16);
  }
  return p;
}

/// Field I of S in the JSON form (", \"NAME\": number"; `from` 2 for the first).
template <const dbw::MessageSpec& S, std::size_t I>
inline char* put_json_field(char* p, std::uint64_t payload, std::int64_t mode, std::size_t& from, NumberMemos& memo) {
  constexpr const dbw::FieldSpec& f = S.fields[I];
  if constexpr (f.mode != dbw::kAnyMode) {
    if (mode != kConst<static_cast<std::int64_t>(f.mode)>) return p;
  }
  constexpr const FieldText& t = kTexts[kIndexOf<S>].fields[I];
  p = put_piece(p, t.json, from, kConst<t.json_len>);
  from = 0;
  const std::int64_t raw = dbw::detail::raw_at<S, I>(payload);
  return put_field_number<S, I>(p, raw, kConst<f.special != dbw::Special::kNone> && raw == kConst<f.special_raw>, memo);
}

template <const dbw::MessageSpec& S, std::size_t... I>
char* put_json_fields(char* p, const OpenedFrame& o, NumberMemos& memo, std::index_sequence<I...>) {
  std::size_t from = 2;
  ((p = put_json_field<S, I>(p, o.payload, o.mode, from, memo)), ...);
  return p;
}

/// The signals of a frame of S that decodes: after the header, up to the end of the line.
using FieldsWriter = char* (*)(char* p, const OpenedFrame& frame, NumberMemos& memo);

template <const dbw::MessageSpec& S>
char* text_fields(char* p, const OpenedFrame& o, NumberMemos& memo) {
  return put_text_fields<S>(p, o, memo, std::make_index_sequence<S.field_count>{});
}
template <const dbw::MessageSpec& S>
char* json_fields(char* p, const OpenedFrame& o, NumberMemos& memo) {
  return put_json_fields<S>(p, o, memo, std::make_index_sequence<S.field_count>{});
}

constexpr bool has_chars(const dbw::MessageSpec& m) {
  for (const dbw::FieldSpec& f : m) {
    if (f.kind == dbw::FieldKind::kChar) return true;
  }
  return false;
}

/// The longest line a message's frames can make, each field at its longest (its longest
/// name of a value, or a number of 32 characters with the unit and the note), with the header
/// and the reserved bits: it must end before the listing formatter's limit, which then never
/// cuts one short.
constexpr std::size_t longest_line(const dbw::MessageSpec& m) {
  std::size_t n = 17 + 1 + 15 + 1 + 4 + 19 + 3 + 1 + 18 + 16;  // time, iface, id, name; "  []"; reserved bits
  for (const dbw::FieldSpec& f : m) {
    std::size_t value = 32 + 1 + f.unit_len + (f.special_note == nullptr ? 0 : 3 + text_length(f.special_note));
    for (std::uint8_t k = 0; k < f.value_count; ++k) value = std::max(value, text_length(f.values[k].name));
    n += 3 + f.name_len + value;
  }
  return n;
}

template <const dbw::MessageSpec& S>
constexpr FieldsWriter text_writer() {
  if constexpr (has_chars(S)) {
    return nullptr;
  } else {
    static_assert(longest_line(S) < kMaxLine - 1 - kPieceRoom, "no line of the message reaches the listing's limit");
    return &text_fields<S>;
  }
}
template <const dbw::MessageSpec& S>
constexpr FieldsWriter json_writer() {
  if constexpr (has_chars(S)) {
    return nullptr;
  } else {
    return &json_fields<S>;
  }
}

using Opener = dbw::DecodeStatus (*)(const CanFrame& frame, std::uint64_t& payload, std::int64_t& mode);

struct MessageLines {
  Opener open;
  FieldsWriter text;  ///< nullptr: the message's lines come from its listing
  FieldsWriter json;
};

template <std::size_t... I>
constexpr std::array<MessageLines, sizeof...(I)> message_lines(std::index_sequence<I...>) {
  return {{MessageLines{&dbw::detail::open_frame<*dbw::pacifica::kMessages[I]>, text_writer<*dbw::pacifica::kMessages[I]>(),
                        json_writer<*dbw::pacifica::kMessages[I]>()}...}};
}
/// kLines[i] for kDescriptors[i].
constexpr auto kLines = message_lines(std::make_index_sequence<std::size(dbw::pacifica::kMessages)>{});

}  // namespace

namespace {

/// open_frame, inline for the frame loop.
inline bool open_by_id(const CanFrame& frame, OpenedFrame& out) {
  out.status = dbw::DecodeStatus{};
  out.message = dbw::detail::message_index(frame, out.status.error);
  if (out.message == dbw::kDescriptors.size()) return false;
  out.status = kLines[out.message].open(frame, out.payload, out.mode);
  return true;
}

}  // namespace

bool open_frame(const CanFrame& frame, OpenedFrame& out) { return open_by_id(frame, out); }

char* LineFormatter::put_time(char* p, std::int64_t t_ns) {
  if (t_ns < 0) *p++ = '-';  // never from a log: candump has no sign
  const std::uint64_t t = t_ns < 0 ? 0 - static_cast<std::uint64_t>(t_ns) : static_cast<std::uint64_t>(t_ns);
  constexpr std::uint64_t kNsPerSec = 1'000'000'000;
  std::uint64_t into = t - second_start_;  // most lines fall in the second of the line before
  if (into >= kNsPerSec) {
    const std::uint64_t sec = t / kNsPerSec;
    second_start_ = sec * kNsPerSec;
    second_len_ = static_cast<std::size_t>(put_uint(second_text_.data(), sec) - second_text_.data());
    into = t - second_start_;
  }
  std::memcpy(p, second_text_.data(), 16);  // second_len_ <= 10
  p += second_len_;
  const auto us = static_cast<std::uint32_t>(into / 1000);
  *p = '.';
  std::memcpy(p + 1, &kDigitPairs[std::size_t{2} * (us / 10000)], 2);
  put4(p + 3, us % 10000);
  return p + 7;
}

[[gnu::always_inline]] inline char* LineFormatter::put_time(char* p, const can_io::CandumpRecord& record) {
  const std::string_view t = record.time_text;
  if (t.size() < 16 || t.size() > 32 || t[0] == '0') return put_time(p, record.frame.t_ns);
  std::memcpy(p, t.data(), 16);  // 16..32 characters as two overlapping 16-byte copies
  std::memcpy(p + t.size() - 16, t.data() + t.size() - 16, 16);
  return p + t.size();
}

[[gnu::always_inline]] inline char* LineFormatter::put_iface_json(char* p, std::string_view iface) {
  if (!iface_known_ || iface.size() != iface_len_ || !same_bytes(iface.data(), iface_.data(), iface_len_)) {
    iface_known_ = true;
    iface_len_ = iface.size();
    std::memcpy(iface_.data(), iface.data(), iface.size());
    iface_json_len_ = static_cast<std::size_t>(put_json_string(iface_json_.data(), iface) - iface_json_.data());
  }
  std::memcpy(p, iface_json_.data(), 16);
  if (iface_json_len_ > 16) std::memcpy(p + 16, iface_json_.data() + 16, iface_json_len_ - 16);
  return p + iface_json_len_;
}

std::size_t LineFormatter::text(const can_io::CandumpRecord& record, const dbw::FrameSignals& s, char (&buf)[kMaxLine]) {
  char* p = put_time(buf, record);
  *p++ = ' ';
  p = put_text_header(p, record, s);
  if (!s.status.ok()) {
    p = put_lit(p, " ! ");
    p = put_reason(p, s, record.frame.frame);
    *p = '\0';
    return static_cast<std::size_t>(p - buf);
  }
  // Values first ("NAME=value unit", two blanks apart, one before the first); the flags that
  // are set kept aside and listed in brackets after them; a run of characters as one string.
  const char* const limit = buf + kMaxLine - 1 - kPieceRoom;  // a piece may start before limit
  std::array<const FieldText*, dbw::kMaxSignals> flags;  // only [0, flag_count) is read
  std::size_t flag_count = 0;
  std::size_t from = 1;
  const MessageText& m = texts_of(s);  // a frame that decodes has its message
  for (const dbw::Signal* x = s.begin(); x != s.end(); ++x) {
    const FieldText& t = text_of(m, *s.spec, *x);
    if (x->flag) {
      if (x->raw != 0) flags[flag_count++] = &t;
      continue;
    }
    if (p >= limit) continue;
    if (x->kind == dbw::FieldKind::kChar) {
      p = put_lit(p, "  ") - from;
      x = put_chars(p, x, s.end());
    } else {
      p = put_piece(p, t.text, from, t.text_len);
      p = put_value_text(p, *x, t);
    }
    from = 0;
  }
  // "  [SHIFT STEER PEDALS]": each flag's text piece less its '=', after "  [" or a blank.
  std::size_t listed = 0;
  for (; listed < flag_count && p < limit; ++listed) {
    const FieldText& t = *flags[listed];
    p = listed == 0 ? put_piece(put_lit(p, "  ["), t.text, 2, t.text_len - 1u) : put_piece(p, t.text, 1, t.text_len - 1u);
  }
  if (listed != 0) *p++ = ']';
  if (s.status.reserved_set() && p < limit) {
    p = put_lit(p, "  reserved bits 0x");
    p = put_hex(p, s.status.reserved_bits, 16);
  }
  *p = '\0';
  return static_cast<std::size_t>(p - buf);
}

std::size_t LineFormatter::json(const can_io::CandumpRecord& record, const dbw::FrameSignals& s, char (&buf)[kMaxLine]) {
  char* p = buf;
  const CanFrame& f = record.frame.frame;
  p = put_lit(p, "{\"t\": ");
  p = put_time(p, record);
  p = put_lit(p, ", \"iface\": ");
  p = put_iface_json(p, record.iface.substr(0, 15));
  if (s.descriptor != nullptr) {
    const MessageText& m = texts_of(s);
    std::memcpy(p, m.json.data(), 48);
    p += m.json_len;
  } else {
    p = put_lit(p, ", \"id\": ");
    p = put_uint(p, f.id);
    p = put_lit(p, ", \"name\": null");
  }
  if (!s.status.ok()) {
    char reason[kPieceRoom];
    const auto n = static_cast<std::size_t>(put_reason(reason, s, f) - reason);
    p = put_lit(p, ", \"error\": ");
    p = put_json_string(p, std::string_view(reason, n).substr(0, (kMaxLine - 1 - static_cast<std::size_t>(p - buf) - 2) / 6));
    p = put_lit(p, "}");
    *p = '\0';
    return static_cast<std::size_t>(p - buf);
  }
  const char* const limit = buf + kMaxLine - 1 - kPieceRoom;
  p = put_lit(p, ", \"signals\": {");
  std::size_t from = 2;  // no ", " before the first
  const MessageText& m = texts_of(s);  // a frame that decodes has its message
  for (const dbw::Signal* x = s.begin(); x != s.end() && p < limit; ++x) {
    const FieldText& t = text_of(m, *s.spec, *x);
    p = put_piece(p, t.json, from, t.json_len);
    p = put_number(p, *x);
    from = 0;
  }
  p = put_lit(p, "}}");
  *p = '\0';
  return static_cast<std::size_t>(p - buf);
}

std::size_t LineFormatter::text(const can_io::CandumpRecord& record, const OpenedFrame& frame, char (&buf)[kMaxLine]) {
  const FieldsWriter fields = kLines[frame.message].text;
  if (fields == nullptr || !frame.status.ok()) return 0;
  char* p = put_time(buf, record);
  *p++ = ' ';
  p = put(p, record.iface.substr(0, 15));
  *p++ = ' ';
  const MessageText& m = kTexts[frame.message];
  p = fields(put_piece(p, m.text, 0, m.text_len), frame, *memo_);
  *p = '\0';
  return static_cast<std::size_t>(p - buf);
}

std::size_t LineFormatter::json(const can_io::CandumpRecord& record, const OpenedFrame& frame, char (&buf)[kMaxLine]) {
  const FieldsWriter fields = kLines[frame.message].json;
  if (fields == nullptr || !frame.status.ok()) return 0;
  char* p = put_lit(buf, "{\"t\": ");
  p = put_time(p, record);
  p = put_lit(p, ", \"iface\": ");
  p = put_iface_json(p, record.iface.substr(0, 15));
  const MessageText& m = kTexts[frame.message];
  std::memcpy(p, m.json.data(), 48);
  p = fields(put_lit(p + m.json_len, ", \"signals\": {"), frame, *memo_);
  p = put_lit(p, "}}");
  *p = '\0';
  return static_cast<std::size_t>(p - buf);
}

namespace {

/// Collects output lines and writes them in large blocks, one write(2) per 256 KiB, straight
/// to the stream's descriptor (what stdio holds is flushed first; a stream without one, such as
/// fmemopen's, gets fwrite). Remembers the first failed write and its errno.
class OutputBuffer {
 public:
  explicit OutputBuffer(std::FILE* out) : out_(out) {}
  OutputBuffer(const OutputBuffer&) = delete;
  OutputBuffer& operator=(const OutputBuffer&) = delete;

  /// Room for one more line of at most kMaxLine characters and its newline.
  char* line() { return data_.data() + used_; }
  /// Keeps the n characters written at line(); false once writing has failed.
  bool commit(std::size_t n) {
    used_ += n;
    return used_ + kMaxLine + 1 <= data_.size() || flush();
  }
  bool flush() {
    if (used_ != 0 && !failed_ && !write_out()) {
      failed_ = true;
      errno_ = errno;
    }
    used_ = 0;
    return !failed_;
  }
  bool failed() const { return failed_; }
  int error() const { return errno_; }

 private:
  /// Writes data_[0, used_); false with errno set (0 if the stream gave none) when it cannot.
  bool write_out() {
    errno = 0;
    const int fd = ::fileno(out_);
    if (fd < 0) return std::fwrite(data_.data(), 1, used_, out_) == used_ && std::ferror(out_) == 0;
    if (std::fflush(out_) != 0) return false;
    for (std::size_t done = 0; done < used_;) {
      const ssize_t r = ::write(fd, data_.data() + done, used_ - done);
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) return false;
      done += static_cast<std::size_t>(r);
    }
    return true;
  }

  std::FILE* out_;
  std::array<char, std::size_t{256} * 1024> data_;  ///< not zeroed: only [0, used_) is ever read
  std::size_t used_ = 0;
  bool failed_ = false;
  int errno_ = 0;
};

}  // namespace

namespace {

/// Counts an opened frame (`known`: its id is a message's) in the summary.
[[gnu::always_inline]] inline void count_frame(const CanFrame& f, bool known, const OpenedFrame& o, DecodeLogSummary& sum) {
  if (known) {
    ++sum.frames_per_message[o.message];
    if (!o.status.ok()) ++sum.undecodable_per_message[o.message];
  } else if (!f.extended && !f.error && f.id < sum.unknown_standard_ids.size()) {
    ++sum.unknown_standard_ids[f.id];
  } else {
    ++sum.unknown_other_ids[std::uint64_t{f.id} | (std::uint64_t{f.extended} << 32) | (std::uint64_t{f.error} << 33)];
  }
  if (!o.status.ok()) {
    ++sum.rejected_by_reason[static_cast<std::size_t>(o.status.error)];
    return;
  }
  ++sum.decoded;
  if (o.status.reserved_set()) ++sum.reserved_bits_frames;
  if (f.id == dbw::id::kLicense) {
    dbw::License page;
    if (dbw::decode(f, page).ok()) dbw::add_page(sum.license, page);
  }
}

/// The frame's line in `format`: from its payload when its message has a formatter, else from
/// its listing (decoded into `s`). Returns the length.
std::size_t write_line(const can_io::CandumpRecord& rec, const OpenedFrame& o, OutputFormat format, LineFormatter& formatter,
                       dbw::FrameSignals& s, char (&line)[kMaxLine]) {
  const bool json = format == OutputFormat::kJson;
  if (o.message < dbw::kDescriptors.size()) {
    if (const std::size_t n = json ? formatter.json(rec, o, line) : formatter.text(rec, o, line); n != 0) return n;
  }
  dbw::decode_signals(rec.frame.frame, s);
  return json ? formatter.json(rec, s, line) : formatter.text(rec, s, line);
}

}  // namespace

namespace {

/// What the loops do on a status other than `frame`: true to go on (a malformed line, reported
/// on `err`), false to stop (the end, or a read failure, reported).
bool report_non_frame(const can_io::CandumpReader& reader, can_io::CandumpReader::Status st, DecodeLogSummary& sum, std::FILE* err) {
  if (st == can_io::CandumpReader::Status::end) return false;
  (void)std::fprintf(err, st == can_io::CandumpReader::Status::read_failed ? "ulc_decode: %s\n" : "ulc_decode: malformed log line: %s\n",
                     reader.error_message().c_str());
  if (st != can_io::CandumpReader::Status::read_failed) return true;
  sum.read_failed = true;
  return false;
}

/// The reader's line counts into the summary, at the end.
void count_lines(const can_io::CandumpReader& reader, DecodeLogSummary& sum) {
  sum.lines = reader.lines_read();
  sum.ignored_lines = reader.lines_ignored();
  sum.malformed_lines = reader.lines_malformed();
}

/// decode_log with no per-frame output: frames are opened and counted, nothing is formatted,
/// and neither the output buffer nor the formatter is made. Frames come in runs from the
/// reader (next_frames: no times or interfaces made), the lines between runs one by one.
DecodeLogSummary count_log(can_io::CandumpReader& reader, std::FILE* err) {
  DecodeLogSummary sum;
  std::array<CanFrame, 256> run;
  can_io::CandumpRecord rec;
  OpenedFrame o;
  for (;;) {
    const std::size_t n = reader.next_frames(run.data(), run.size());
    for (std::size_t i = 0; i < n; ++i) count_frame(run[i], open_by_id(run[i], o), o, sum);
    sum.frames += n;
    if (n != 0) continue;
    if (const can_io::CandumpReader::Status st = reader.next(rec); st != can_io::CandumpReader::Status::frame) {
      if (!report_non_frame(reader, st, sum, err)) break;
      continue;
    }
    ++sum.frames;
    count_frame(rec.frame.frame, open_by_id(rec.frame.frame, o), o, sum);
  }
  count_lines(reader, sum);
  return sum;
}

}  // namespace

DecodeLogSummary decode_log(can_io::CandumpReader& reader, OutputFormat format, std::FILE* out, std::FILE* err) {
  if (format == OutputFormat::kNone) return count_log(reader, err);
  DecodeLogSummary sum;
  can_io::CandumpRecord rec;
  // Large: on the heap, once per run (the frame loop itself allocates nothing).
  const auto buffer = std::make_unique<OutputBuffer>(out);
  dbw::FrameSignals s;
  OpenedFrame o;
  LineFormatter formatter;
  for (;;) {
    if (const can_io::CandumpReader::Status st = reader.next(rec); st != can_io::CandumpReader::Status::frame) {
      // A malformed line's report goes next to the frames around it on a terminal.
      if (st == can_io::CandumpReader::Status::malformed && buffer->flush()) (void)std::fflush(out);
      if (buffer->failed() || !report_non_frame(reader, st, sum, err)) break;
      continue;
    }
    ++sum.frames;
    count_frame(rec.frame.frame, open_by_id(rec.frame.frame, o), o, sum);
    char (&line)[kMaxLine] = *reinterpret_cast<char(*)[kMaxLine]>(buffer->line());
    const std::size_t n = write_line(rec, o, format, formatter, s, line);
    line[n] = '\n';
    if (!buffer->commit(n + 1)) break;
  }
  if (!buffer->flush() || buffer->failed()) {
    sum.write_failed = true;
    sum.write_errno = buffer->error();
  }
  count_lines(reader, sum);
  return sum;
}

std::string escaped(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f && c != '\\') {
      out += c;
    } else {
      static constexpr char kDigits[] = "0123456789ABCDEF";
      out += "\\x";
      out += kDigits[u >> 4];
      out += kDigits[u & 0xF];
    }
  }
  return out;
}

bool print_summary(const DecodeLogSummary& s, std::FILE* err) {
  bool ok = true;  // every write checked: a summary that cannot be written is reported
  ok = std::fprintf(err, "ulc_decode: %llu frames from %llu lines (%llu decoded, %llu undecodable; %llu lines ignored, %llu malformed)\n",
               static_cast<unsigned long long>(s.frames), static_cast<unsigned long long>(s.lines),
               static_cast<unsigned long long>(s.decoded), static_cast<unsigned long long>(s.frames - s.decoded),
               static_cast<unsigned long long>(s.ignored_lines), static_cast<unsigned long long>(s.malformed_lines)) >= 0 && ok;
  ok = std::fprintf(err, "  %-8s %-20s %8s %12s\n", "id", "message", "frames", "undecodable") >= 0 && ok;
  for (std::size_t i = 0; i < dbw::kDescriptors.size(); ++i) {
    if (s.frames_per_message[i] == 0) continue;
    ok = std::fprintf(err, "  %03X      %-20s %8llu %12llu\n", static_cast<unsigned>(dbw::kDescriptors[i].id),
                 dbw::kDescriptors[i].name, static_cast<unsigned long long>(s.frames_per_message[i]),
                 static_cast<unsigned long long>(s.undecodable_per_message[i])) >= 0 && ok;
  }
  for (std::size_t id = 0; id < s.unknown_standard_ids.size(); ++id) {
    if (s.unknown_standard_ids[id] == 0) continue;
    const auto count = static_cast<unsigned long long>(s.unknown_standard_ids[id]);
    ok = std::fprintf(err, "  %03X      %-20s %8llu %12llu\n", static_cast<unsigned>(id), "(unknown)", count, count) >= 0 && ok;
  }
  for (const auto& [key, count] : s.unknown_other_ids) {
    const bool extended = (key >> 32) & 1u;
    const bool error = (key >> 33) & 1u;
    const auto id = static_cast<unsigned>(key & 0xFFFFFFFFu);
    const char* what = error ? "(error frame)" : extended ? "(extended, unknown)" : "(unknown)";
    ok = std::fprintf(err, extended || error ? "  %08X %-20s %8llu %12llu\n" : "  %03X      %-20s %8llu %12llu\n", id, what,
                 static_cast<unsigned long long>(count), static_cast<unsigned long long>(count)) >= 0 && ok;
  }
  bool any = false;
  for (std::size_t r = 1; r < kDecodeErrorCount; ++r) {
    if (s.rejected_by_reason[r] == 0) continue;
    ok = std::fprintf(err, "%s%s %llu", any ? ", " : "  undecodable: ", dbw::to_string(static_cast<dbw::DecodeError>(r)),
                 static_cast<unsigned long long>(s.rejected_by_reason[r])) >= 0 && ok;
    any = true;
  }
  if (any) ok = std::fprintf(err, "\n") >= 0 && ok;
  if (s.reserved_bits_frames != 0) {
    ok = std::fprintf(err, "  reserved bits set in %llu decoded frames (accepted, see docs/protocol.md)\n",
                 static_cast<unsigned long long>(s.reserved_bits_frames)) >= 0 && ok;
  }
  const dbw::LicenseAssembler& a = s.license;
  if (a.pages_seen != 0) {
    ok = std::fprintf(err, "  license:") >= 0 && ok;
    if (dbw::vin_complete(a)) {
      ok = std::fprintf(err, " VIN %s", escaped(dbw::vin(a)).c_str()) >= 0 && ok;
    } else {
      ok = std::fprintf(err, " VIN incomplete") >= 0 && ok;
    }
    if (dbw::date_complete(a)) {
      ok = std::fprintf(err, ", build date %s", escaped(dbw::build_date(a)).c_str()) >= 0 && ok;
    } else {
      ok = std::fprintf(err, ", build date incomplete") >= 0 && ok;
    }
    if (dbw::mac_complete(a)) {
      ok = std::fprintf(err, ", MAC %02X:%02X:%02X:%02X:%02X:%02X\n", a.mac[0], a.mac[1], a.mac[2], a.mac[3], a.mac[4], a.mac[5]) >= 0 && ok;
    } else {
      ok = std::fprintf(err, ", MAC incomplete\n") >= 0 && ok;
    }
  }
  return std::fflush(err) == 0 && ok;
}

}  // namespace ulc::apps

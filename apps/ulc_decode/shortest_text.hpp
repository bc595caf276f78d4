#pragma once
// Numbers as the generated descriptions print them (the DBC, docs/protocol.md's field tables):
// the shortest text that reads back as the same value (Python's repr, which cantools reads).

#include <charconv>
#include <cstdint>
#include <string>

namespace ulc::apps {

inline std::string shortest_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, static_cast<std::size_t>(r.ptr - buf));
}

inline std::string shortest_text(std::int64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, static_cast<std::size_t>(r.ptr - buf));
}

}  // namespace ulc::apps

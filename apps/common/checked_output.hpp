#pragma once
// Write checks for the programs: an output that fails is an error naming the file and the OS
// reason, never a silent exit 0 (issue 10, defect 3).

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <utility>

namespace ulc::apps {

/// Flushes std::cout and C's stdout. Returns "" when everything written so far reached the
/// descriptor, else "stdout: <what> failed: <OS reason>".
inline std::string flush_stdout(const std::string& what = "writing") {
  errno = 0;
  std::cout.flush();
  const bool cpp_ok = static_cast<bool>(std::cout);
  const bool c_ok = std::fflush(stdout) == 0 && std::ferror(stdout) == 0;
  if (cpp_ok && c_ok) return "";
  const int err = errno;
  return "stdout: " + what + " failed: " + (err != 0 ? std::strerror(err) : "stream error");
}

/// Throws std::runtime_error "stdout: writing failed: <OS reason>" when what was just written
/// to std::cout (and flushed, e.g. by std::endl) did not reach the descriptor: call it right
/// after the write, while errno still says why.
inline void require_stdout() {
  if (std::cout && std::ferror(stdout) == 0) return;
  const int err = errno;
  throw std::runtime_error(std::string("stdout: writing failed: ") +
                           (err != 0 ? std::strerror(err) : "stream error"));
}

/// A file the program writes at the end of a run, opened (created or truncated) when the run
/// starts so that an unwritable path is reported before the run, not after it.
class OutputFile {
 public:
  /// Throws std::runtime_error "PATH: cannot write the WHAT: <OS reason>".
  OutputFile(std::string path, std::string what) : path_(std::move(path)), what_(std::move(what)) {
    errno = 0;
    out_.open(path_, std::ios::out | std::ios::trunc);
    if (!out_) throw std::runtime_error(failure("cannot write the " + what_));
  }

  /// Writes `text` and closes the file. Throws std::runtime_error naming the path when the
  /// write or the close fails (a full disk shows only there).
  void commit(const std::string& text) {
    errno = 0;
    out_ << text;
    out_.close();
    if (out_.fail()) throw std::runtime_error(failure("writing the " + what_ + " failed"));
  }

  const std::string& path() const noexcept { return path_; }

 private:
  std::string failure(const std::string& text) const {
    const int err = errno;
    return path_ + ": " + text + (err != 0 ? std::string(": ") + std::strerror(err) : std::string());
  }

  std::string path_;
  std::string what_;
  std::ofstream out_;
};

/// Replaces what stands between `<!-- NAME:begin -->` and `<!-- NAME:end -->` in the file at
/// `path` with "\n" + body, keeping the rest. Throws std::runtime_error naming the path when the
/// file cannot be read, lacks the markers, or cannot be written (`what` names it then).
inline void replace_marked_section(const std::string& path, const std::string& name,
                                   const std::string& body, const std::string& what) {
  const std::string begin = "<!-- " + name + ":begin -->";
  const std::string end = "<!-- " + name + ":end -->";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  const std::size_t b = text.find(begin);
  const std::size_t e = text.find(end);
  if (b == std::string::npos || e == std::string::npos || e < b) {
    throw std::runtime_error(path + ": needs the markers " + begin + " and " + end);
  }
  in.close();
  OutputFile out(path, what);
  out.commit(text.substr(0, b + begin.size()) + "\n" + body + text.substr(e));
}

}  // namespace ulc::apps

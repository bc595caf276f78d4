// ulc_decode: decodes a candump log of the Pacifica DBW / ULC bus, one line per frame.
//
//   ulc_decode drive.log            text, one line per frame
//   candump -L can0 | ulc_decode    the same from stdin
//   ulc_decode --json drive.log     one JSON object per line
//
// Exit status: 0 when every line was read and every output written; 1 when a line was
// malformed or reading failed; 2 when the log cannot be opened; 3 when the output cannot be
// written (stdout full or closed: the message names it and the OS reason; or the summary on
// stderr); CLI11's codes
// (above 100) for a bad command line. Frames that do not decode (unknown id, short, ...) are
// data, not failures: they are printed with their reason and counted in the summary.

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "apps/common/checked_output.hpp"
#include "apps/common/version_text.hpp"
#include "apps/ulc_decode/dbc.hpp"
#include "apps/ulc_decode/decode_log.hpp"
#include "apps/ulc_decode/field_tables.hpp"
#include "can_io/candump.hpp"
#include "ulc/dbw/pacifica.hpp"

// A function try block: nothing the set-up throws (CLI11, allocation) escapes main.
int main(int argc, char** argv) try {
  CLI::App app{
      "Decodes a candump log (the `candump -L` form, e.g. \"(1699999999.123456) can0 065#0011223344556677\",\n"
      "or what plain `candump can0` / `candump -ta can0` print, e.g. \"  can0  065   [8]  00 11 22 33 44 55 66 77\")\n"
      "of the Chrysler Pacifica drive-by-wire and ULC messages, one line per frame on stdout.\n"
      "Frames that do not decode are printed with the reason; malformed log lines are reported\n"
      "on stderr with their line number; a summary of frames per message goes to stderr at the end.\n"
      "Exit status: 0 ok, 1 malformed line or read error, 2 log cannot be opened,\n"
      "3 output (or the summary on stderr) cannot be written, above 100 bad command line."};
  app.name("ulc_decode");
  app.set_version_flag("--version", ulc::apps::version_text("ulc_decode"));
  std::string path = "-";
  bool json = false;
  bool summary_only = false;
  bool no_summary = false;
  bool dbc = false;
  bool markdown_fields = false;
  std::string field_tables_doc;
  app.add_option("log", path, "candump log file; \"-\" (the default) reads stdin");
  auto* json_opt = app.add_flag("--json", json,
                                "one JSON object per frame: {\"t\", \"iface\", \"id\", \"name\", \"signals\"}; "
                                "a frame that does not decode has \"error\" instead of \"signals\"");
  auto* only_opt = app.add_flag("--summary-only", summary_only, "print no frames, only the summary");
  auto* none_opt = app.add_flag("--no-summary", no_summary, "do not print the summary on stderr");
  auto* dbc_opt = app.add_flag("--dbc", dbc,
                               "print the DBC of the protocol, generated from its message descriptions "
                               "(ulc/dbw/pacifica_dbw.dbc is this output), and exit");
  dbc_opt->excludes(json_opt, only_opt, none_opt);
  auto* md_opt = app.add_flag("--markdown-fields", markdown_fields,
                              "print docs/protocol.md's field tables, generated from the message "
                              "descriptions, and exit");
  auto* write_opt = app.add_option("--write-field-tables", field_tables_doc,
                                   "replace the field tables between <!-- message-fields:begin --> and "
                                   "<!-- message-fields:end --> in this file (docs/protocol.md) with "
                                   "--markdown-fields' output, and exit");
  md_opt->excludes(json_opt, only_opt, none_opt, dbc_opt, write_opt);
  write_opt->excludes(json_opt, only_opt, none_opt, dbc_opt);
  only_opt->excludes(json_opt);
  only_opt->excludes(none_opt);
  CLI11_PARSE(app, argc, argv);

  if (!field_tables_doc.empty()) {
    try {
      ulc::apps::replace_marked_section(field_tables_doc, "message-fields",
                                        ulc::apps::markdown_field_tables(ulc::dbw::pacifica::kPlatform),
                                        "the field tables");
    } catch (const std::exception& e) {
      (void)std::fprintf(stderr, "ulc_decode: %s\n", e.what());
      return 3;
    }
    return 0;
  }
  if (dbc || markdown_fields) {
    const std::string text = dbc ? ulc::apps::dbc_text(ulc::dbw::pacifica::kPlatform)
                                 : ulc::apps::markdown_field_tables(ulc::dbw::pacifica::kPlatform);
    errno = 0;
    if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0) {
      (void)std::fprintf(stderr, "ulc_decode: cannot write to stdout: %s\n", errno != 0 ? std::strerror(errno) : "write error");
      return 3;
    }
    return 0;
  }
  const ulc::apps::OutputFormat format = summary_only ? ulc::apps::OutputFormat::kNone
                                         : json       ? ulc::apps::OutputFormat::kJson
                                                      : ulc::apps::OutputFormat::kText;
  ulc::apps::DecodeLogSummary summary;
  if (path == "-") {
    ulc::can_io::CandumpReader reader(0, "stdin");
    summary = ulc::apps::decode_log(reader, format, stdout, stderr);
  } else {
    try {
      ulc::can_io::CandumpReader reader = ulc::can_io::CandumpReader::open(path);
      summary = ulc::apps::decode_log(reader, format, stdout, stderr);
    } catch (const std::exception& e) {
      (void)std::fprintf(stderr, "ulc_decode: %s\n", e.what());
      return 2;
    }
  }
  if (summary.frames == 0 && summary.ignored_lines != 0) {
    (void)std::fprintf(stderr,
                 "ulc_decode: no frame among %llu lines; expected candump -L lines such as "
                 "\"(1699999999.123456) can0 065#0011223344556677\" or candump lines such as "
                 "\"  can0  065   [8]  00 11 22 33 44 55 66 77\"\n",
                 static_cast<unsigned long long>(summary.lines));
  }
  errno = 0;
  if (!summary.write_failed && (std::fflush(stdout) != 0 || std::ferror(stdout) != 0)) {
    summary.write_failed = true;
    summary.write_errno = errno;
  }
  if (summary.write_failed) {
    (void)std::fprintf(stderr, "ulc_decode: cannot write to stdout: %s\n",
                 summary.write_errno != 0 ? std::strerror(summary.write_errno) : "write error");
  }
  if (!no_summary && !ulc::apps::print_summary(summary, stderr)) return 3;  // stderr closed or full
  if (summary.write_failed) return 3;
  return summary.malformed_lines != 0 || summary.read_failed ? 1 : 0;
} catch (const std::exception& e) {
  (void)std::fprintf(stderr, "ulc_decode: %s\n", e.what());
  return 2;
}

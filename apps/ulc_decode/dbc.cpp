#include "apps/ulc_decode/dbc.hpp"
#include "apps/ulc_decode/shortest_text.hpp"

#include <charconv>
#include <cstdint>
#include <string_view>

namespace ulc::apps {

namespace {

std::string number(double v) { return shortest_text(v); }
std::string integer(std::int64_t v) { return shortest_text(v); }

void signal_line(std::string& out, const dbw::MessageSpec& m, const dbw::FieldSpec& f, bool is_mux) {
  out += " SG_ ";
  out += f.dbc_name;
  if (is_mux) {
    out += " M";
  } else if (f.mode != dbw::kAnyMode) {
    out += " m" + integer(f.mode);
  }
  out += " : " + integer(f.start) + "|" + integer(f.len) + "@1" + (f.sign == dbw::Sign::kSigned ? "-" : "+");
  out += " (" + number(f.scale.step()) + ",0)";
  out += " [" + number(f.min_value()) + "|" + number(f.max_value()) + "]";
  out += " \"";
  out += f.unit;
  out += "\" ";
  out += m.receiver;
  out += "\n";
}

}  // namespace

std::string dbc_text(const dbw::Platform& platform) {
  std::string out;
  out += "VERSION \"";
  out += platform.dbc_version;
  out += "\"\n\nNS_ :\n\tCM_\n\tBA_DEF_\n\tBA_\n\tVAL_\n\tBA_DEF_DEF_\n\nBS_:\n\nBU_: ";
  out += platform.nodes;
  out += "\n\n";
  for (std::size_t i = 0; i < platform.message_count; ++i) {
    const dbw::MessageSpec& m = *platform.messages[i];
    out += "BO_ " + integer(m.descriptor->id) + " " + m.descriptor->name + ": " + integer(m.descriptor->length) + " ";
    out += m.transmitter;
    out += "\n";
    // The multiplexer goes just before the first field it selects, as DBC readers expect.
    bool mux_written = false;
    for (std::uint8_t k = 0; k < m.field_count; ++k) {
      const dbw::FieldSpec& f = m.fields[k];
      if (k == static_cast<std::uint8_t>(m.mode_field) && m.mode_field >= 0) {
        if (!mux_written) signal_line(out, m, f, true);
        mux_written = true;
        continue;
      }
      if (f.mode != dbw::kAnyMode && !mux_written) {
        signal_line(out, m, m.fields[m.mode_field], true);
        mux_written = true;
      }
      signal_line(out, m, f, false);
    }
    out += "\n";
  }
  out += "CM_ \"";
  out += platform.comment;
  out += "\";\n";
  for (std::size_t i = 0; i < platform.message_count; ++i) {
    const dbw::MessageSpec& m = *platform.messages[i];
    out += "CM_ BO_ " + integer(m.descriptor->id) + " \"" + m.comment + "\";\n";
  }
  out += "BA_DEF_ BO_ \"GenMsgCycleTime\" INT 0 65535;\nBA_DEF_DEF_ \"GenMsgCycleTime\" 0;\n";
  for (std::size_t i = 0; i < platform.message_count; ++i) {
    const dbw::MessageSpec& m = *platform.messages[i];
    out += "BA_ \"GenMsgCycleTime\" BO_ " + integer(m.descriptor->id) + " " + integer(m.descriptor->period_ms) + ";\n";
  }
  for (std::size_t i = 0; i < platform.message_count; ++i) {
    const dbw::MessageSpec& m = *platform.messages[i];
    auto values = [&](const dbw::FieldSpec& f) {
      if (f.value_count == 0) return;
      out += "VAL_ " + integer(m.descriptor->id) + " " + f.dbc_name;
      for (std::uint8_t v = 0; v < f.value_count; ++v) {
        out += " " + integer(f.values[v].raw) + " \"" + f.values[v].name + "\"";
      }
      out += " ;\n";
    };
    if (m.mode_field >= 0) values(m.fields[m.mode_field]);
    for (std::uint8_t k = 0; k < m.field_count; ++k) {
      if (k != static_cast<std::uint8_t>(m.mode_field) || m.mode_field < 0) values(m.fields[k]);
    }
  }
  return out;
}

}  // namespace ulc::apps

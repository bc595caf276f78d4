#pragma once
// docs/protocol.md's field tables, written from the message descriptions (ulc/dbw/spec.hpp):
// what `ulc_decode --markdown-fields` prints and what stands between the markers
// <!-- message-fields:begin --> and <!-- message-fields:end --> of docs/protocol.md
// (tests/dbw checks that they are equal; `ulc_decode --write-field-tables docs/protocol.md`
// rewrites the section).
//
// Per message: a "### 0x0NN Name" heading; its DLC, direction, period and receiver timeout;
// a table of its fields (DBC names, by start bit, then name) with bits, type (mode-dependent
// fields with the mode value that selects them), scale, unit, encode range and notes; and the
// reserved (Unimplemented) bits of each mode, modes with the same bits listed together.

#include <string>

#include "ulc/dbw/spec.hpp"

namespace ulc::apps {

std::string markdown_field_tables(const dbw::Platform& platform);

}  // namespace ulc::apps

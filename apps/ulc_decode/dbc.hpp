#pragma once
// The DBC of a platform, written from its message descriptions (ulc/dbw/spec.hpp): what
// `ulc_decode --dbc` prints and ulc/dbw/pacifica_dbw.dbc must equal (tests/dbw checks it).
//
// Little-endian signals with their exact scale as the factor, the encode range as [min|max],
// mode-dependent fields multiplexed by their mode field (the multiplexer listed just before
// them), value tables for enumerations and special raw values, the period as GenMsgCycleTime,
// and each message's comment.

#include <string>

#include "ulc/dbw/spec.hpp"

namespace ulc::apps {

std::string dbc_text(const dbw::Platform& platform);

}  // namespace ulc::apps

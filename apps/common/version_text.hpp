#pragma once
// What every program prints for --version (CLI11's set_version_flag).

#include <string>

namespace ulc::apps {

/// "<program> <ULC_VERSION>", e.g. "ulc_node 0.1.0", then a line naming the project and license.
std::string version_text(const std::string& program);

}  // namespace ulc::apps

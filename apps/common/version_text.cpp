#include "apps/common/version_text.hpp"

#include "ulc/version.hpp"

namespace ulc::apps {

std::string version_text(const std::string& program) {
  return program + " " + ULC_VERSION +
         "\nULC, the Universal Lat/Lon Controller. BSD-3-Clause license, (c) The ULC authors.";
}

}  // namespace ulc::apps

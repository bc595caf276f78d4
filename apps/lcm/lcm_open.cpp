#include "apps/lcm/lcm_open.hpp"

#include <lcm/lcm-cpp.hpp>

namespace ulc::lcm_io {

std::string describe_url(const std::string& url) {
  if (!url.empty()) return "'" + url + "'";
  return std::string("its default URL (") + kLcmDefaultUrl +
         " unless $LCM_DEFAULT_URL says otherwise)";
}

std::unique_ptr<lcm::LCM> open_lcm(const std::string& url) {
  auto lcm = std::make_unique<lcm::LCM>(url);
  if (!lcm->good()) {
    throw LcmOpenError("LCM cannot open " + describe_url(url) +
                       (url.empty() ? " (for udpm: is there a multicast route?)" : ""));
  }
  return lcm;
}

}  // namespace ulc::lcm_io

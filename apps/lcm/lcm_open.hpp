#pragma once
// Opening LCM, once per process: ulc_node's telemetry publisher and its command input share
// one lcm::LCM (one UDP multicast membership, one receive thread).

#include <memory>
#include <stdexcept>
#include <string>

namespace lcm {
class LCM;
}

namespace ulc::lcm_io {

/// The URL LCM uses when given none and $LCM_DEFAULT_URL is unset. ttl=0: nothing leaves the host.
inline constexpr const char* kLcmDefaultUrl = "udpm://239.255.76.67:7667?ttl=0";

/// LCM refused a URL, or cannot receive on it.
class LcmOpenError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "'memq://'", or for the empty URL "its default URL (...)": how messages name a URL.
std::string describe_url(const std::string& url);

/// Opens LCM at `url`; the empty string means LCM's default ($LCM_DEFAULT_URL, else
/// kLcmDefaultUrl). Publishing only needs this; receiving starts with the first subscription.
/// Throws LcmOpenError naming the URL if LCM refuses it.
std::unique_ptr<lcm::LCM> open_lcm(const std::string& url);

}  // namespace ulc::lcm_io

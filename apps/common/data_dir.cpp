#include "apps/common/data_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace ulc::apps {

namespace fs = std::filesystem;

namespace {

/// The installed parameter directory next to the running program, or "" when there is none.
std::string installed_params_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const fs::path params = exe.parent_path() / ULC_BIN_TO_DATA_DIR / "params";
  if (!fs::is_directory(params, ec)) return {};
  return params.lexically_normal().string();
}

}  // namespace

std::string default_params_dir() {
  if (const char* env = std::getenv("ULC_DATA_DIR"); env != nullptr && *env != '\0') {
    return (fs::path(env) / "params").string();
  }
  std::string installed = installed_params_dir();
  if (!installed.empty()) return installed;
  return (fs::path(ULC_SOURCE_DATA_DIR) / "params").string();
}

}  // namespace ulc::apps

#pragma once
// The shared body of the YAML loader harnesses: any text either parses and loads, or is refused
// with params::ParamError (which names the file and the field). Any other exception escaping
// the loader (yaml-cpp's BadConversion, std::out_of_range, ...) is a finding: the user would
// get a message that names no field. Parse errors of the YAML itself come from YAML::Load here
// (load_yaml_file turns them into ParamError with the line for files).

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "ulc/params/yaml_fields.hpp"

namespace ulc::fuzz {

inline constexpr const char* kFuzzFile = "fuzz.yaml";

template <class Load, class Check>
int load_yaml_input(const std::uint8_t* data, std::size_t size, Load load, Check check) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const YAML::Exception&) {
    return 0;  // not YAML: the file loader reports it with the line
  }
  try {
    check(load(root));
  } catch (const params::ParamError& e) {
    const std::string what = e.what();
    if (what.find(kFuzzFile) == std::string::npos) {
      std::fprintf(stderr, "ParamError without the file name: %s\n", what.c_str());
      std::abort();
    }
  }
  return 0;
}

/// Aborts with `what` unless `cond`.
inline void require(bool cond, const char* what) {
  if (!cond) {
    std::fprintf(stderr, "invariant broken: %s\n", what);
    std::abort();
  }
}

}  // namespace ulc::fuzz

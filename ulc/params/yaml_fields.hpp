#pragma once
// Range-checked reading of YAML parameter files. Each loader walks its section with a
// Section, asking for every field by name with its allowed range; the first bad, missing or
// unknown field throws ParamError naming the file, the field, the value and the range.
// Parameters are read once at start-up, so exceptions are fine here (never in a step).

#include <yaml-cpp/yaml.h>

#include <set>
#include <stdexcept>
#include <string>

namespace ulc::params {

class ParamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The name of a key of the mapping at `where` ("file: path"); a map, a list or a null as a key
/// names no field, so it throws ParamError: "WHERE has a key that is not a name (a map)".
std::string key_name(const YAML::Node& key, const std::string& where);

/// Parses a YAML file, turning syntax errors into ParamError with the file name and line.
YAML::Node load_yaml_file(const std::string& path);

/// One mapping of a parameter file, e.g. `vehicle:`. Its path ("vehicle") prefixes every field
/// name in errors: "params/pacifica.yaml: vehicle.wheelbase_m = -3 is outside [0.5, 10] m".
class Section {
 public:
  /// Opens `key` of `parent`; throws if it is missing or not a mapping.
  Section(const YAML::Node& parent, const std::string& key, std::string file,
          const std::string& parent_path = "");

  /// A required number within [lo, hi] (inclusive); unit is for the error text only.
  double number(const std::string& key, double lo, double hi, const char* unit);
  /// A required whole number within [lo, hi].
  long integer(const std::string& key, long lo, long hi);
  /// A required true/false.
  bool boolean(const std::string& key);
  /// A required string.
  std::string text(const std::string& key);
  /// A required nested mapping.
  Section section(const std::string& key);
  /// The raw node of a required field, for lists and tables the caller checks itself.
  YAML::Node node(const std::string& key);

  bool has(const std::string& key) const;
  /// key_name(key, "file: path") for a key of this mapping.
  std::string key_name(const YAML::Node& key) const;
  /// Throws if the mapping holds a key that no call above asked for (catches typos).
  void reject_unknown() const;

  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  /// "file: path.key" for error messages.
  std::string where(const std::string& key) const;

 private:
  YAML::Node required(const std::string& key);

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> asked_;
};

}  // namespace ulc::params

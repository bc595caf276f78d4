#include "ulc/params/yaml_fields.hpp"

#include <cmath>
#include <sstream>

namespace ulc::params {

YAML::Node load_yaml_file(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ParamError(path + ": cannot open parameter file");
  } catch (const YAML::ParserException& e) {
    throw ParamError(path + ": YAML syntax error at line " + std::to_string(e.mark.line + 1) +
                     ": " + e.msg);
  }
}

Section::Section(const YAML::Node& parent, const std::string& key, std::string file,
                 const std::string& parent_path)
    : file_(std::move(file)), path_(parent_path.empty() ? key : parent_path + "." + key) {
  if (!parent.IsMap() || !parent[key]) {
    throw ParamError(file_ + ": missing section " + path_);
  }
  node_ = parent[key];
  if (!node_.IsMap()) {
    throw ParamError(file_ + ": " + path_ + " must be a mapping of fields");
  }
}

std::string Section::where(const std::string& key) const { return file_ + ": " + path_ + "." + key; }

std::string Section::key_name(const YAML::Node& key) const { return params::key_name(key, file_ + ": " + path_); }

std::string key_name(const YAML::Node& key, const std::string& where) {
  if (!key.IsScalar()) {
    throw ParamError(where + " has a key that is not a name (a " +
                     (key.IsMap() ? "map" : key.IsSequence() ? "list" : "null") + ")");
  }
  return key.Scalar();
}

bool Section::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node Section::required(const std::string& key) {
  asked_.insert(key);
  YAML::Node n = node_[key];
  if (!n) {
    throw ParamError(where(key) + " is missing");
  }
  return n;
}

double Section::number(const std::string& key, double lo, double hi, const char* unit) {
  const YAML::Node n = required(key);
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
    throw ParamError(where(key) + " = '" + (n.IsScalar() ? n.Scalar() : std::string("<not a scalar>")) +
                     "' is not a finite number");
  }
  if (v < lo || v > hi) {
    std::ostringstream s;
    s << where(key) << " = " << v << " is outside [" << lo << ", " << hi << "] " << unit;
    throw ParamError(s.str());
  }
  return v;
}

long Section::integer(const std::string& key, long lo, long hi) {
  const YAML::Node n = required(key);
  long v = 0;
  if (!n.IsScalar() || !YAML::convert<long>::decode(n, v)) {
    throw ParamError(where(key) + " = '" + (n.IsScalar() ? n.Scalar() : std::string("<not a scalar>")) +
                     "' is not a whole number");
  }
  if (v < lo || v > hi) {
    std::ostringstream s;
    s << where(key) << " = " << v << " is outside [" << lo << ", " << hi << "]";
    throw ParamError(s.str());
  }
  return v;
}

bool Section::boolean(const std::string& key) {
  const YAML::Node n = required(key);
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    throw ParamError(where(key) + " = '" + (n.IsScalar() ? n.Scalar() : std::string("<not a scalar>")) +
                     "' is not true or false");
  }
  return v;
}

std::string Section::text(const std::string& key) {
  const YAML::Node n = required(key);
  if (!n.IsScalar()) {
    throw ParamError(where(key) + " must be a string");
  }
  return n.Scalar();
}

Section Section::section(const std::string& key) {
  asked_.insert(key);
  return Section(node_, key, file_, path_);
}

YAML::Node Section::node(const std::string& key) { return required(key); }

void Section::reject_unknown() const {
  for (const auto& kv : node_) {
    const std::string key = key_name(kv.first);
    if (asked_.count(key) == 0) {
      throw ParamError(where(key) + " is not a known field (misspelt?)");
    }
  }
}

}  // namespace ulc::params

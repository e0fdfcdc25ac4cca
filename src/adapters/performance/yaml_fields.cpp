#include "yaml_fields.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "performance_data_error.hpp"

namespace tma::performance {
namespace {

std::string range_text(double min, double max) {
  std::ostringstream s;
  s << "[" << min << ", ";
  if (max >= std::numeric_limits<double>::max()) {
    s << "inf)";
  } else {
    s << max << "]";
  }
  return s.str();
}

} // namespace

YamlFields YamlFields::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw PerformanceDataError(path, "", "cannot open the file");
  YamlFields f;
  f.file_ = path;
  try {
    f.root_ = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw PerformanceDataError(path, "",
                               "not valid YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!f.root_.IsMap()) throw PerformanceDataError(path, "", "the top level is not a mapping");
  return f;
}

YAML::Node YamlFields::find(const std::string& key_path) const {
  // Copy construction and reset() rebind without writing; operator= would overwrite the tree.
  YAML::Node node(root_);
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key_path.find('.', start);
    const std::string key = key_path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!node.IsMap()) return YAML::Node(YAML::NodeType::Null);
    const YAML::Node child = static_cast<const YAML::Node&>(node)[key];
    if (!child.IsDefined() || child.IsNull()) return YAML::Node(YAML::NodeType::Null);
    node.reset(child);
    if (dot == std::string::npos) return node;
    start = dot + 1;
  }
}

bool YamlFields::has(const std::string& key_path) const { return !find(key_path).IsNull(); }

YAML::Node YamlFields::scalar(const std::string& key_path) const {
  const YAML::Node n = find(key_path);
  if (n.IsNull()) throw PerformanceDataError(file_, key_path, "missing or null, a value is needed");
  if (!n.IsScalar()) throw PerformanceDataError(file_, key_path, "is not a single value");
  return n;
}

double YamlFields::number(const std::string& key_path, double min, double max) const {
  const YAML::Node n = scalar(key_path);
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw PerformanceDataError(file_, key_path, "'" + n.Scalar() + "' is not a number (line " +
                                                    std::to_string(n.Mark().line + 1) + ")");
  }
  if (!std::isfinite(v) || v < min || v > max) {
    throw PerformanceDataError(file_, key_path, "'" + n.Scalar() + "' is out of range " + range_text(min, max) +
                                                    " (line " + std::to_string(n.Mark().line + 1) + ")");
  }
  return v;
}

int YamlFields::integer(const std::string& key_path, int min, int max) const {
  const double v = number(key_path, min, max);
  if (v != std::floor(v)) throw PerformanceDataError(file_, key_path, "must be a whole number");
  return static_cast<int>(v);
}

std::string YamlFields::text(const std::string& key_path) const {
  const std::string s = scalar(key_path).Scalar();
  if (s.empty()) throw PerformanceDataError(file_, key_path, "is empty, a name is needed");
  return s;
}

} // namespace tma::performance

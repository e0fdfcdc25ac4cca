#include "config_node.hpp"

#include <cmath>
#include <sstream>

namespace tma::config {

namespace {
std::string range_text(double min, double max) {
  std::ostringstream s;
  s << "allowed range [" << min << ", " << max << "]";
  return s.str();
}
}  // namespace

ConfigNode ConfigNode::load_file(const std::string& path) {
  try {
    YAML::Node root = YAML::LoadFile(path);
    if (!root.IsMap()) throw ConfigError(path, "", "expected a mapping of settings at the top level");
    return ConfigNode(root, path, "");
  } catch (const YAML::BadFile&) {
    throw ConfigError(path, "", "cannot open the file");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, "", std::string("not valid YAML: ") + e.what());
  }
}

ConfigNode::ConfigNode(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) throw ConfigError(file_, path_, "expected a mapping");
}

std::string ConfigNode::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void ConfigNode::fail(const std::string& key, const std::string& what) const {
  throw ConfigError(file_, key_path(key), what);
}

bool ConfigNode::has(const std::string& key) const {
  return node_ && node_.IsMap() && node_[key] && !node_[key].IsNull();
}

YAML::Node ConfigNode::scalar_node(const std::string& key) {
  read_.insert(key);
  YAML::Node n = node_[key];
  if (!n.IsScalar()) fail(key, "expected a single value");
  return n;
}

double ConfigNode::number(const std::string& key, double fallback, double min, double max) {
  if (!has(key)) {
    read_.insert(key);
    return fallback;
  }
  return required_number(key, min, max);
}

double ConfigNode::required_number(const std::string& key, double min, double max) {
  if (!has(key)) fail(key, "required, " + range_text(min, max));
  YAML::Node n = scalar_node(key);
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "'" + n.Scalar() + "' is not a number, " + range_text(min, max));
  }
  if (!std::isfinite(v) || v < min || v > max) {
    std::ostringstream s;
    s << "value " << n.Scalar() << " out of " << range_text(min, max);
    fail(key, s.str());
  }
  return v;
}

long long ConfigNode::integer(const std::string& key, long long fallback, long long min, long long max) {
  if (!has(key)) {
    read_.insert(key);
    return fallback;
  }
  YAML::Node n = scalar_node(key);
  long long v = 0;
  try {
    v = n.as<long long>();
  } catch (const YAML::Exception&) {
    fail(key, "'" + n.Scalar() + "' is not an integer, " +
                  range_text(static_cast<double>(min), static_cast<double>(max)));
  }
  if (v < min || v > max) {
    fail(key, "value " + n.Scalar() + " out of " + range_text(static_cast<double>(min), static_cast<double>(max)));
  }
  return v;
}

bool ConfigNode::boolean(const std::string& key, bool fallback) {
  if (!has(key)) {
    read_.insert(key);
    return fallback;
  }
  YAML::Node n = scalar_node(key);
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "'" + n.Scalar() + "' is not true or false");
  }
}

std::string ConfigNode::text(const std::string& key, const std::string& fallback,
                             const std::vector<std::string>& allowed) {
  if (!has(key)) {
    read_.insert(key);
    return fallback;
  }
  return required_text(key, allowed);
}

std::string ConfigNode::required_text(const std::string& key, const std::vector<std::string>& allowed) {
  if (!has(key)) fail(key, "required");
  const std::string v = scalar_node(key).Scalar();
  if (!allowed.empty()) {
    bool ok = false;
    std::string list;
    for (const std::string& a : allowed) {
      ok = ok || a == v;
      list += (list.empty() ? "" : ", ") + a;
    }
    if (!ok) fail(key, "'" + v + "' is not one of: " + list);
  }
  return v;
}

ConfigNode ConfigNode::child(const std::string& key) {
  read_.insert(key);
  if (!has(key)) return ConfigNode(YAML::Node(YAML::NodeType::Map), file_, key_path(key));
  if (!node_[key].IsMap()) fail(key, "expected a mapping of settings");
  return ConfigNode(node_[key], file_, key_path(key));
}

std::vector<ConfigNode> ConfigNode::sequence(const std::string& key) {
  read_.insert(key);
  std::vector<ConfigNode> out;
  if (!has(key)) return out;
  YAML::Node seq = node_[key];
  if (!seq.IsSequence()) fail(key, "expected a list");
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const std::string p = key_path(key) + "[" + std::to_string(i) + "]";
    if (!seq[i].IsMap()) throw ConfigError(file_, p, "expected a mapping of settings");
    out.emplace_back(seq[i], file_, p);
  }
  return out;
}

std::vector<double> ConfigNode::numbers(const std::string& key, double min, double max) {
  read_.insert(key);
  std::vector<double> out;
  if (!has(key)) return out;
  YAML::Node seq = node_[key];
  if (!seq.IsSequence()) fail(key, "expected a list of numbers");
  for (std::size_t i = 0; i < seq.size(); ++i) {
    double v = 0;
    try {
      v = seq[i].as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "element " + std::to_string(i) + " is not a number");
    }
    if (!std::isfinite(v) || v < min || v > max) fail(key, "element " + std::to_string(i) + " out of " + range_text(min, max));
    out.push_back(v);
  }
  return out;
}

void ConfigNode::finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.as<std::string>();
    if (read_.count(k) == 0) {
      std::string known;
      for (const std::string& r : read_) known += (known.empty() ? "" : ", ") + r;
      fail(k, "unknown key (known here: " + known + ")");
    }
  }
}

} // namespace tma::config

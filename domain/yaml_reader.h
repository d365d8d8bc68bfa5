#pragma once
// Strict reading of YAML mappings: every lookup knows its file, line and key path, and
// finish() rejects keys nobody asked for. Errors are domain::InputError.
//
//   YamlMap m = YamlMap::load_file("scenarios/default.yaml");
//   int seed = m.get<int>("seed", 1);
//   YamlMap game = m.map("game");           // required mapping
//   double t = game.get<double>("production_s", 1020.0);
//   game.finish(); m.finish();              // unknown keys -> error naming them
#include <yaml-cpp/yaml.h>

#include <memory>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "domain/error.h"

namespace rcll::domain {

class YamlMap {
 public:
  YamlMap(YAML::Node node, std::string file, std::string path);
  static YamlMap load_file(const std::string& file);
  static YamlMap load_string(const std::string& text, const std::string& name);

  bool has(const std::string& key) const;
  /// Required key.
  template <class T> T get(const std::string& key);
  /// Optional key with a default.
  template <class T> T get(const std::string& key, const T& def);
  /// Required nested mapping / optional nested mapping (empty mapping if absent).
  YamlMap map(const std::string& key);
  YamlMap map_or_empty(const std::string& key);
  /// Sequence of mappings under key (empty if absent).
  std::vector<YamlMap> maps(const std::string& key);
  /// Sequence of scalars under key (empty if absent).
  template <class T> std::vector<T> list(const std::string& key);
  /// All keys in file order (for maps whose keys are data, such as machine names).
  std::vector<std::string> keys() const;
  /// Marks key as known without reading it.
  void touch(const std::string& key) { used_.insert(key); }
  /// Throws if the mapping has keys that were never looked up.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  std::string path_of(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& file() const { return file_; }
  const YAML::Node& node() const { return node_; }
  int line_of(const std::string& key) const;

 private:
  YAML::Node node_;
  std::string file_, path_;
  std::set<std::string> used_;
  template <class T> T convert(const YAML::Node& n, const std::string& key) const;
  /// The sequence at key (marked used; an empty one if absent); fails with `expected` if not a sequence.
  YAML::Node sequence(const std::string& key, const std::string& expected);
};

template <class T>
std::string yaml_expected_name() {
  if constexpr (std::is_same_v<T, bool>) return "true or false";
  else if constexpr (std::is_integral_v<T>) return "an integer";
  else if constexpr (std::is_floating_point_v<T>) return "a number";
  else if constexpr (std::is_same_v<T, std::string>) return "a string";
  else return "a value of another type";
}

/// Bounds every number read from a scenario must keep whatever its key: finite, and
/// |v| <= kYamlMaxMagnitude; keys named `*_s` are seconds (|v| <= kYamlMaxSeconds, one week of
/// game time); keys named `p`, `*_p`, `loss` or `*_rate` are probabilities (0..1).
constexpr double kYamlMaxMagnitude = 1e9;
constexpr double kYamlMaxSeconds = 7 * 24 * 3600.0;
/// "" if v is acceptable for key, else what was expected.
std::string yaml_number_problem(const std::string& key, double v);

template <class T>
T YamlMap::convert(const YAML::Node& n, const std::string& key) const {
  try {
    if constexpr (std::is_floating_point_v<T>) {
      T v = n.as<T>();
      std::string why = yaml_number_problem(key, static_cast<double>(v));
      if (!why.empty()) fail(key, why + ", got '" + n.Scalar() + "'");
      return v;
    } else {
      return n.as<T>();
    }
  } catch (const YAML::Exception&) {
    fail(key, "expected " + yaml_expected_name<T>() + ", got '" +
                  (n.IsScalar() ? n.Scalar() : std::string(n.IsSequence() ? "<sequence>" : "<mapping>")) + "'");
  }
}

template <class T>
T YamlMap::get(const std::string& key) {
  used_.insert(key);
  if (!has(key)) fail(key, "required key is missing");
  return convert<T>(node_[key], key);
}

template <class T>
T YamlMap::get(const std::string& key, const T& def) {
  used_.insert(key);
  if (!has(key)) return def;
  return convert<T>(node_[key], key);
}

template <class T>
std::vector<T> YamlMap::list(const std::string& key) {
  std::vector<T> out;
  YAML::Node n = sequence(key, "expected a sequence");
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(convert<T>(n[i], key + "[" + std::to_string(i) + "]"));
  return out;
}

}  // namespace rcll::domain

#include "domain/yaml_reader.h"

#include <fstream>
#include <sstream>

namespace rcll::domain {

YamlMap::YamlMap(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (node_ && !node_.IsNull() && !node_.IsMap())
    throw InputError(format_location(file_, node_.Mark().line + 1, node_.Mark().column + 1, path_,
                                     "expected a mapping"));
}

YamlMap YamlMap::load_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(format_location(file, 0, 0, "", "cannot open file"));
  std::stringstream ss;
  ss << in.rdbuf();
  return load_string(ss.str(), file);
}

YamlMap YamlMap::load_string(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(format_location(name, e.mark.line + 1, e.mark.column + 1, "", "YAML syntax: " + e.msg));
  }
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw InputError(format_location(name, 1, 1, "", "expected a mapping at the top level"));
  return YamlMap(root, name, "");
}

bool YamlMap::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull(); }

int YamlMap::line_of(const std::string& key) const {
  if (node_.IsMap() && node_[key].IsDefined()) return node_[key].Mark().line + 1;
  return node_.IsDefined() && node_.Mark().line >= 0 ? node_.Mark().line + 1 : 0;
}

void YamlMap::fail(const std::string& key, const std::string& message) const {
  int line = 0, col = 0;
  if (node_.IsMap() && node_[key].IsDefined()) {
    line = node_[key].Mark().line + 1;
    col = node_[key].Mark().column + 1;
  } else if (node_.IsDefined() && node_.Mark().line >= 0) {
    line = node_.Mark().line + 1;
    col = node_.Mark().column + 1;
  }
  throw InputError(format_location(file_, line, col, path_of(key), message));
}

YamlMap YamlMap::map(const std::string& key) {
  used_.insert(key);
  if (!has(key)) fail(key, "required mapping is missing");
  if (!node_[key].IsMap()) fail(key, "expected a mapping");
  return YamlMap(node_[key], file_, path_of(key));
}

YamlMap YamlMap::map_or_empty(const std::string& key) {
  used_.insert(key);
  if (!has(key)) return YamlMap(YAML::Node(YAML::NodeType::Map), file_, path_of(key));
  if (!node_[key].IsMap()) fail(key, "expected a mapping");
  return YamlMap(node_[key], file_, path_of(key));
}

std::vector<YamlMap> YamlMap::maps(const std::string& key) {
  used_.insert(key);
  std::vector<YamlMap> out;
  if (!has(key)) return out;
  YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, "expected a sequence of mappings");
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsMap()) fail(key, "element " + std::to_string(i) + " is not a mapping");
    out.emplace_back(n[i], file_, path_of(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) return out;
  for (auto it = node_.begin(); it != node_.end(); ++it) out.push_back(it->first.as<std::string>());
  return out;
}

void YamlMap::finish() const {
  if (!node_.IsMap()) return;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    std::string k = it->first.as<std::string>();
    if (!used_.count(k)) {
      std::string known;
      for (const auto& u : used_) known += (known.empty() ? "" : ", ") + u;
      throw InputError(format_location(file_, it->first.Mark().line + 1, it->first.Mark().column + 1, path_of(k),
                                       "unknown key (known here: " + known + ")"));
    }
  }
}

}  // namespace rcll::domain

#include "domain/yaml_reader.h"

#include <cmath>
#include <set>

#include "domain/bounded_file.h"

namespace rcll::domain {

YamlMap::YamlMap(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (node_ && !node_.IsNull() && !node_.IsMap())
    throw InputError(format_location(file_, node_.Mark().line + 1, node_.Mark().column + 1, path_,
                                     "expected a mapping"));
}

YamlMap YamlMap::load_file(const std::string& file) { return load_string(read_bounded_file(file, "YAML file"), file); }

std::string yaml_number_problem(const std::string& key_in, double v) {
  std::string key = key_in.substr(0, key_in.find('['));
  if (!std::isfinite(v)) return "expected a finite number";
  if (std::fabs(v) > kYamlMaxMagnitude) return "expected a number of magnitude <= 1e9";
  auto ends = [&](const char* suf) {
    std::string s(suf);
    return key.size() >= s.size() && key.compare(key.size() - s.size(), s.size(), s) == 0;
  };
  if (ends("_s") && std::fabs(v) > kYamlMaxSeconds) return "expected at most 604800 seconds (one week)";
  if ((key == "p" || ends("_p") || key == "loss" || ends("_rate")) && (v < 0 || v > 1))
    return "expected a probability 0..1";
  return "";
}

namespace {
// yaml-cpp 0.7 parses recursively and without a depth limit: a document nested thousands of
// levels deep overflows the stack. Block nesting needs indentation, flow nesting brackets, so
// the depth is bounded by the indentation plus the bracket depth, checked here first.
constexpr int kMaxFlowDepth = 64;
constexpr std::size_t kMaxIndent = 256;
constexpr std::size_t kMaxNodes = 200000;

void check_nesting(const std::string& text, const std::string& name) {
  int depth = 0, line = 1;
  std::size_t col = 0, indent = 0;
  bool in_indent = true, comment = false;
  char quote = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c == '\n' || (c == '\r' && (i + 1 == text.size() || text[i + 1] != '\n'))) {
      ++line;
      col = 0;
      indent = 0;
      in_indent = true;
      comment = false;
      quote = 0;  // a quoted scalar may span lines; counting its brackets only errs on the safe side
      continue;
    }
    ++col;
    if (comment) continue;
    if (in_indent) {
      // indentation, including the compact forms "- - - x" and "? "
      if (c == ' ' || c == '\t' || ((c == '-' || c == '?' || c == ':') && i + 1 < text.size() &&
                                     (text[i + 1] == ' ' || text[i + 1] == '\t'))) {
        if (++indent > kMaxIndent)
          throw InputError(format_location(name, line, static_cast<int>(col), "",
                                           "YAML nested deeper than this reader accepts (indentation > 256)"));
        continue;
      }
      in_indent = false;
    }
    if (quote) {
      if (c == quote) quote = 0;
      else if (c == '\\' && quote == '"') ++i;
      continue;
    }
    if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t')) comment = true;
    else if ((c == '"' || c == '\'') && (i == 0 || std::string(" \t[{,:").find(text[i - 1]) != std::string::npos))
      quote = c;
    else if (c == '[' || c == '{') {
      if (++depth > kMaxFlowDepth)
        throw InputError(format_location(name, line, static_cast<int>(col), "",
                                         "YAML nested deeper than this reader accepts (more than 64 brackets)"));
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

// Duplicate keys (yaml-cpp keeps the first silently), non-scalar keys, and a node budget
// (aliases share nodes, so a small file can describe a huge tree).
void check_tree(const YAML::Node& n, const std::string& name, const std::string& path, std::size_t& budget,
                int depth) {
  if (budget == 0 || --budget == 0 || depth > 2 * kMaxFlowDepth + static_cast<int>(kMaxIndent))
    throw InputError(format_location(name, n.Mark().line + 1, n.Mark().column + 1, path,
                                     "YAML document too large (more than 200000 nodes once aliases are expanded)"));
  if (n.IsMap()) {
    std::set<std::string> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      // copies: the iterator hands out a temporary pair (a reference to it would dangle)
      const YAML::Node k = it->first;
      const YAML::Node v = it->second;
      if (!k.IsScalar())
        throw InputError(format_location(name, k.Mark().line + 1, k.Mark().column + 1, path,
                                         "expected a plain key, found a " + std::string(k.IsMap() ? "mapping" : "sequence")));
      const std::string kp = path.empty() ? k.Scalar() : path + "." + k.Scalar();
      if (!seen.insert(k.Scalar()).second)
        throw InputError(format_location(name, k.Mark().line + 1, k.Mark().column + 1, kp, "key given twice"));
      check_tree(v, name, kp, budget, depth + 1);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i)
      check_tree(n[i], name, path + "[" + std::to_string(i) + "]", budget, depth + 1);
  }
}
}  // namespace

YamlMap YamlMap::load_string(const std::string& text, const std::string& name) {
  YAML::Node root;
  check_nesting(text, name);
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(format_location(name, e.mark.line + 1, e.mark.column + 1, "", "YAML syntax: " + e.msg));
  }
  std::size_t budget = kMaxNodes;
  if (root) check_tree(root, name, "", budget, 0);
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

YAML::Node YamlMap::sequence(const std::string& key, const std::string& expected) {
  used_.insert(key);
  if (!has(key)) return YAML::Node(YAML::NodeType::Sequence);
  YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, expected);
  return n;
}

std::vector<YamlMap> YamlMap::maps(const std::string& key) {
  std::vector<YamlMap> out;
  YAML::Node n = sequence(key, "expected a sequence of mappings");
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsMap()) fail(key, "element " + std::to_string(i) + " is not a mapping");
    out.emplace_back(n[i], file_, path_of(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) return out;
  for (auto it = node_.begin(); it != node_.end(); ++it) out.push_back(it->first.Scalar());
  return out;
}

void YamlMap::finish() const {
  if (!node_.IsMap()) return;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    std::string k = it->first.Scalar();
    if (!used_.count(k)) {
      std::string known;
      for (const auto& u : used_) known += (known.empty() ? "" : ", ") + u;
      throw InputError(format_location(file_, it->first.Mark().line + 1, it->first.Mark().column + 1, path_of(k),
                                       "unknown key (known here: " + known + ")"));
    }
  }
}

}  // namespace rcll::domain

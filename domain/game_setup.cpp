#include "domain/game_setup.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "domain/bounded_file.h"
#include "domain/error.h"
#include "domain/yaml_reader.h"

namespace rcll::domain {

const MachinePlacement* FieldLayout::find(const std::string& name) const {
  for (const auto& m : machines)
    if (m.name == name) return &m;
  return nullptr;
}

Shelves default_shelves() {
  Shelves s;
  for (Team t : {Team::Cyan, Team::Magenta}) {
    const std::string p = team_prefix(t);
    s[p + "-CS1"] = CapColor::Grey;
    s[p + "-CS2"] = CapColor::Black;
  }
  return s;
}

CapColor shelf_cap(const Shelves& shelves, const std::string& cs) {
  auto it = shelves.find(cs);
  return it == shelves.end() ? CapColor::None : it->second;
}

void read_shelves(YamlMap& m, Shelves& shelves) {
  for (const auto& k : m.keys()) {
    if (!is_machine_name(k) || machine_type(k) != MachineType::CS)
      m.fail(k, "expected a cap station name (C-CS1, C-CS2, M-CS1, M-CS2)");
    auto col = cap_from_string(m.get<std::string>(k));
    if (!col || *col == CapColor::None) m.fail(k, "expected a cap colour BLACK or GREY");
    shelves[k] = *col;
  }
  m.finish();
}

void check_layout_basic(const FieldLayout& layout) {
  std::map<Zone, std::string> used;
  std::set<std::string> names;
  for (const auto& m : layout.machines) {
    auto where = [&](const std::string& msg) {
      return InputError(format_location(layout.source, m.source_line, 0, "machines." + m.name, msg));
    };
    if (!is_machine_name(m.name)) throw where("unknown machine (expected one of C-BS C-CS1 C-CS2 C-DS C-RS1 C-RS2 C-SS and M-...)");
    if (!names.insert(m.name).second) throw where("machine listed twice");
    if (!m.zone.exists()) throw where("zone " + m.zone.name() + " cannot hold a machine (insertion area)");
    if (m.rotation < 0 || m.rotation >= 360 || m.rotation % 45 != 0)
      throw where("rotation " + std::to_string(m.rotation) + " is not one of 0, 45, ..., 315");
    auto it = used.find(m.zone);
    if (it != used.end()) throw where("zone " + m.zone.name() + " is already used by " + it->second);
    used[m.zone] = m.name;
  }
}

FieldLayout read_layout_machines(YamlMap& ms, const std::string& source) {
  FieldLayout layout;
  layout.source = source;
  for (const auto& name : ms.keys()) {
    YamlMap m = ms.map(name);
    MachinePlacement p;
    p.name = name;
    p.source_line = ms.line_of(name);
    std::string zs = m.get<std::string>("zone");
    auto z = zone_from_name(zs);
    if (!z) m.fail("zone", "unknown zone '" + zs + "' (expected C_Zxy or M_Zxy with x 1..7, y 1..8)");
    p.zone = *z;
    p.rotation = m.get<int>("rotation");
    m.finish();
    layout.machines.push_back(p);
  }
  std::sort(layout.machines.begin(), layout.machines.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  check_layout_basic(layout);
  return layout;
}

FieldLayout load_layout_yaml(const std::string& file) {
  YamlMap root = YamlMap::load_file(file);
  YamlMap ms = root.map("machines");
  FieldLayout layout = read_layout_machines(ms, file);
  root.finish();
  return layout;
}

namespace {
using nlohmann::json;

[[noreturn]] void jfail(const std::string& file, const std::string& path, const std::string& msg) {
  throw InputError(format_location(file, 0, 0, path, msg));
}

const json& jget(const json& j, const std::string& key, const std::string& file, const std::string& path) {
  if (!j.is_object() || !j.contains(key)) jfail(file, path + "." + key, "required key is missing");
  return j.at(key);
}

// An integer as a refbox report holds it: a JSON integer, or what mongoexport writes for a BSON
// integer in MongoDB Extended JSON ({"$numberLong": "90"}, {"$numberInt": "90"}; canonical mode
// and the legacy exporter), or an integral double (a float in a hand-edited report). Anything
// else, or a magnitude above 1e6, is refused with the key path.
std::optional<long long> report_integer(const json& v) {
  if (v.is_number_integer()) return v.get<long long>();
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (std::isfinite(d) && std::fabs(d) <= 1e6 && d == std::floor(d)) return static_cast<long long>(d);
    return std::nullopt;
  }
  if (v.is_object() && v.size() == 1) {
    const auto it = v.begin();
    if ((it.key() == "$numberLong" || it.key() == "$numberInt") && it.value().is_string()) {
      const std::string& t = it.value().get_ref<const std::string&>();
      std::size_t i = (!t.empty() && t[0] == '-') ? 1 : 0;
      if (i == t.size() || t.size() - i > 7) return std::nullopt;
      for (std::size_t k = i; k < t.size(); ++k)
        if (t[k] < '0' || t[k] > '9') return std::nullopt;
      return std::stoll(t);
    }
  }
  return std::nullopt;
}

int jint_value(const json& v, const std::string& file, const std::string& where) {
  const auto x = report_integer(v);
  if (!x) jfail(file, where, "expected an integer (a JSON integer or {\"$numberLong\": \"N\"})");
  if (*x < -1000000 || *x > 1000000) jfail(file, where, "expected an integer of magnitude <= 1000000");
  return static_cast<int>(*x);
}

int jint(const json& j, const std::string& key, const std::string& file, const std::string& path) {
  return jint_value(jget(j, key, file, path), file, path + "." + key);
}

const json& jarray(const json& j, const std::string& key, const std::string& file, const std::string& path) {
  const json& v = jget(j, key, file, path);
  if (!v.is_array()) jfail(file, path.empty() ? key : path + "." + key, "expected an array");
  return v;
}

std::string jstr(const json& j, const std::string& key, const std::string& file, const std::string& path) {
  const json& v = jget(j, key, file, path);
  if (!v.is_string()) jfail(file, path + "." + key, "expected a string");
  return v.get<std::string>();
}

bool jbool(const json& j, const std::string& key, const std::string& file, const std::string& path) {
  const json& v = jget(j, key, file, path);
  if (v.is_boolean()) return v.get<bool>();
  if (v.is_string() && (v == "TRUE" || v == "FALSE")) return v == "TRUE";
  jfail(file, path + "." + key, "expected TRUE or FALSE");
}
}  // namespace

namespace {
std::vector<RingColor> jrings(const json& j, const std::string& key, const std::string& file, const std::string& path) {
  std::vector<RingColor> out;
  for (const auto& c : jarray(j, key, file, path)) {
    auto r = c.is_string() ? ring_from_string(c.get<std::string>()) : std::nullopt;
    if (!r) jfail(file, path + "." + key, "unknown ring colour");
    out.push_back(*r);
  }
  return out;
}

// refbox reports nest 4 levels; anything deeper than this is refused (std::length_error)
constexpr int kMaxJsonDepth = 32;
json parse_bounded(const std::string& text) {
  return json::parse(text, [](int depth, json::parse_event_t, json&) {
    if (depth > kMaxJsonDepth) throw std::length_error("JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    return true;
  });
}

// The JSON values of text[from, to), one after another (mongoexport writes one per line, or
// --pretty ones over several lines; inside an array, separated by single commas), with the line
// each starts on (`line`: the line at `from`): braces and brackets are matched outside strings,
// nesting bounded at kMaxJsonDepth. Only objects and arrays are values here. Throws InputError
// naming file:line.
struct Span {
  std::size_t begin, end;
  int line;
};
std::vector<Span> scan_values(const std::string& text, std::size_t from, std::size_t to, int line, bool commas,
                              const std::string& file) {
  std::vector<Span> out;
  int depth = 0, start_line = line;
  bool in_string = false, escaped = false, need_comma = false;
  std::size_t begin = 0;
  auto fail = [&file](int at, const std::string& why) { throw InputError(format_location(file, at, 0, "", why)); };
  for (std::size_t k = from; k < to; ++k) {
    const char c = text[k];
    if (c == '\n') ++line;
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (depth == 0) {
      if (c == ' ' || c == '\t' || c == '\r' || c == '\n') continue;
      if (commas && c == ',') {
        if (!need_comma) fail(line, "JSON syntax: a ',' where a game report was expected");
        need_comma = false;
        continue;
      }
      if (c != '{' && c != '[')
        fail(line, "expected a game report (a JSON object) or an array of them, found '" + std::string(1, c) + "'");
      if (need_comma) fail(line, "JSON syntax: expected ',' between the array's game reports");
      begin = k, start_line = line;
    }
    if (c == '"') in_string = true;
    else if (c == '{' || c == '[') {
      if (++depth > kMaxJsonDepth) fail(line, "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    } else if ((c == '}' || c == ']') && --depth == 0) {
      if (out.size() >= kMaxSplitDocuments) throw InputError(file + ": more than " + std::to_string(kMaxSplitDocuments) + " documents");
      out.push_back({begin, k + 1, start_line});
      need_comma = commas;
    }
  }
  if (depth > 0 || in_string) fail(start_line, "JSON syntax: the document starting here does not end");
  if (commas && !need_comma && !out.empty()) fail(line, "JSON syntax: a ',' after the array's last game report");
  return out;
}

json parse_report(const std::string& file) {
  const std::string text = read_bounded_file(file, "refbox game report");
  json root;
  try {
    root = parse_bounded(text);
  } catch (const std::length_error& e) {
    throw InputError(format_location(file, 0, 0, "", e.what()));
  } catch (const json::exception& e) {
    // a mongoexport of several reports (one per line, or --pretty ones one after another): name
    // that case instead of a syntax error where the second document starts
    std::vector<Span> docs;
    try {
      docs = scan_values(text, text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0, text.size(), 1, false, file);
    } catch (const InputError&) {
      docs.clear();  // not a run of complete documents: the syntax error below says where
    }
    bool all_json = docs.size() > 1, one_per_line = true;
    for (const Span& d : docs) {
      const std::string_view v(text.data() + d.begin, d.end - d.begin);
      all_json = all_json && json::accept(v);
      one_per_line = one_per_line && v.find('\n') == std::string_view::npos;
    }
    if (all_json)
      throw InputError(format_location(file, 0, 0, "", "holds " + std::to_string(docs.size()) + " documents, " +
                                                           (one_per_line ? "one per line" : "one after another (mongoexport --pretty?)") +
                                                           " (a mongoexport of several game reports): "
                                                           "expected one game report; keep the " +
                                                           (one_per_line ? "line" : "document") +
                                                           " of the game to play, or split the export: rcll-bench layout split FILE --out DIR"));
    throw InputError(format_location(file, 0, 0, "", std::string("JSON syntax: ") + e.what()));
  }
  // mongoexport --jsonArray of a single game report
  if (root.is_array() && root.size() == 1 && root[0].is_object()) return root[0];
  if (root.is_array())
    throw InputError(format_location(file, 0, 0, "", "holds an array of " + std::to_string(root.size()) +
                                                         " elements (mongoexport --jsonArray?): expected one game report (rcll-bench layout "
                                                         "split FILE --out DIR writes one file per element)"));
  if (!root.is_object()) throw InputError(format_location(file, 0, 0, "", "expected a JSON object at the top level"));
  return root;
}

void read_report_machines(const json& root, const std::string& file, GameSetup& g) {
  const json& ms = jarray(root, "machines", file, "");
  for (std::size_t i = 0; i < ms.size(); ++i) {
    std::string p = "machines[" + std::to_string(i) + "]";
    const json& m = ms[i];
    MachinePlacement mp;
    mp.name = jstr(m, "name", file, p);
    std::string zs = jstr(m, "zone", file, p);
    auto z = zone_from_name(zs);
    if (!z) jfail(file, p + ".zone", "unknown zone '" + zs + "'");
    mp.zone = *z;
    mp.rotation = jint(m, "rotation", file, p);
    if (m.contains("rs-ring-colors")) g.rs_rings[mp.name] = jrings(m, "rs-ring-colors", file, p);
    g.layout.machines.push_back(mp);
  }
  std::sort(g.layout.machines.begin(), g.layout.machines.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  check_layout_basic(g.layout);
}

Order read_report_order(const json& o, const std::string& file, const std::string& p) {
  Order ord;
  ord.id = jint(o, "id", file, p);
  std::string cx = jstr(o, "complexity", file, p);
  if (cx.size() != 2 || cx[0] != 'C' || cx[1] < '0' || cx[1] > '3') jfail(file, p + ".complexity", "expected C0..C3");
  ord.complexity = cx[1] - '0';
  auto b = base_from_string(jstr(o, "base-color", file, p));
  if (!b) jfail(file, p + ".base-color", "unknown base colour");
  ord.base = *b;
  ord.rings = jrings(o, "ring-colors", file, p);
  if (static_cast<int>(ord.rings.size()) != ord.complexity)
    jfail(file, p + ".ring-colors", "a C" + std::to_string(ord.complexity) + " order needs " +
                                        std::to_string(ord.complexity) + " rings");
  auto c = cap_from_string(jstr(o, "cap-color", file, p));
  if (!c) jfail(file, p + ".cap-color", "unknown cap colour");
  ord.cap = *c;
  ord.quantity = jint(o, "quantity-requested", file, p);
  const json& dp = jget(o, "delivery-period", file, p);
  long long begin = -1, end = -1;
  if (dp.is_array() && dp.size() == 2) {
    begin = report_integer(dp[0]).value_or(-1);
    end = report_integer(dp[1]).value_or(-1);
  }
  if (begin < 0 || end < begin || end > 100000)
    jfail(file, p + ".delivery-period", "expected [begin, end], integer seconds 0 <= begin <= end <= 100000");
  ord.delivery_begin = static_cast<int>(begin);
  ord.delivery_end = static_cast<int>(end);
  ord.gate = jint(o, "delivery-gate", file, p);
  ord.activate_at = jint(o, "activate-at", file, p);
  ord.competitive = jbool(o, "competitive", file, p);
  ord.allow_overtime = jbool(o, "allow-overtime", file, p);
  return ord;
}
}  // namespace

namespace {
GameSetup setup_from_report(const json& root, const std::string& file) {
  GameSetup g;
  g.layout.source = file;
  read_report_machines(root, file, g);
  if (root.contains("ring-specs")) {
    const json& rs = jarray(root, "ring-specs", file, "");
    for (std::size_t i = 0; i < rs.size(); ++i) {
      std::string p = "ring-specs[" + std::to_string(i) + "]";
      std::string cs = jstr(rs[i], "color", file, p);
      auto c = ring_from_string(cs);
      if (!c) jfail(file, p + ".color", "unknown ring colour '" + cs + "'");
      g.ring_cost[*c] = jint(rs[i], "req-bases", file, p);
    }
  }
  if (root.contains("orders")) {
    const json& os = jarray(root, "orders", file, "");
    for (std::size_t i = 0; i < os.size(); ++i) g.orders.push_back(read_report_order(os[i], file, "orders[" + std::to_string(i) + "]"));
    std::sort(g.orders.begin(), g.orders.end(), [](const Order& a, const Order& b) { return a.id < b.id; });
  }
  return g;
}

ReportDocument split_document(json doc, const std::string& where) {
  if (!doc.is_object()) throw InputError(where + ": expected a game report (a JSON object)");
  ReportDocument d;
  d.where = where;
  if (doc.contains("report-name") && doc["report-name"].is_string()) d.name = doc["report-name"].get<std::string>();
  d.json = doc.dump(1);
  const GameSetup g = refbox_report_from_text(d.json, where);  // one game report, or the error names where
  d.machines = static_cast<int>(g.layout.machines.size());
  d.orders = static_cast<int>(g.orders.size());
  return d;
}
}  // namespace

GameSetup load_refbox_report(const std::string& file) { return setup_from_report(parse_report(file), file); }

GameSetup refbox_report_from_text(const std::string& text, const std::string& where) {
  json root;
  try {
    root = parse_bounded(text);
  } catch (const std::exception& e) {
    throw InputError(format_location(where, 0, 0, "", std::string("JSON syntax: ") + e.what()));
  }
  if (!root.is_object()) throw InputError(format_location(where, 0, 0, "", "expected a JSON object at the top level"));
  return setup_from_report(root, where);
}


std::vector<ReportDocument> split_refbox_reports(const std::string& file) {
  const std::string text = read_bounded_file(file, "mongoexport of game reports", kMaxSplitBytes);
  const std::size_t from = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;  // a UTF-8 byte order mark, as json::parse skips it
  std::vector<Span> values = scan_values(text, from, text.size(), 1, false, file);
  std::vector<std::string> where;
  if (values.size() == 1 && text[values[0].begin] == '[') {  // mongoexport --jsonArray: its elements, one at a time
    const Span a = values[0];
    values = scan_values(text, a.begin + 1, a.end - 1, a.line, true, file);
    for (std::size_t k = 0; k < values.size(); ++k)
      where.push_back(file + ":" + std::to_string(values[k].line) + " (element " + std::to_string(k + 1) + ")");
  } else {
    for (const Span& v : values) where.push_back(values.size() == 1 ? file : file + ":" + std::to_string(v.line));
  }
  std::vector<ReportDocument> docs;
  for (std::size_t k = 0; k < values.size(); ++k) {
    json doc;
    try {
      doc = parse_bounded(text.substr(values[k].begin, values[k].end - values[k].begin));
    } catch (const std::exception& e) {
      throw InputError(format_location(where[k], 0, 0, "", std::string("JSON syntax: ") + e.what()));
    }
    docs.push_back(split_document(std::move(doc), where[k]));
  }
  if (docs.empty()) throw InputError(file + ": no game report in it");
  return docs;
}

GameSetup load_game_setup(const std::string& file) {
  if (file.size() > 5 && file.substr(file.size() - 5) == ".json") return load_refbox_report(file);
  GameSetup g;
  g.layout = load_layout_yaml(file);
  return g;
}

std::string layout_to_yaml(const FieldLayout& layout) {
  std::ostringstream os;
  os << "machines:\n";
  for (const auto& m : layout.machines)
    os << "  " << m.name << ": {zone: " << m.zone.name() << ", rotation: " << m.rotation << "}\n";
  return os.str();
}

}  // namespace rcll::domain

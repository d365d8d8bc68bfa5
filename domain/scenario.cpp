#include "domain/scenario.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <sstream>
#include <tuple>

#include "domain/bounded_file.h"
#include "domain/error.h"

namespace rcll::domain {
namespace fs = std::filesystem;

int agent_node_id(Team t, int robot) { return (t == Team::Cyan ? 1 : 4) + robot; }

std::vector<int> game_nodes(const Scenario& s) {
  std::vector<int> nodes = {kNodeSim, kNodeRefbox};
  for (int r = 1; r <= s.cyan.robots; ++r) nodes.push_back(agent_node_id(Team::Cyan, r));
  for (int r = 1; r <= s.magenta.robots; ++r) nodes.push_back(agent_node_id(Team::Magenta, r));
  if (s.has_gateway()) nodes.push_back(kNodeGateway);
  return nodes;
}

bool spells_too_close(double from_a, double to_a, double from_b, double to_b, double gap_s) {
  return from_b < to_a + gap_s && from_a < to_b + gap_s;
}
std::string node_name(int id) {
  if (id == kNodeSim) return "sim";
  if (id == kNodeRefbox) return "refbox";
  if (id >= 2 && id <= 4) return "agent-cyan-" + std::to_string(id - 1);
  if (id >= 5 && id <= 7) return "agent-magenta-" + std::to_string(id - 4);
  if (id == kNodeGateway) return "gateway";
  return "node-" + std::to_string(id);
}
int node_id_from_name(const std::string& name) {
  for (int i = 0; i <= kNodeGateway; ++i)
    if (node_name(i) == name) return i;
  return -1;
}

bool Expectations::any() const {
  for (int t = 0; t < 2; ++t)
    if (min_score[t] >= 0 || max_score[t] >= 0 || min_deliveries[t] >= 0) return true;
  return false;
}

std::string seed_text_problem(const std::string& text, long long& out) {
  const char* b = text.data();
  const char* e = b + text.size();
  auto [ptr, ec] = std::from_chars(b, e, out);
  if (text.empty() || ec == std::errc::invalid_argument || ptr != e) return "expected an integer 0..9223372036854775807";
  if (ec == std::errc::result_out_of_range || out < 0) return "out of range (expected 0..9223372036854775807)";
  return "";
}

std::string run_name_problem(const std::string& name) {
  if (name.empty()) return "expected a non-empty name";
  if (name.size() > 100) return "expected a name of at most 100 characters";
  if (name == "." || name.find("..") != std::string::npos) return "expected a name without '..'";
  for (unsigned char c : name) {
    if (c == '/' || c == '\\') return "expected a name without path separators";
    if (c < 0x20 || c == 0x7f) return "expected a name without control characters";
  }
  return "";
}

YamlMap Scenario::section(const YAML::Node& n, const std::string& key) const {
  return YamlMap(n && !n.IsNull() ? n : YAML::Node(YAML::NodeType::Map), file, key);
}

namespace {
Scenario load_scenario_root(YamlMap& root, const std::string& name, const std::string& base_dir,
                            const std::vector<Override>& overrides);

TeamSpec read_team(YamlMap m) {
  TeamSpec t;
  t.name = m.get<std::string>("name", "");
  t.external = m.get<bool>("external", false);
  t.robots = m.get<int>("robots", t.name.empty() || t.external ? 0 : 3);
  if (t.robots < 0 || t.robots > 3) m.fail("robots", "expected 0..3 robots");
  if (t.external && t.robots != 0)
    m.fail("robots", "an external team has no agents of ours (its robots are those that send beacons): expected 0 or no key");
  if (t.external && t.name.empty()) m.fail("name", "an external team needs a name");
  if (t.name.empty() && t.robots > 0) m.fail("name", "a team with robots needs a name");
  m.finish();
  return t;
}

// Where resolve_path looks, for the message when it finds nothing.
std::string looked_in(const std::string& p, const std::string& base_dir) {
  if (fs::path(p).is_absolute()) return "";
  std::string dir = base_dir.empty() ? std::string(".") : base_dir;
  return " (a relative path is looked up beside the scenario in " + dir + ", in the working directory, and in " +
         (fs::path(dir) / "..").lexically_normal().string() + ")";
}

// Whether a file exists; a path the system cannot even look up (a name too long, a loop of
// links) counts as missing, so the caller reports it as not found with the key's position.
bool file_exists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec) && !ec;
}

std::string resolve_path(const std::string& p, const std::string& base_dir) {
  if (p.empty() || fs::path(p).is_absolute()) return p;
  fs::path rel = fs::path(base_dir) / p;
  if (!base_dir.empty() && file_exists(rel)) return rel.lexically_normal().string();
  if (file_exists(p)) return p;
  // Scenarios live in scenarios/; layouts are named relative to the project root.
  fs::path up = fs::path(base_dir) / ".." / p;
  if (!base_dir.empty() && file_exists(up)) return up.lexically_normal().string();
  return p;
}

void positive(YamlMap& m, const std::string& key, double v, bool allow_zero) {
  if (v < 0 || (!allow_zero && v == 0)) m.fail(key, allow_zero ? "expected a number >= 0" : "expected a number > 0");
}
}  // namespace

namespace {
// A key path as the error messages write it (restarts[1].kill_at_s) in the dotted form of
// --set (restarts.1.kill_at_s); nullopt if a bracket is not [digits] after a key
std::optional<std::string> dotted_path(const std::string& path) {
  std::string out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i] == ']') return std::nullopt;
    if (path[i] != '[') {
      out += path[i];
      continue;
    }
    const std::size_t close = path.find(']', i);
    if (i == 0 || out.empty() || out.back() == '.' || close == std::string::npos || close == i + 1) return std::nullopt;
    const std::string idx = path.substr(i + 1, close - i - 1);
    if (!std::all_of(idx.begin(), idx.end(), [](char c) { return c >= '0' && c <= '9'; })) return std::nullopt;
    if (close + 1 < path.size() && path[close + 1] != '.' && path[close + 1] != '[') return std::nullopt;
    out += "." + idx;
    i = close;
  }
  return out;
}
}  // namespace

Override parse_override(const std::string& arg) {
  auto eq = arg.find('=');
  Override o{arg, arg.substr(0, eq == std::string::npos ? arg.size() : eq), eq == std::string::npos ? "" : arg.substr(eq + 1)};
  auto bad = [&](const std::string& why) { throw InputError("--set " + arg + ": " + why); };
  if (eq == std::string::npos) bad("expected key.path=value");
  if (o.path.find_first_of("[]") != std::string::npos) {  // restarts[1].kill_at_s, as errors name keys
    auto d = dotted_path(o.path);
    if (!d) bad("expected an index in brackets after a key, such as restarts[0].kill_at_s");
    o.path = *d;
  }
  if (o.path.empty() || o.path.front() == '.' || o.path.back() == '.' || o.path.find("..") != std::string::npos)
    bad("expected a dotted key path before '=' such as sim.failures.shelf_get.p");
  for (char c : o.path)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      bad(std::string("unexpected character '") + c + "' in the key path");
  return o;
}

std::vector<Override> parse_overrides(const std::vector<std::string>& args) {
  std::vector<Override> out;
  for (const auto& a : args) out.push_back(parse_override(a));
  return out;
}

std::string attribute_to_override(const std::string& message, const std::vector<Override>& overrides) {
  auto k = message.find("key '");
  if (k == std::string::npos) return message;
  auto e = message.find('\'', k + 5);
  if (e == std::string::npos) return message;
  const std::string key = dotted_path(message.substr(k + 5, e - k - 5)).value_or(message.substr(k + 5, e - k - 5));
  for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
    const std::string& p = it->path;
    bool inside = key == p || (key.size() > p.size() && key.compare(0, p.size(), p) == 0 && key[p.size()] == '.');
    // an unknown key on the override's way (a mistyped segment) is the override's too
    bool on_way = message.find("unknown key", e) != std::string::npos && p.size() > key.size() &&
                  p.compare(0, key.size(), key) == 0 && p[key.size()] == '.';
    if (inside || on_way) return "--set " + it->arg + ": " + message.substr(k);
  }
  return message;
}

namespace {
// Keys that take a name or a mapping with that name and keys below it (sim.profile: robotino-2019,
// or {name: robotino-2019, machines: {...}}): an override below the name turns it into the mapping.
const std::string kNamedMappings[] = {"sim.profile"};

void apply_override(YAML::Node root, const Override& o) {
  auto bad = [&](const std::string& why) { throw InputError("--set " + o.arg + ": " + why); };
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    bad("the value is not valid YAML: " + e.msg);
  }
  if (!value || value.IsNull()) bad("expected a value after '='");
  std::vector<std::string> seg;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= o.path.size(); ++i)
    if (i == o.path.size() || o.path[i] == '.') {
      seg.push_back(o.path.substr(start, i - start));
      start = i + 1;
    }
  YAML::Node cur = root;
  std::string walked;
  for (std::size_t i = 0; i < seg.size(); ++i) {
    const bool last = i + 1 == seg.size();
    const std::string& k = seg[i];
    if (cur.IsSequence()) {
      bool digits = !k.empty() && std::all_of(k.begin(), k.end(), [](char c) { return c >= '0' && c <= '9'; });
      if (!digits) bad("key '" + walked + "' is a sequence: expected an index 0.." + std::to_string(cur.size() - 1));
      std::size_t idx = std::stoul(k);
      if (idx >= cur.size()) bad("key '" + walked + "' has " + std::to_string(cur.size()) + " elements, no index " + k);
      if (last) {
        cur[idx] = value;
        return;
      }
      YAML::Node next = cur[idx];
      cur.reset(next);
    } else {
      if (!cur.IsMap()) bad("key '" + walked + "' holds a value, not a mapping");
      if (last) {
        cur[k] = value;
        return;
      }
      YAML::Node next = cur[k];
      const std::string& nk = seg[i + 1];
      const bool index_next = std::all_of(nk.begin(), nk.end(), [](char c) { return c >= '0' && c <= '9'; });
      const std::string here = walked.empty() ? k : walked + "." + k;
      if (index_next && (!next.IsDefined() || next.IsNull()))
        bad("key '" + here + "' is not in the scenario: index " + nk +
            " needs an existing sequence (give the whole list instead, e.g. " + k + "=[...])");
      if (next.IsScalar() && std::find(std::begin(kNamedMappings), std::end(kNamedMappings), here) != std::end(kNamedMappings)) {
        YAML::Node m(YAML::NodeType::Map);  // robotino-2019 -> {name: robotino-2019}, then the key below
        m["name"] = next.Scalar();
        cur[k] = m;
        next.reset(cur[k]);
      }
      if (!next.IsDefined() || next.IsNull()) {
        cur[k] = YAML::Node(YAML::NodeType::Map);
        next.reset(cur[k]);
      }
      cur.reset(next);
    }
    walked += (walked.empty() ? "" : ".") + k;
  }
}
}  // namespace

Scenario load_scenario_string(const std::string& text, const std::string& name, const std::string& base_dir,
                              const std::vector<Override>& overrides) {
  YamlMap root = YamlMap::load_string(text, name);
  for (const auto& o : overrides) apply_override(root.node(), o);
  try {
    return load_scenario_root(root, name, base_dir, overrides);
  } catch (const InputError& e) {
    std::string m = attribute_to_override(e.what(), overrides);
    if (m == e.what()) throw;
    throw InputError(m + " (scenario " + name + ")");
  }
}

namespace {
void read_bus_and_game(YamlMap& root, Scenario& s) {
  YamlMap bus = root.map_or_empty("bus");
  s.tick_ms = bus.get<int>("tick_ms", 200);
  if (s.tick_ms < 10 || s.tick_ms > 1000) bus.fail("tick_ms", "expected 10..1000 milliseconds");
  s.dead_timeout_s = bus.get<double>("dead_timeout_s", 10.0);
  positive(bus, "dead_timeout_s", s.dead_timeout_s, false);
  if (s.dead_timeout_s > 3600) bus.fail("dead_timeout_s", "expected at most 3600 wall seconds");
  bus.finish();

  YamlMap game = root.map_or_empty("game");
  s.setup_s = game.get<double>("setup_s", 300.0);
  s.exploration_s = game.get<double>("exploration_s", 180.0);
  s.production_s = game.get<double>("production_s", 1020.0);
  s.overtime_s = game.get<double>("overtime_s", 300.0);
  positive(game, "setup_s", s.setup_s, true);
  positive(game, "exploration_s", s.exploration_s, true);
  positive(game, "production_s", s.production_s, false);
  positive(game, "overtime_s", s.overtime_s, true);
  if (s.max_game_seconds() > kMaxGameSeconds)
    game.fail("production_s", "expected phases of at most 86400 simulated seconds in total (24 h), got " +
                                  std::to_string(static_cast<long long>(s.max_game_seconds())));
  game.finish();
}

void read_teams(YamlMap& root, Scenario& s) {
  YamlMap teams = root.map_or_empty("teams");
  if (teams.has("cyan")) s.cyan = read_team(teams.map("cyan"));
  if (teams.has("magenta")) s.magenta = read_team(teams.map("magenta"));
  teams.touch("cyan");
  teams.touch("magenta");
  teams.finish();
  if (s.cyan.robots + s.magenta.robots == 0 && !s.cyan.external && !s.magenta.external)
    root.fail("teams", "no team has robots");
}

void read_field(YamlMap& root, Scenario& s, const std::string& name, const std::string& base_dir) {
  YamlMap field = root.map_or_empty("field");
  int given = field.has("layout") + field.has("machines") + field.has("generate");
  if (given != 1) field.fail("layout", "give exactly one of field.layout (file), field.machines (inline) or field.generate: true");
  if (field.has("layout")) {
    std::string lf = field.get<std::string>("layout");
    s.layout_file = resolve_path(lf, base_dir);
    if (!file_exists(s.layout_file))
      field.fail("layout", "layout file '" + lf + "' not found" + looked_in(lf, base_dir));
    s.setup = load_game_setup(s.layout_file);
  } else if (field.has("machines")) {
    YamlMap ms = field.map("machines");
    s.setup.layout = read_layout_machines(ms, name);
  } else {
    s.layout_generate = field.get<bool>("generate");
    if (!s.layout_generate) field.fail("generate", "expected true (or give field.layout)");
  }
  YamlMap shelves = field.map_or_empty("shelves");
  read_shelves(shelves, s.setup.shelves);
  field.finish();
}

void read_expect(YamlMap& root, Scenario& s) {
  YamlMap ex = root.map_or_empty("expect");
  auto per_team = [&](const char* key, int (&out)[2]) {
    if (!ex.has(key)) {
      ex.touch(key);
      return;
    }
    YamlMap m = ex.map(key);
    const char* teams_[2] = {"cyan", "magenta"};
    for (int t = 0; t < 2; ++t) {
      if (!m.has(teams_[t])) continue;
      int v = m.get<int>(teams_[t]);
      if (v < 0) m.fail(teams_[t], "expected an integer >= 0");
      if ((t == 0 ? s.cyan.robots : s.magenta.robots) == 0)
        m.fail(teams_[t], std::string("team ") + teams_[t] + " does not play in this scenario");
      out[t] = v;
    }
    m.finish();
  };
  per_team("min_score", s.expectations.min_score);
  per_team("max_score", s.expectations.max_score);
  per_team("min_deliveries", s.expectations.min_deliveries);
  s.expectations.audit_ok = ex.get<bool>("audit_ok", true);
  if (!s.expectations.audit_ok)
    ex.fail("audit_ok", "expected true (every game is audited; a broken invariant always fails the run)");
  for (int t = 0; t < 2; ++t)
    if (s.expectations.min_score[t] >= 0 && s.expectations.max_score[t] >= 0 &&
        s.expectations.min_score[t] > s.expectations.max_score[t])
      ex.fail("max_score", "expected max_score >= min_score");
  ex.finish();
}

void read_restarts(YamlMap& root, Scenario& s) {
  for (auto& r : root.maps("restarts")) {
    RestartSpec rs;
    rs.node = r.get<std::string>("node");
    int id = node_id_from_name(rs.node);
    if (id < 2) r.fail("node", "expected an agent node name such as agent-cyan-2");
    const bool cyan_node = id <= 4;
    const int robot = cyan_node ? id - 1 : id - 4;
    const int have = cyan_node ? s.cyan.robots : s.magenta.robots;
    if (robot > have)
      r.fail("node", "agent '" + rs.node + "' is not in the game (team " + (cyan_node ? "cyan" : "magenta") +
                         " has " + std::to_string(have) + " robot" + (have == 1 ? "" : "s") + ")");
    rs.kill_at_s = r.get<double>("kill_at_s");
    positive(r, "kill_at_s", rs.kill_at_s, false);
    if (rs.kill_at_s > s.max_game_seconds())
      r.fail("kill_at_s", "expected a time inside the game (at most " +
                              std::to_string(static_cast<long long>(s.max_game_seconds())) + " s)");
    rs.restart_after_s = r.get<double>("restart_after_s", -1.0);
    // An agent may be down several times, one outage after the other: it is back (the bus admits
    // it no earlier than 3 ticks after the kill) and has taken part for a moment (the larger of
    // 1 s and 2 ticks) before the next kill. One that is never restarted stays down.
    const double tick_s = s.tick_ms / 1000.0, gap_s = std::max(1.0, 2 * tick_s);
    auto back_s = [&](const RestartSpec& x) {
      return x.restart_after_s < 0 ? 1e300 : x.kill_at_s + std::max(x.restart_after_s, 3 * tick_s);
    };
    for (std::size_t j = 0; j < s.restarts.size(); ++j) {
      const RestartSpec& o = s.restarts[j];
      if (o.node != rs.node || !spells_too_close(o.kill_at_s, back_s(o), rs.kill_at_s, back_s(rs), gap_s)) continue;
      const auto secs = [](double v) {
        std::ostringstream os;
        os << std::setprecision(6) << v << " s";
        return os.str();
      };
      r.fail("kill_at_s", rs.node + " is down from " + secs(o.kill_at_s) + " (restarts[" + std::to_string(j) + "]) " +
                              (o.restart_after_s < 0 ? std::string("for the rest of the game")
                                                     : "until " + secs(back_s(o))) +
                              ": expected its outages one after the other, each kill at least " + secs(gap_s) +
                              " after the agent is back");
    }
    r.finish();
    s.restarts.push_back(rs);
  }
}

// The component sections, kept as YAML for their owners' strict readers.
void read_sections(YamlMap& root, Scenario& s, const std::string& name, const std::string& base_dir) {
  for (const char* k : {"sim", "refbox", "agent", "network", "gateway", "render"}) root.touch(k);
  // Copy-construct (never assign) from the lookup: yaml-cpp throws when assigning a missing node.
  auto child = [&](const char* k) { return root.has(k) ? YAML::Node(root.node()[k]) : YAML::Node(); };
  s.sim = child("sim");
  s.refbox = child("refbox");
  s.agent = child("agent");
  s.network = child("network");
  s.expect = child("expect");
  s.gateway = child("gateway");
  s.render = child("render");
  for (const auto* n : {&s.sim, &s.refbox, &s.agent, &s.network, &s.expect, &s.gateway, &s.render})
    if (n->IsDefined() && !n->IsNull() && !n->IsMap())
      throw InputError(format_location(name, n->Mark().line + 1, n->Mark().column + 1, "", "expected a mapping"));
  // The shelf contents are the game setup's (field.shelves), read by sim and agent alike.
  for (auto [n, key, sec] : {std::tuple<const YAML::Node*, const char*, const char*>{&s.sim, "shelves", "sim"},
                             {&s.agent, "cs_caps", "agent"}})
    if (n->IsMap() && (*n)[key].IsDefined()) {
      const YAML::Mark mk = (*n)[key].Mark();
      throw InputError(format_location(name, mk.line + 1, mk.column + 1, std::string(sec) + "." + key,
                                       "the shelf contents moved to field.shelves: {C-CS1: GREY, C-CS2: BLACK, ...}"));
    }
  // agent.domain (a PDDL file) is a path like field.layout: resolved here, written back absolute
  // so the resolved scenario of a run directory still finds it
  if (s.agent.IsMap() && s.agent["domain"].IsScalar()) {
    YAML::Node d = s.agent["domain"];
    const std::string given = d.as<std::string>();
    const std::string p = resolve_path(given, base_dir);
    if (!given.empty() && !file_exists(p))
      throw InputError(format_location(name, d.Mark().line + 1, d.Mark().column + 1, "agent.domain",
                                       "PDDL domain file '" + given + "' not found" + looked_in(given, base_dir)));
    if (!given.empty()) s.agent["domain"] = fs::absolute(p).lexically_normal().string();
  }
}

Scenario load_scenario_root(YamlMap& root, const std::string& name, const std::string& base_dir,
                            const std::vector<Override>& overrides) {
  Scenario s;
  // a regress suite (scenarios/suites/) given where a scenario is expected: say so, instead of
  // the first scenario key it lacks
  if (root.has("scenarios") && root.has("metrics") && !root.has("teams"))
    root.fail("scenarios", "this is a regress suite (scenarios, seeds, metrics), not a scenario: play it with "
                           "`rcll-bench regress FILE --baseline BASELINE`; `run` and `check` take a scenario");
  for (const auto& o : overrides) s.overrides.push_back(o.arg);
  s.file = name;
  s.name = root.get<std::string>("name", fs::path(name).stem().string());
  if (std::string why = run_name_problem(s.name); !why.empty())
    root.fail(root.has("name") ? "name" : "", why + " (it names the run directory), got '" + s.name + "'");
  long long seed = root.get<long long>("seed", 1);
  if (seed < 0) root.fail("seed", "expected an integer >= 0");
  s.seed = static_cast<uint64_t>(seed);
  read_bus_and_game(root, s);
  read_teams(root, s);
  read_field(root, s, name, base_dir);
  read_expect(root, s);
  read_restarts(root, s);
  read_sections(root, s, name, base_dir);
  root.finish();
  return s;
}
}  // namespace

bool Scenario::external_referee() const {
  if (!has_gateway() || !gateway.IsMap()) return false;
  const YAML::Node r = gateway["referee"];  // a missing key is an invalid node: test before use
  return r.IsDefined() && r.IsScalar() && r.Scalar() == "external";
}

double Scenario::post_game_s() const {
  if (!has_gateway()) return 0;
  constexpr double kDefault = kGatewayPostGameS;
  if (!gateway.IsMap()) return kDefault;
  const YAML::Node p = gateway["post_game_s"];
  if (!p.IsDefined() || !p.IsScalar()) return kDefault;
  double v = kDefault;
  if (!YAML::convert<double>::decode(p, v) || !(v >= 0 && v <= kMaxGatewayPostGameS)) return kDefault;  // refused by gateway/config
  return v;
}

Scenario load_scenario(const std::string& file, const std::vector<Override>& overrides) {
  return load_scenario_string(read_bounded_file(file, "scenario file"), file, fs::path(file).parent_path().string(),
                              overrides);
}

std::string Scenario::resolved_yaml() const {
  std::string head;
  for (const auto& o : overrides) head += "# resolved with --set " + o + "\n";
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << name;
  e << YAML::Key << "seed" << YAML::Value << seed;
  e << YAML::Key << "bus" << YAML::Value << YAML::BeginMap << YAML::Key << "tick_ms" << YAML::Value << tick_ms
    << YAML::Key << "dead_timeout_s" << YAML::Value << dead_timeout_s << YAML::EndMap;
  e << YAML::Key << "game" << YAML::Value << YAML::BeginMap << YAML::Key << "setup_s" << YAML::Value << setup_s
    << YAML::Key << "exploration_s" << YAML::Value << exploration_s << YAML::Key << "production_s" << YAML::Value
    << production_s << YAML::Key << "overtime_s" << YAML::Value << overtime_s << YAML::EndMap;
  e << YAML::Key << "teams" << YAML::Value << YAML::BeginMap;
  for (auto [k, t] : {std::pair<const char*, const TeamSpec*>{"cyan", &cyan}, {"magenta", &magenta}})
  {
    e << YAML::Key << k << YAML::Value << YAML::BeginMap << YAML::Key << "name" << YAML::Value << t->name
      << YAML::Key << "robots" << YAML::Value << t->robots;
    if (t->external) e << YAML::Key << "external" << YAML::Value << true;
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
  e << YAML::Key << "field" << YAML::Value << YAML::BeginMap;
  if (!layout_file.empty() && layout_file.size() > 5 && layout_file.substr(layout_file.size() - 5) == ".json") {
    e << YAML::Key << "layout" << YAML::Value << fs::absolute(layout_file).lexically_normal().string();
  } else if (layout_generate) {
    e << YAML::Key << "generate" << YAML::Value << true;
  } else {
    e << YAML::Key << "machines" << YAML::Value << YAML::BeginMap;
    for (const auto& m : setup.layout.machines)
      e << YAML::Key << m.name << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "zone" << YAML::Value
        << m.zone.name() << YAML::Key << "rotation" << YAML::Value << m.rotation << YAML::EndMap;
    e << YAML::EndMap;
  }
  if (setup.shelves != default_shelves()) {  // written only when chosen: default runs read as before
    e << YAML::Key << "shelves" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const auto& [cs, cap] : setup.shelves) e << YAML::Key << cs << YAML::Value << to_string(cap);
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
  if (!restarts.empty()) {
    e << YAML::Key << "restarts" << YAML::Value << YAML::BeginSeq;
    for (const auto& r : restarts)
      e << YAML::BeginMap << YAML::Key << "node" << YAML::Value << r.node << YAML::Key << "kill_at_s" << YAML::Value
        << r.kill_at_s << YAML::Key << "restart_after_s" << YAML::Value << r.restart_after_s << YAML::EndMap;
    e << YAML::EndSeq;
  }
  for (auto [k, n] : {std::pair<const char*, const YAML::Node*>{"sim", &sim}, {"refbox", &refbox}, {"agent", &agent},
                      {"network", &network}, {"expect", &expect}, {"gateway", &gateway}, {"render", &render}})
    if (n->IsDefined() && !n->IsNull()) e << YAML::Key << k << YAML::Value << *n;
  e << YAML::EndMap;
  return head + std::string(e.c_str()) + "\n";
}

}  // namespace rcll::domain

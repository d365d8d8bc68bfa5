#include "domain/scenario.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "domain/error.h"

namespace rcll::domain {
namespace fs = std::filesystem;

int agent_node_id(Team t, int robot) { return (t == Team::Cyan ? 1 : 4) + robot; }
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

YamlMap Scenario::section(const YAML::Node& n, const std::string& key) const {
  return YamlMap(n && !n.IsNull() ? n : YAML::Node(YAML::NodeType::Map), file, key);
}

namespace {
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

std::string resolve_path(const std::string& p, const std::string& base_dir) {
  if (p.empty() || fs::path(p).is_absolute()) return p;
  fs::path rel = fs::path(base_dir) / p;
  if (!base_dir.empty() && fs::exists(rel)) return rel.lexically_normal().string();
  if (fs::exists(p)) return p;
  // Scenarios live in scenarios/; layouts are named relative to the project root.
  fs::path up = fs::path(base_dir) / ".." / p;
  if (!base_dir.empty() && fs::exists(up)) return up.lexically_normal().string();
  return p;
}

void positive(YamlMap& m, const std::string& key, double v, bool allow_zero) {
  if (v < 0 || (!allow_zero && v == 0)) m.fail(key, allow_zero ? "expected a number >= 0" : "expected a number > 0");
}
}  // namespace

Scenario load_scenario_string(const std::string& text, const std::string& name, const std::string& base_dir) {
  YamlMap root = YamlMap::load_string(text, name);
  Scenario s;
  s.file = name;
  s.name = root.get<std::string>("name", fs::path(name).stem().string());
  long long seed = root.get<long long>("seed", 1);
  if (seed < 0) root.fail("seed", "expected an integer >= 0");
  s.seed = static_cast<uint64_t>(seed);

  YamlMap bus = root.map_or_empty("bus");
  s.tick_ms = bus.get<int>("tick_ms", 200);
  if (s.tick_ms < 10 || s.tick_ms > 1000) bus.fail("tick_ms", "expected 10..1000 milliseconds");
  s.dead_timeout_s = bus.get<double>("dead_timeout_s", 10.0);
  positive(bus, "dead_timeout_s", s.dead_timeout_s, false);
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
  game.finish();

  YamlMap teams = root.map_or_empty("teams");
  if (teams.has("cyan")) s.cyan = read_team(teams.map("cyan"));
  if (teams.has("magenta")) s.magenta = read_team(teams.map("magenta"));
  teams.touch("cyan");
  teams.touch("magenta");
  teams.finish();
  if (s.cyan.robots + s.magenta.robots == 0 && !s.cyan.external && !s.magenta.external)
    root.fail("teams", "no team has robots");

  YamlMap field = root.map_or_empty("field");
  int given = field.has("layout") + field.has("machines") + field.has("generate");
  if (given != 1) field.fail("layout", "give exactly one of field.layout (file), field.machines (inline) or field.generate: true");
  if (field.has("layout")) {
    std::string lf = field.get<std::string>("layout");
    s.layout_file = resolve_path(lf, base_dir);
    if (!fs::exists(s.layout_file)) field.fail("layout", "layout file '" + lf + "' not found");
    s.setup = load_game_setup(s.layout_file);
  } else if (field.has("machines")) {
    YamlMap ms = field.map("machines");
    s.setup.layout = read_layout_machines(ms, name);
  } else {
    s.layout_generate = field.get<bool>("generate");
    if (!s.layout_generate) field.fail("generate", "expected true (or give field.layout)");
  }
  field.finish();

  for (auto& r : root.maps("restarts")) {
    RestartSpec rs;
    rs.node = r.get<std::string>("node");
    int id = node_id_from_name(rs.node);
    if (id < 2) r.fail("node", "expected an agent node name such as agent-cyan-2");
    rs.kill_at_s = r.get<double>("kill_at_s");
    positive(r, "kill_at_s", rs.kill_at_s, false);
    rs.restart_after_s = r.get<double>("restart_after_s", -1.0);
    r.finish();
    s.restarts.push_back(rs);
  }

  for (const char* k : {"sim", "refbox", "agent", "network", "expect", "gateway"}) root.touch(k);
  // Copy-construct (never assign) from the lookup: yaml-cpp throws when assigning a missing node.
  auto child = [&](const char* k) { return root.has(k) ? YAML::Node(root.node()[k]) : YAML::Node(); };
  s.sim = child("sim");
  s.refbox = child("refbox");
  s.agent = child("agent");
  s.network = child("network");
  s.expect = child("expect");
  s.gateway = child("gateway");
  for (const auto* n : {&s.sim, &s.refbox, &s.agent, &s.network, &s.expect, &s.gateway})
    if (n->IsDefined() && !n->IsNull() && !n->IsMap())
      throw InputError(format_location(name, n->Mark().line + 1, n->Mark().column + 1, "", "expected a mapping"));
  // agent.domain (a PDDL file) is a path like field.layout: resolved here, written back absolute
  // so the resolved scenario of a run directory still finds it
  if (s.agent.IsMap() && s.agent["domain"].IsScalar()) {
    YAML::Node d = s.agent["domain"];
    const std::string given = d.as<std::string>();
    const std::string p = resolve_path(given, base_dir);
    if (!given.empty() && !fs::exists(p))
      throw InputError(format_location(name, d.Mark().line + 1, d.Mark().column + 1, "agent.domain",
                                       "PDDL domain file '" + given + "' not found"));
    if (!given.empty()) s.agent["domain"] = fs::absolute(p).lexically_normal().string();
  }
  root.finish();
  return s;
}

bool Scenario::external_referee() const {
  if (!has_gateway() || !gateway.IsMap()) return false;
  const YAML::Node r = gateway["referee"];  // a missing key is an invalid node: test before use
  return r.IsDefined() && r.IsScalar() && r.Scalar() == "external";
}

Scenario load_scenario(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(format_location(file, 0, 0, "", "cannot open scenario file"));
  std::stringstream ss;
  ss << in.rdbuf();
  return load_scenario_string(ss.str(), file, fs::path(file).parent_path().string());
}

std::string Scenario::resolved_yaml() const {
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
  e << YAML::EndMap;
  if (!restarts.empty()) {
    e << YAML::Key << "restarts" << YAML::Value << YAML::BeginSeq;
    for (const auto& r : restarts)
      e << YAML::BeginMap << YAML::Key << "node" << YAML::Value << r.node << YAML::Key << "kill_at_s" << YAML::Value
        << r.kill_at_s << YAML::Key << "restart_after_s" << YAML::Value << r.restart_after_s << YAML::EndMap;
    e << YAML::EndSeq;
  }
  for (auto [k, n] : {std::pair<const char*, const YAML::Node*>{"sim", &sim}, {"refbox", &refbox}, {"agent", &agent},
                      {"network", &network}, {"expect", &expect}, {"gateway", &gateway}})
    if (n->IsDefined() && !n->IsNull()) e << YAML::Key << k << YAML::Value << *n;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace rcll::domain

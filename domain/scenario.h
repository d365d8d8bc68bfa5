#pragma once
// A scenario: what game to play, with which seed, field, teams, faults and expectations.
// The top-level keys are read here; the `sim`, `refbox`, `agent` and `network` sections are
// kept as YAML and read (strictly) by the component that owns them.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "domain/game_setup.h"
#include "domain/yaml_reader.h"

namespace rcll::domain {

struct TeamSpec {
  std::string name;   // team name, "" = the team does not play
  int robots = 0;     // 0..3
};

/// A scheduled agent outage: the process is killed at kill_at_s (simulated seconds since the
/// start of the run) and restarted after restart_after_s (negative: never).
struct RestartSpec {
  std::string node;          // e.g. "agent-cyan-2"
  double kill_at_s = 0;
  double restart_after_s = -1;
};

struct Scenario {
  std::string file;            // where it was read from
  std::string name;
  uint64_t seed = 1;
  int tick_ms = 200;           // bus tick period, milliseconds of simulated time (docs/bus.md: why 200)
  double dead_timeout_s = 10;  // wall seconds of silence before a node is declared dead

  // game phases, seconds (rules defaults 300/180/1020/300; the default scenario sets 0/0)
  double setup_s = 300, exploration_s = 180, production_s = 1020, overtime_s = 300;

  TeamSpec cyan{"Carologistics", 3};
  TeamSpec magenta{"", 0};

  std::string layout_file;     // field.layout (YAML layout or refbox report), "" if generated/inline
  bool layout_generate = false;
  GameSetup setup;             // loaded setup (layout empty if generated: the refbox makes it)

  std::vector<RestartSpec> restarts;

  YAML::Node sim, refbox, agent, network, expect, render;  // component sections (may be null)

  /// Game seconds of the whole run (phases plus possible overtime), for progress output.
  double max_game_seconds() const { return setup_s + exploration_s + production_s + overtime_s; }
  /// YAML of the resolved scenario (seed and layout filled in), loadable again.
  std::string resolved_yaml() const;
  /// A YamlMap over a component section, for that component's strict parser.
  YamlMap section(const YAML::Node& n, const std::string& key) const;
};

/// Loads and checks a scenario file. Relative paths inside it (field.layout) are resolved
/// against the scenario's folder first, then the working directory.
Scenario load_scenario(const std::string& file);
Scenario load_scenario_string(const std::string& text, const std::string& name, const std::string& base_dir);

/// Node ids on the bus (architecture.md section 3).
constexpr int kNodeSim = 0;
constexpr int kNodeRefbox = 1;
int agent_node_id(Team t, int robot);          // cyan 2..4, magenta 5..7
std::string node_name(int node_id);            // "sim", "refbox", "agent-cyan-1", ...
int node_id_from_name(const std::string& name);  // -1 if unknown

}  // namespace rcll::domain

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
  int robots = 0;     // 0..3 agents of ours
  bool external = false;  // played by outside software through rcll-gateway (no agents of ours)
};

/// A scheduled agent outage: the process is killed at kill_at_s (simulated seconds since the
/// start of the run) and restarted after restart_after_s (negative: never).
struct RestartSpec {
  std::string node;          // e.g. "agent-cyan-2"
  double kill_at_s = 0;
  double restart_after_s = -1;
};

/// The scenario's `expect:` section: checks on the finished game's report; an unmet one makes
/// `rcll-bench run` exit 1 (kExitFailure) naming it. Index 0 cyan, 1 magenta; -1 = no bound.
struct Expectations {
  int min_score[2] = {-1, -1};
  int max_score[2] = {-1, -1};
  int min_deliveries[2] = {-1, -1};  // delivered products (points records with reason "delivered ...")
  bool audit_ok = true;              // the game audit passes (always checked; `audit: false` is refused)
  bool any() const;
};

/// Longest game a scenario may ask for (sum of the phases plus overtime), simulated seconds.
constexpr double kMaxGameSeconds = 24 * 3600.0;

/// `gateway.post_game_s`: its default (>= 4 GameStates at the refbox's 1 s period) and upper
/// bound, shared by Scenario::post_game_s() (the refbox's view) and gateway/config (the strict read).
constexpr double kGatewayPostGameS = 5;
constexpr double kMaxGatewayPostGameS = 600;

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
  std::vector<std::string> overrides;  // the `--set` arguments applied, in order (resolved_yaml notes them)

  YAML::Node sim, refbox, agent, network, expect, render;  // component sections (may be null)
  Expectations expectations;   // the `expect:` section, read and checked at load
  YAML::Node gateway;          // `gateway:` (rcll-gateway, read strictly by gateway/); null = no gateway

  bool has_gateway() const { return gateway.IsDefined() && !gateway.IsNull(); }
  /// `gateway.referee: external`: an outside controller drives teams, phases and states.
  bool external_referee() const;
  /// Run seconds the game stays in POST_GAME before the run ends: `gateway.post_game_s` (default
  /// kGatewayPostGameS with a gateway, so outside software sees the POST_GAME GameState as from the real refbox,
  /// which stays in POST_GAME; 0 without one: the run ends at POST_GAME). Validated by gateway/.
  double post_game_s() const;

  /// Game seconds of the whole run (phases plus possible overtime), for progress output.
  double max_game_seconds() const { return setup_s + exploration_s + production_s + overtime_s; }
  /// YAML of the resolved scenario (seed and layout filled in), loadable again.
  std::string resolved_yaml() const;
  /// A YamlMap over a component section, for that component's strict parser.
  YamlMap section(const YAML::Node& n, const std::string& key) const;
};

/// A command-line override `--set key.path=value`: `value` is parsed as YAML (so `0.35` is a
/// number, `[a, b]` a sequence) and put at `key.path` of the scenario before any reader runs,
/// so it is typed and checked exactly like the file. Numeric segments index sequences
/// (`restarts.0.kill_at_s=120`). Missing mappings on the way are created.
struct Override {
  std::string arg;    // the argument as given, "sim.failures.shelf_get.p=0.35"
  std::string path;   // "sim.failures.shelf_get.p"
  std::string value;  // "0.35"
};
/// Splits `key.path=value`; throws InputError naming the argument when it is malformed.
Override parse_override(const std::string& arg);
std::vector<Override> parse_overrides(const std::vector<std::string>& args);
/// An InputError message about an overridden key (or a key below it) rewritten to name the
/// `--set` argument first; other messages unchanged.
std::string attribute_to_override(const std::string& message, const std::vector<Override>& overrides);

/// Loads and checks a scenario file. Relative paths inside it (field.layout) are resolved
/// against the scenario's folder first, then the working directory.
Scenario load_scenario(const std::string& file, const std::vector<Override>& overrides = {});
Scenario load_scenario_string(const std::string& text, const std::string& name, const std::string& base_dir,
                              const std::vector<Override>& overrides = {});

/// Reads a seed given as text (a command line's --seed) into out: a decimal integer
/// 0 .. 2^63-1, the range of a scenario's seed; anything else is refused, never clamped.
/// "" if it is one, else why not ("expected an integer 0..9223372036854775807", "out of range
/// (expected 0..9223372036854775807)"), for the caller to put after the option's name.
std::string seed_text_problem(const std::string& text, long long& out);

/// "" if name may name a run directory (runs/<name>-seed<N>), else why not: no path
/// separators, no "..", no control characters, 1..100 bytes.
std::string run_name_problem(const std::string& name);

/// Node ids on the bus (architecture.md section 3).
constexpr int kNodeSim = 0;
constexpr int kNodeRefbox = 1;
constexpr int kNodeGateway = 8;               // rcll-gateway (scenarios with `gateway:`)
int agent_node_id(Team t, int robot);          // cyan 2..4, magenta 5..7
std::string node_name(int node_id);            // "sim", "refbox", "agent-cyan-1", ..., "gateway"
int node_id_from_name(const std::string& name);  // -1 if unknown
/// The nodes of a game, ascending: sim, refbox, our agents of each team, the gateway if any.
std::vector<int> game_nodes(const Scenario& s);

/// Two spells of one robot's or agent's downtime, [from, to] in seconds (to 1e300: for good), that
/// overlap or lie less than gap_s apart: a scenario refuses them (restarts, sim outages, maintenance).
bool spells_too_close(double from_a, double to_a, double from_b, double to_b, double gap_s);

}  // namespace rcll::domain

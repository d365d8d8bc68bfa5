#pragma once
// Shared helpers of the sim tests: a scenario with the default field layout inlined, and a
// loop that steps a World until a robot's skill ends.
#include <functional>
#include <string>

#include "domain/layout_rules.h"
#include "domain/scenario.h"
#include "sim/config.h"
#include "sim/world.h"

namespace rcll::sim::test {

/// The default 2019 layout (field-layouts/default.yaml), inline. C-BS stands in C_Z44 at 90 deg.
inline const char* kLayout = R"(
field:
  machines:
    C-BS: {zone: C_Z44, rotation: 90}
    C-CS1: {zone: M_Z67, rotation: 180}
    C-CS2: {zone: C_Z26, rotation: 225}
    C-DS: {zone: C_Z58, rotation: 180}
    C-RS1: {zone: C_Z63, rotation: 90}
    C-RS2: {zone: M_Z24, rotation: 0}
    C-SS: {zone: C_Z53, rotation: 270}
    M-BS: {zone: M_Z44, rotation: 90}
    M-CS1: {zone: C_Z67, rotation: 0}
    M-CS2: {zone: M_Z26, rotation: 315}
    M-DS: {zone: M_Z58, rotation: 0}
    M-RS1: {zone: M_Z63, rotation: 90}
    M-RS2: {zone: C_Z24, rotation: 180}
    M-SS: {zone: M_Z53, rotation: 270}
)";

/// A scenario with `cyan`/`magenta` robots and the given `sim:` section body (YAML, indented
/// by two spaces, may be empty).
inline domain::Scenario make_scenario(const std::string& sim_yaml = "", int cyan = 3, int magenta = 0,
                                      uint64_t seed = 1) {
  std::string text = "name: test\nseed: " + std::to_string(seed) + "\n";
  text += "teams:\n  cyan: {name: A, robots: " + std::to_string(cyan) + "}\n";
  if (magenta > 0) text += "  magenta: {name: B, robots: " + std::to_string(magenta) + "}\n";
  text += kLayout;
  if (!sim_yaml.empty()) text += "sim:\n" + sim_yaml;
  return domain::load_scenario_string(text, "test.yaml", ".");
}

inline SimConfig make_config(const std::string& sim_yaml = "", int cyan = 3, int magenta = 0, uint64_t seed = 1) {
  return read_config(make_scenario(sim_yaml, cyan, magenta, seed));
}

struct Harness {
  explicit Harness(const SimConfig& cfg, const domain::FieldLayout& layout) : world(cfg, layout) {}
  explicit Harness(const domain::Scenario& s) : world(read_config(s), domain::game_layout(s)) {}
  World world;
  std::vector<SkillStatus> extra;
  std::vector<FaultEvent> faults;
  int next_id = 1;

  World::StepResult tick(const std::vector<SkillCommand>& sk = {}, const std::vector<MpsCommand>& mc = {}) {
    auto r = world.step(0.1, sk, mc);
    extra.insert(extra.end(), r.extra_statuses.begin(), r.extra_statuses.end());
    faults.insert(faults.end(), r.faults.begin(), r.faults.end());
    return r;
  }
  void run(double seconds) {
    for (int i = 0, n = static_cast<int>(seconds * 10 + 0.5); i < n; ++i) tick();
  }
  /// Sends a skill to cyan robot `robot` and steps until it is no longer RUNNING (or max_s).
  SkillStatus skill(SkillCommand c, double max_s = 120, int robot = 1,
                    domain::Team team = domain::Team::Cyan) {
    c.team = team;
    c.robot = robot;
    c.id = next_id++;
    tick({c});
    int idx = index(team, robot);
    for (int i = 0; i < static_cast<int>(max_s * 10); ++i) {
      if (world.status(idx).status != skill::kRunning) break;
      tick();
    }
    return world.status(idx);
  }
  int index(domain::Team team, int robot) const {
    for (std::size_t i = 0; i < world.robots().size(); ++i)
      if (world.robots()[i].team == team && world.robots()[i].number == robot) return static_cast<int>(i);
    return -1;
  }
  MpsCommand mps(const std::string& machine, int8_t cmd, int a1 = 0, int a2 = 0, int a3 = 0) {
    return MpsCommand{machine, next_id++, cmd, a1, a2, a3};
  }
};

inline SkillCommand move_to_machine(const std::string& m, int side) {
  SkillCommand c;
  c.skill = skill::kMoveToMachine;
  c.machine = m;
  c.side = side;
  return c;
}
inline SkillCommand move_to_point(double x, double y, double ori) {
  SkillCommand c;
  c.skill = skill::kMoveToPoint;
  c.x = x;
  c.y = y;
  c.ori = ori;
  return c;
}
inline SkillCommand machine_skill(int8_t sk, const std::string& m, int side = 1, int slot = 0) {
  SkillCommand c;
  c.skill = sk;
  c.machine = m;
  c.side = side;
  c.slot = slot;
  return c;
}

}  // namespace rcll::sim::test

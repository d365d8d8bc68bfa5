#pragma once
// A scripted 1020 s game for the determinism test and the benchmark: every robot cycles
// through machine visits and waiting points; cyan robot 1 shuttles workpieces BS -> RS1 ->
// discard while a tiny stand-in for the refbox drives the machines; handling failures on.
#include <functional>

#include "sim_test_util.h"

namespace rcll::sim::test {

inline const char* kScriptedSim =
    "  failures: {move: {p: 0.05}, conveyor_get: {p: 0.15}, conveyor_put: {p: 0.15, effect: drop},\n"
    "             discard: {p: 0.15}}\n"
    "  outages: [{robot: M-R3, at_s: 400, for_s: 60}]\n";

/// Runs the script for `seconds`; `on_tick` (optional) is called after every tick.
inline void scripted_game(World& w, double seconds, const std::function<void()>& on_tick = {}) {
  using domain::Team;
  std::vector<std::vector<SkillCommand>> cycles(w.robots().size());
  std::vector<std::size_t> next(w.robots().size(), 0);
  for (std::size_t i = 0; i < w.robots().size(); ++i) {
    const RobotState& r = w.robots()[i];
    std::string p = domain::team_prefix(r.team);
    double sx = r.team == Team::Cyan ? 1 : -1;
    auto& c = cycles[i];
    c.push_back(SkillCommand{r.team, r.number, 0, skill::kEnterField});
    if (r.team == Team::Cyan && r.number == 1) {
      c.push_back(machine_skill(skill::kGetFromConveyor, p + "-BS", 2));
      c.push_back(machine_skill(skill::kPutOnConveyor, p + "-RS1", 1));
      c.push_back(machine_skill(skill::kGetFromConveyor, p + "-RS1", 2));
      c.push_back(SkillCommand{r.team, r.number, 0, skill::kDiscard});
    } else {
      const char* ms[] = {"-CS1", "-CS2", "-RS2", "-DS", "-BS", "-SS"};
      for (int k = 0; k < 6; ++k) {
        c.push_back(move_to_machine(p + ms[(k + r.number * 2) % 6], k % 2 == 0 ? 1 : 1));
        c.push_back(move_to_point(sx * (3.5 + r.number), 4.5 + 0.6 * (k % 3), 0.5 * k));
      }
    }
    for (auto& s : c) {
      s.team = r.team;
      s.robot = r.number;
    }
  }
  int id = 1, mid = 1;
  int ticks = static_cast<int>(seconds * 10 + 0.5);
  for (int t = 0; t < ticks; ++t) {
    std::vector<SkillCommand> cmds;
    for (std::size_t i = 0; i < w.robots().size(); ++i) {
      int8_t st = w.robots()[i].status;
      if (st == skill::kRunning || !w.robots()[i].active) continue;
      SkillCommand c = cycles[i][next[i]];
      next[i] = next[i] + 1 < cycles[i].size() ? next[i] + 1 : 1;
      if (c.skill == skill::kDiscard && !w.robots()[i].holding) continue;
      c.id = id++;
      cmds.push_back(c);
    }
    std::vector<MpsCommand> mc;
    const MachineState* bs = w.machine("C-BS");
    if (!bs->busy() && !bs->wp[kSlotOutput]) mc.push_back(MpsCommand{"C-BS", mid++, mps::kDispenseBase, 1 + t % 3, 2});
    const MachineState* rs = w.machine("C-RS1");
    if (!rs->busy() && rs->wp[kSlotInput]) {
      mc.push_back(MpsCommand{"C-RS1", mid++, mps::kConveyorToMiddle});
      mc.push_back(MpsCommand{"C-RS1", mid++, mps::kMountRing, 0, 1 + t % 4, 0});
      mc.push_back(MpsCommand{"C-RS1", mid++, mps::kConveyorToOutput});
    }
    w.step(0.1, cmds, mc);
    if (on_tick) on_tick();
  }
}

}  // namespace rcll::sim::test

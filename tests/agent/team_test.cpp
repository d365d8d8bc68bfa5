// Tests of three executives playing together against the fake world, with the agent/coord
// mutexes and world-model sync carried between them as on the bus (one tick per message).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "agent/coord_adapters.h"
#include "agent/executive.h"
#include "agent/goal_classes.h"
#include "agent/plan_library.h"
#include "fake_world.h"

namespace rcll::agent {
namespace {

struct Team {
  test::FakeWorld w;
  std::vector<std::unique_ptr<Executive>> ex;
  std::vector<mutex_t> mutexes;       // sent in the last tick
  std::vector<wm_update_t> updates;
  int breaks = 0;
  explicit Team(int n, int special_role_robot = 0) {
    for (int r = 1; r <= n; ++r) {
      ExecConfig c;
      c.robot = r;
      c.team_size = n;
      c.special_role_robot = special_role_robot;
      ex.push_back(std::make_unique<Executive>(c, make_coord_locks(c)));
    }
  }
  void tick() {
    Inputs base = w.inputs();
    base.mutexes = mutexes;
    base.wm_updates = updates;
    mutexes.clear();
    updates.clear();
    Outputs all;
    for (auto& e : ex) {
      if (!e) continue;  // killed
      Outputs o = e->step(base, w.now);
      for (auto& x : o.skills) all.skills.push_back(x);
      for (auto& x : o.prepares) all.prepares.push_back(x);
      for (auto& x : o.resets) all.resets.push_back(x);
      for (auto& x : o.reports) all.reports.push_back(x);
      for (auto& x : o.beacons) all.beacons.push_back(x);
      for (auto& x : o.mutexes) mutexes.push_back(x);
      for (auto& x : o.wm_updates) updates.push_back(x);
    }
    for (const auto& p : all.prepares)
      if (w.machines[p.machine].state == "READY-AT-OUTPUT") ++breaks;
    w.apply(all, w.now + 0.1);
  }
};

// Tests that three robots deliver two C0 orders without ever breaking a machine by a bad prepare.
TEST(Team, ThreeRobotsDeliverTwoC0) {
  Team t(3);
  t.w.add_order(1, 0, 1, 2);  // grey cap: C-CS1
  t.w.add_order(2, 0, 2, 1);  // black cap: C-CS2
  for (int i = 0; i < 6000 && (t.w.delivered(1) == 0 || t.w.delivered(2) == 0); ++i) t.tick();
  EXPECT_EQ(t.w.delivered(1), 1);
  EXPECT_EQ(t.w.delivered(2), 1);
  EXPECT_EQ(t.breaks, 0);
  EXPECT_LT(t.w.now, 400.0);
  // every robot did some work
  std::set<std::string> busy;
  for (const auto& r : t.w.reports)
    if (r.section == "goals") {
      auto j = nlohmann::json::parse(r.json);
      if (j["outcome"] == "COMPLETED" && j["class"] != "ENTER-FIELD") busy.insert(j["robot"].get<std::string>());
    }
  EXPECT_GE(busy.size(), 2u);
}

// Tests that the shared world model reaches every robot: all replicas hold the same facts.
TEST(Team, WorldModelConverges) {
  Team t(3);
  t.w.add_order(1, 0, 1, 2);
  for (int i = 0; i < 300; ++i) t.tick();
  for (int i = 0; i < 3; ++i) t.tick();
  EXPECT_EQ(t.ex[0]->state().wm.keys(), t.ex[1]->state().wm.keys());
  EXPECT_EQ(t.ex[0]->state().wm.keys(), t.ex[2]->state().wm.keys());
  EXPECT_FALSE(t.ex[0]->state().wm.keys().empty());
}

// Tests the special role: robot 3 never formulates (so never selects) a production goal outside
// the production-critical classes, while the other robots do take such goals (FILL-RS, ...).
TEST(Team, SpecialRoleRobotTakesOnlyCriticalGoals) {
  Team t(3, 3);
  t.w.add_order(1, 1, 1, 2, {1});     // C1: ring from C-RS1 (costly rings need FILL-RS)
  t.w.add_order(2, 2, 2, 1, {3, 2});  // C2
  t.w.add_order(3, 0, 3, 2);
  std::map<int, std::set<std::string>> classes;  // robot -> production leaf classes ever formulated
  for (int i = 0; i < 4000; ++i) {
    t.tick();
    for (std::size_t r = 0; r < t.ex.size(); ++r)
      for (const auto& [id, g] : t.ex[r]->state().goals.goals())
        if (g.sub == SubType::Simple && find_goal_class(g.cls) && !find_goal_class(g.cls)->node.empty())
          classes[static_cast<int>(r) + 1].insert(g.cls);
  }
  for (const auto& c : classes[3]) EXPECT_TRUE(is_production_critical_class(c)) << "R-3 formulated " << c;
  EXPECT_FALSE(classes[3].empty());
  bool others_non_critical = false;
  for (int r : {1, 2})
    for (const auto& c : classes[r]) others_non_critical |= !is_production_critical_class(c);
  EXPECT_TRUE(others_non_critical);
  // R-3 still works on production
  std::set<std::string> r3_done;
  for (const auto& r : t.w.reports)
    if (r.section == "goals") {
      auto j = nlohmann::json::parse(r.json);
      if (j["robot"] == "C-R3" && j["outcome"] == "COMPLETED") r3_done.insert(j["class"].get<std::string>());
    }
  bool r3_critical = false;
  for (const auto& c : r3_done) r3_critical |= c != "ENTER-FIELD" && is_production_critical_class(c) && c != "GO-WAIT" && c != "WAIT";
  EXPECT_TRUE(r3_critical);
}

// Tests reinsertion after an agent dies in the middle of a machine process (its PROCESS-MPS had
// prepared the machine): once its locks expire a peer applies the finished process's effects
// (the piece at the output, the cap buffered) and production goes on; the restarted agent
// rebuilds its world model from its peers.
TEST(Team, PeersFinishTheProcessOfADeadAgent) {
  Team t(3);
  t.w.add_order(1, 0, 1, 2);
  int victim = -1;
  for (int i = 0; i < 3000 && victim < 0; ++i) {
    t.tick();
    for (std::size_t r = 0; r < t.ex.size() && victim < 0; ++r)
      for (const auto& [id, g] : t.ex[r]->state().goals.goals()) {
        if (g.cls != "PROCESS-MPS" || g.mode != GoalMode::Dispatched) continue;
        auto pl = t.ex[r]->state().plans.find(id);
        if (pl == t.ex[r]->state().plans.end()) continue;
        for (const auto& a : pl->second)
          if (find_action_type(a.name) && find_action_type(a.name)->kind == ActionKind::Exogenous &&
              a.state != ActionState::Formulated && a.state != ActionState::Final)
            victim = static_cast<int>(r);
      }
  }
  ASSERT_GE(victim, 0) << "no PROCESS-MPS reached its machine process";
  t.ex[static_cast<std::size_t>(victim)].reset();  // killed after the prepare
  for (int i = 0; i < 600; ++i) t.tick();           // 60 s: its locks expire, the machine finishes
  ExecConfig c;
  c.robot = victim + 1;
  c.team_size = 3;
  t.ex[static_cast<std::size_t>(victim)] = std::make_unique<Executive>(c, make_coord_locks(c));
  for (int i = 0; i < 6000 && t.w.delivered(1) == 0; ++i) t.tick();
  EXPECT_EQ(t.w.delivered(1), 1);
  for (int i = 0; i < 50; ++i) t.tick();
  for (const auto& e : t.ex) EXPECT_TRUE(e->state().wm.query(Pred::MpsHandling).empty());
  EXPECT_EQ(t.ex[0]->state().wm.keys(), t.ex[static_cast<std::size_t>(victim)]->state().wm.keys());
}

}  // namespace
}  // namespace rcll::agent

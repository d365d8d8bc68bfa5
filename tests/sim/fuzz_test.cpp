#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "sim_test_util.h"

namespace rcll::sim {
namespace {
using namespace test;

// Every workpiece is in exactly one place, and every place agrees with the workpiece's record.
void check_invariants(const World& w) {
  std::set<int> referenced;
  auto ref = [&](int id, int8_t at_kind, const std::string& holder, int slot) {
    ASSERT_TRUE(referenced.insert(id).second) << "workpiece " << id << " in two places";
    const Workpiece* p = w.workpiece(id);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(p->at, at_kind) << id;
    EXPECT_EQ(p->holder, holder) << id;
    if (slot >= 0) {
      EXPECT_EQ(p->slot, slot) << id;
    }
  };
  for (std::size_t i = 0; i < w.robots().size(); ++i) {
    const RobotState& r = w.robots()[i];
    if (r.holding) ref(r.holding, at::kGripper, r.name, -1);
    domain::Pose2 p = w.robot_pose(i);
    EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
    EXPECT_LE(std::fabs(p.x), 7.0);
    EXPECT_GE(p.y, 0.0);
    EXPECT_LE(p.y, 8.0);
  }
  for (const auto& [name, m] : w.machines()) {
    for (int k = 0; k < 3; ++k)
      if (m.wp[k]) ref(m.wp[k], at::kMachine, name, k);
    for (int k = 0; k < 3; ++k)
      if (m.shelf[k]) ref(m.shelf[k], at::kShelf, name, k);
    for (int id : m.slide) ref(id, at::kSlide, name, -1);
    if (m.store) ref(m.store, at::kMachine, name, kSlotStore);
  }
  for (const auto& [id, p] : w.workpieces()) {
    bool placed = p.at == at::kGripper || p.at == at::kMachine || p.at == at::kShelf || p.at == at::kSlide;
    EXPECT_EQ(placed, referenced.count(id) == 1) << "workpiece " << id << " at " << int(p.at);
  }
}

// Tests that random, often invalid commands never crash and keep every workpiece in one consistent place.
TEST(Fuzz, RandomCommandsKeepInvariants) {
  Harness h(make_scenario("  failures: {conveyor_get: {p: 0.3, effect: drop}, conveyor_put: {p: 0.3, effect: misplace},\n"
                          "             shelf_get: {p: 0.3, effect: drop}, slide_put: {p: 0.3, effect: drop}}\n"
                          "  durations: {conveyor_get: 1, shelf_get: 1, conveyor_put: 1, slide_put: 1, discard: 1}\n"
                          "  stuck_p: 0.05\n",
                          3, 3));
  domain::Rng rng(99, "test/fuzz");
  const auto& names = domain::all_machine_names();
  int id = 1;
  for (int t = 0; t < 3000; ++t) {
    std::vector<SkillCommand> sk;
    std::vector<MpsCommand> mc;
    if (rng.chance(0.3)) {
      SkillCommand c;
      c.team = rng.chance(0.5) ? domain::Team::Cyan : domain::Team::Magenta;
      c.robot = static_cast<int>(rng.uniform_int(0, 4));
      c.id = id++;
      c.skill = static_cast<int8_t>(rng.uniform_int(0, 10));
      c.machine = rng.chance(0.9) ? names[static_cast<std::size_t>(rng.uniform_int(0, 13))] : "nonsense";
      c.side = static_cast<int>(rng.uniform_int(0, 3));
      c.slot = static_cast<int>(rng.uniform_int(-1, 3));
      c.x = rng.uniform() * 16 - 8;
      c.y = rng.uniform() * 10 - 1;
      c.ori = rng.uniform() * 10 - 5;
      sk.push_back(c);
    }
    if (rng.chance(0.2)) {
      MpsCommand c;
      c.machine = names[static_cast<std::size_t>(rng.uniform_int(0, 13))];
      c.id = id++;
      c.command = static_cast<int8_t>(rng.uniform_int(0, 12));
      c.arg1 = static_cast<int>(rng.uniform_int(-1, 4));
      c.arg2 = static_cast<int>(rng.uniform_int(-1, 4));
      c.arg3 = static_cast<int>(rng.uniform_int(-1, 3));
      mc.push_back(c);
    }
    h.tick(sk, mc);
    if (t % 100 == 0) {
      check_invariants(h.world);
      if (HasFailure()) return;
    }
  }
  check_invariants(h.world);
}

}  // namespace
}  // namespace rcll::sim

#include <gtest/gtest.h>

#include "test_util.h"

namespace rcll::refbox {
using namespace testing;
using domain::Phase;

// Tests that the phases run SETUP -> EXPLORATION -> PRODUCTION -> POST_GAME with per-phase game time and a stop request.
TEST(Clock, PhasesInOrderAndStop) {
  Driver d(base_config(3, 2, 5));
  d.game.mutable_state();
  std::vector<int> phases;
  bool stopped = false;
  for (int i = 0; i < 200 && !stopped; ++i) {
    auto& o = d.step();
    for (const auto& g : o.all<rcll::game_state_t>("GAME_STATE"))
      if (phases.empty() || phases.back() != g.phase) phases.push_back(g.phase);
    stopped = o.stop;
  }
  // scores tie 0:0 -> overtime, which ends 300 s later
  EXPECT_FALSE(stopped);
  EXPECT_EQ(phases, (std::vector<int>{0, 10, 20, 30}));
  EXPECT_TRUE(d.game.state().overtime);
  d.run_until(3 + 2 + 5 + 300 + 0.05);
  auto& o = d.step();
  EXPECT_TRUE(o.stop);
  EXPECT_EQ(d.game.state().phase, Phase::PostGame);
}

// Tests that a phase of 0 s is skipped and the game ends when production ends with unequal scores or no overtime.
TEST(Clock, ZeroPhasesSkippedNoOvertime) {
  Config c = base_config(0, 0, 10);
  c.overtime_s = 0;
  Driver d(c);
  auto& o0 = d.step();
  auto gs = o0.all<rcll::game_state_t>("GAME_STATE");
  ASSERT_FALSE(gs.empty());
  EXPECT_EQ(d.game.state().phase, Phase::Production);
  d.run_until(10.0);
  EXPECT_EQ(d.game.state().phase, Phase::Production);
  auto& o = d.step();
  EXPECT_TRUE(o.stop);
  EXPECT_FALSE(d.game.state().overtime);
}

// Tests that with post_game_s (gateway games) the game stays in POST_GAME, still publishing
// GAME_STATE POST_GAME every second, and asks for the stop only after that many run seconds.
TEST(Clock, PostGameLingersBeforeStop) {
  Config c = base_config(0, 0, 10);
  c.overtime_s = 0;
  c.post_game_s = 3;
  Driver d(c);
  d.run_until(10.0);
  bool stopped = false;
  int post_game_states = 0;
  double stop_at = -1;
  for (int i = 0; i < 100 && !stopped; ++i) {
    auto& o = d.step();
    for (const auto& g : o.all<rcll::game_state_t>("GAME_STATE"))
      if (g.phase == rcll::game_state_t::PHASE_POST_GAME) ++post_game_states;
    stopped = o.stop;
    if (stopped) stop_at = d.game.state().now;
  }
  ASSERT_TRUE(stopped);
  EXPECT_EQ(d.game.state().phase, Phase::PostGame);
  EXPECT_NEAR(stop_at, 10.0 + 3.0, 0.15) << "stops post_game_s after POST_GAME began";
  EXPECT_GE(post_game_states, 3) << "GAME_STATE POST_GAME at once and every second";
}

// Tests that GAME_STATE goes out every second and game_time restarts at each phase.
TEST(Clock, GameStateEverySecond) {
  Driver d(base_config(5, 0, 1020));
  int n = 0;
  double last_time = -1;
  for (int i = 0; i < 100; ++i) {
    for (const auto& g : d.step().all<rcll::game_state_t>("GAME_STATE")) {
      ++n;
      last_time = g.game_time;
    }
  }
  EXPECT_GE(n, 11);
  EXPECT_LE(n, 13);
  EXPECT_LT(last_time, 5.0);  // in production, which started at 5 s
  EXPECT_EQ(d.game.state().phase, Phase::Production);
}

// Tests that ORDER_INFO (active orders), MACHINE_INFO and RING_INFO are published in production at their rates.
TEST(Clock, ProductionPublications) {
  Driver d(base_config(0, 0, 1020));
  int oi = 0, mi = 0, ri = 0, rob = 0;
  for (int i = 0; i < 300; ++i) {
    auto& o = d.step();
    for (const auto& m : o.all<rcll::order_info_t>("ORDER_INFO")) {
      ++oi;
      for (const auto& x : m.orders) EXPECT_LE(d.game.state().orders[static_cast<std::size_t>(x.id - 1)].activate_at, 30);
    }
    for (const auto& m : o.all<rcll::machine_info_t>("CYAN/MACHINE_INFO")) {
      ++mi;
      EXPECT_EQ(m.nmachines, 7);
    }
    ri += static_cast<int>(o.all<rcll::ring_info_t>("CYAN/RING_INFO").size());
    rob += static_cast<int>(o.all<rcll::robot_info_t>("ROBOT_INFO").size());
  }
  EXPECT_GE(oi, 15);        // 10 at 0.5 s, then every 2 s
  EXPECT_GE(mi, 30);        // 30 at 0.5 s
  EXPECT_GE(ri, 15);
  EXPECT_GE(rob, 12);
}

}  // namespace rcll::refbox

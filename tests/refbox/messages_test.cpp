#include <gtest/gtest.h>

#include "test_util.h"

namespace rcll::refbox {
using namespace testing;
using P = rcll::prepare_machine_t;

namespace {
template <class T>
T last(const Loop& g, const std::string& ch) {
  for (auto it = g.log.rbegin(); it != g.log.rend(); ++it) {
    auto v = it->all<T>(ch);
    if (!v.empty()) return v.back();
  }
  ADD_FAILURE() << "nothing on " << ch;
  return T{};
}
}  // namespace

// Tests that MACHINE_INFO holds own machines only, state names, layout zone and rotation, RS colours, loaded_with.
TEST(Messages, MachineInfo) {
  Loop g(fixed_config());
  g.ticks(2);
  g.mps.add_base("C-RS1");
  g.prepare(prep_cs("C-CS1", P::CS_RETRIEVE_CAP), Team::Cyan);
  g.wait(2.5);
  auto mi = last<rcll::machine_info_t>(g, "CYAN/MACHINE_INFO");
  EXPECT_EQ(mi.team, 0);
  ASSERT_EQ(mi.nmachines, 7);
  const auto* lay = g.game.config().layout.find("C-BS");
  ASSERT_NE(lay, nullptr);
  for (const auto& m : mi.machines) {
    EXPECT_EQ(m.name[0], 'C');
    EXPECT_EQ(m.team, 0);
    if (m.name == "C-BS") {
      EXPECT_EQ(m.type, "BS");
      EXPECT_EQ(m.zone, lay->zone.code());
      EXPECT_EQ(m.rotation, lay->rotation);
      EXPECT_EQ(m.state, "IDLE");
    }
    if (m.name == "C-CS1") {
      EXPECT_EQ(m.state, "PREPARED");
    }
    if (m.name == "C-RS1") {
      EXPECT_EQ(m.nrings, 2);
      EXPECT_EQ(m.ring_colors[0], static_cast<int8_t>(domain::RingColor::Blue));
      EXPECT_EQ(m.loaded_with, 1);
    }
  }
  auto mm = last<rcll::machine_info_t>(g, "MAGENTA/MACHINE_INFO");
  for (const auto& m : mm.machines) EXPECT_EQ(m.name[0], 'M');
}

// Tests that RING_INFO lists the four colours with their costs.
TEST(Messages, RingInfo) {
  Loop g(fixed_config());
  g.ticks(2);
  auto ri = last<rcll::ring_info_t>(g, "CYAN/RING_INFO");
  ASSERT_EQ(ri.nrings, 4);
  std::map<int, int> cost;
  for (int i = 0; i < ri.nrings; ++i) cost[ri.ring_colors[static_cast<std::size_t>(i)]] = ri.raw_material[static_cast<std::size_t>(i)];
  EXPECT_EQ(cost, (std::map<int, int>{{1, 2}, {2, 0}, {3, 1}, {4, 0}}));
}

// Tests that ORDER_INFO lists active orders with their parameters and delivered counts per team.
TEST(Messages, OrderInfo) {
  Loop g(fixed_config());
  g.ticks(2);
  g.prepare(prep_ds("M-DS", 1), Team::Magenta);
  g.tick();
  g.mps.put_input("M-DS", 1001);
  ASSERT_TRUE(g.until("M-DS", MState::Idle, 9));
  g.wait(2.5);
  auto oi = last<rcll::order_info_t>(g, "ORDER_INFO");
  ASSERT_EQ(oi.norders, 5);  // order 6 activates at 400
  const auto& o1 = oi.orders[0];
  EXPECT_EQ(o1.id, 1);
  EXPECT_EQ(o1.complexity, 0);
  EXPECT_EQ(o1.base_color, 1);
  EXPECT_EQ(o1.cap_color, 1);
  EXPECT_EQ(o1.delivery_period_end, 1020);
  EXPECT_EQ(o1.delivery_gate, 1);
  EXPECT_EQ(o1.quantity_delivered_magenta, 1);
  EXPECT_EQ(o1.quantity_delivered_cyan, 0);
  EXPECT_EQ(oi.orders[1].nrings, 1);
  EXPECT_TRUE(oi.orders[2].competitive);
}

// Tests that GAME_STATE carries team names and points and goes out on a points change.
TEST(Messages, GameStateOnChange) {
  Loop g(fixed_config());
  g.ticks(3);
  g.mps.add_base("C-RS2");
  g.ticks(2);
  auto& o = g.tick();
  (void)o;
  auto gs = last<rcll::game_state_t>(g, "GAME_STATE");
  EXPECT_EQ(gs.points_cyan, 2);
  EXPECT_EQ(gs.team_cyan, "Cyan");
  EXPECT_EQ(gs.team_magenta, "Magenta");
  EXPECT_EQ(gs.state, rcll::game_state_t::STATE_RUNNING);
  EXPECT_EQ(gs.phase, rcll::game_state_t::PHASE_PRODUCTION);
  EXPECT_LT(gs.game_time, 1.0);  // sent at once, not at the next full second
}

}  // namespace rcll::refbox

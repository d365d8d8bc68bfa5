#include <gtest/gtest.h>

#include "test_util.h"

namespace rcll::refbox {
using namespace testing;
using P = rcll::prepare_machine_t;
using domain::RingColor;

namespace {
/// The machine's state sequence from the REPORT "machines" transitions.
std::vector<std::string> states(const Driver& d, const std::string& m) {
  std::vector<std::string> r;
  for (const auto& o : d.log)
    for (const auto& e : o.all<rcll::report_event_t>("REPORT")) {
      if (e.section != "machines") continue;
      auto j = nlohmann::json::parse(e.json);
      if (j["machine"] != m || !j.contains("to")) continue;
      if (r.empty()) r.push_back(j["from"]);
      r.push_back(j["to"]);
    }
  return r;
}
using S = std::vector<std::string>;
struct Transitions : ::testing::Test {
  Loop g{fixed_config()};
  void SetUp() override {
    g.mps.busy_for = 2;
    g.ticks(2);
  }
  void finish(const std::string& m) {
    ASSERT_TRUE(g.until(m, MState::ReadyAtOutput, 8));
    g.mps.take_output(m);
    ASSERT_TRUE(g.until(m, MState::Idle, 7));
  }
};
}  // namespace

// Tests that a BS cycle passes exactly the expected states.
TEST_F(Transitions, BaseStation) {
  g.prepare(prep_bs("C-BS", P::SIDE_INPUT, 3), Team::Cyan);
  g.tick();
  finish("C-BS");
  EXPECT_EQ(states(g, "C-BS"), (S{"IDLE", "PREPARED", "PROCESSING", "PROCESSED", "READY-AT-OUTPUT", "WAIT-IDLE", "IDLE"}));
}

// Tests that an RS cycle passes exactly the expected states.
TEST_F(Transitions, RingStation) {
  g.prepare(prep_rs("C-RS2", RingColor::Yellow), Team::Cyan);
  g.tick();
  g.mps.put_input("C-RS2", 1001);
  finish("C-RS2");
  EXPECT_EQ(states(g, "C-RS2"), (S{"IDLE", "PREPARED", "PROCESSING", "PROCESSED", "READY-AT-OUTPUT", "WAIT-IDLE", "IDLE"}));
}

// Tests that a CS cycle passes exactly the expected states.
TEST_F(Transitions, CapStation) {
  g.prepare(prep_cs("M-CS2", P::CS_RETRIEVE_CAP), Team::Magenta);
  g.tick();
  g.mps.put_input("M-CS2", 4001);
  finish("M-CS2");
  EXPECT_EQ(states(g, "M-CS2"), (S{"IDLE", "PREPARED", "PROCESSING", "PROCESSED", "READY-AT-OUTPUT", "WAIT-IDLE", "IDLE"}));
}

// Tests that a DS cycle passes exactly the expected states.
TEST_F(Transitions, DeliveryStation) {
  g.prepare(prep_ds("C-DS", 2), Team::Cyan);
  g.tick();
  g.mps.put_input("C-DS", 2001);
  ASSERT_TRUE(g.until("C-DS", MState::Idle, 9));
  EXPECT_EQ(states(g, "C-DS"), (S{"IDLE", "PREPARED", "PROCESSING", "PROCESSED", "WAIT-IDLE", "IDLE"}));
}

// Tests that an SS cycle passes exactly the expected states.
TEST_F(Transitions, StorageStation) {
  g.prepare(prep_ss("C-SS", P::SS_RETRIEVE), Team::Cyan);
  g.tick();
  finish("C-SS");
  EXPECT_EQ(states(g, "C-SS"), (S{"IDLE", "PREPARED", "PROCESSING", "PROCESSED", "READY-AT-OUTPUT", "WAIT-IDLE", "IDLE"}));
}

// Tests that BROKEN returns to IDLE and DOWN to the previous state in the transition record.
TEST(TransitionsDown, BrokenAndDown) {
  Config c = fixed_config();
  c.down_times = true;
  Loop g(c);
  g.ticks(2);
  std::string rs;
  for (const char* n : {"C-RS1", "C-RS2"})
    if (g.machine(n).down_start >= 0) rs = n;
  ASSERT_FALSE(rs.empty());
  double start = g.machine(rs).down_start;
  g.prepare(prep_rs(rs, RingColor::None), Team::Cyan);  // bad colour: BROKEN
  g.tick();
  g.wait(31);
  g.run_until(start + 70);
  g.tick();
  EXPECT_EQ(states(g, rs), (S{"IDLE", "BROKEN", "IDLE", "DOWN", "IDLE"}));
}

// Tests that while DOWN a PROCESSING machine's processing clock is shifted by the down time.
TEST(TransitionsDown, ProcessingShiftedByDown) {
  Config c = fixed_config();
  c.down_times = true;
  Loop g(c);
  g.ticks(2);
  std::string cs;
  for (const char* n : {"C-CS1", "C-CS2"})
    if (g.machine(n).down_start >= 0) cs = n;
  ASSERT_FALSE(cs.empty());
  double start = g.machine(cs).down_start, end = g.machine(cs).down_end;
  while (g.now < start - 10) g.tick();
  g.prepare(prep_cs(cs, P::CS_RETRIEVE_CAP), Team::Cyan);
  g.tick();
  g.mps.put_input(cs, 4001);
  for (int i = 0; i < 10 && g.machine(cs).task != Task::ToMiddle; ++i) g.tick();
  g.mps.jam(cs);
  ASSERT_TRUE(g.until(cs, MState::Processing, 2));
  double proc = g.machine(cs).proc_t;
  while (g.now < start + 0.5) g.tick();
  EXPECT_EQ(g.machine(cs).state, MState::Down);
  EXPECT_DOUBLE_EQ(g.machine(cs).proc_t, proc + (end - start));
  while (g.now < end + 1) g.tick();
  EXPECT_EQ(g.machine(cs).state, MState::Processing);
}

// Tests that the 2019 prepare clock runs on while DOWN, and that the option stops it.
TEST(TransitionsDown, PrepareClockDuringDown) {
  for (bool runs_on : {true, false}) {
    Config c = fixed_config();
    c.down_times = true;
    c.machine.prepare_timeout_during_down = runs_on;
    Loop g(c);
    g.ticks(2);
    std::string rs;
    for (const char* n : {"C-RS1", "C-RS2"})
      if (g.machine(n).down_start >= 0) rs = n;
    double start = g.machine(rs).down_start, end = g.machine(rs).down_end;
    while (g.now < start - 5) g.tick();
    g.prepare(prep_rs(rs, g.machine(rs).rings[1]), Team::Cyan);  // the free colour
    g.tick();
    while (g.now < end + 1) g.tick();
    EXPECT_EQ(g.machine(rs).state, runs_on ? MState::Broken : MState::Prepared) << runs_on;
  }
}

// Tests that in SETUP the machine types go dark in turn.
TEST(Lights, SetupTurns) {
  Config c = fixed_config();
  c.setup_s = 20;
  Driver d(c);
  d.step();
  d.step();
  int dark = 0;
  for (const auto& [n, m] : d.game.state().machines) dark += m.lights == std::array<int8_t, 3>{0, 0, 0};
  EXPECT_EQ(dark, 2);  // the two BS (type 0) in the first second
  d.run_until(1.5);
  d.step();
  EXPECT_EQ(d.machine("C-BS").lights, (std::array<int8_t, 3>{1, 1, 1}));
  EXPECT_EQ(d.machine("C-DS").lights, (std::array<int8_t, 3>{0, 0, 0}));
}

// Tests that the SS product is known to tracking and that an unknown delivered piece with no single fit turns tracking off (fail-safe).
TEST(Tracking, SsPieceAndUnknownDelivery) {
  Loop g(fixed_config());
  g.ticks(2);
  g.prepare(prep_ss("C-SS", P::SS_RETRIEVE), Team::Cyan);
  ASSERT_TRUE(g.until("C-SS", MState::ReadyAtOutput, 8));
  EXPECT_EQ(g.game.state().wps.count(3999), 1u);
  EXPECT_TRUE(g.game.state().wps.at(3999).capped);
  EXPECT_TRUE(g.game.state().tracking);
  g.prepare(prep_ds("C-DS", 2), Team::Cyan);
  g.tick();
  g.mps.put_input("C-DS", 2777);  // never seen
  ASSERT_TRUE(g.until("C-DS", MState::Idle, 9));
  g.tick();
  EXPECT_FALSE(g.game.state().tracking);
}

// Tests that with fail-safe off an unknown delivered piece leaves tracking on.
TEST(Tracking, NoFailSafe) {
  Config c = fixed_config();
  c.fail_safe = false;
  Loop g(c);
  g.ticks(2);
  g.prepare(prep_ds("C-DS", 1), Team::Cyan);
  g.tick();
  g.mps.put_input("C-DS", 1777);
  ASSERT_TRUE(g.until("C-DS", MState::Idle, 9));
  g.tick();
  EXPECT_TRUE(g.game.state().tracking);
}

// Tests that a ring mounted after the order's window end earns nothing.
TEST(Tracking, RingAfterWindowEnd) {
  Config c = fixed_config();
  c.setup.orders[1].delivery_end = 30;  // order 2: C1 BLACK + BLUE
  Loop g(c);
  g.ticks(2);
  g.prepare(prep_bs("C-BS", P::SIDE_OUTPUT, 2), Team::Cyan);
  ASSERT_TRUE(g.until("C-BS", MState::ReadyAtOutput, 3));
  int id = g.mps.m("C-BS").s.wp_output;
  g.mps.take_output("C-BS");
  g.mps.add_base("C-RS1");
  g.mps.add_base("C-RS1");
  g.wait(31);
  g.prepare(prep_rs("C-RS1", RingColor::Blue), Team::Cyan);
  g.tick();
  g.mps.put_input("C-RS1", id);
  ASSERT_TRUE(g.until("C-RS1", MState::ReadyAtOutput, 3));
  EXPECT_TRUE(g.points("ring-mounted").empty());
}

}  // namespace rcll::refbox

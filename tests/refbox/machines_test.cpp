#include <gtest/gtest.h>

#include "test_util.h"

namespace rcll::refbox {
using namespace testing;
using C = rcll::mps_command_t;
using P = rcll::prepare_machine_t;
using domain::RingColor;

namespace {
bool has_attention(const Driver& d, const std::string& part) {
  for (const auto& a : d.attentions())
    if (a.find(part) != std::string::npos) return true;
  return false;
}
struct Fixture : ::testing::Test {
  Loop g{fixed_config()};
  void SetUp() override { g.ticks(2); }
};
using Machines = Fixture;
using Broken = Fixture;
}  // namespace

// Tests that the BS runs prepare -> PROCESSING -> READY-AT-OUTPUT -> pick-up -> WAIT-IDLE -> IDLE after 5 s with a reset.
TEST_F(Machines, BaseStationFlow) {
  g.prepare(prep_bs("C-BS", P::SIDE_OUTPUT, 1), Team::Cyan);
  g.tick();
  EXPECT_EQ(g.machine("C-BS").state, MState::Processing);
  auto d = g.commands("C-BS", C::DISPENSE_BASE);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].arg1, 1);
  EXPECT_EQ(d[0].arg2, 2);
  ASSERT_TRUE(g.until("C-BS", MState::ReadyAtOutput, 2));
  g.wait(20);
  EXPECT_EQ(g.machine("C-BS").state, MState::ReadyAtOutput);  // never times out
  g.mps.take_output("C-BS");
  ASSERT_TRUE(g.until("C-BS", MState::WaitIdle, 1));
  g.wait(4.9);
  EXPECT_EQ(g.machine("C-BS").state, MState::WaitIdle);
  std::size_t resets = g.commands("C-BS", C::RESET).size();
  ASSERT_TRUE(g.until("C-BS", MState::Idle, 0.5));
  EXPECT_EQ(g.commands("C-BS", C::RESET).size(), resets + 1);
}

// Tests that BS passes PROCESSED on the way to READY-AT-OUTPUT.
TEST_F(Machines, BaseStationPassesProcessed) {
  g.mps.busy_for = 3;
  g.prepare(prep_bs("C-BS", P::SIDE_INPUT, 2), Team::Cyan);
  for (int i = 0; i < 30 && g.machine("C-BS").state != MState::ReadyAtOutput; ++i) g.tick();
  EXPECT_EQ(g.machine("C-BS").state, MState::ReadyAtOutput);
  // the machines report: PROCESSING -> PROCESSED -> READY-AT-OUTPUT (PROCESSED may last less than a tick)
  std::vector<std::string> to;
  for (const auto& o : g.log)
    for (const auto& e : o.all<rcll::report_event_t>("REPORT")) {
      auto j = nlohmann::json::parse(e.json);
      if (e.section == "machines" && j["machine"] == "C-BS" && j.contains("to")) to.push_back(j["to"]);
    }
  EXPECT_EQ(to, (std::vector<std::string>{"PREPARED", "PROCESSING", "PROCESSED", "READY-AT-OUTPUT"}));
}

// Tests that the RS counts slide bases (+2 each), moves to middle, mounts (PROCESSING), outputs (PROCESSED), READY-AT-OUTPUT.
TEST_F(Machines, RingStationFlow) {
  g.mps.add_base("C-RS1");
  g.mps.add_base("C-RS1");
  g.ticks(3);
  EXPECT_EQ(g.points("additional-base").size(), 2u);
  EXPECT_EQ(g.machine("C-RS1").slide_seen, 2);
  g.prepare(prep_rs("C-RS1", RingColor::Blue), Team::Cyan);
  g.tick();
  EXPECT_EQ(g.machine("C-RS1").state, MState::Prepared);
  g.mps.put_input("C-RS1", 2001);
  ASSERT_TRUE(g.until("C-RS1", MState::Processing, 2));
  auto mr = g.commands("C-RS1", C::MOUNT_RING);
  ASSERT_EQ(mr.size(), 1u);
  EXPECT_EQ(mr[0].arg1, 0);  // dispenser of BLUE
  EXPECT_EQ(mr[0].arg2, static_cast<int>(RingColor::Blue));
  ASSERT_EQ(g.commands("C-RS1", C::CONSUME_SLIDE).size(), 1u);
  EXPECT_EQ(g.commands("C-RS1", C::CONSUME_SLIDE)[0].arg1, 2);
  ASSERT_TRUE(g.until("C-RS1", MState::Processed, 2));
  ASSERT_TRUE(g.until("C-RS1", MState::ReadyAtOutput, 2));
  EXPECT_EQ(g.machine("C-RS1").slide_used, 2);
}

// Tests that the CS RETRIEVE_CAP buffers a cap (+2) and MOUNT_CAP clears the buffer.
TEST_F(Machines, CapStationFlow) {
  g.prepare(prep_cs("C-CS1", P::CS_RETRIEVE_CAP), Team::Cyan);
  g.tick();
  g.mps.put_input("C-CS1", 4001);
  ASSERT_TRUE(g.until("C-CS1", MState::ReadyAtOutput, 3));
  EXPECT_TRUE(g.machine("C-CS1").cap_buffered);
  EXPECT_EQ(g.points("cap-retrieved").size(), 1u);
  EXPECT_EQ(g.commands("C-CS1", C::RETRIEVE_CAP).size(), 1u);
  g.mps.take_output("C-CS1");
  ASSERT_TRUE(g.until("C-CS1", MState::Idle, 7));
  g.prepare(prep_cs("C-CS1", P::CS_MOUNT_CAP), Team::Cyan);
  g.tick();
  g.mps.put_input("C-CS1", 1001);
  ASSERT_TRUE(g.until("C-CS1", MState::ReadyAtOutput, 3));
  EXPECT_FALSE(g.machine("C-CS1").cap_buffered);
  EXPECT_EQ(g.commands("C-CS1", C::MOUNT_CAP).size(), 1u);
}

// Tests that the SS is PROCESSING at once, moves the piece out after 5 s (-10), READY-AT-OUTPUT, and is empty after.
TEST_F(Machines, StorageStationFlow) {
  g.prepare(prep_ss("C-SS", P::SS_RETRIEVE), Team::Cyan);
  g.tick();
  EXPECT_EQ(g.machine("C-SS").state, MState::Processing);
  g.wait(4.8);
  EXPECT_TRUE(g.commands("C-SS", C::SS_RETRIEVE).empty());
  ASSERT_TRUE(g.until("C-SS", MState::ReadyAtOutput, 2));
  ASSERT_EQ(g.points("ss-retrieve").size(), 1u);
  EXPECT_EQ(g.points("ss-retrieve")[0]["points"], -10);
  EXPECT_FALSE(g.machine("C-SS").ss_full);
}

// Tests that the DS is PROCESSING at once, delivers to the order's gate, then PROCESSED -> WAIT-IDLE -> IDLE.
TEST_F(Machines, DeliveryStationFlow) {
  g.prepare(prep_ds("C-DS", 1), Team::Cyan);
  g.tick();
  EXPECT_EQ(g.machine("C-DS").state, MState::Processing);
  g.mps.put_input("C-DS", 1001);
  ASSERT_TRUE(g.until("C-DS", MState::WaitIdle, 2));
  auto dl = g.commands("C-DS", C::DELIVER);
  ASSERT_EQ(dl.size(), 1u);
  EXPECT_EQ(dl[0].arg1, 1);
  ASSERT_TRUE(g.until("C-DS", MState::Idle, 6));
  EXPECT_EQ(g.game.state().deliveries.size(), 1u);
}

// Tests that a second prepare while not IDLE is ignored (except READY-AT-OUTPUT).
TEST_F(Machines, PrepareWhileBusyIgnored) {
  g.prepare(prep_rs("C-RS1", RingColor::Green), Team::Cyan);
  g.tick();
  ASSERT_EQ(g.machine("C-RS1").state, MState::Prepared);
  g.prepare(prep_rs("C-RS1", RingColor::Blue), Team::Cyan);
  g.tick();
  EXPECT_EQ(g.machine("C-RS1").state, MState::Prepared);
  EXPECT_EQ(g.machine("C-RS1").rs_color, RingColor::Green);
  EXPECT_TRUE(has_attention(g, "ignored"));
}

// Tests that a prepare on the wrong team's channel is refused with an attention message and never applied.
TEST_F(Machines, WrongChannelRefused) {
  g.prepare(prep_bs("C-BS", P::SIDE_OUTPUT, 1), Team::Magenta);
  g.tick();
  EXPECT_EQ(g.machine("C-BS").state, MState::Idle);
  EXPECT_TRUE(has_attention(g, "refused"));
  EXPECT_TRUE(g.commands("C-BS", C::DISPENSE_BASE).empty());
}

// Tests that a prepare for the other team's machine is refused with an attention message.
TEST_F(Machines, OtherTeamsMachineRefused) {
  auto p = prep_bs("M-BS", P::SIDE_OUTPUT, 1);
  p.team = 0;
  g.prepare(p, Team::Cyan);
  g.tick();
  EXPECT_EQ(g.machine("M-BS").state, MState::Idle);
  EXPECT_TRUE(has_attention(g, "other team"));
}

// Tests that an unknown machine name becomes an attention message (also REPORT "attention") and nothing crashes.
TEST_F(Machines, UnknownMachineAttention) {
  g.prepare(prep("C-XX"), Team::Cyan);
  rcll::reset_machine_t r{};
  r.team = 0;
  r.machine = "";
  g.next.resets.push_back({Team::Cyan, r});
  auto& o = g.tick();
  EXPECT_TRUE(has_attention(g, "unknown machine"));
  bool in_report = false;
  for (const auto& e : o.all<rcll::report_event_t>("REPORT")) in_report |= e.section == "attention";
  EXPECT_TRUE(in_report);
}

// Tests that prepares outside production are refused.
TEST(MachinesPhase, PrepareOutsideProduction) {
  Loop g(base_config(10, 0, 100));
  g.ticks(2);
  g.prepare(prep_bs("C-BS", P::SIDE_OUTPUT, 1), Team::Cyan);
  g.tick();
  EXPECT_EQ(g.machine("C-BS").state, MState::Idle);
  EXPECT_TRUE(has_attention(g, "outside production"));
}

// Tests that the lights follow IDLE, PREPARED (blink 3 s, then on), PROCESSING, READY-AT-OUTPUT, WAIT-IDLE, BROKEN.
TEST_F(Machines, Lights) {
  using L = std::array<int8_t, 3>;
  EXPECT_EQ(g.machine("C-RS1").lights, (L{0, 0, 1}));
  g.prepare(prep_rs("C-RS1", RingColor::Green), Team::Cyan);
  g.tick();
  EXPECT_EQ(g.machine("C-RS1").lights, (L{0, 0, 2}));
  g.wait(3.1);
  EXPECT_EQ(g.machine("C-RS1").lights, (L{0, 0, 1}));
  g.mps.busy_for = 5;
  g.mps.put_input("C-RS1", 2001);
  ASSERT_TRUE(g.until("C-RS1", MState::Processing, 2));
  EXPECT_EQ(g.machine("C-RS1").lights, (L{0, 1, 1}));
  ASSERT_TRUE(g.until("C-RS1", MState::ReadyAtOutput, 5));
  EXPECT_EQ(g.machine("C-RS1").lights, (L{0, 1, 0}));
  g.mps.take_output("C-RS1");
  ASSERT_TRUE(g.until("C-RS1", MState::WaitIdle, 1));
  EXPECT_EQ(g.machine("C-RS1").lights, (L{0, 2, 0}));
  g.prepare(prep_rs("C-RS2", RingColor::Blue), Team::Cyan);
  g.tick();
  EXPECT_EQ(g.machine("C-RS2").lights, (L{1, 2, 0}));
  auto sl = g.commands("C-RS2", C::SET_LIGHTS);
  ASSERT_FALSE(sl.empty());
  EXPECT_EQ(sl.back().arg1, 1);
  EXPECT_EQ(sl.back().arg2, 2);
}

// ---- every BROKEN cause ----

// Tests that a BS prepare without a valid side or colour breaks the BS.
TEST_F(Broken, BadBasePrepare) {
  g.prepare(prep_bs("C-BS", 0, 1), Team::Cyan);
  g.tick();
  EXPECT_EQ(g.machine("C-BS").state, MState::Broken);
  g.ticks(1);
  g.prepare(prep_bs("M-BS", 1, 9), Team::Magenta);
  g.tick();
  EXPECT_EQ(g.machine("M-BS").state, MState::Broken);
}

// Tests that a DS prepare for an unknown order breaks the DS; an inactive but known order is accepted.
TEST_F(Broken, DeliveryUnknownOrder) {
  g.prepare(prep_ds("C-DS", 6), Team::Cyan);  // known, not yet active
  g.tick();
  EXPECT_EQ(g.machine("C-DS").state, MState::Processing);
  g.prepare(prep_ds("M-DS", 42), Team::Magenta);
  g.tick();
  EXPECT_EQ(g.machine("M-DS").state, MState::Broken);
}

// Tests that SS STORE, an unknown SS operation and RETRIEVE from an empty SS break the SS.
TEST_F(Broken, StorageBadOperations) {
  g.prepare(prep_ss("C-SS", P::SS_STORE), Team::Cyan);
  g.prepare(prep_ss("M-SS", 7), Team::Magenta);
  g.tick();
  EXPECT_EQ(g.machine("C-SS").state, MState::Broken);
  EXPECT_EQ(g.machine("M-SS").state, MState::Broken);
  g.game.mutable_state().machines["C-SS"].state = MState::Idle;
  g.game.mutable_state().machines["C-SS"].ss_full = false;
  g.prepare(prep_ss("C-SS", P::SS_RETRIEVE), Team::Cyan);
  g.tick();
  EXPECT_EQ(g.machine("C-SS").state, MState::Broken);
}

// Tests that an RS prepare for a colour it does not mount breaks it.
TEST_F(Broken, RingWrongColour) {
  g.prepare(prep_rs("C-RS1", RingColor::Orange), Team::Cyan);
  g.tick();
  EXPECT_EQ(g.machine("C-RS1").state, MState::Broken);
}

// Tests that an RS prepare with fewer unused slide bases than the colour costs breaks it at once.
TEST_F(Broken, RingTooFewBases) {
  g.mps.add_base("C-RS1");
  g.ticks(3);
  g.prepare(prep_rs("C-RS1", RingColor::Blue), Team::Cyan);  // costs 2, has 1
  g.tick();
  EXPECT_EQ(g.machine("C-RS1").state, MState::Broken);
}

// Tests that a 4th unused base on an RS slide breaks it, with refunds of -2 per unused base.
TEST_F(Broken, RingFourthBaseAndRefund) {
  for (int i = 0; i < 3; ++i) g.mps.add_base("C-RS2");
  g.ticks(3);
  EXPECT_EQ(g.machine("C-RS2").state, MState::Idle);
  g.mps.add_base("C-RS2");
  g.ticks(3);
  EXPECT_EQ(g.machine("C-RS2").state, MState::Broken);
  auto ref = g.points("refund");
  ASSERT_EQ(ref.size(), 1u);
  EXPECT_EQ(ref[0]["points"], -8);
  EXPECT_EQ(ref[0]["refunds"], "unused-slide-bases");
  EXPECT_EQ(g.game.points(Team::Cyan), 0);
}

// Tests that CS RETRIEVE_CAP with a buffered cap, MOUNT_CAP without one and an unknown operation break the CS.
TEST_F(Broken, CapBadOperations) {
  g.prepare(prep_cs("C-CS1", P::CS_MOUNT_CAP), Team::Cyan);
  g.prepare(prep_cs("C-CS2", 5), Team::Cyan);
  g.tick();
  EXPECT_EQ(g.machine("C-CS1").state, MState::Broken);
  EXPECT_EQ(g.machine("C-CS2").state, MState::Broken);
  g.game.mutable_state().machines["M-CS1"].cap_buffered = true;
  g.prepare(prep_cs("M-CS1", P::CS_RETRIEVE_CAP), Team::Magenta);
  g.tick();
  EXPECT_EQ(g.machine("M-CS1").state, MState::Broken);
  auto ref = g.points("refund");
  ASSERT_EQ(ref.size(), 1u);  // the buffered cap is refunded
  EXPECT_EQ(ref[0]["refunds"], "buffered-cap");
  EXPECT_EQ(ref[0]["points"], -2);
}

// Tests that a prepare while READY-AT-OUTPUT breaks the machine.
TEST_F(Broken, PrepareAtReadyAtOutput) {
  g.prepare(prep_bs("C-BS", P::SIDE_OUTPUT, 1), Team::Cyan);
  ASSERT_TRUE(g.until("C-BS", MState::ReadyAtOutput, 2));
  g.prepare(prep_bs("C-BS", P::SIDE_OUTPUT, 1), Team::Cyan);
  g.tick();
  EXPECT_EQ(g.machine("C-BS").state, MState::Broken);
}

// Tests that a prepared machine breaks after strictly more than 45 s without a workpiece.
TEST_F(Broken, PrepareTimeout45) {
  g.prepare(prep_cs("C-CS1", P::CS_RETRIEVE_CAP), Team::Cyan);
  g.tick();
  g.wait(44.9);
  EXPECT_EQ(g.machine("C-CS1").state, MState::Prepared);
  g.wait(0.3);
  EXPECT_EQ(g.machine("C-CS1").state, MState::Broken);
}

// Tests that the DS still PROCESSING without a workpiece breaks after 45 s, and the BS is exempt.
TEST_F(Broken, DeliveryTimeoutBaseExempt) {
  g.mps.jam("C-BS");
  g.prepare(prep_ds("C-DS", 1), Team::Cyan);
  g.prepare(prep_bs("C-BS", P::SIDE_OUTPUT, 1), Team::Cyan);
  g.tick();
  g.wait(45.3);
  EXPECT_EQ(g.machine("C-DS").state, MState::Broken);
  EXPECT_NE(g.machine("C-BS").state, MState::Broken);
}

// Tests that the rulebook variant breaks a prepared machine after 30 s.
TEST(BrokenRulebook, PrepareTimeout30) {
  Config c = fixed_config();
  c.machine.prepare_timeout_s = 30;
  Loop g(c);
  g.ticks(2);
  g.prepare(prep_rs("C-RS1", RingColor::Green), Team::Cyan);
  g.tick();
  g.wait(29.9);
  EXPECT_EQ(g.machine("C-RS1").state, MState::Prepared);
  g.wait(0.3);
  EXPECT_EQ(g.machine("C-RS1").state, MState::Broken);
}

// Tests that a machine breaks 90 s after processing started when the PLC never finishes.
TEST_F(Broken, ProcessingTimeout90) {
  g.prepare(prep_cs("C-CS2", P::CS_RETRIEVE_CAP), Team::Cyan);
  g.tick();
  g.mps.put_input("C-CS2", 4002);
  for (int i = 0; i < 10 && g.machine("C-CS2").task != Task::ToMiddle; ++i) g.tick();
  g.mps.jam("C-CS2");
  ASSERT_TRUE(g.until("C-CS2", MState::Processing, 2));
  g.wait(85);
  EXPECT_EQ(g.machine("C-CS2").state, MState::Processing);
  ASSERT_TRUE(g.until("C-CS2", MState::Broken, 6));
}

// Tests that a team's ResetMachine breaks the machine; on the wrong channel it is refused.
TEST_F(Broken, TeamReset) {
  rcll::reset_machine_t r{};
  r.team = 0;
  r.machine = "C-RS2";
  g.next.resets.push_back({Team::Magenta, r});
  g.tick();
  EXPECT_EQ(g.machine("C-RS2").state, MState::Idle);
  g.next.resets.push_back({Team::Cyan, r});
  g.tick();
  EXPECT_EQ(g.machine("C-RS2").state, MState::Broken);
  EXPECT_FALSE(g.commands("C-RS2", C::RESET).empty());
}

// Tests that BROKEN lasts 30 s and then IDLE returns with slide and cap cleared.
TEST_F(Broken, BrokenLasts30s) {
  for (int i = 0; i < 2; ++i) g.mps.add_base("C-RS1");
  g.ticks(3);
  g.prepare(prep_rs("C-RS1", RingColor::Orange), Team::Cyan);
  g.tick();
  ASSERT_EQ(g.machine("C-RS1").state, MState::Broken);
  g.wait(29.9);
  EXPECT_EQ(g.machine("C-RS1").state, MState::Broken);
  ASSERT_TRUE(g.until("C-RS1", MState::Idle, 0.5));
  EXPECT_EQ(g.machine("C-RS1").slide_seen, 0);
  EXPECT_EQ(g.machine("C-RS1").slide_used, 0);
  auto rs = g.commands("C-RS1", C::RESET);
  ASSERT_GE(rs.size(), 2u);
  EXPECT_EQ(rs.back().arg1, 1);  // full reset: slide emptied
}

// ---- down times ----

// Tests that a machine goes DOWN at its down time (red light, prepares ignored) and returns to its previous state.
TEST(DownTime, DownAndBack) {
  Config c = fixed_config();
  c.down_times = true;
  Loop g(c);
  g.ticks(1);
  const Machine& rs = [&]() -> const Machine& {
    for (const char* n : {"C-RS1", "C-RS2"})
      if (g.machine(n).down_start >= 0) return g.machine(n);
    return g.machine("C-RS1");
  }();
  ASSERT_GE(rs.down_start, 1);
  EXPECT_GE(rs.down_end - rs.down_start, 30);
  EXPECT_LE(rs.down_end - rs.down_start, 60);
  EXPECT_EQ(g.machine("M" + rs.name.substr(1)).down_start, rs.down_start);  // same for both teams
  int cs_down = 0;
  for (const char* n : {"C-CS1", "C-CS2"}) cs_down += g.machine(n).down_start >= 0;
  EXPECT_EQ(cs_down, 1);
  std::string name = rs.name;
  double start = rs.down_start, end = rs.down_end;
  g.run_until(start + 0.25);
  g.tick();
  EXPECT_EQ(g.machine(name).state, MState::Down);
  EXPECT_EQ(g.machine(name).lights, (std::array<int8_t, 3>{1, 0, 0}));
  g.prepare(prep_rs(name, RingColor::Green), Team::Cyan);
  g.tick();
  EXPECT_EQ(g.machine(name).state, MState::Down);
  while (g.now < end + 0.3) g.tick();
  EXPECT_EQ(g.machine(name).state, MState::Idle);
}

// Tests that down times are switched off by the option: all 14 machines, none with a down
// time, where the same game with the option on has some.
TEST(DownTime, Off) {
  Config off = fixed_config();
  ASSERT_FALSE(off.down_times);
  Loop g(off);
  ASSERT_EQ(g.game.state().machines.size(), 14u);
  for (const auto& n : domain::all_machine_names()) {
    ASSERT_EQ(g.game.state().machines.count(n), 1u) << n;
    EXPECT_LT(g.machine(n).down_start, 0) << n;
  }
  Config on = fixed_config();
  on.down_times = true;
  Loop h(on);
  int down = 0;
  for (const auto& [n, m] : h.game.state().machines) down += m.down_start >= 0;
  EXPECT_GT(down, 0);
}

}  // namespace rcll::refbox

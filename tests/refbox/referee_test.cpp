// The referee / controller commands (REFEREE) and the external-referee flow of the refbox.
#include <gtest/gtest.h>

#include "test_util.h"

namespace rcll::refbox {
namespace {
using testing::base_config;
using testing::Driver;
using R = rcll::referee_command_t;
using GS = rcll::game_state_t;

R cmd(int8_t c, int value = 0, int8_t team = -1, const std::string& name = "") {
  R r{};
  r.command = c;
  r.value = value;
  r.team = team;
  r.name = name;
  r.source = "test";
  return r;
}

Outputs& send(Driver& d, const R& r) {
  Inputs in;
  in.referee.push_back(r);
  return d.step(in);
}

bool refused(const Outputs& o, const std::string& what) {
  for (const auto& a : o.all<rcll::attention_t>("ATTENTION"))
    if (a.message.find(what + " refused") != std::string::npos) return true;
  return false;
}

Config external() {
  Config c = base_config(0, 0, 60);
  c.overtime_s = 0;
  c.external_referee = true;
  c.gateway = true;
  return c;
}

// Tests that with an external referee the game waits in PRE_GAME (WAIT_START, no team names)
// however long it runs.
TEST(Referee, ExternalRefereeWaitsInPreGame) {
  Driver d(external());
  d.run_until(100);
  EXPECT_EQ(d.game.state().phase, domain::Phase::PreGame);
  d.step();
  const auto& g = d.game.state();
  EXPECT_EQ(g.state, GS::STATE_WAIT_START);
  EXPECT_EQ(g.team_cyan, "");
  EXPECT_EQ(g.game_time, 0);
}

// Tests the upstream referee flow: team names, SETUP, EXPLORATION, PRODUCTION, RUNNING, PAUSED,
// and that production then ends by itself after its length.
TEST(Referee, UpstreamFlowDrivesTheGame) {
  Driver d(external());
  d.run_until(1);
  send(d, cmd(R::SET_TEAM_NAME, 0, 0, "Carologistics"));
  EXPECT_EQ(d.game.state().team_cyan, "Carologistics");
  send(d, cmd(R::SET_GAME_PHASE, GS::PHASE_SETUP));
  EXPECT_EQ(d.game.state().phase, domain::Phase::Setup);
  d.run_until(5);  // a phase of 0 s waits for the referee
  EXPECT_EQ(d.game.state().phase, domain::Phase::Setup);
  send(d, cmd(R::SET_GAME_PHASE, GS::PHASE_EXPLORATION));
  send(d, cmd(R::SET_GAME_PHASE, GS::PHASE_PRODUCTION));
  EXPECT_EQ(d.game.state().phase, domain::Phase::Production);
  d.run_until(10);
  EXPECT_EQ(d.game.state().game_time, 0) << "WAIT_START: production time stands still";
  send(d, cmd(R::SET_GAME_STATE, GS::STATE_RUNNING));
  d.run_until(20);
  double t_run = d.game.state().game_time;
  EXPECT_NEAR(t_run, 9.9, 0.11);
  send(d, cmd(R::SET_GAME_STATE, GS::STATE_PAUSED));
  d.run_until(30);
  EXPECT_NEAR(d.game.state().game_time, t_run + 0.1, 0.11) << "PAUSED: the clock stops";
  send(d, cmd(R::SET_GAME_STATE, GS::STATE_RUNNING));
  d.run_until(120);
  EXPECT_EQ(d.game.state().phase, domain::Phase::PostGame);
  EXPECT_TRUE(d.log.back().stop || d.log[d.log.size() - 2].stop);
  EXPECT_EQ(d.game.state().team_cyan, "Carologistics");
}

// Tests that commands outside the phase the rules allow are refused with an attention message
// and change nothing.
TEST(Referee, RefusesWhatTheRulesDoNotAllow) {
  Driver d(external());
  d.run_until(1);
  auto& o1 = send(d, cmd(R::SET_MACHINE_STATE, R::MS_RESET, -1, "C-BS"));
  EXPECT_TRUE(refused(o1, "SetMachineState"));
  EXPECT_EQ(d.game.state().machines.at("C-BS").state, MState::Idle);
  auto& o2 = send(d, cmd(R::RANDOMIZE_FIELD));
  EXPECT_TRUE(refused(o2, "RandomizeField"));
  auto& o3 = send(d, cmd(R::SET_GAME_PHASE, 17));
  EXPECT_TRUE(refused(o3, "SetGamePhase"));
  EXPECT_EQ(d.game.state().phase, domain::Phase::PreGame);
  auto& o4 = send(d, cmd(R::SET_TEAM_NAME, 0, 5, "X"));
  EXPECT_TRUE(refused(o4, "SetTeamName"));
  auto& o5 = send(d, cmd(R::SET_ROBOT_MAINTENANCE, 2, 0));
  EXPECT_TRUE(refused(o5, "SetRobotMaintenance"));
}

// Tests the machine commands in PRODUCTION RUNNING: RESET breaks the machine, IDLE brings it
// back, MachineAddBase adds a base (+2 points), SetMachineLights holds the lights, and 2014
// machine states are refused.
TEST(Referee, MachineCommandsInProduction) {
  Config c = base_config(0, 0, 600);
  c.gateway = true;
  Driver d(c);
  d.run_until(2);
  ASSERT_EQ(d.game.state().phase, domain::Phase::Production);
  send(d, cmd(R::SET_MACHINE_STATE, R::MS_RESET, -1, "C-CS1"));
  EXPECT_EQ(d.game.state().machines.at("C-CS1").state, MState::Broken);
  send(d, cmd(R::SET_MACHINE_STATE, R::MS_IDLE, -1, "C-CS1"));
  EXPECT_EQ(d.game.state().machines.at("C-CS1").state, MState::Idle);
  auto& o = send(d, cmd(R::SET_MACHINE_STATE, R::MS_DELIVERED, -1, "C-CS1"));
  EXPECT_TRUE(refused(o, "SetMachineState"));
  int before = d.game.points(Team::Cyan);
  send(d, cmd(R::MACHINE_ADD_BASE, 0, -1, "C-RS1"));
  EXPECT_EQ(d.game.points(Team::Cyan), before + 2);
  EXPECT_EQ(d.game.unused_slide_of("C-RS1"), 1);
  auto& o2 = send(d, cmd(R::MACHINE_ADD_BASE, 0, -1, "C-BS"));
  EXPECT_TRUE(refused(o2, "MachineAddBase"));
  R l = cmd(R::SET_MACHINE_LIGHTS, 0, -1, "C-BS");
  l.lights[0] = 2;
  send(d, l);
  d.run_until(4);
  auto lights = d.game.state().machines.at("C-BS").lights;
  EXPECT_EQ(lights[0], 2);
  EXPECT_EQ(lights[2], 0);
  // MACHINE_INFO_ALL carries all 14 machines with their states
  rcll::machine_info_t all{};
  bool seen = false;
  for (const auto& out : d.log)
    for (const auto& m : out.all<rcll::machine_info_t>("MACHINE_INFO_ALL")) {
      all = m;
      seen = true;
    }
  ASSERT_TRUE(seen);
  EXPECT_EQ(all.nmachines, 14);
}

// Tests SetOrderDelivered (scores a delivery), ConfirmDelivery of an unknown id (refused) and
// SetRobotMaintenance for a robot known from its beacons.
TEST(Referee, DeliveriesAndMaintenance) {
  Config c = base_config(0, 0, 1020);
  Driver d(c);
  const auto& orders = d.game.state().orders;
  ASSERT_FALSE(orders.empty());
  const domain::Order* first = &orders.front();
  for (const auto& o : orders)
    if (o.delivery_begin < first->delivery_begin) first = &o;
  int id = first->id;
  d.run_until(first->delivery_begin + 1.5);
  int before = d.game.points(Team::Cyan);
  send(d, cmd(R::SET_ORDER_DELIVERED, id, 0));
  EXPECT_GT(d.game.points(Team::Cyan), before);
  auto& o = send(d, cmd(R::CONFIRM_DELIVERY, 999));
  EXPECT_TRUE(refused(o, "ConfirmDelivery"));
  Inputs in;
  rcll::beacon_t b{};
  b.team = 0;
  b.number = 2;
  b.peer_name = "R-2";
  in.beacons.push_back({Team::Cyan, b});
  d.step(in);
  R m = cmd(R::SET_ROBOT_MAINTENANCE, 2, 0);
  m.flag = true;
  send(d, m);
  EXPECT_EQ(d.game.state().robots.at({0, 2}).state, rcll::robot_t::MAINTENANCE);
  m.flag = false;
  send(d, m);
  EXPECT_EQ(d.game.state().robots.at({0, 2}).state, rcll::robot_t::ACTIVE);
}

}  // namespace
}  // namespace rcll::refbox

#include <gtest/gtest.h>

#include "domain/error.h"
#include "domain/layout_rules.h"
#include "refbox/refbox_node.h"
#include "test_util.h"

namespace rcll::refbox {

namespace {
domain::Scenario scenario(const std::string& extra, const std::string& game = "{setup_s: 0, exploration_s: 0, production_s: 30, overtime_s: 0}") {
  std::string text = "name: t\nseed: 3\ngame: " + game +
                     "\nteams:\n  cyan: {name: A, robots: 1}\n  magenta: {name: B, robots: 1}\nfield:\n  generate: true\n" + extra;
  return domain::load_scenario_string(text, "t.yaml", RCLL_SOURCE_DIR);
}
template <class T>
bus::Message msg(const std::string& ch, const T& m, int16_t sender = 2) {
  bus::Message x;
  x.sender = sender;
  x.channel = ch;
  x.data.resize(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(x.data.data(), 0, static_cast<int>(x.data.size()));
  return x;
}
template <class T>
std::vector<T> decoded(bus::Outbox& out, const std::string& ch) {
  std::vector<T> r;
  for (auto& [c, d] : out.items())
    if (c == ch) {
      T m;
      if (m.decode(d.data(), 0, static_cast<int>(d.size())) == static_cast<int>(d.size())) r.push_back(m);
    }
  return r;
}
}  // namespace

// Tests that the scenario `refbox:` section is read strictly: unknown keys and bad values throw InputError naming the key.
TEST(Config, StrictRefboxSection) {
  EXPECT_NO_THROW(validate_config(scenario("")));
  EXPECT_NO_THROW(validate_config(scenario("refbox: {rules: rulebook, fail_safe: false, auto_confirm: false, down_times: false}\n")));
  try {
    validate_config(scenario("refbox: {prepare_timeout: 3}\n"));
    FAIL() << "unknown key accepted";
  } catch (const domain::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("prepare_timeout"), std::string::npos) << e.what();
  }
  EXPECT_THROW(validate_config(scenario("refbox: {rules: fancy}\n")), domain::InputError);
  EXPECT_THROW(validate_config(scenario("refbox: {broken_s: -1}\n")), domain::InputError);
  EXPECT_THROW(validate_config(scenario("refbox: {maintenance: [{team: blue, robot: 1, at_s: 3}]}\n")), domain::InputError);
  EXPECT_THROW(validate_config(scenario("refbox: {breaks: [{machine: C-XX, at_s: 3}]}\n")), domain::InputError);
  EXPECT_THROW(validate_config(scenario("refbox: {breaks: [{machine: C-BS, at: 3}]}\n")), domain::InputError);
  EXPECT_EQ(read_config(scenario("refbox: {breaks: [{machine: M-CS2, at_s: 30}]}\n")).breaks.at(0).machine, "M-CS2");
  // scheduled events that would silently never happen are refused, naming the key
  auto error = [](const std::string& extra, const std::string& teams = "") {
    try {
      std::string text = "name: t\ngame: {setup_s: 0, exploration_s: 0, production_s: 30, overtime_s: 10}\nteams:\n" +
                         (teams.empty() ? std::string("  cyan: {name: A, robots: 2}\n") : teams) +
                         "field:\n  generate: true\n" + extra;
      validate_config(domain::load_scenario_string(text, "t.yaml", RCLL_SOURCE_DIR));
    } catch (const domain::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::pair<const char*, const char*> refused[] = {
      {"{maintenance: [{team: cyan, robot: 3, at_s: 5}]}", "key 'refbox.maintenance[0].robot': team cyan has 2 robots, got robot 3"},
      {"{maintenance: [{team: magenta, robot: 1, at_s: 5}]}", "key 'refbox.maintenance[0].team': team magenta does not play"},
      {"{maintenance: [{team: cyan, robot: 1, at_s: 41}]}",
       "key 'refbox.maintenance[0].at_s': expected production seconds inside the game (at most 40 s"},
      {"{maintenance: [{team: cyan, robot: 1, at_s: 5, duration_s: -1}]}", "key 'refbox.maintenance[0].duration_s'"},
      {"{breaks: [{machine: C-BS, at_s: 3}, {machine: C-RS1, at_s: 40.5}]}",
       "key 'refbox.breaks[1].at_s': expected production seconds inside the game"},
      {"{maintenance: [{team: cyan, robot: 1, at_s: 5, duration_s: 20}, {team: cyan, robot: 2, at_s: 6},"
       " {team: cyan, robot: 1, at_s: 20, duration_s: 5}]}",
       "key 'refbox.maintenance[2].at_s': robot 1 of team cyan is in maintenance from 5 s (maintenance[0]) until 25 s"}};
  for (const auto& [section, want] : refused) {
    const std::string e = error(std::string("refbox: ") + section + "\n");
    EXPECT_NE(e.find(want), std::string::npos) << section << ": " << e;
  }
  EXPECT_EQ(error("refbox: {maintenance: [{team: cyan, robot: 1, at_s: 5, duration_s: 20}, {team: cyan, robot: 1, at_s: 26}]}\n"),
            "");
  // an outside team's robots are those that send beacons: any of 1..3
  EXPECT_EQ(error("refbox: {maintenance: [{team: cyan, robot: 3, at_s: 40}]}\n",
                  "  cyan: {name: A, external: true}\n  magenta: {name: B, robots: 1}\n"),
            "");
}

// Tests that the options take effect: rulebook prepare timeout 30 s, explicit overrides, switches.
TEST(Config, Options) {
  EXPECT_EQ(read_config(scenario("")).machine.prepare_timeout_s, 45);
  EXPECT_EQ(read_config(scenario("refbox: {rules: rulebook}\n")).machine.prepare_timeout_s, 30);
  Config c = read_config(scenario("refbox: {processing_timeout_s: 20, fail_safe: false, down_times: false, "
                                  "maintenance: [{team: magenta, robot: 1, at_s: 20, duration_s: 30}]}\n"));
  EXPECT_EQ(c.machine.processing_timeout_s, 20);
  EXPECT_FALSE(c.fail_safe);
  EXPECT_FALSE(c.down_times);
  ASSERT_EQ(c.maintenance.size(), 1u);
  EXPECT_EQ(c.maintenance[0].team, domain::Team::Magenta);
  EXPECT_EQ(c.maintenance[0].robot, 1);
  EXPECT_EQ(c.maintenance[0].at_s, 20);
  EXPECT_EQ(c.maintenance[0].duration_s, 30);
  EXPECT_EQ(c.layout.machines.size(), 14u);  // field.generate: the seed's layout
  EXPECT_TRUE(domain::check_layout_rules(c.layout).empty());
}

// Tests that the bus node sends GAME_STATE on tick 0, decodes team channels, turns garbled input into ATTENTION, stops at POST_GAME.
TEST(Node, RunsGameOnBus) {
  auto node = make_node(scenario(""), 1);
  EXPECT_TRUE(node->wants("CYAN/PREPARE_MACHINE"));
  EXPECT_TRUE(node->wants("MPS_SENSOR"));
  EXPECT_FALSE(node->wants("CYAN/WM_UPDATE"));
  EXPECT_FALSE(node->wants("GAME_STATE"));
  bus::StepContext ctx;
  bus::Outbox out;
  node->step(ctx, {}, out);
  EXPECT_FALSE(decoded<rcll::game_state_t>(out, "GAME_STATE").empty());
  bool stopped = false, attention = false, beacon_seen = false;
  for (int k = 1; k < 400 && !stopped; ++k) {
    out.clear();
    ctx.tick = k;
    ctx.time_us = k * 100000LL;
    std::vector<bus::Message> in;
    if (k == 3) {
      bus::Message bad;
      bad.channel = "CYAN/PREPARE_MACHINE";
      bad.data = {1, 2, 3};
      in.push_back(bad);
      rcll::beacon_t b{};
      b.team = 0;
      b.number = 1;
      b.peer_name = "R-1";
      in.push_back(msg("CYAN/BEACON", b));
    }
    node->step(ctx, in, out);
    for (const auto& a : decoded<rcll::attention_t>(out, "ATTENTION")) attention |= a.message.find("Undecodable") != std::string::npos;
    for (const auto& r : decoded<rcll::robot_info_t>(out, "ROBOT_INFO")) beacon_seen |= r.nrobots == 1;
    stopped = out.stop_requested();
  }
  EXPECT_TRUE(attention);
  EXPECT_TRUE(beacon_seen);
  EXPECT_TRUE(stopped);
  EXPECT_NEAR(ctx.t(), 30.0, 0.25);
}

// Tests that two runs of the node with the same scenario publish byte-identical messages.
TEST(Node, Deterministic) {
  auto run = [] {
    auto node = make_node(scenario("", "{setup_s: 2, exploration_s: 2, production_s: 40, overtime_s: 0}"), 1);
    std::vector<std::pair<std::string, std::vector<uint8_t>>> all;
    bus::Outbox out;
    bus::StepContext ctx;
    for (int k = 0; k < 500; ++k) {
      out.clear();
      ctx.tick = k;
      ctx.time_us = k * 100000LL;
      node->step(ctx, {}, out);
      for (auto& it : out.items()) all.push_back(it);
      if (out.stop_requested()) break;
    }
    return all;
  };
  auto a = run(), b = run();
  EXPECT_EQ(a, b);
  EXPECT_GT(a.size(), 100u);
}

// Tests that robots register on their first beacon, are lost after 5 s without one and come back.
TEST(Robots, BeaconsAndLost) {
  testing::Driver d(testing::fixed_config());
  rcll::beacon_t b{};
  b.team = 1;
  b.number = 2;
  b.peer_name = "R-2";
  b.x = 1.5;
  Inputs in;
  in.beacons.push_back({Team::Magenta, b});
  d.step(in);
  ASSERT_EQ(d.game.state().robots.size(), 1u);
  EXPECT_EQ(d.game.state().robots.at({1, 2}).pose.x, 1.5);
  d.run_until(5.05);
  EXPECT_FALSE(d.game.state().robots.at({1, 2}).lost);
  d.run_until(5.25);
  EXPECT_TRUE(d.game.state().robots.at({1, 2}).lost);
  d.step(in);
  EXPECT_FALSE(d.game.state().robots.at({1, 2}).lost);
  Inputs wrong;
  wrong.beacons.push_back({Team::Cyan, b});  // magenta beacon on the cyan channel
  d.step(wrong);
  EXPECT_EQ(d.game.state().robots.size(), 1u);
}

// Tests that the overtime starts on a 0:0 tie and the game then ends 300 s later; unequal scores end it at production end.
TEST(Clock, OvertimeOnlyOnTie) {
  Config c = testing::fixed_config();
  c.production_s = 30;
  testing::Loop g(c);
  g.wait(30.2);
  EXPECT_TRUE(g.game.state().overtime);
  EXPECT_EQ(g.game.state().phase, domain::Phase::Production);
  testing::Loop h(c);
  h.ticks(2);
  h.prepare(testing::prep_cs("C-CS1", rcll::prepare_machine_t::CS_RETRIEVE_CAP), Team::Cyan);
  h.tick();
  h.mps.put_input("C-CS1", 4001);
  h.wait(30.2);
  EXPECT_GT(h.game.points(Team::Cyan), 0);
  EXPECT_FALSE(h.game.state().overtime);
  EXPECT_EQ(h.game.state().phase, domain::Phase::PostGame);
}

// Tests that in exploration all lights are yellow and in POST_GAME red blinking.
TEST(Lights, PhaseLights) {
  Config c = testing::fixed_config();
  c.exploration_s = 5;
  c.production_s = 5;
  c.overtime_s = 0;
  testing::Driver d(c);
  d.step();
  EXPECT_EQ(d.machine("C-BS").lights, (std::array<int8_t, 3>{0, 1, 0}));
  d.run_until(10.5);
  d.step();
  EXPECT_EQ(d.game.state().phase, domain::Phase::PostGame);
  EXPECT_EQ(d.machine("M-SS").lights, (std::array<int8_t, 3>{2, 0, 0}));
}

}  // namespace rcll::refbox

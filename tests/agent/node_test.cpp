// Tests of the agent's bus node: configuration checks, channel filter, beacons on the team channel.
#include <gtest/gtest.h>

#include <rcll/beacon_t.hpp>
#include <rcll/game_state_t.hpp>

#include "agent/agent_node.h"
#include "domain/error.h"
#include "domain/scenario.h"

namespace rcll::agent {
namespace {

domain::Scenario scenario(const std::string& agent_section) {
  std::string text =
      "name: t\nseed: 1\ngame: {setup_s: 0, exploration_s: 0, production_s: 1020}\n"
      "teams:\n  cyan: {name: Carologistics, robots: 3}\n  magenta: {name: GRIPS, robots: 2}\n"
      "field:\n  machines: {C-BS: {zone: C_Z44, rotation: 90}, M-BS: {zone: M_Z44, rotation: 90}}\n" +
      agent_section;
  return domain::load_scenario_string(text, "t.yaml", ".");
}

// Tests that validate_config accepts the documented keys and names an unknown one.
TEST(AgentNode, ValidateConfig) {
  EXPECT_NO_THROW(validate_config(scenario("agent: {enable_bot: true, allowed_complexities: [C0, C2]}\n")));
  // the shelf contents are the game setup's (field.shelves), not the agent's
  EXPECT_THROW(scenario("agent: {cs_caps: {CS1: BLACK}}\n"), domain::InputError);
  try {
    validate_config(scenario("agent: {enable_bots: true}\n"));
    FAIL() << "no error";
  } catch (const domain::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("enable_bots"), std::string::npos) << e.what();
  }
  EXPECT_THROW(validate_config(scenario("agent: {allowed_complexities: [C4]}\n")), domain::InputError);
  EXPECT_NO_THROW(validate_config(scenario("agent: {special_role_robot: 3}\n")));
  EXPECT_THROW(validate_config(scenario("agent: {special_role_robot: 4}\n")), domain::InputError);
  EXPECT_THROW(validate_config(scenario("agent: {special_role_robot: yes}\n")), domain::InputError);
  try {  // a robot number no team has: no agent would take the role
    validate_config(domain::load_scenario_string(
        "teams: {cyan: {name: A, robots: 2}}\nfield: {machines: {C-BS: {zone: C_Z44, rotation: 90}}}\n"
        "agent: {special_role_robot: 3}\n",
        "t.yaml", "."));
    ADD_FAILURE() << "special_role_robot 3 accepted with two robots";
  } catch (const domain::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'agent.special_role_robot': no team of this game has a robot 3 (cyan 2, magenta 0)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(make_node(scenario(""), 1), domain::InputError);  // node 1 is the refbox
}

// Tests that a magenta node takes only its own team's channels and beacons as magenta robot 2.
TEST(AgentNode, ChannelsAndBeacon) {
  auto node = make_node(scenario(""), 6);  // magenta robot 2
  EXPECT_TRUE(node->wants("GAME_STATE"));
  EXPECT_TRUE(node->wants("MAGENTA/SKILL_STATUS"));
  EXPECT_TRUE(node->wants("MAGENTA/MACHINE_INFO"));
  EXPECT_FALSE(node->wants("CYAN/SKILL_STATUS"));
  EXPECT_FALSE(node->wants("WORLD_STATE"));
  bus::StepContext ctx;
  bus::Outbox out;
  node->step(ctx, {}, out);
  bool beacon = false;
  for (auto& [ch, data] : out.items()) {
    if (ch != "MAGENTA/BEACON") continue;
    beacon_t b;
    ASSERT_EQ(b.decode(data.data(), 0, static_cast<int>(data.size())), static_cast<int>(data.size()));
    EXPECT_EQ(b.team, 1);
    EXPECT_EQ(b.number, 2);
    EXPECT_EQ(b.team_name, "GRIPS");
    beacon = true;
  }
  EXPECT_TRUE(beacon);
}

}  // namespace
}  // namespace rcll::agent

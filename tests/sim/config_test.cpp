#include <gtest/gtest.h>

#include "domain/error.h"
#include "sim/sim_node.h"
#include "sim_test_util.h"
#include "tests/common/refusal.h"

namespace rcll::sim {
namespace {
using namespace test;

std::string error_of(const std::string& sim_yaml, int cyan = 3) {
  return rcll_test::refusal_of([&] { make_config(sim_yaml, cyan); });
}

// Tests that an empty sim section gives the documented defaults.
TEST(Config, Defaults) {
  SimConfig c = make_config();
  EXPECT_EQ(c.physics_hz, 40);
  EXPECT_DOUBLE_EQ(c.robot.radius, 0.23);
  EXPECT_DOUBLE_EQ(c.dur.conveyor_get, 10);
  EXPECT_DOUBLE_EQ(c.dur.cap, 17.5);
  EXPECT_EQ(c.shelves.at("C-CS1"), domain::CapColor::Grey);
  EXPECT_EQ(c.shelves.at("M-CS2"), domain::CapColor::Black);
  EXPECT_EQ(c.failure(ActionClass::Move).p, 0.0);
}

// Tests that every key is read: durations, failures, shelves, outages.
TEST(Config, ReadsKeys) {
  SimConfig c = make_config(
      "  physics_hz: 50\n"
      "  durations: {conveyor_get: 4, ds_gates: [1, 2, 3]}\n"
      "  failures: {shelf_get: {p: 0.4, effect: drop}, slide_put: {p: 0.35, effect: misplace}}\n"
      "  stuck_p: 0.01\n"
      "  outages: [{robot: C-R3, at_s: 100, for_s: 30}]\n");
  EXPECT_EQ(c.physics_hz, 50);
  EXPECT_DOUBLE_EQ(c.dur.conveyor_get, 4);
  EXPECT_DOUBLE_EQ(c.dur.ds_gates[2], 3);
  EXPECT_DOUBLE_EQ(c.failure(ActionClass::ShelfGet).p, 0.4);
  EXPECT_EQ(c.failure(ActionClass::ShelfGet).effect, FailEffect::Drop);
  EXPECT_EQ(c.failure(ActionClass::SlidePut).effect, FailEffect::Misplace);
  ASSERT_EQ(c.outages.size(), 1u);
  EXPECT_EQ(c.outages[0].robot, 3);
  EXPECT_DOUBLE_EQ(c.outages[0].for_s, 30);
}

// Tests that the shelves are the game setup's (field.shelves), which the agents read too.
TEST(Config, ShelvesFromGameSetup) {
  domain::Scenario s = make_scenario();
  s.setup.shelves["C-CS1"] = domain::CapColor::Black;
  EXPECT_EQ(read_config(s).shelves, s.setup.shelves);
}

// Tests that unknown keys and bad values are InputErrors naming the file, line and key.
TEST(Config, StrictErrors) {
  std::string e = error_of("  physics_hz: 40\n  grasp_time: 3\n");
  EXPECT_NE(e.find("test.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("sim.grasp_time"), std::string::npos) << e;
  EXPECT_NE(e.find(":"), std::string::npos) << e;
  e = error_of("  failures: {conveyor_get: {p: 1.5}}\n");
  EXPECT_NE(e.find("sim.failures.conveyor_get.p"), std::string::npos) << e;
  e = error_of("  failures: {conveyor_get: {p: 0.1, effect: explode}}\n");
  EXPECT_NE(e.find("effect"), std::string::npos) << e;
  e = error_of("  failures: {grasp: {p: 0.1}}\n");
  EXPECT_NE(e.find("sim.failures.grasp"), std::string::npos) << e;
  e = error_of("  robot: {radius: -1}\n");
  EXPECT_NE(e.find("sim.robot.radius"), std::string::npos) << e;
  e = error_of("  outages: [{robot: C-R3, at_s: 10}]\n", 2);
  EXPECT_NE(e.find("not in the game"), std::string::npos) << e;
  e = error_of("  shelves: {C-CS1: GREY}\n");  // the shelf contents are the game setup's
  EXPECT_NE(e.find("sim.shelves"), std::string::npos) << e;
  EXPECT_NE(e.find("field.shelves"), std::string::npos) << e;
  e = error_of("  durations: {ds_gates: [1, 2]}\n");
  EXPECT_NE(e.find("ds_gates"), std::string::npos) << e;
  e = error_of("  machine_faults: [{machine: C-XX, at_s: 1}]\n");
  EXPECT_NE(e.find("unknown machine"), std::string::npos) << e;
  // a fault after the game would silently never happen (the default game: 300 + 180 + 1020 + 300 s)
  e = error_of("  machine_faults: [{machine: C-RS1, at_s: 1800.5}]\n");
  EXPECT_NE(e.find("key 'sim.machine_faults[0].at_s': expected simulated seconds inside the game (at most 1800 s"),
            std::string::npos)
      << e;
  e = error_of("  outages: [{robot: C-R1, at_s: 10}, {robot: C-R2, at_s: 5000}]\n");
  EXPECT_NE(e.find("key 'sim.outages[1].at_s': expected simulated seconds inside the game"), std::string::npos) << e;
  EXPECT_EQ(error_of("  outages: [{robot: C-R2, at_s: 1800}]\n  machine_faults: [{machine: C-RS1, at_s: 1800}]\n"), "");
  // one robot's outages one after the other
  e = error_of("  outages: [{robot: C-R2, at_s: 10, for_s: 100}, {robot: C-R2, at_s: 50, for_s: 10}]\n");
  EXPECT_NE(e.find("key 'sim.outages[1].at_s': C-R2 is out from 10 s (outages[0]) until 110 s"), std::string::npos) << e;
  e = error_of("  outages: [{robot: C-R2, at_s: 300}, {robot: C-R2, at_s: 100, for_s: 250}]\n");
  EXPECT_NE(e.find("key 'sim.outages[1].at_s': C-R2 is out from 300 s (outages[0]) for good"), std::string::npos) << e;
  EXPECT_EQ(error_of("  outages: [{robot: C-R2, at_s: 10, for_s: 100}, {robot: C-R2, at_s: 111, for_s: 10},\n"
                     "            {robot: C-R1, at_s: 50}, {robot: C-R2, at_s: 200}]\n"),
            "");
  e = error_of("  shelf_refill_s: -1\n");
  EXPECT_NE(e.find("sim.shelf_refill_s"), std::string::npos) << e;
  e = error_of("  nav: {clearance: 0.05, tight_clearance: 0.06}\n");
  EXPECT_NE(e.find("sim.nav.tight_clearance"), std::string::npos) << e;
  EXPECT_NE(e.find("at most clearance"), std::string::npos) << e;
}

// Tests that validate_config and make_node reject a bad section the same way.
TEST(Config, ValidateConfig) {
  auto s = make_scenario("  bogus: 1\n");
  EXPECT_THROW(validate_config(s), domain::InputError);
  EXPECT_THROW(make_node(s, 0), domain::InputError);
  EXPECT_NO_THROW(validate_config(make_scenario()));
}

// Tests that the project's default scenario (its layout file, no sim section) makes a node.
TEST(Config, DefaultScenarioFile) {
  auto s = domain::load_scenario(std::string(RCLL_SOURCE_DIR) + "/scenarios/default.yaml");
  EXPECT_NO_THROW(validate_config(s));
  auto node = make_node(s, 0);
  ASSERT_NE(node, nullptr);
  EXPECT_TRUE(node->wants("MPS_COMMAND"));
}

}  // namespace
}  // namespace rcll::sim

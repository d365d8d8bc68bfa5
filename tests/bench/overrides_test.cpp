// `--set key.path=value` overrides: applied to the YAML before the strict readers, so values
// are typed and checked like the file; errors name the --set argument.
#include <gtest/gtest.h>

#include <fstream>

#include "bench/game.h"
#include "domain/error.h"
#include "domain/scenario.h"
#include "tests/common/refusal.h"
#include "tests/common/scratch.h"

namespace d = rcll::domain;

namespace {
const std::string kScenario =
    "name: t\nseed: 3\nteams: {cyan: {name: Carologistics, robots: 3}}\n"
    "field: {layout: " RCLL_SOURCE_DIR "/field-layouts/default.yaml}\n"
    "restarts:\n  - {node: agent-cyan-2, kill_at_s: 300, restart_after_s: 60}\n";

d::Scenario load(const std::vector<std::string>& sets) {
  return d::load_scenario_string(kScenario, "t.yaml", "", d::parse_overrides(sets));
}

std::string error_of(const std::vector<std::string>& sets) {
  return rcll_test::refusal_of([&] { load(sets); });
}
}  // namespace

// Tests that overrides reach typed top-level keys, create missing sections and index sequences.
TEST(Overrides, AppliedAndTyped) {
  d::Scenario s = load({"seed=42", "game.production_s=600", "sim.failures.shelf_get.p=0.35", "restarts.0.kill_at_s=120"});
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.production_s, 600);
  EXPECT_DOUBLE_EQ(s.sim["failures"]["shelf_get"]["p"].as<double>(), 0.35);
  ASSERT_EQ(s.restarts.size(), 1u);
  EXPECT_EQ(s.restarts[0].kill_at_s, 120);
  // the resolved scenario shows the result and notes the overrides
  std::string y = s.resolved_yaml();
  EXPECT_NE(y.find("# resolved with --set sim.failures.shelf_get.p=0.35"), std::string::npos) << y;
  EXPECT_NE(y.find("seed: 42"), std::string::npos) << y;
  d::Scenario again = d::load_scenario_string(y, "resolved.yaml", "");
  EXPECT_DOUBLE_EQ(again.sim["failures"]["shelf_get"]["p"].as<double>(), 0.35);
  EXPECT_EQ(again.production_s, 600);
}

// Tests that a wrongly typed or unknown overridden key is reported naming the --set argument.
TEST(Overrides, ErrorsNameTheArgument) {
  std::string e = error_of({"seed=abc"});
  EXPECT_NE(e.find("--set seed=abc: key 'seed': expected an integer"), std::string::npos) << e;
  e = error_of({"game.prodution_s=10"});
  EXPECT_NE(e.find("--set game.prodution_s=10: key 'game.prodution_s': unknown key"), std::string::npos) << e;
  e = error_of({"seed.x=1"});
  EXPECT_NE(e.find("--set seed.x=1: key 'seed' holds a value"), std::string::npos) << e;
  e = error_of({"restarts.5.kill_at_s=1"});
  EXPECT_NE(e.find("--set restarts.5.kill_at_s=1: key 'restarts' has 1 elements"), std::string::npos) << e;
  // a key as the errors name it (restarts[0].kill_at_s) works as the dotted one, and an error
  // inside a list element names the argument either way
  EXPECT_EQ(load({"restarts[0].kill_at_s=150"}).restarts.at(0).kill_at_s, 150);
  e = error_of({"restarts[0].kill_at_s=-4"});
  EXPECT_NE(e.find("--set restarts[0].kill_at_s=-4: key 'restarts[0].kill_at_s': expected a number > 0"), std::string::npos) << e;
  e = error_of({"restarts.0.kill_at_s=-4"});
  EXPECT_NE(e.find("--set restarts.0.kill_at_s=-4: key 'restarts[0].kill_at_s'"), std::string::npos) << e;
  for (const char* bad : {"restarts[x].kill_at_s=1", "restarts[0]x=1", "[0]=1", "restarts[]=1", "restarts]0[=1"}) {
    e = error_of({bad});
    EXPECT_NE(e.find(std::string("--set ") + bad + ": expected an index in brackets after a key"), std::string::npos) << e;
  }
  e = error_of({"network.partitions.0.from_s=1"});
  EXPECT_NE(e.find("--set network.partitions.0.from_s=1: key 'network.partitions' is not in the scenario"), std::string::npos) << e;
  e = error_of({"nokey"});
  EXPECT_NE(e.find("--set nokey: expected key.path=value"), std::string::npos) << e;
  e = error_of({"seed="});
  EXPECT_NE(e.find("--set seed=: expected a value"), std::string::npos) << e;
  e = error_of({"teams.cyan.robots=[1"});
  EXPECT_NE(e.find("--set teams.cyan.robots=[1: the value is not valid YAML"), std::string::npos) << e;
}

// Tests that a key set below a profile given by name turns the name into its mapping (the
// robocup-2019 scenario's `profile: robotino-2019`: a sweep over one of its levels refused every
// value with "holds a value, not a mapping"), and that other scalars still refuse keys below them.
TEST(Overrides, KeyBelowANamedProfile) {
  const std::string named = kScenario + "sim: {profile: robotino-2019}\n";
  d::Scenario s = d::load_scenario_string(named, "t.yaml", "", d::parse_overrides({"sim.profile.machines.stuck_dispense_p=0.1"}));
  EXPECT_EQ(s.sim["profile"]["name"].as<std::string>(), "robotino-2019");
  EXPECT_DOUBLE_EQ(s.sim["profile"]["machines"]["stuck_dispense_p"].as<double>(), 0.1);
  // the resolved scenario is the mapping, and is read again as such
  d::Scenario again = d::load_scenario_string(s.resolved_yaml(), "resolved.yaml", "");
  EXPECT_EQ(again.sim["profile"]["name"].as<std::string>(), "robotino-2019");
  // a second key keeps the first; the name itself may still be set
  s = d::load_scenario_string(named, "t.yaml", "",
                              d::parse_overrides({"sim.profile.machines.stuck_dispense_p=0.1", "sim.profile.robots.inoperable_per_h=0"}));
  EXPECT_DOUBLE_EQ(s.sim["profile"]["machines"]["stuck_dispense_p"].as<double>(), 0.1);
  EXPECT_DOUBLE_EQ(s.sim["profile"]["robots"]["inoperable_per_h"].as<double>(), 0);
  EXPECT_EQ(d::load_scenario_string(named, "t.yaml", "", d::parse_overrides({"sim.profile=ideal"})).sim["profile"].as<std::string>(),
            "ideal");
  const std::string e = rcll_test::refusal_of([&] {
    d::load_scenario_string(named, "t.yaml", "", d::parse_overrides({"name.x=1"}));
  });
  EXPECT_NE(e.find("key 'name' holds a value"), std::string::npos) << e;
}

// Tests that component sections (read by sim, refbox, agent) check overridden values too and
// name the argument.
TEST(Overrides, ComponentSectionsChecked) {
  std::string f = rcll_test::scratch("ov.yaml").string();
  { std::ofstream(f) << kScenario; }
  try {
    rcll::bench::load_and_validate(f, -1, {"sim.failures.shelf_get.p=high"});
    FAIL() << "no error";
  } catch (const d::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--set sim.failures.shelf_get.p=high:"), std::string::npos) << e.what();
  }
  try {
    rcll::bench::load_and_validate(f, -1, {"sim.failures.shelf_gett.p=0.3"});
    FAIL() << "no error";
  } catch (const d::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--set sim.failures.shelf_gett.p=0.3:"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(rcll::bench::load_and_validate(f, -1, {"sim.failures.shelf_get.p=0.35"}));
}

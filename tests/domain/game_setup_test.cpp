// Tests of the game setup's shelf contents (domain/game_setup.h Shelves, scenario field.shelves).
#include <gtest/gtest.h>

#include "domain/error.h"
#include "domain/game_setup.h"
#include "domain/scenario.h"
#include "tests/common/refusal.h"

using namespace rcll::domain;

namespace {
const std::string kTeams = "teams: {cyan: {name: A, robots: 3}}\n";
Scenario load(const std::string& field_and_more) {
  return load_scenario_string(kTeams + field_and_more, "s.yaml", RCLL_SOURCE_DIR "/scenarios");
}
std::string error_of(const std::string& field_and_more) {
  return rcll_test::refusal_of([&] { load(field_and_more); });
}
}  // namespace

// Tests the default shelves: every cap station of both teams, CS1 grey, CS2 black.
TEST(Shelves, Default) {
  Shelves s = default_shelves();
  EXPECT_EQ(s, (Shelves{{"C-CS1", CapColor::Grey}, {"C-CS2", CapColor::Black},
                        {"M-CS1", CapColor::Grey}, {"M-CS2", CapColor::Black}}));
  EXPECT_EQ(shelf_cap(s, "M-CS2"), CapColor::Black);
  EXPECT_EQ(shelf_cap(s, "C-RS1"), CapColor::None);
  EXPECT_EQ(load("field: {layout: field-layouts/default.yaml}\n").setup.shelves, s);
}

// Tests that field.shelves sets a station's colour over the default, with any kind of field.
TEST(Shelves, FromScenario) {
  Scenario s = load("field: {layout: field-layouts/default.yaml, shelves: {C-CS2: GREY, M-CS1: black}}\n");
  EXPECT_EQ(s.setup.shelves.at("C-CS2"), CapColor::Grey);
  EXPECT_EQ(s.setup.shelves.at("M-CS1"), CapColor::Black);
  EXPECT_EQ(s.setup.shelves.at("C-CS1"), CapColor::Grey);  // not given: default
  Scenario g = load("field: {generate: true, shelves: {C-CS1: BLACK}}\n");
  EXPECT_EQ(g.setup.shelves.at("C-CS1"), CapColor::Black);
}

// Tests that bad shelves are errors naming the key, and the former component keys point to field.shelves.
TEST(Shelves, Errors) {
  std::string e = error_of("field: {layout: field-layouts/default.yaml, shelves: {C-BS: GREY}}\n");
  EXPECT_NE(e.find("field.shelves.C-BS"), std::string::npos) << e;
  EXPECT_NE(e.find("cap station"), std::string::npos) << e;
  e = error_of("field: {layout: field-layouts/default.yaml, shelves: {C-CS1: RED}}\n");
  EXPECT_NE(e.find("field.shelves.C-CS1"), std::string::npos) << e;
  EXPECT_NE(e.find("BLACK or GREY"), std::string::npos) << e;
  for (const char* old : {"sim: {shelves: {C-CS1: GREY}}\n", "agent: {cs_caps: {CS1: GREY}}\n"}) {
    e = error_of("field: {layout: field-layouts/default.yaml}\n" + std::string(old));
    EXPECT_NE(e.find("moved to field.shelves"), std::string::npos) << e;
    EXPECT_NE(e.find("s.yaml:"), std::string::npos) << e;
  }
}

// Tests that a chosen shelf colour survives the resolved scenario, and the default adds nothing.
TEST(Shelves, ResolvedScenario) {
  Scenario d = load("field: {layout: field-layouts/default.yaml}\n");
  EXPECT_EQ(d.resolved_yaml().find("shelves"), std::string::npos);
  Scenario s = load("field: {layout: field-layouts/default.yaml, shelves: {M-CS2: GREY}}\n");
  Scenario again = load_scenario_string(s.resolved_yaml(), "r.yaml", RCLL_SOURCE_DIR "/scenarios");
  EXPECT_EQ(again.setup.shelves, s.setup.shelves);
  EXPECT_EQ(again.setup.shelves.at("M-CS2"), CapColor::Grey);
}

// End-to-end: the agents play. The default game delivers a C0 and a C2 or C3, and the team
// keeps scoring under the paper's handling failure rates.
#include <gtest/gtest.h>

#include <set>

#include "e2e_util.h"

namespace fs = std::filesystem;

namespace {
std::map<std::string, int> deliveries(const nlohmann::json& rep, const std::string& team = "CYAN") {
  std::map<std::string, int> by_complexity;
  for (const auto& p : rep["points"])
    if (p["kind"] == "delivery" && p["team"] == team) ++by_complexity[p["complexity"].get<std::string>()];
  return by_complexity;
}
int total_deliveries(const nlohmann::json& rep, const std::string& team = "CYAN") {
  int total = 0;
  for (const auto& [c, n] : deliveries(rep, team)) total += n;
  return total;
}
}  // namespace

// Tests that without injected failures the team delivers at least one C0 and one C2 or C3,
// and that goal and action records reach the report.
TEST(Play, DefaultGameDeliversC0AndHigher) {
  std::string out = e2e::temp_dir("play");
  auto r = e2e::bench("run scenarios/default.yaml --inproc --quiet --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  auto rep = e2e::report(out);
  auto d = deliveries(rep);
  EXPECT_GE(d["C0"], 1) << rep["points"].dump();
  EXPECT_GE(d["C2"] + d["C3"], 1) << rep["points"].dump();
  EXPECT_GE(rep["score"]["cyan"].get<int>(), 100);
  EXPECT_GT(rep["goals"].size(), 10u);
  EXPECT_GT(rep["actions"].size(), 10u);
  for (const auto& g : rep["goals"]) {
    ASSERT_TRUE(g.contains("class") && g.contains("outcome") && g.contains("start") && g.contains("end")) << g.dump();
    EXPECT_LE(g["start"].get<double>(), g["end"].get<double>());
  }
  auto t = e2e::bench("report " + out);
  EXPECT_EQ(t.code, 0);
  EXPECT_NE(t.output.find("DELIVER"), std::string::npos) << t.output;
  fs::remove_all(out);
}

// Tests that under the paper's failure rates faults are injected and recorded and the team
// still delivers and scores.
TEST(Play, KeepsScoringUnderPaperFailureRates) {
  std::string out = e2e::temp_dir("play-fail");
  auto r = e2e::bench("run scenarios/paper-failures.yaml --inproc --quiet --seed 2 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  auto rep = e2e::report(out);
  EXPECT_GT(rep["faults"].size(), 5u);
  EXPECT_GE(total_deliveries(rep), 1);
  EXPECT_GE(rep["score"]["cyan"].get<int>(), 100);
  bool failed_goal = false;
  for (const auto& g : rep["goals"]) failed_goal |= g["outcome"] == "FAILED";
  EXPECT_TRUE(failed_goal) << "injected failures show as failed goals";
  fs::remove_all(out);
}

// Tests that both teams play a shared field: each delivers and scores, and each team's
// robots are recorded under their own names.
TEST(Play, TwoTeamsBothScore) {
  std::string out = e2e::temp_dir("play-two");
  auto r = e2e::bench("run scenarios/two-teams.yaml --inproc --quiet --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  auto rep = e2e::report(out);
  for (const char* team : {"CYAN", "MAGENTA"}) EXPECT_GE(total_deliveries(rep, team), 1) << team;
  EXPECT_GE(rep["score"]["cyan"].get<int>(), 100);
  EXPECT_GE(rep["score"]["magenta"].get<int>(), 100);
  std::set<std::string> robots;
  for (const auto& g : rep["goals"]) robots.insert(g["robot"].get<std::string>());
  EXPECT_EQ(robots, (std::set<std::string>{"C-R1", "C-R2", "C-R3", "M-R1", "M-R2", "M-R3"}));
  fs::remove_all(out);
}

// Tests that every shipped scenario is valid.
TEST(Play, ShippedScenariosAreValid) {
  int n = 0;
  for (const auto& f : fs::directory_iterator(fs::path(RCLL_SOURCE_DIR) / "scenarios")) {
    if (f.path().extension() != ".yaml") continue;
    auto r = e2e::bench("check scenarios/" + f.path().filename().string());
    EXPECT_EQ(r.code, 0) << f.path() << ": " << r.output;
    ++n;
  }
  EXPECT_GE(n, 4);
}

// Tests a game with the 2019 exploration phase (multi-process): the team explores, reports its
// seven machines with zone and rotation and gets the full 14 exploration points.
TEST(Play, ExplorationPhaseScoresEveryMachine) {
  std::string scen = e2e::write_temp("explore.yaml",
                                     "name: explore\nseed: 2\ngame: {setup_s: 0, exploration_s: 180, production_s: 30, overtime_s: 0}\n"
                                     "teams: {cyan: {name: Carologistics, robots: 3}}\n"
                                     "field: {layout: " RCLL_SOURCE_DIR "/field-layouts/default.yaml}\n");
  std::string out = e2e::temp_dir("explore");
  auto r = e2e::bench("run " + scen + " --quiet --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  auto rep = e2e::report(out);
  int zone = 0, rotation = 0;
  std::set<std::string> machines;
  for (const auto& p : rep["points"]) {
    if (p["kind"] == "exploration-zone") zone += p["points"].get<int>();
    if (p["kind"] == "exploration-rotation") rotation += p["points"].get<int>();
    if (p["kind"] == "exploration-zone") machines.insert(p["machine"].get<std::string>());
  }
  EXPECT_EQ(zone, 7) << rep["points"].dump();
  EXPECT_EQ(rotation, 7);
  EXPECT_EQ(machines.size(), 7u);
  fs::remove_all(out);
  fs::remove(scen);
}

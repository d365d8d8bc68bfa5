// End-to-end: the robotino-2019 profile's consequences as the referee sees them. A misaligned
// put breaks the machine by the refbox's own rule (prepared, no workpiece within 45 s); an
// inoperable robot goes to maintenance and comes back under the rules' maintenance bookkeeping.
#include <gtest/gtest.h>

#include <set>

#include "e2e_util.h"

namespace fs = std::filesystem;

namespace {
std::string scenario(const std::string& name, const std::string& handling, const std::string& robots) {
  return "name: " + name + "\nseed: 1\nbus: {tick_ms: 200}\ngame: {setup_s: 0, exploration_s: 0, production_s: 300}\n"
         "teams:\n  cyan: {name: Carologistics, robots: 3}\nfield: {layout: " + std::string(RCLL_SOURCE_DIR) +
         "/field-layouts/default.yaml}\nsim:\n  profile:\n    name: robotino-2019\n"
         "    drive: {unreachable_p: 0, hiccup_per_m: 0}\n    machines: {stuck_assembly_p: 0, stuck_conveyor_p: 0, stuck_dispense_p: 0, retrieve_tilt_p: 0}\n"
         "    robots: " + robots + "\n    handling:\n" + handling;
}
const char* kNoHandlingFailures =
    "      conveyor_get: {p: 0}\n      conveyor_put: {p: 0}\n      shelf_get: {p: 0}\n      slide_put: {p: 0}\n"
    "      discard: {p: 0}\n";
}  // namespace

// Tests that every misaligned put leaves a machine the refbox breaks (prepared, but its input
// sensor never sees the piece), and that the refbox never credits a step on such a piece.
TEST(Fidelity, MisalignedPutBreaksTheMachine) {
  std::string f = e2e::write_temp("misalign.yaml",
                                  scenario("misalign",
                                           "      conveyor_get: {p: 0}\n      conveyor_put: {p: 1, consequences: {misalign: 1}}\n"
                                           "      shelf_get: {p: 0}\n      slide_put: {p: 0}\n      discard: {p: 0}\n",
                                           "{inoperable_per_h: 0}"));
  std::string out = e2e::temp_dir("fidelity-misalign");
  auto r = e2e::bench("run " + f + " --inproc --quiet --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  auto rep = e2e::report(out);
  std::map<std::string, double> misaligned_at;  // machine -> first misaligned put
  std::set<int> pieces;
  for (const auto& x : rep["faults"])
    if (x["kind"] == "conveyor_put") {
      EXPECT_EQ(x["effect"], "misalign");
      misaligned_at.emplace(x["detail"].get<std::string>(), x["t"].get<double>());
      pieces.insert(x["workpiece"].get<int>());
    }
  ASSERT_GE(misaligned_at.size(), 2u) << rep["faults"].dump();
  int broken_after = 0;
  for (const auto& [m, t] : misaligned_at)
    for (const auto& e : rep["machines"])
      if (e["machine"] == m && e.value("event", "") == "broken" && e["t"].get<double>() > t) {
        EXPECT_EQ(e["reason"], "no workpiece within 45 s of the prepare");
        ++broken_after;
        break;
      }
  EXPECT_GE(broken_after, 2);
  for (const auto& p : rep["points"])
    if (p.contains("workpiece")) {
      EXPECT_EQ(pieces.count(p["workpiece"].get<int>()), 0u) << p.dump();
    }
  fs::remove_all(out);
  fs::remove(f);
}

// Tests that robots that become inoperable are taken out (the refbox records a maintenance and
// its end) and that the second maintenance of a robot costs the rules' 5 points.
TEST(Fidelity, InoperableRobotsGoToMaintenance) {
  std::string f = e2e::write_temp(
      "maintenance.yaml", scenario("maintenance", kNoHandlingFailures,
                                   "{inoperable_per_h: 120, maintenance_react: 5, maintenance: 30, max_maintenance: 2}"));
  std::string out = e2e::temp_dir("fidelity-maint");
  auto r = e2e::bench("run " + f + " --inproc --quiet --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  auto rep = e2e::report(out);
  int starts = 0, ends = 0, inoperable = 0, reinserted = 0;
  for (const auto& e : rep["robots"]) {
    starts += e["event"] == "maintenance";
    ends += e["event"] == "maintenance-end";
  }
  for (const auto& x : rep["faults"]) {
    inoperable += x["kind"] == "inoperable";
    reinserted += x["kind"] == "reinserted";
  }
  EXPECT_GE(starts, 2) << rep["robots"].dump();
  EXPECT_GE(inoperable, starts);
  EXPECT_EQ(ends, reinserted);
  EXPECT_GE(ends, 1);
  int second = 0;
  for (const auto& p : rep["points"])
    if (p["kind"] == "maintenance" && p["cycle"] == 2) {
      EXPECT_EQ(p["points"], -5);
      ++second;
    }
  for (const auto& e : rep["robots"])
    if (e["event"] == "maintenance" && e["cycle"] == 2) --second;
  EXPECT_EQ(second, 0);
  fs::remove_all(out);
  fs::remove(f);
}

// Tests that a bad agent latency and a bad profile number stop the check with file:line:col and
// the key, and that report --against refuses a bad reference file and a non-run directory.
TEST(Fidelity, BadInputIsRefused) {
  std::string f = e2e::write_temp("latency.yaml", "name: x\nteams:\n  cyan: {name: A, robots: 3}\nfield: {layout: " +
                                                      std::string(RCLL_SOURCE_DIR) +
                                                      "/field-layouts/default.yaml}\nagent: {action_latency_s: -1}\n");
  auto r = e2e::bench("check " + f);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(":5:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("key 'agent.action_latency_s'"), std::string::npos) << r.output;
  std::string g = e2e::write_temp("profile.yaml", scenario("p", "      discard: {p: 0, duration: {dist: normal, mean: 3, sd: 2}}\n",
                                                           "{inoperable_per_h: 0}"));
  r = e2e::bench("check " + g);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("key 'sim.profile.handling.discard.duration.min'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("negative times"), std::string::npos) << r.output;
  std::string ref = e2e::write_temp("ref.yaml", "goals:\n  DELIVER: {finished: 3}\n");
  std::string run = e2e::temp_dir("fidelity-none");
  fs::create_directories(run);
  r = e2e::bench("report " + run + " --against " + ref);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("goals.DELIVER.time_finished"), std::string::npos) << r.output;
  r = e2e::bench("report " + run + " --against paper");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("no report.json"), std::string::npos) << r.output;
  fs::remove_all(run);
  for (const auto& x : {f, g, ref}) fs::remove(x);
}

// Tests that slide puts whose bases went down unseen are the refbox's bases and not the agent's:
// each is counted (an additional-base award) while the agent, which forgets a failed put's
// piece, keeps filling, until the 4th unused base breaks the RS by the rules' slide limit.
TEST(Fidelity, UnseenSlidePutsFillTheRefboxsSlide) {
  std::string y = scenario("unseen",
                           "      conveyor_get: {p: 0}\n      conveyor_put: {p: 0}\n      shelf_get: {p: 0}\n"
                           "      slide_put: {p: 1, consequences: {unseen: 1}}\n      discard: {p: 0}\n",
                           "{inoperable_per_h: 0}");
  y.replace(y.find("production_s: 300"), 17, "production_s: 1020");  // time for four fills of one RS
  std::string f = e2e::write_temp("unseen.yaml", y);
  std::string out = e2e::temp_dir("fidelity-unseen");
  auto r = e2e::bench("run " + f + " --inproc --quiet --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  auto rep = e2e::report(out);
  std::map<std::string, std::vector<double>> unseen;  // RS -> times of its unseen puts
  for (const auto& x : rep["faults"])
    if (x["kind"] == "slide_put") {
      EXPECT_EQ(x["effect"], "unseen");
      unseen[x["detail"].get<std::string>()].push_back(x["t"].get<double>());
    }
  std::map<std::string, int> awards;
  for (const auto& p : rep["points"])
    if (p["kind"] == "additional-base") ++awards[p["machine"].get<std::string>()];
  int broken = 0;
  for (const auto& [m, ts] : unseen) {
    double first_break = 1e9;
    for (const auto& e : rep["machines"])
      if (e["machine"] == m && e.value("event", "") == "broken" &&
          e["reason"] == "more than 3 unused bases on the slide") first_break = std::min(first_break, e["t"].get<double>());
    if (ts.size() < 4) continue;
    ++broken;
    EXPECT_LT(ts[3] - 1.0, first_break) << m;   // not before the 4th base
    EXPECT_LT(first_break, ts[3] + 2.0) << m;   // but at once
    EXPECT_GE(awards[m], 4) << m;               // every one of them counted
  }
  EXPECT_GE(broken, 1) << rep["faults"].dump();
  EXPECT_TRUE(rep["audit"]["ok"].get<bool>()) << rep["audit"].dump();
  fs::remove_all(out);
  fs::remove(f);
}

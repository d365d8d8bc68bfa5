// End-to-end: the batch workflows as a user runs them (batch, resume, merge, compare, regress,
// GNU parallel). Short games (120 s of production) keep each test to seconds.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "e2e_util.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
const std::string kShort = "--set game.production_s=120 --set game.overtime_s=0";

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }
}  // namespace

// Tests that a batch plays the cross product into one run directory per game, writes
// results.csv and summary.json, applies --set, and resumes without replaying finished games.
TEST(Workflow, BatchResultsAndResume) {
  std::string out = e2e::temp_dir("batch");
  auto r = e2e::bench("batch scenarios/default.yaml --seeds 1-3 -j 2 --quiet " + kShort + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("games/hour"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("peak RSS per game"), std::string::npos) << r.output;
  std::string csv = slurp(fs::path(out) / "results.csv");
  EXPECT_EQ(lines(csv), 4) << csv;
  EXPECT_EQ(csv.rfind("scenario,layout,seed,exit_code,status,message,wall_s,peak_rss_kb,log_sha256,dir,score_cyan", 0), 0u) << csv;
  json s = json::parse(slurp(fs::path(out) / "summary.json"));
  EXPECT_EQ(s["scenarios"]["default"]["n"], 3);
  EXPECT_TRUE(s["scenarios"]["default"]["score"]["cyan"].contains("ci95"));
  fs::path g = fs::path(out) / "default/seed0002";
  EXPECT_TRUE(fs::exists(g / "report.json"));
  EXPECT_FALSE(fs::exists(g / "frame_0120.0.png")) << "no frames by default in a batch";
  EXPECT_NE(slurp(g / "scenario.yaml").find("production_s: 120"), std::string::npos);
  EXPECT_NE(slurp(g / "scenario.yaml").find("# resolved with --set game.production_s=120"), std::string::npos);
  std::string hash2 = e2e::report(g.string())["log_sha256"];
  // the same game alone gives the same log (forked children do not disturb determinism)
  std::string one = e2e::temp_dir("batch-one");
  auto r1 = e2e::bench("run scenarios/default.yaml --inproc --quiet --seed 2 " + kShort + " --out " + one);
  ASSERT_EQ(r1.code, 0) << r1.output;
  EXPECT_EQ(e2e::report(one)["log_sha256"], hash2);
  // resume: nothing played again
  auto r2 = e2e::bench("batch scenarios/default.yaml --seeds 1-3 -j 2 --quiet " + kShort + " --out " + out);
  ASSERT_EQ(r2.code, 0) << r2.output;
  EXPECT_NE(r2.output.find("resumed: 3 finished games were not played again"), std::string::npos) << r2.output;
  EXPECT_EQ(r2.output.find("games/hour"), std::string::npos) << r2.output;
  // compare a batch with itself: paired, no significant change, exit 0
  auto c = e2e::bench("compare " + out + " " + out);
  EXPECT_EQ(c.code, 0) << c.output;
  EXPECT_NE(c.output.find("paired by layout and seed"), std::string::npos) << c.output;
  EXPECT_NE(c.output.find("no significant change"), std::string::npos) << c.output;
  // a metric by name: that one only; a name neither side has is refused (it printed an empty table)
  auto cm = e2e::bench("compare " + out + " " + out + " --metrics deliveries_cyan");
  EXPECT_EQ(cm.code, 0) << cm.output;
  EXPECT_NE(cm.output.find("deliveries_cyan"), std::string::npos) << cm.output;
  EXPECT_EQ(cm.output.find("score_cyan"), std::string::npos) << cm.output;
  auto ct = e2e::bench("compare " + out + " " + out + " --metrics score_cyna");
  EXPECT_EQ(ct.code, 2) << ct.output;
  EXPECT_NE(ct.output.find("--metrics score_cyna: no such metric on both sides"), std::string::npos) << ct.output;
  // merge: a deleted run directory is a named gap, the rest is merged
  fs::remove_all(fs::path(out) / "default/seed0003");
  auto m = e2e::bench("merge " + out);
  EXPECT_EQ(m.code, 1) << m.output;
  EXPECT_NE(m.output.find("seed0003: missing"), std::string::npos) << m.output;
  EXPECT_NE(m.output.find("merged 2 games"), std::string::npos) << m.output;
  fs::remove_all(out);
  fs::remove_all(one);
}

// Tests that bad overrides and seeds are reported before any game starts.
TEST(Workflow, BadInputBeforeAnyGame) {
  std::string out = e2e::temp_dir("bad");
  auto r = e2e::bench("batch scenarios/default.yaml --seeds 1-2 --set sim.failures.shelf_get.p=lots --out " + out);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--set sim.failures.shelf_get.p=lots"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "no game may start on bad input";
  auto r2 = e2e::bench("batch scenarios/default.yaml --seeds 1-x --out " + out);
  EXPECT_EQ(r2.code, 2) << r2.output;
  EXPECT_NE(r2.output.find("--seeds 1-x"), std::string::npos) << r2.output;
  auto r3 = e2e::bench("run scenarios/default.yaml --set game.prodution_s=5 --out " + out);
  EXPECT_EQ(r3.code, 2) << r3.output;
  EXPECT_NE(r3.output.find("--set game.prodution_s=5: key 'game.prodution_s': unknown key"), std::string::npos) << r3.output;
  auto r4 = e2e::bench("check scenarios/default.yaml --set teams.cyan.robots=4");
  EXPECT_EQ(r4.code, 2) << r4.output;
  EXPECT_NE(r4.output.find("--set teams.cyan.robots=4: key 'teams.cyan.robots': expected 0..3"), std::string::npos) << r4.output;
  EXPECT_FALSE(fs::exists(out));
}

// Tests regress: a baseline is written, the same build passes, a worse baseline-relative score
// fails with a table and JUnit XML, and --exact names the first game whose log hash differs;
// a baseline or JUnit file that cannot be written is refused before any game.
TEST(Workflow, Regress) {
  std::string dir = e2e::temp_dir("regress");
  fs::create_directories(dir);
  std::string suite = dir + "/suite.yaml";
  std::ofstream(suite) << "name: mini\nseeds: 1-2\nscenarios:\n  - file: " RCLL_SOURCE_DIR "/scenarios/default.yaml\n"
                          "    set: [game.production_s=120, game.overtime_s=0]\n"
                          "metrics:\n  score_cyan: {tolerance: 5}\n  goal_failures: {tolerance: 3}\n";
  std::string base = dir + "/baseline.json", junit = dir + "/junit.xml", out = dir + "/out";
  auto u = e2e::bench("regress " + suite + " --baseline " + base + " --update-baseline -j 2 --out " + out);
  ASSERT_EQ(u.code, 0) << u.output;
  auto ok = e2e::bench("regress " + suite + " --baseline " + base + " --exact -j 2 --junit " + junit + " --out " + out);
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_NE(slurp(junit).find("failures=\"0\""), std::string::npos);
  // a baseline that was 50 points better and had other log hashes
  json b = json::parse(slurp(base));
  for (auto& g : b["games"]) g["metrics"]["score_cyan"] = g["metrics"]["score_cyan"].get<double>() + 50;
  b["games"][1]["log_sha256"] = "0000";
  std::ofstream(base) << b.dump();
  auto bad = e2e::bench("regress " + suite + " --baseline " + base + " --exact -j 2 --junit " + junit + " --out " + out);
  EXPECT_EQ(bad.code, 1) << bad.output;
  EXPECT_NE(bad.output.find("WORSE"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("first differing game: default layout default seed 2"), std::string::npos) << bad.output;
  std::string x = slurp(junit);
  EXPECT_NE(x.find("<testcase classname=\"mini.default\" name=\"score_cyan\""), std::string::npos) << x;
  EXPECT_NE(x.find("<failure type=\"regression\" message=\"score_cyan got worse"), std::string::npos) << x;
  EXPECT_NE(x.find("failures=\"2\""), std::string::npos) << x;
  // files it cannot write are refused before any game (they were found after them all)
  for (const auto& args : {std::string(" --baseline " + dir + "/no/such/dir/b.json --update-baseline"),
                           std::string(" --baseline " + base + " --junit " + dir)}) {
    fs::remove_all(out);
    auto w = e2e::bench("regress " + suite + args + " -j 2 --out " + out);
    EXPECT_EQ(w.code, 2) << w.output;
    EXPECT_NE(w.output.find("cannot write ("), std::string::npos) << w.output;
    EXPECT_EQ(w.output.find("regress mini: "), std::string::npos) << "no game was played: " << w.output;
  }
  // a bad suite is named with file, line and key
  std::ofstream(suite) << "name: mini\nscenarios:\n  - file: " RCLL_SOURCE_DIR "/scenarios/default.yaml\n"
                          "metrics:\n  score_cyna: {tolerance: 5}\n";
  auto bs = e2e::bench("regress " + suite + " --baseline " + base);
  EXPECT_EQ(bs.code, 2) << bs.output;
  EXPECT_NE(bs.output.find(suite + ":5"), std::string::npos) << bs.output;
  EXPECT_NE(bs.output.find("metrics.score_cyna"), std::string::npos) << bs.output;
  fs::remove_all(dir);
}

// Tests the GNU parallel path: the emitted command line plays every game and merges them into
// the same results a local batch gives.
TEST(Workflow, GnuParallel) {
  if (std::system("command -v parallel >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "GNU parallel is not installed (scripts/setup installs it)";
  std::string out = e2e::temp_dir("parallel");
  auto e = e2e::bench("batch scenarios/default.yaml --seeds 4-5 -j 2 " + kShort + " --emit parallel --out " + out);
  ASSERT_EQ(e.code, 0) << e.output;
  EXPECT_NE(e.output.find("parallel --jobs 2"), std::string::npos) << e.output;
  std::string script = out + ".sh";
  std::ofstream(script) << e.output;
  auto r = e2e::bench("--help >/dev/null; sh " + script);
  ASSERT_EQ(r.code, 0) << r.output;
  std::string csv = slurp(fs::path(out) / "results.csv");
  EXPECT_EQ(lines(csv), 3) << csv;
  json s = json::parse(slurp(fs::path(out) / "summary.json"));
  EXPECT_EQ(s["scenarios"]["default"]["n"], 2);
  auto sl = e2e::bench("batch scenarios/default.yaml --seeds 4-5 --emit slurm --out " + out);
  EXPECT_EQ(sl.code, 0);
  EXPECT_NE(sl.output.find("#SBATCH --array=0-1"), std::string::npos) << sl.output;
  EXPECT_NE(sl.output.find("--job \"$first-$last\""), std::string::npos) << sl.output;
  fs::remove_all(out);
  fs::remove(script);
}

// Tests sweep: one batch game per grid point and seed, sweep.csv with a row per value (n, mean
// of the metric) and the chart; with --against paper fidelity.csv; a metric results.csv cannot have and a value given twice are
// refused before any game (the first plotted zeros for every point, the second played it twice).
TEST(Workflow, Sweep) {
  std::string out = e2e::temp_dir("sweep");
  auto r = e2e::bench("sweep scenarios/paper-failures.yaml --param sim.failures.shelf_get.p=0,0.9 --seeds 1-2 -j 2 " +
                      kShort + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string csv = slurp(fs::path(out) / "sweep.csv");
  EXPECT_EQ(lines(csv), 3) << csv;  // header and the two values
  EXPECT_NE(csv.find("\n0,score_cyan,2,0,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n0.9,score_cyan,2,0,"), std::string::npos) << csv;
  EXPECT_TRUE(fs::exists(fs::path(out) / "sweep.png"));
  fs::remove_all(out);
  // --against paper: per point the comparison of its games, in fidelity.csv; the jam level is
  // set below the profile's name (scenarios/robocup-2019.yaml: `profile: robotino-2019`)
  r = e2e::bench("sweep scenarios/robocup-2019.yaml --param sim.profile.machines.stuck_dispense_p=0,1 --seeds 1 -j 2 "
                 "--set game.production_s=300 --set game.overtime_s=0 --against paper --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("against paper: goal classes on target"), std::string::npos) << r.output;
  std::istringstream fid(slurp(fs::path(out) / "fidelity.csv"));
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(fid, line);) {
    rows.emplace_back();
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) rows.back().push_back(cell);
  }
  ASSERT_EQ(rows.size(), 3u) << "header and the two values";
  const auto col = std::find(rows[0].begin(), rows[0].end(), "PRODUCE-C0.rate") - rows[0].begin();
  ASSERT_LT(col, static_cast<long>(rows[0].size()));
  ASSERT_LT(col, static_cast<long>(rows[2].size()));
  EXPECT_EQ(rows[1][0], "0");
  EXPECT_EQ(rows[2][0], "1");
  EXPECT_EQ(rows[2][1], "1") << "one run per point";
  // every dispense jams: every PRODUCE-C0 fails; without jams some finish
  EXPECT_EQ(rows[2][static_cast<std::size_t>(col)], "1");
  EXPECT_LT(std::stod(rows[1][static_cast<std::size_t>(col)]), 1.0);
  // all targets met: the classes on target plus the three game figures' (score, deviation, C0)
  auto at = [&rows](std::size_t row, const std::string& name) {
    const auto k = static_cast<std::size_t>(std::find(rows[0].begin(), rows[0].end(), name) - rows[0].begin());
    return k < rows[row].size() ? std::stoi(rows[row][k]) : -1;
  };
  for (std::size_t row : {1u, 2u}) {
    EXPECT_EQ(at(row, "targets_met"), at(row, "on_target") + at(row, "game_targets_met")) << row;
    EXPECT_EQ(at(row, "targets_all"), at(row, "targets") + 3) << row;
    EXPECT_GE(at(row, "game_targets_met"), 0) << row;
    EXPECT_LE(at(row, "game_targets_met"), 3) << row;
  }
  EXPECT_NE(r.output.find(std::to_string(at(2, "targets_met")) + " of " + std::to_string(at(2, "targets_all"))),
            std::string::npos)
      << r.output;
  // the execution monitoring: a jammed dispense is a stuck machine step, so every dispense
  // jamming aborts more stuck actions per goal, and more of them at machines
  auto num = [&rows](std::size_t row, const std::string& name) {
    const auto k = static_cast<std::size_t>(std::find(rows[0].begin(), rows[0].end(), name) - rows[0].begin());
    return k < rows[row].size() ? std::stod(rows[row][k]) : -1.0;
  };
  EXPECT_GT(num(2, "stuck_actions_per_goal"), num(1, "stuck_actions_per_goal"));
  EXPECT_GT(num(2, "stuck_machine_share"), num(1, "stuck_machine_share"));
  EXPECT_GE(num(1, "retried_finished_share"), 0.0);
  fs::remove_all(out);
  struct Case {
    std::string args, expect;
  };
  for (const Case& c : {Case{"--param sim.failures.shelf_get.p=0,0.9 --metric score_cyna",
                             "--metric score_cyna: unknown metric (expected score_<team>"},
                        Case{"--param sim.failures.shelf_get.p=0,0,0.9", "value 0 given twice"},
                        Case{"--param sim.failures.shelf_get.p=0,0.9 --against /nonexistent/ref.yaml", "/nonexistent/ref.yaml"}}) {
    auto b = e2e::bench("sweep scenarios/paper-failures.yaml " + c.args + " --seeds 1 --out " + out);
    EXPECT_EQ(b.code, 2) << c.args << ": " << b.output;
    EXPECT_NE(b.output.find(c.expect), std::string::npos) << c.args << ": " << b.output;
    EXPECT_FALSE(fs::exists(out)) << c.args << ": no game may start on bad input";
  }
}

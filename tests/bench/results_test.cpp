// The merge step: run directories made anywhere -> rows, results.csv, summary.json; missing and
// corrupt run directories are named as gaps while the rest is merged.
#include "bench/results.h"

#include "bench/batch.h"
#include "domain/error.h"
#include "tests/common/scratch.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
fs::path fresh(const std::string& name) { return rcll_test::scratch_dir("results-" + name); }

void game(const fs::path& dir, const std::string& label, long long seed, int score, int exit_code = 0) {
  fs::create_directories(dir);
  json st = {{"label", label}, {"layout", "default"}, {"seed", seed}, {"exit_code", exit_code},
             {"status", exit_code ? "exit 3" : "ok"}, {"message", exit_code ? "sim died" : ""},
             {"wall_s", 1.0}, {"peak_rss_kb", 40000}};
  std::ofstream(dir / "status.json") << st.dump();
  std::ofstream(dir / "scenario.yaml") << "teams: {cyan: {name: C, robots: 3}, magenta: {name: '', robots: 0}}\n";
  if (exit_code) return;
  json rep = {{"scenario", label}, {"seed", seed}, {"log_sha256", std::string(63, 'a') + std::to_string(seed % 10)},
              {"sim_seconds", 1020.0}, {"wall_seconds", 1.0}, {"realtime_factor", 1020.0},
              {"processes", json::array({{{"name", "bench"}, {"max_rss_kb", 40000}}})},
              {"score", {{"cyan", score}, {"magenta", 0}}},
              {"orders", json::array({{{"id", 1}, {"complexity", "C0"}, {"delivered_cyan", 2}, {"delivered_magenta", 0}},
                                      {{"id", 2}, {"complexity", "C2"}, {"delivered_cyan", 1}, {"delivered_magenta", 0}}})},
              {"points", json::array({{{"team", "CYAN"}, {"kind", "delivery"}, {"points", 20}},
                                      {{"team", "CYAN"}, {"kind", "delivery"}, {"points", 5}},
                                      {{"team", "CYAN"}, {"kind", "cap-mounted"}, {"points", 10}}})},
              {"faults", json::array({{{"t", 1.0}, {"kind", "shelf_get"}, {"effect", "retry"}},
                                      {{"t", 2.0}, {"kind", "shelf_get"}, {"effect", "retry"}},
                                      {{"t", 3.0}, {"kind", "move"}, {"effect", "retry"}}})},
              {"goals", json::array({{{"class", "DELIVER"}, {"outcome", "COMPLETED"}, {"start", 10.0}, {"end", 40.0}},
                                     {{"class", "DELIVER"}, {"outcome", "FAILED"}, {"start", 50.0}, {"end", 60.0}}})},
              {"actions", json::array({{{"name", "move"}, {"outcome", "FINAL"}, {"start", 10.0}, {"end", 20.0}},
                                       {{"name", "move"}, {"outcome", "FAILED"}, {"start", 20.0}, {"end", 30.0}}})}};
  std::ofstream(dir / "report.json") << rep.dump();
}
}  // namespace

// Tests that a run directory becomes a row with scores, deliveries per complexity, points and
// faults per kind, and goal and action failures.
TEST(Results, RowFromRunDir) {
  fs::path d = fresh("row");
  game(d / "g1", "default", 7, 123);
  rcll::bench::GameRow r = rcll::bench::read_run_dir((d / "g1").string());
  EXPECT_EQ(r.label, "default");
  EXPECT_EQ(r.seed, 7);
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.metrics.at("score_cyan"), 123);
  EXPECT_EQ(r.metrics.count("score_magenta"), 0u) << "magenta has no robots";
  EXPECT_EQ(r.metrics.at("deliveries_cyan"), 3);
  EXPECT_EQ(r.metrics.at("deliveries_cyan_C0"), 2);
  EXPECT_EQ(r.metrics.at("deliveries_cyan_C1"), 0);
  EXPECT_EQ(r.metrics.at("deliveries_cyan_C2"), 1);
  EXPECT_EQ(r.metrics.at("points_cyan.delivery"), 25);
  EXPECT_EQ(r.metrics.at("faults.shelf_get"), 2);
  EXPECT_EQ(r.metrics.at("goal_failures"), 1);
  EXPECT_EQ(r.metrics.at("action_failures"), 1);
  EXPECT_EQ(r.goals.at("DELIVER").finished, 1);
}

// Tests that merge names missing and corrupt run directories, keeps failed games as rows and
// writes a results.csv that reads back the same.
TEST(Results, MergeWithGaps) {
  fs::path d = fresh("merge");
  game(d / "a/seed0001", "default", 1, 100);
  game(d / "a/seed0002", "default", 2, 140);
  game(d / "a/seed0003", "default", 3, 0, 3);   // failed: a row, not a gap
  fs::create_directories(d / "a/seed0004");
  std::ofstream(d / "a/seed0004/report.json") << "{ not json";
  json plan = {{"jobs", json::array()}};
  for (const char* s : {"a/seed0001", "a/seed0002", "a/seed0003", "a/seed0004", "a/seed0005"})
    plan["jobs"].push_back({{"dir", s}});
  std::ofstream(d / "batch.json") << plan.dump();
  std::vector<rcll::bench::GameRow> rows;
  std::vector<rcll::bench::Gap> gaps;
  rcll::bench::collect({d.string()}, rows, gaps);
  ASSERT_EQ(rows.size(), 3u);
  ASSERT_EQ(gaps.size(), 2u);
  EXPECT_NE(gaps[0].dir.find("seed0004"), std::string::npos);
  EXPECT_NE(gaps[0].why.find("not valid JSON"), std::string::npos) << gaps[0].why;
  EXPECT_NE(gaps[1].dir.find("seed0005"), std::string::npos);
  EXPECT_NE(gaps[1].why.find("missing"), std::string::npos);
  EXPECT_EQ(rows[2].exit_code, 3);
  EXPECT_EQ(rows[2].message, "sim died");

  EXPECT_EQ(rcll::bench::write_merged(d.string(), rows, gaps), 2);
  auto back = rcll::bench::read_results_csv((d / "results.csv").string());
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[1].metrics.at("score_cyan"), 140);
  EXPECT_EQ(back[1].log_sha256, std::string(63, 'a') + "2");
  EXPECT_EQ(back[2].status, "exit 3");
  EXPECT_EQ(back[2].metrics.count("score_cyan"), 0u);

  std::ifstream in(d / "summary.json");
  json s = json::parse(in);
  const json& def = s["scenarios"]["default"];
  EXPECT_EQ(def["n"], 2);
  EXPECT_EQ(def["games"], 3);
  EXPECT_EQ(def["failed"].size(), 1u);
  EXPECT_DOUBLE_EQ(def["score"]["cyan"]["mean"].get<double>(), 120.0);
  EXPECT_DOUBLE_EQ(def["score"]["cyan"]["min"].get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(def["deliveries_per_complexity"]["cyan"]["C0"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(def["goal_classes"]["DELIVER"]["fail_rate"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(def["action_failure_rates"]["move"]["fail_rate"].get<double>(), 0.5);
  EXPECT_EQ(s["gaps"].size(), 2u);
}

// Tests the seed lists of --seeds (ranges, lists, duplicates once) and that bad ones are named.
TEST(Results, SeedLists) {
  using rcll::bench::parse_seeds;
  EXPECT_EQ(parse_seeds("1-3,5,2", "--seeds"), (std::vector<long long>{1, 2, 3, 5}));
  EXPECT_EQ(parse_seeds("7", "--seeds").size(), 1u);
  for (const char* bad : {"1-x", "3-1", "", "-2", "1,,2x"}) {
    try {
      parse_seeds(bad, std::string("--seeds ") + bad);
      ADD_FAILURE() << bad;
    } catch (const rcll::domain::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("--seeds ") + bad + ":"), std::string::npos) << e.what();
    }
  }
}

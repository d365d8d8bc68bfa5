// End-to-end: the default 17-minute game, multi-process and in-process, and determinism.
#include <gtest/gtest.h>

#include <algorithm>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "e2e_util.h"

namespace fs = std::filesystem;

// Tests that the default game runs its full production phase multi-process and leaves a
// complete run directory.
TEST(Game, DefaultGameMultiProcess) {
  std::string out = e2e::temp_dir("default");
  auto r = e2e::bench("run scenarios/default.yaml --quiet --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"game.lcmlog", "report.json", "scenario.yaml", "sim.log", "refbox.log", "agent-cyan-1.log",
                        "agent-cyan-2.log", "agent-cyan-3.log"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  auto rep = e2e::report(out);
  EXPECT_EQ(rep["seed"], 1);
  EXPECT_EQ(rep["scenario"], "default");
  EXPECT_GE(rep["sim_seconds"].get<double>(), 1020.0);
  EXPECT_EQ(rep["ticks"].get<int>(), static_cast<int>(rep["sim_seconds"].get<double>() * 1000 / rep["tick_ms"].get<int>() + 0.5));
  EXPECT_GE(rep["ticks"].get<int>(), 1020 * 1000 / rep["tick_ms"].get<int>());
  EXPECT_GT(rep["wall_seconds"].get<double>(), 0.0);
  EXPECT_TRUE(rep["score"].contains("cyan"));
  EXPECT_TRUE(rep["score"].contains("magenta"));
  EXPECT_EQ(rep["log_sha256"].get<std::string>().size(), 64u);
  EXPECT_EQ(rep["final_phase"], 40) << "the game ends in POST_GAME";
  ASSERT_EQ(rep["processes"].size(), 6u);
  for (const auto& p : rep["processes"]) EXPECT_EQ(p["exit_code"], 0) << p.dump();
  // Every process talked: the log holds the channels of each component.
  for (const char* ch : {"GAME_STATE", "WORLD_STATE", "CYAN/BEACON", "CYAN/SKILL_COMMAND", "CYAN/SKILL_STATUS",
                         "CYAN/MACHINE_INFO", "ORDER_INFO"})
    EXPECT_TRUE(rep["channels"].contains(ch)) << ch;
  // report.json's schema: exactly these top-level keys, and the record keys the workflows read
  // (merge, compare, figures, report --against).
  std::set<std::string> keys;
  for (const auto& [k, v] : rep.items()) keys.insert(k);
  EXPECT_EQ(keys, (std::set<std::string>{"actions", "attention", "audit", "channels", "deliveries", "expectations",
                                         "faults", "final_phase", "game", "goals", "log_events", "log_sha256",
                                         "machines", "mode", "orders", "overtime", "phase_totals", "points",
                                         "processes", "realtime_factor", "robots", "scenario", "scenario_file", "score",
                                         "seed", "setup", "sim_seconds", "stop_reason", "tick_ms", "ticks",
                                         "wall_seconds"}));
  const std::map<std::string, std::vector<std::string>> record_keys = {
      {"goals", {"class", "params", "robot", "start", "end", "outcome"}},
      {"actions", {"name", "params", "robot", "start", "end", "outcome"}},
      {"points", {"team", "phase", "points", "kind", "t"}},
      {"deliveries", {"team", "order", "workpiece", "t"}},
      {"phase_totals", {"team", "phases", "total"}},
      {"processes", {"name", "exit_status", "exit_code", "max_rss_kb", "starts"}}};
  for (const auto& [section, want] : record_keys) {
    ASSERT_TRUE(rep[section].is_array() && !rep[section].empty()) << section;
    for (const auto& rec : rep[section])
      for (const auto& k : want) EXPECT_TRUE(rec.contains(k)) << section << " record without '" << k << "': " << rec.dump();
  }
  fs::remove_all(out);
}

// Tests that two multi-process runs and one in-process run of the same scenario and seed
// write byte-identical game logs.
TEST(Game, DeterministicAcrossRunsAndModes) {
  std::string a = e2e::temp_dir("det-a"), b = e2e::temp_dir("det-b"), c = e2e::temp_dir("det-c");
  auto ra = e2e::bench("run scenarios/default.yaml --seed 7 --quiet --out " + a);
  auto rb = e2e::bench("run scenarios/default.yaml --seed 7 --quiet --out " + b);
  auto rc = e2e::bench("run scenarios/default.yaml --seed 7 --quiet --inproc --out " + c);
  ASSERT_EQ(ra.code, 0) << ra.output;
  ASSERT_EQ(rb.code, 0) << rb.output;
  ASSERT_EQ(rc.code, 0) << rc.output;
  auto ja = e2e::report(a), jb = e2e::report(b), jc = e2e::report(c);
  EXPECT_EQ(ja["seed"], 7);
  EXPECT_EQ(ja["log_sha256"], jb["log_sha256"]);
  EXPECT_EQ(ja["log_sha256"], jc["log_sha256"]);
  EXPECT_EQ(ja["score"], jc["score"]);
  auto other = e2e::temp_dir("det-d");
  auto rd = e2e::bench("run scenarios/default.yaml --seed 8 --quiet --inproc --out " + other);
  ASSERT_EQ(rd.code, 0) << rd.output;
  EXPECT_NE(e2e::report(other)["log_sha256"], jc["log_sha256"]) << "another seed plays another game";
  for (const auto& d : {a, b, c, other}) fs::remove_all(d);
}

namespace {
// Plays a 120 s game with the given restarts multi-process and in-process; both must end well
// and agree on the log. Returns the multi-process run's report.
nlohmann::json play_restarts(const std::string& tag, const std::string& restarts) {
  std::string scen = e2e::write_temp(tag + ".yaml",
                                     "name: " + tag + "\nseed: 3\ngame: {setup_s: 0, exploration_s: 0, production_s: 120, overtime_s: 0}\n"
                                     "teams: {cyan: {name: Carologistics, robots: 3}}\n"
                                     "field: {layout: " RCLL_SOURCE_DIR "/field-layouts/default.yaml}\n"
                                     "restarts: " + restarts + "\n");
  std::string a = e2e::temp_dir(tag + "-a"), b = e2e::temp_dir(tag + "-b");
  auto ra = e2e::bench("run " + scen + " --quiet --out " + a);
  auto rb = e2e::bench("run " + scen + " --quiet --inproc --out " + b);
  EXPECT_EQ(ra.code, 0) << ra.output;
  EXPECT_EQ(rb.code, 0) << rb.output;
  nlohmann::json ja = ra.code == 0 ? e2e::report(a) : nlohmann::json::object();
  if (ra.code == 0 && rb.code == 0) {
    EXPECT_EQ(ja["log_sha256"], e2e::report(b)["log_sha256"]);
  }
  fs::remove_all(a);
  fs::remove_all(b);
  fs::remove(scen);
  return ja;
}

int starts_of(const nlohmann::json& report, const std::string& process) {
  for (const auto& p : report.value("processes", nlohmann::json::array()))
    if (p["name"] == process) return p["starts"].get<int>();
  return 0;
}
}  // namespace

// Tests that a scheduled agent outage kills and restarts the process and the game goes on.
TEST(Game, ScheduledAgentRestart) {
  auto ja = play_restarts("restart", "[{node: agent-cyan-2, kill_at_s: 30, restart_after_s: 20}]");
  EXPECT_EQ(starts_of(ja, "agent-cyan-2"), 2);
}

// Tests that one agent can be down several times in a game, one outage after the other (listed
// out of order): each restart starts a new process that enters the field again, the last outage
// keeps it down, and both runners play the same game.
TEST(Game, RepeatedAgentRestarts) {
  auto ja = play_restarts("restart2",
                          "[{node: agent-cyan-2, kill_at_s: 60, restart_after_s: 10},\n"
                          "           {node: agent-cyan-2, kill_at_s: 25, restart_after_s: 20},\n"
                          "           {node: agent-cyan-2, kill_at_s: 100}]");
  ASSERT_TRUE(ja.contains("goals"));
  EXPECT_EQ(starts_of(ja, "agent-cyan-2"), 3);
  std::vector<double> entered;  // ENTER-FIELD goals of robot 2: at the start and after each restart
  double last_start = 0;
  for (const auto& g : ja["goals"])
    if (g["robot"] == "C-R2") {
      if (g["class"] == "ENTER-FIELD") entered.push_back(g["start"].get<double>());
      last_start = std::max(last_start, g["start"].get<double>());
    }
  ASSERT_EQ(entered.size(), 3u);
  std::sort(entered.begin(), entered.end());
  EXPECT_LT(entered[0], 25);
  EXPECT_GE(entered[1], 45);
  EXPECT_LT(entered[1], 60);
  EXPECT_GE(entered[2], 70);
  EXPECT_LT(entered[2], 100);
  EXPECT_LT(last_start, 100) << "the last outage keeps the agent down";
  EXPECT_TRUE(ja["audit"]["ok"].get<bool>()) << ja["audit"].dump();
}

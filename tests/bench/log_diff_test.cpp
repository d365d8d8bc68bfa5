// Tests of `rcll-bench diff` (bench/log_diff.h) on small hand-made logs: identical logs, logs
// that part at a payload byte and at a report record, a log that is a prefix of the other, a
// truncated log, and the command's refusals.
#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "bench/log_diff.h"

#include <nlohmann/json.hpp>
#include "bus/exit_codes.h"
#include "rcll/game_state_t.hpp"
#include "rcll/report_event_t.hpp"
#include "rcll/world_state_t.hpp"
#include "tests/common/log_writer.h"
#include "tests/common/scratch.h"

using namespace rcll::bench;

namespace {
class Log : public rcll::test::LogWriter {
 public:
  explicit Log(const std::string& name) : rcll::test::LogWriter(rcll_test::scratch("diff-" + name).string()) {}
  template <class T>
  Log& add(const std::string& channel, double t_s, const T& m) {
    rcll::test::LogWriter::add(channel, t_s, m);
    return *this;
  }
  Log& world(double t, double dx) {
    rcll::world_state_t w{};
    w.time_us = static_cast<int64_t>((t + dx) * 1e6);
    return add("WORLD_STATE", t, w);
  }
  Log& record(double t, const std::string& section, const std::string& json) {
    rcll::report_event_t r;
    r.section = section;
    r.t = t;
    r.json = json;
    return add("REPORT", t, r);
  }
  Log& score(double t, int cyan, int magenta) {
    rcll::game_state_t g{};
    g.points_cyan = cyan;
    g.points_magenta = magenta;
    return add("GAME_STATE", t, g);
  }
};

// A game of five ticks: a world state each 0.2 s, three report records, the score at the end.
Log& game(Log& l, double second_world_x = 0, const std::string& third_record = R"({"class":"DELIVER","outcome":"COMPLETED"})") {
  l.world(0.2, 0).record(0.2, "points", R"({"points":1})");
  l.world(0.4, second_world_x).record(0.4, "actions", R"({"name":"move","outcome":"FINAL"})");
  l.world(0.6, 0).record(0.6, "goals", third_record);
  l.world(0.8, 0).score(0.8, 20, 5);
  return l;
}
}  // namespace

TEST(LogDiff, IdenticalLogs) {
  Log a("same-a"), b("same-b");
  const std::string pa = game(a).close(), pb = game(b).close();
  const LogDiff d = diff_logs(pa, pb, 2);
  EXPECT_TRUE(d.identical);
  EXPECT_EQ(d.common_events, 8u);
  EXPECT_EQ(d.a.records, 3u);
  EXPECT_FALSE(d.records_differ);
  EXPECT_TRUE(d.channel_counts.empty());
  EXPECT_NE(format_log_diff(d).find("identical: the same 8 events"), std::string::npos) << format_log_diff(d);
  EXPECT_EQ(cmd_diff(pa, pb, 2), rcll::kExitOk);
}

TEST(LogDiff, NamesTheFirstDifferingEventAndRecord) {
  Log a("part-a"), b("part-b");
  const std::string pa = game(a).close();
  const std::string pb = game(b, 0.5, R"({"class":"DELIVER","outcome":"FAILED"})").close();
  const LogDiff d = diff_logs(pa, pb, 1);
  EXPECT_FALSE(d.identical);
  // events: 1 world, 2 record, 3 world (differs in its payload only)
  EXPECT_EQ(d.common_events, 2u);
  ASSERT_TRUE(d.event_a.present && d.event_b.present);
  EXPECT_EQ(d.event_a.index, 3);
  EXPECT_EQ(d.event_a.channel, "WORLD_STATE");
  EXPECT_DOUBLE_EQ(d.event_a.t, 0.4);
  EXPECT_GE(d.first_byte, 0);
  // records: the third one (the goal's outcome) differs, after two identical ones; context 1
  EXPECT_TRUE(d.records_differ);
  EXPECT_EQ(d.common_records, 2u);
  ASSERT_EQ(d.context.size(), 1u);
  EXPECT_EQ(d.context[0].channel, "actions");
  EXPECT_EQ(d.record_a.index, 3);
  EXPECT_NE(d.record_a.text.find("COMPLETED"), std::string::npos);
  EXPECT_NE(d.record_b.text.find("FAILED"), std::string::npos);
  const std::string text = format_log_diff(d);
  EXPECT_NE(text.find("the logs part at event 3, after 2 identical events"), std::string::npos) << text;
  EXPECT_NE(text.find("payloads first differ at byte"), std::string::npos) << text;
  EXPECT_NE(text.find("B record 3: goals, sim 0.6 s: {\"class\":\"DELIVER\",\"outcome\":\"FAILED\"}"), std::string::npos) << text;
  EXPECT_NE(text.find("final score: A cyan 20, magenta 5; B cyan 20, magenta 5"), std::string::npos) << text;
  EXPECT_EQ(cmd_diff(pa, pb, 1), rcll::kExitFailure);
  // --json: the same facts for tools
  const std::string jpath = rcll_test::scratch("diff-part.json").string();
  EXPECT_EQ(cmd_diff(pa, pb, 1, jpath), rcll::kExitFailure);
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(jpath));
  EXPECT_EQ(j["identical"], false);
  EXPECT_EQ(j["common_events"], 2);
  EXPECT_EQ(j["first_event"]["a"]["channel"], "WORLD_STATE");
  EXPECT_EQ(j["first_record"]["b"]["record"], R"({"class":"DELIVER","outcome":"FAILED"})");
  EXPECT_EQ(j["context"].size(), 1u);
  EXPECT_EQ(j["b"]["score"]["cyan"], 20);
  EXPECT_EQ(cmd_diff(pa, pb, 1, rcll_test::scratch("no-such-dir").string() + "/x.json"), rcll::kExitBadInput);
}

TEST(LogDiff, OneLogGoesOn) {
  Log a("long-a"), b("long-b");
  const std::string pa = game(a).close();
  game(b).record(1.0, "points", R"({"points":20})").score(1.0, 40, 5);
  const std::string pb = b.close();
  const LogDiff d = diff_logs(pa, pb, 2);
  EXPECT_FALSE(d.identical);
  EXPECT_EQ(d.common_events, 8u);
  EXPECT_FALSE(d.event_a.present);
  ASSERT_TRUE(d.event_b.present);
  EXPECT_EQ(d.event_b.channel, "REPORT");
  EXPECT_TRUE(d.records_differ);
  EXPECT_FALSE(d.record_a.present);
  EXPECT_EQ(d.record_b.index, 4);
  EXPECT_EQ(d.channel_counts.at("REPORT"), std::make_pair(uint64_t{3}, uint64_t{4}));
  EXPECT_EQ(d.channel_counts.at("GAME_STATE"), std::make_pair(uint64_t{1}, uint64_t{2}));
  EXPECT_EQ(d.channel_counts.count("WORLD_STATE"), 0u);
  const std::string text = format_log_diff(d);
  EXPECT_NE(text.find("A: (no more events)"), std::string::npos) << text;
  EXPECT_NE(text.find("A record 4: (no more records)"), std::string::npos) << text;
  EXPECT_NE(text.find("B cyan 40, magenta 5"), std::string::npos) << text;
}

TEST(LogDiff, TruncatedLogIsComparedUpToItsEnd) {
  Log a("cut-a"), b("cut-b");
  const std::string pa = game(a).close(), pb = game(b).close();
  std::filesystem::resize_file(pb, std::filesystem::file_size(pb) - 10);  // inside the last event
  const LogDiff d = diff_logs(pa, pb, 2);
  EXPECT_FALSE(d.identical);
  EXPECT_EQ(d.common_events, 7u);
  EXPECT_NE(d.b.problem.find("truncated"), std::string::npos) << d.b.problem;
  const std::string text = format_log_diff(d);
  EXPECT_NE(text.find("the log stops: truncated"), std::string::npos) << text;
  EXPECT_EQ(cmd_diff(pa, pb, 2), rcll::kExitFailure);
}

TEST(LogDiff, RefusesWhatIsNoLog) {
  Log a("ref-a");
  const std::string pa = game(a).close();
  const std::string dir = rcll_test::scratch("diff-empty-run").string();
  std::filesystem::create_directories(dir);
  EXPECT_EQ(cmd_diff(pa, dir, 2), rcll::kExitBadInput);             // a folder without game.lcmlog
  EXPECT_EQ(cmd_diff(pa, dir + "/nope.lcmlog", 2), rcll::kExitBadInput);  // no such file
  const std::string text = rcll_test::scratch("diff-not-a-log.txt").string();
  std::ofstream(text) << "machines:\n  C-BS: {zone: C_Z11}\n";
  EXPECT_EQ(cmd_diff(pa, text, 2), rcll::kExitBadInput);  // a file that is no game log
  // a run directory is read through its game.lcmlog
  std::filesystem::copy_file(pa, std::filesystem::path(dir) / "game.lcmlog");
  EXPECT_EQ(cmd_diff(pa, dir, 2), rcll::kExitOk);
}

TEST(LogDiff, LongRecordsShowWhereTheyDiffer) {
  const std::string pad(800, 'x');
  Log a("wide-a"), b("wide-b");
  a.record(0.2, "faults", "{\"detail\":\"" + pad + "\",\"effect\":\"drop\"}");
  b.record(0.2, "faults", "{\"detail\":\"" + pad + "\",\"effect\":\"retry\"}");
  const LogDiff d = diff_logs(a.close(), b.close(), 2);
  const std::string text = format_log_diff(d);
  // 11 + 800 + 12 characters agree; the window around character 824 is shown, not the first 400 characters of padding
  EXPECT_NE(text.find("\"effect\":\"drop\"}"), std::string::npos) << text;
  EXPECT_NE(text.find("\"effect\":\"retry\"}"), std::string::npos) << text;
  EXPECT_NE(text.find("first differ at character 824"), std::string::npos) << text;
}

namespace {
// A run directory as `batch` leaves it (status.json, report.json with the log's hash), with a
// copy of `log` as its game.lcmlog when one is given.
void run_dir(const std::filesystem::path& dir, long long seed, const std::string& hash, const std::string& log = "") {
  std::filesystem::create_directories(dir);
  const nlohmann::json st = {{"label", "robocup-2019"}, {"layout", "benchmark_007"}, {"seed", seed}, {"exit_code", 0},
                             {"status", "ok"}, {"message", ""}, {"wall_s", 1.0}, {"peak_rss_kb", 40000}};
  std::ofstream(dir / "status.json") << st.dump();
  std::ofstream(dir / "scenario.yaml") << "teams: {cyan: {name: C, robots: 3}, magenta: {name: '', robots: 0}}\n";
  const nlohmann::json rep = {{"scenario", "robocup-2019"}, {"seed", seed}, {"log_sha256", hash},
                              {"sim_seconds", 1.0}, {"wall_seconds", 1.0}, {"realtime_factor", 1.0},
                              {"processes", nlohmann::json::array({{{"name", "bench"}, {"max_rss_kb", 40000}}})},
                              {"score", {{"cyan", 20}, {"magenta", 0}}}};
  std::ofstream(dir / "report.json") << rep.dump();
  if (!log.empty()) std::filesystem::copy_file(log, dir / "game.lcmlog");
}
}  // namespace

// Two folders of games: paired by scenario, layout and seed, compared by their logs' hashes; the
// first differing pair with both logs kept is diffed in full; games on one side only are named.
TEST(LogDiff, FoldersOfGamesPairedBySeed) {
  Log la("fold-a"), lb("fold-b");
  const std::string pa = game(la).close(), pb = game(lb, 0.5).close();
  const auto a = rcll_test::scratch_dir("diff-batch-a"), b = rcll_test::scratch_dir("diff-batch-b");
  run_dir(a / "s1", 1, std::string(64, '1'));
  run_dir(b / "s1", 1, std::string(64, '1'));
  run_dir(a / "s2", 2, std::string(64, '2'), pa);  // differs, logs kept
  run_dir(b / "s2", 2, std::string(64, '3'), pb);
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(cmd_diff(a.string(), b.string(), 1), rcll::kExitFailure);
  std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("2 pairs (by scenario, layout and seed): 1 with identical logs, 1 differ"), std::string::npos) << out;
  EXPECT_NE(out.find("robocup-2019 benchmark_007/seed2: A 2222222222222222, B 3333333333333333"), std::string::npos) << out;
  EXPECT_NE(out.find("the logs part at event 3"), std::string::npos) << out;
  // a game only one side has
  run_dir(b / "s9", 9, std::string(64, '9'));
  ::testing::internal::CaptureStdout();
  cmd_diff(a.string(), b.string(), 1);
  out = ::testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("only in B (1): robocup-2019 benchmark_007/seed9"), std::string::npos) << out;
  // the same folder against itself: identical
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(cmd_diff(a.string(), a.string(), 1), rcll::kExitOk);
  out = ::testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("2 with identical logs, 0 differ"), std::string::npos) << out;
  // --json of two folders: the pairs that differ, the games one side lacks, the first pair in full
  const std::string jpath = rcll_test::scratch("diff-folders.json").string();
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(cmd_diff(a.string(), b.string(), 1, jpath), rcll::kExitFailure);
  ::testing::internal::GetCapturedStdout();
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(jpath));
  EXPECT_EQ(j["pairs"], 2);
  ASSERT_EQ(j["differ"].size(), 1u);
  EXPECT_EQ(j["differ"][0]["game"], "robocup-2019 benchmark_007/seed2");
  EXPECT_EQ(j["only_in_b"], nlohmann::json::array({"robocup-2019 benchmark_007/seed9"}));
  EXPECT_EQ(j["first_pair"]["common_events"], 2);
  // a folder against a log, and a folder without games
  EXPECT_EQ(cmd_diff(a.string(), pa, 1), rcll::kExitBadInput);
  EXPECT_EQ(cmd_diff(a.string(), rcll_test::scratch_dir("diff-no-games").string(), 1), rcll::kExitBadInput);
}

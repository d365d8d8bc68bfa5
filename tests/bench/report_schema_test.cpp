// Tests of report.json's typed schema (bench/report_schema.h): records keep what they were written
// with, a wrong type or an unknown outcome spelling is refused naming the key, a real game's
// report has exactly the documented keys, and `rcll-bench report` refuses a bad one with exit 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "../e2e/e2e_util.h"
#include "bench/report_schema.h"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace rcll::bench;

namespace {

std::string refusal(const json& report, bool records_only = false) {
  try {
    if (records_only) records_from_json(report);
    else report_from_json(report);
  } catch (const SchemaError& e) {
    return e.what();
  }
  return "";
}

json minimal_report() {
  return {{"scenario", "t"}, {"seed", 1u}, {"score", {{"cyan", 0}, {"magenta", 0}}}, {"log_sha256", std::string(64, '0')},
          {"sim_seconds", 1.0}, {"wall_seconds", 1.0}, {"realtime_factor", 1.0}, {"processes", json::array()}};
}

json goal(const std::string& outcome) {
  return {{"class", "DELIVER"}, {"robot", "C-R1"}, {"start", 10.0}, {"end", 40.5}, {"outcome", outcome},
          {"reason", ""}, {"params", {{"order", "1"}}}, {"t", 40.5}};
}

// One in-process default game per test process (about a second), removed at exit.
struct GameDir {
  std::string dir = e2e::temp_dir("schema-game");
  GameDir() {
    auto r = e2e::bench("run scenarios/default.yaml --inproc --quiet --out " + dir);
    EXPECT_EQ(r.code, 0) << r.output;
  }
  ~GameDir() { fs::remove_all(dir); }
};

const std::string& game_dir() {
  static const GameDir g;
  return g.dir;
}

}  // namespace

// Tests that each typed record reads and writes back exactly as written, extra keys included.
TEST(ReportSchema, RecordsRoundTrip) {
  Report r;
  const json g = goal("FAILED");
  const json p = {{"t", 12.0}, {"phase", "PRODUCTION"}, {"team", "CYAN"}, {"points", -5}, {"kind", "penalty"}, {"order", 3}};
  const json f = {{"t", 2.5}, {"robot", "C-R2"}, {"kind", "move"}, {"effect", "drop"}, {"workpiece", 1002}};
  ASSERT_TRUE(add_record(r, "goals", g));
  ASSERT_TRUE(add_record(r, "points", p));
  ASSERT_TRUE(add_record(r, "faults", f));
  EXPECT_FALSE(add_record(r, "machines", json::object())) << "machines is a free section";
  EXPECT_EQ(r.goals[0].outcome, GoalOutcome::Failed);
  EXPECT_EQ(r.points[0].points, -5);
  EXPECT_EQ(r.points[0].extra, (json{{"order", 3}}));
  EXPECT_EQ(to_json(r.goals[0]), g);
  EXPECT_EQ(to_json(r.points[0]), p);
  EXPECT_EQ(to_json(r.faults[0]), f);
}

// Tests that an outcome in another spelling, a wrong type or a missing key is refused naming the
// key path and what was expected.
TEST(ReportSchema, RefusesWhatDoesNotFit) {
  json j = minimal_report();
  EXPECT_EQ(refusal(j), "");
  j["goals"] = json::array({goal("COMPLETED"), goal("completed")});
  EXPECT_EQ(refusal(j), "key 'goals[1].outcome': expected one of COMPLETED, FAILED, REJECTED, UNKNOWN (got \"completed\")");
  EXPECT_EQ(refusal(j, true), refusal(j)) << "the records-only reader checks records the same way";
  j["goals"] = json::array({goal("COMPLETED")});
  j["goals"][0]["start"] = "10";
  EXPECT_EQ(refusal(j), "key 'goals[0].start': expected a number");
  j["goals"][0].erase("start");
  EXPECT_EQ(refusal(j), "key 'goals[0].start': expected a number (missing)");
  j = minimal_report();
  j["actions"] = json::array({{{"name", "move"}, {"start", 1.0}, {"end", 2.0}, {"outcome", "COMPLETED"}}});
  EXPECT_EQ(refusal(j), "key 'actions[0].outcome': expected one of FINAL, FAILED (got \"COMPLETED\")");
  j = minimal_report();
  j["score"]["magenta"] = 1.5;
  EXPECT_EQ(refusal(j), "key 'score.magenta': expected an integer");
  j = minimal_report();
  j["machines"] = "broken";
  EXPECT_EQ(refusal(j), "key 'machines': expected an array (a REPORT section)");
  j = minimal_report();
  j.erase("log_sha256");
  EXPECT_EQ(refusal(j), "key 'log_sha256': expected a string (missing)");
  EXPECT_EQ(refusal(json::array()), "expected a JSON object at the top level");
}

// The keys bench/README.md documents for report.json (its table "| key | type | present | meaning |"):
// key -> whether every report has it.
std::map<std::string, bool> documented_keys() {
  std::ifstream in(std::string(RCLL_SOURCE_DIR) + "/bench/README.md");
  std::map<std::string, bool> keys;
  std::string line;
  bool in_table = false;
  while (std::getline(in, line)) {
    if (line.rfind("| key | type | present | meaning |", 0) == 0) in_table = true;
    else if (in_table && line.empty()) break;
    else if (in_table && line.rfind("| `", 0) == 0) {
      const std::size_t end = line.find('`', 3);
      const std::size_t present = line.find(" | ", line.find(" | ", end) + 3);
      keys[line.substr(3, end - 3)] = line.compare(present + 3, 6, "always") == 0;
    }
  }
  return keys;
}

// Tests that a game's report.json has exactly the keys bench/README.md documents (every one
// marked always, no undocumented one), and reads through the schema and writes back byte for byte.
TEST(ReportSchema, GameReportHasTheDocumentedKeys) {
  std::ifstream in(fs::path(game_dir()) / "report.json");
  std::stringstream text;
  text << in.rdbuf();
  const json j = json::parse(text.str());
  const auto documented = documented_keys();
  ASSERT_GT(documented.size(), 30u) << "the README's report.json table was not found";
  for (const auto& [k, v] : j.items()) EXPECT_TRUE(documented.count(k)) << "undocumented key '" << k << "'";
  for (const auto& [k, always] : documented) {
    if (always) {
      EXPECT_TRUE(j.contains(k)) << "missing key '" << k << "'";
    }
  }
  const Report r = report_from_json(j);
  EXPECT_FALSE(r.goals.empty());
  EXPECT_FALSE(r.actions.empty());
  EXPECT_FALSE(r.deliveries.empty());
  EXPECT_TRUE(r.rejected_records.empty());
  EXPECT_EQ(to_json(r).dump(2) + "\n", text.str()) << "reading and writing a report changes it";
}

// Tests that `rcll-bench report` refuses a report with an unknown outcome spelling or a wrong
// type with exit 2, naming the file and the key.
TEST(ReportSchema, ReportCommandRefusesBadReports) {
  const std::string src = game_dir();
  const std::string bad = e2e::temp_dir("schema-bad");
  fs::create_directories(bad);
  fs::copy_file(fs::path(src) / "game.lcmlog", fs::path(bad) / "game.lcmlog");
  json j = e2e::report(src);
  ASSERT_EQ(e2e::bench("report " + src).code, 0);
  j["goals"][0]["outcome"] = "completed";
  std::ofstream(fs::path(bad) / "report.json") << j.dump();
  auto r = e2e::bench("report " + bad);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(bad + "/report.json: key 'goals[0].outcome': expected one of COMPLETED"), std::string::npos)
      << r.output;
  r = e2e::bench("report " + bad + " --against paper");  // the paper comparison reads the same records
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("key 'goals[0].outcome': expected one of COMPLETED"), std::string::npos) << r.output;
  j["goals"][0]["outcome"] = "COMPLETED";
  j["deliveries"][0]["order"] = "1";
  std::ofstream(fs::path(bad) / "report.json") << j.dump();
  r = e2e::bench("report " + bad);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("key 'deliveries[0].order': expected an integer"), std::string::npos) << r.output;
  fs::remove_all(bad);
}

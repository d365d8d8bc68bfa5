// The REPORT channel's typed records (domain/report_records.h): what a writer puts on the wire
// (typed keys beside `extra`, sorted as JSON objects are), what a reader accepts and refuses.
#include <gtest/gtest.h>

#include "domain/report_records.h"
#include "tests/common/refusal.h"

namespace rcll::domain {
namespace {

std::string refusal(const nlohmann::json& j) {
  const std::string e = rcll_test::refusal_of<SchemaError>([&] { record_from_json<GoalRecord>(j, "goals[2]"); });
  return e.empty() ? "(accepted)" : e;
}

// Tests that a goal record is written with its typed keys (an unset optional is left out) and
// read back the same, its further keys kept in `extra`.
TEST(ReportRecords, GoalRoundTrip) {
  GoalRecord g;
  g.cls = "DELIVER";
  g.robot = "C-R2";
  g.start = 12.5;
  g.end = 40;
  g.outcome = GoalOutcome::Failed;
  g.reason = "wp-put SKILL-FAILED";
  g.params = RecordParams{{"order", "3"}, {"wp", "WP-1"}};
  g.extra = {{"note", "kept"}};
  const nlohmann::json j = to_json(g);
  EXPECT_EQ(j.dump(),
            R"({"class":"DELIVER","end":40.0,"note":"kept","outcome":"FAILED","params":{"order":"3","wp":"WP-1"},)"
            R"("reason":"wp-put SKILL-FAILED","robot":"C-R2","start":12.5})");
  const GoalRecord back = record_from_json<GoalRecord>(j, "goals[0]");
  EXPECT_EQ(back.cls, "DELIVER");
  EXPECT_EQ(back.outcome, GoalOutcome::Failed);
  EXPECT_EQ(back.params->at("wp"), "WP-1");
  EXPECT_FALSE(back.t);
  EXPECT_EQ(back.extra, (nlohmann::json{{"note", "kept"}}));
  EXPECT_EQ(to_json(back), j);
}

// Tests the refusals: the key path and what was expected, one spelling per outcome.
TEST(ReportRecords, RefusalsNameTheKey) {
  nlohmann::json j = {{"class", "DELIVER"}, {"start", 1.0}, {"end", 2.0}, {"outcome", "failed"}};
  EXPECT_EQ(refusal(j), "key 'goals[2].outcome': expected one of COMPLETED, FAILED, REJECTED, UNKNOWN (got \"failed\")");
  j["outcome"] = "FAILED";
  EXPECT_EQ(refusal(j), "(accepted)");
  j.erase("start");
  EXPECT_EQ(refusal(j), "key 'goals[2].start': expected a number (missing)");
  j["start"] = "soon";
  EXPECT_EQ(refusal(j), "key 'goals[2].start': expected a number");
  j["start"] = 1.0;
  j["params"] = {{"order", 3}};
  EXPECT_EQ(refusal(j), "key 'goals[2].params.order': expected a string");
  EXPECT_EQ(refusal(nlohmann::json::array()), "key 'goals[2]': expected an object");
}

// Tests the other records' typed keys beside their producers' details.
TEST(ReportRecords, ProducersDetailsStayInExtra) {
  PointAward p;
  p.team = "CYAN";
  p.kind = "delivery";
  p.points = -5;
  p.phase = "PRODUCTION";
  p.t = 300;
  p.extra = {{"order", 4}};
  EXPECT_EQ(to_json(p).dump(), R"({"kind":"delivery","order":4,"phase":"PRODUCTION","points":-5,"t":300.0,"team":"CYAN"})");
  FaultRecord f;
  f.t = 10;
  f.kind = "wp_get";
  f.effect = "drop";
  f.extra = {{"robot", "C-R1"}};
  EXPECT_EQ(to_json(f).dump(), R"({"effect":"drop","kind":"wp_get","robot":"C-R1","t":10.0})");  // no workpiece: left out
  const auto d = record_from_json<DeliveryRecord>(
      nlohmann::json{{"t", 2.0}, {"id", 1}, {"team", "CYAN"}, {"order", 3}, {"workpiece", 0}, {"by_referee", true}}, "deliveries[0]");
  EXPECT_EQ(d.order, 3);
  EXPECT_EQ(d.extra, (nlohmann::json{{"by_referee", true}}));
  PhaseTotal t;
  t.team = "MAGENTA";
  t.phases = {{"PRODUCTION", 40}, {"SETUP", 0}};
  t.total = 40;
  EXPECT_EQ(record_from_json<PhaseTotal>(to_json(t), "phase_totals[0]").phases.at("PRODUCTION"), 40);
}

}  // namespace
}  // namespace rcll::domain

// Tests that a REPORT text never throws on a name that is not UTF-8 (the bad byte becomes
// U+FFFD) and writes valid text exactly as json::dump does.
TEST(ReportRecords, DumpReportReplacesBadBytes) {
  const nlohmann::json ok = {{"robot", "R-1 \xc3\xa4"}, {"n", 2}};
  EXPECT_EQ(rcll::domain::dump_report(ok), ok.dump());
  EXPECT_EQ(rcll::domain::dump_report(ok, 2), ok.dump(2));
  const nlohmann::json bad = {{"robot", "R-2\xff"}};
  EXPECT_THROW((void)bad.dump(), nlohmann::json::type_error);
  EXPECT_EQ(rcll::domain::dump_report(bad), "{\"robot\":\"R-2\xef\xbf\xbd\"}");
}

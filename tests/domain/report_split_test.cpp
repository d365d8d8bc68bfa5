// Tests of split_refbox_reports (domain/game_setup.h): a mongoexport of several refbox game
// reports read as one setup per game, and the export's bad documents named by line or element.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "domain/error.h"
#include "domain/game_setup.h"
#include "tests/common/refusal.h"
#include "tests/common/scratch.h"

using namespace rcll::domain;

namespace {
nlohmann::json report(int k) {
  char name[64];
  std::snprintf(name, sizeof name, "%s/field-layouts/refbox-2019/benchmark_%03d.json", RCLL_SOURCE_DIR, k);
  return nlohmann::json::parse(std::ifstream(name));
}
std::string write(const std::string& name, const std::string& text) {
  const std::string p = rcll_test::scratch(name).string();
  std::ofstream(p) << text;
  return p;
}
std::string split_error(const std::string& path) {
  return rcll_test::refusal_of([&] { split_refbox_reports(path); });
}
// the machines of a setup as "name zone rotation" lines
std::string machines(const GameSetup& g) {
  std::string s;
  for (const auto& m : g.layout.machines) s += m.name + " " + m.zone.name() + " " + std::to_string(m.rotation) + "\n";
  return s;
}
}  // namespace

// Tests that an export with one report per line (mongoexport's default, a blank line between)
// gives each report in order, named by its line and report-name, each the same setup as its source;
// that --jsonArray gives elements and a single report itself.
TEST(ReportSplit, OneSetupPerGameInExportOrder) {
  const nlohmann::json a = report(1), b = report(3), c = report(5);
  const std::string lines = write("export-lines.json", a.dump() + "\n" + b.dump() + "\n\n" + c.dump() + "\n");
  const std::vector<ReportDocument> d = split_refbox_reports(lines);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].where, lines + ":1");
  EXPECT_EQ(d[1].where, lines + ":2");
  EXPECT_EQ(d[2].where, lines + ":4");
  EXPECT_EQ(d[0].name, a["report-name"].get<std::string>());
  EXPECT_EQ(d[2].name, c["report-name"].get<std::string>());
  int k = 0;
  for (const nlohmann::json* src : {&a, &b, &c}) {
    const GameSetup want = refbox_report_from_text(src->dump(), "src");
    const GameSetup got = refbox_report_from_text(d[static_cast<std::size_t>(k)].json, "split");
    EXPECT_EQ(machines(got), machines(want)) << k;
    EXPECT_EQ(got.orders.size(), want.orders.size()) << k;
    EXPECT_EQ(d[static_cast<std::size_t>(k)].machines, static_cast<int>(want.layout.machines.size()));
    EXPECT_EQ(d[static_cast<std::size_t>(k)].orders, static_cast<int>(want.orders.size()));
    ++k;
  }
  EXPECT_NE(machines(refbox_report_from_text(d[0].json, "x")), machines(refbox_report_from_text(d[1].json, "y")));
  const std::string arr = write("export-array.json", "[" + c.dump() + ",\n " + a.dump() + "\n]\n");
  const std::vector<ReportDocument> e = split_refbox_reports(arr);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].where, arr + ":1 (element 1)");
  EXPECT_EQ(e[1].where, arr + ":2 (element 2)");
  EXPECT_EQ(e[1].name, a["report-name"].get<std::string>());
  // mongoexport --pretty: documents over several lines one after another; a brace or quote
  // inside a string does not end a document
  nlohmann::json tricky = b;
  tricky["report-name"] = "final } of \"2019\" {";
  const std::string pa = a.dump(2), pretty = write("export-pretty.json", pa + "\n" + tricky.dump(2) + "\n");
  const std::vector<ReportDocument> g = split_refbox_reports(pretty);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].where, pretty + ":1");
  EXPECT_EQ(g[1].where, pretty + ":" + std::to_string(std::count(pa.begin(), pa.end(), '\n') + 2));
  EXPECT_EQ(g[1].name, "final } of \"2019\" {");
  EXPECT_EQ(machines(refbox_report_from_text(g[1].json, "x")), machines(refbox_report_from_text(b.dump(), "y")));
  // Windows line ends and a UTF-8 byte order mark, as some tools write them
  const std::string crlf = write("export-crlf.json", "\xEF\xBB\xBF" + a.dump() + "\r\n" + c.dump() + "\r\n");
  const std::vector<ReportDocument> h = split_refbox_reports(crlf);
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(h[1].where, crlf + ":2");
  EXPECT_EQ(h[1].name, c["report-name"].get<std::string>());
  const std::string one = write("export-one.json", b.dump(1));
  const std::vector<ReportDocument> f = split_refbox_reports(one);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].where, one);
}

// Tests that a document that is no JSON, no object or no game report is named with its line
// (or element) and what was expected, and that an export without reports is refused.
TEST(ReportSplit, BadDocumentsNamedByLine) {
  const nlohmann::json a = report(2);
  nlohmann::json bad_zone = a;
  bad_zone["machines"][0]["zone"] = "C_Z99";
  struct Case {
    std::string name, text, expect1, expect2;
  };
  for (const Case& c : {Case{"bad-syntax.json", a.dump() + "\n{\"machines\": [\n", ":2: ", "JSON syntax"},
                        Case{"bad-zone.json", a.dump() + "\n" + a.dump() + "\n" + bad_zone.dump() + "\n", ":3: ",
                             "machines[0].zone"},
                        Case{"bad-kind.json", a.dump() + "\n[1, 2]\n", ":2: ", "expected a game report"},
                        Case{"bad-element.json", nlohmann::json::array({a, 7}).dump(), ":1: ",
                             "expected a game report"},
                        Case{"bad-element2.json", "[" + a.dump() + ",\n[1]]", ":2 (element 2): ", "expected a game report"},
                        Case{"bad-comma.json", "[" + a.dump() + "\n" + a.dump() + "]", ":2: ", "expected ','"},
                        Case{"bad-trailing.json", "[" + a.dump() + ",\n]", ":2: ", "after the array's last"},
                        Case{"bad-leading.json", "[,\n" + a.dump() + "]", ":1: ", "where a game report was expected"},
                        Case{"bad-missing.json", nlohmann::json::array({a, {{"orders", nlohmann::json::array()}}}).dump(),
                             "element 2", "machines"},
                        Case{"bad-scalar.json", a.dump() + "\n42\n", ":2: ", "expected a game report"},
                        Case{"bad-deep.json", std::string(40, '[') + std::string(40, ']'), ":1: ", "deeper than 32"},
                        Case{"bad-open.json", a.dump() + "\n\n{\"machines\": \"}\n", ":3: ", "does not end"},
                        Case{"empty.json", "\n\n", "", "no game report"}}) {
    const std::string p = write(c.name, c.text);
    const std::string e = split_error(p);
    EXPECT_NE(e.find(p), std::string::npos) << c.name << ": " << e;
    EXPECT_NE(e.find(c.expect1), std::string::npos) << c.name << ": " << e;
    EXPECT_NE(e.find(c.expect2), std::string::npos) << c.name << ": " << e;
  }
  EXPECT_NE(split_error("/nonexistent/export.json").find("/nonexistent/export.json"), std::string::npos);
}

// `rcll-bench compare`'s verdicts over many metrics: Holm-adjusted by default, so a metric that
// only looks worse by chance among many does not fail the comparison, while a real change does.
#include "bench/compare.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace rcll::bench {
namespace {

// Two sides of ten games each (unpaired: other seeds): score_cyan drops by 100 points, which no
// test misses; deliveries_cyan drops a little (Welch p about 0.03 alone); fourteen other
// metrics are the same on both sides but for noise; one is 0 in every game.
Side side(const std::string& name, bool b) {
  Side s;
  s.path = name;
  for (int i = 0; i < 10; ++i) {
    GameRow r;
    r.label = "default";
    r.layout = "default";
    r.seed = (b ? 100 : 0) + i;
    r.metrics["score_cyan"] = (b ? 200 : 300) + (i % 3);
    r.metrics["deliveries_cyan"] = (b ? 4.0 : 5.0) + (i % 2 ? 1.0 : -1.0) * (i % 4 < 2 ? 1.0 : 0.0);
    for (int k = 0; k < 14; ++k) r.metrics["score_n" + std::to_string(k)] = 100 + ((i * 7 + k * 3 + (b ? 1 : 0)) % 5);
    r.metrics["deliveries_cyan_C3"] = 0;  // the same on both sides: no test, left out of the family
    s.rows.push_back(r);
  }
  return s;
}

const MetricComparison& find(const std::vector<MetricComparison>& cs, const std::string& m) {
  for (const auto& c : cs)
    if (c.metric == m) return c;
  throw std::runtime_error("no " + m);
}

// Tests that the default verdicts hold the family together: the small drop that a single test
// at 0.05 calls worse is no significant change among sixteen, the large one stays worse; with
// the correction off each p stands alone; the adjusted p is Holm's over the sixteen that can
// differ (the metric that is 0 everywhere is left out).
TEST(Compare, VerdictsHoldTheMetricsTogether) {
  const Side a = side("A", false), b = side("B", true);
  CompareOptions o;
  const auto cs = compare_sides(a, b, o);
  ASSERT_EQ(cs.size(), 17u);
  const auto& small = find(cs, "deliveries_cyan");
  ASSERT_LT(small.test.p, 0.05) << "the small drop must be significant alone for this test to mean anything";
  ASSERT_GT(small.test.p, 0.05 / 16);
  EXPECT_EQ(small.verdict, "no significant change");
  EXPECT_GT(small.p_adjusted, small.test.p);
  EXPECT_EQ(find(cs, "score_cyan").verdict, "worse");
  std::vector<double> p;
  std::vector<const MetricComparison*> family;
  for (const auto& c : cs)
    if (c.metric != "deliveries_cyan_C3") {
      p.push_back(c.test.p);
      family.push_back(&c);
    }
  EXPECT_TRUE(same_values(find(cs, "deliveries_cyan_C3")));
  EXPECT_FALSE(same_values(small));
  const auto adj = stats::holm_adjust(p);
  ASSERT_EQ(adj.size(), 16u);
  for (std::size_t i = 0; i < adj.size(); ++i) EXPECT_DOUBLE_EQ(family[i]->p_adjusted, adj[i]) << family[i]->metric;
  EXPECT_EQ(find(cs, "deliveries_cyan_C3").verdict, "no significant change");
  o.holm = false;
  const auto alone = compare_sides(a, b, o);
  EXPECT_EQ(find(alone, "deliveries_cyan").verdict, "worse");
  EXPECT_DOUBLE_EQ(find(alone, "deliveries_cyan").p_adjusted, find(alone, "deliveries_cyan").test.p);
  const std::string table = compare_table(cs, a, b, CompareOptions{});
  EXPECT_NE(table.find("Holm-adjusted over the 16 comparisons; 1 with the same values on both sides"), std::string::npos)
      << table;
  EXPECT_NE(table.find("p adj"), std::string::npos) << table;
  EXPECT_EQ(compare_json(cs, a, b, CompareOptions{})["correction"], "holm");
}

}  // namespace
}  // namespace rcll::bench

// The figures' data worked out from a typed report (bench/figure_data.h), checked against the
// hand-counted fixture report, and the figures drawn from it (5-8) against their golden images.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "bench/figure_data.h"
#include "bench/report.h"
#include "render/render.h"

namespace rcll::bench {
namespace {

const Report& small_report() {
  static const Report r = [] {
    std::ifstream in(std::string(RCLL_SOURCE_DIR) + "/tests/bench/data/report_small.json");
    return report_from_json(nlohmann::json::parse(in));
  }();
  return r;
}

uint64_t fnv1a(const std::vector<uint8_t>& v) {
  uint64_t h = 1469598103934665603ull;
  for (uint8_t b : v) h = (h ^ b) * 1099511628211ull;
  return h;
}

// Tests the figures' data against the hand-counted fixture report.
TEST(FigureData, FromFixedReport) {
  const auto pt = production_times(small_report());
  ASSERT_EQ(pt.size(), 3u);  // the failed DELIVER of order 3 is not a delivery
  EXPECT_EQ(pt[0].complexity, 0);
  EXPECT_DOUBLE_EQ(pt[0].seconds, 140);  // first dispatched goal on WP-A at 30 (the REJECTED at 25 is not)
  EXPECT_EQ(pt[1].complexity, 1);
  EXPECT_DOUBLE_EQ(pt[1].seconds, 260);  // from the FAILED MOUNT-FIRST-RING at 40
  EXPECT_EQ(pt[2].complexity, 0);
  EXPECT_DOUBLE_EQ(pt[2].seconds, 110);
  const auto st = class_totals({small_report()});
  ASSERT_TRUE(st.count("DELIVER"));
  EXPECT_EQ(st.at("DELIVER").finished, 3);
  EXPECT_EQ(st.at("DELIVER").failed, 1);
  EXPECT_DOUBLE_EQ(st.at("DELIVER").t_finished, 140);
  EXPECT_DOUBLE_EQ(st.at("DELIVER").t_failed, 30);
  EXPECT_EQ(st.at("PRODUCE-C0").finished, 2) << "REJECTED goals are not counted";
  EXPECT_EQ(st.at("PRODUCE-C0").failed, 0);
  const auto twice = class_totals({small_report(), small_report()});
  EXPECT_EQ(twice.at("DELIVER").finished, 6);
  const render::Schedule s = goal_schedule(small_report());
  EXPECT_EQ(s.scenario, small_report().scenario);
  for (const auto& g : s.goals) EXPECT_FALSE(g.robot.empty()) << g.cls;
  std::size_t dispatched = 0;
  for (const auto& g : small_report().goals)
    dispatched += g.outcome == GoalOutcome::Completed || g.outcome == GoalOutcome::Failed;
  EXPECT_EQ(s.goals.size(), dispatched) << "only dispatched goals are drawn";
  const auto at = action_times(small_report());
  ASSERT_EQ(at.size(), 5u) << "the FAILED wp-put is not a successfully executed action";
  EXPECT_EQ(at[0].action, "move");
  EXPECT_DOUBLE_EQ(at[0].seconds, 8.5);
  EXPECT_EQ(at[2].action, "wp-put");
  EXPECT_DOUBLE_EQ(at[2].seconds, 14.0);
}

// Tests `rcll-bench report`'s action table on the fixed report: a row per action name, done
// and failed counted apart, the failure rate, and mean, median and 90th percentile (nearest rank)
// of the done ones.
TEST(FigureData, ActionTableOfFixedReport) {
  const std::string t = action_table(small_report());
  EXPECT_NE(t.find("action                         done   failed fail rate  mean time     median       90 %"),
            std::string::npos) << t;
  EXPECT_NE(t.find("move                              2        0      0.0%       7.2s       6.0s       8.5s"),
            std::string::npos) << t;
  EXPECT_NE(t.find("wp-put                            1        1     50.0%      14.0s      14.0s      14.0s"),
            std::string::npos) << t;
  EXPECT_NE(t.find("unlock                            1        0"), std::string::npos) << t;
  EXPECT_EQ(std::count(t.begin(), t.end(), '\n'), 5) << "a header and four actions: " << t;
}

// Tests that each figure drawn from the fixed report is byte-identical to its golden image.
TEST(FigureData, GoldenImages) {
  const Report& r = small_report();
  const render::Image f5 = render::figure_production_times(production_times(r), 1);
  const render::Image f6 = render::figure_goal_stats(class_totals({r}), 1);
  const render::Image f7 = render::figure_goal_schedule(goal_schedule(r));
  const render::Image f8 = render::figure_action_times(action_times(r), 1);
  for (const auto* im : {&f5, &f6, &f7, &f8}) {
    ASSERT_GT(im->w, 0);
    ASSERT_EQ(im->rgba.size(), size_t(im->w) * im->h * 4);
  }
  EXPECT_EQ(f7.h > 200, true) << "three robot rows and a legend";
  if (const char* dir = std::getenv("RCLL_FIGURES_DUMP")) {  // to look at them
    render::write_png(std::string(dir) + "/figure5.png", f5.rgba, f5.w, f5.h);
    render::write_png(std::string(dir) + "/figure6.png", f6.rgba, f6.w, f6.h);
    render::write_png(std::string(dir) + "/figure7.png", f7.rgba, f7.w, f7.h);
    render::write_png(std::string(dir) + "/figure8.png", f8.rgba, f8.w, f8.h);
  }
  if (!render::text_available()) GTEST_SKIP() << "golden images need FreeType and DejaVuSans";
  EXPECT_EQ(fnv1a(f5.rgba), 0x97780f7fdecbe8adull) << std::hex << "0x" << fnv1a(f5.rgba);
  EXPECT_EQ(fnv1a(f6.rgba), 0x23b487d49f9557c7ull) << std::hex << "0x" << fnv1a(f6.rgba);
  EXPECT_EQ(fnv1a(f7.rgba), 0x99e1d26a224936a9ull) << std::hex << "0x" << fnv1a(f7.rgba);
  EXPECT_EQ(fnv1a(f8.rgba), 0xc47d3ded56b7633cull) << std::hex << "0x" << fnv1a(f8.rgba);
}

}  // namespace
}  // namespace rcll::bench

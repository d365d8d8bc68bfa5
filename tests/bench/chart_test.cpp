// The sweep chart: round ticks, deterministic pictures, series drawn in their colours.
#include "render/chart.h"

#include <gtest/gtest.h>

namespace r = rcll::render;

// Tests that ticks are round steps covering the range.
TEST(Chart, NiceTicks) {
  auto t = r::nice_ticks(0, 0.5, 5);
  ASSERT_GE(t.size(), 5u);
  EXPECT_DOUBLE_EQ(t.front(), 0.0);
  EXPECT_NEAR(t[1] - t[0], 0.1, 1e-12);
  EXPECT_NEAR(t.back(), 0.5, 1e-12);
  auto u = r::nice_ticks(283, 377, 6);
  EXPECT_NEAR(u[1] - u[0], 20, 1e-9);
  EXPECT_DOUBLE_EQ(u.front(), 300);
  EXPECT_EQ(r::tick_label(0.35, 0.05), "0.35");
  EXPECT_EQ(r::tick_label(300, 20), "300");
}

// Tests that a chart is deterministic and shows the series colour and its interval bars.
TEST(Chart, DrawsSeries) {
  r::ChartSpec s;
  s.title = "score against p";
  s.x_label = "p";
  s.y_label = "score";
  s.series.push_back({"a", {0, 0.5}, {300, 200}, {280, 150}, {320, 250}});
  s.width = 400;
  s.height = 300;
  auto px = r::draw_chart(s);
  ASSERT_EQ(px.size(), 400u * 300u * 4u);
  EXPECT_EQ(px, r::draw_chart(s));
  int blue = 0;
  for (std::size_t i = 0; i < px.size(); i += 4)
    if (px[i] == 0 && px[i + 1] == 114 && px[i + 2] == 178) ++blue;
  EXPECT_GT(blue, 100) << "the first series is drawn in the palette's first colour";
  s.series[0].lo = {1};
  EXPECT_THROW(r::draw_chart(s), std::invalid_argument);
  if (r::chart_text_available()) {
    r::ChartSpec t = s;
    t.series[0].lo = {280, 150};
    t.title = "a different title";
    EXPECT_NE(r::draw_chart(t), px) << "the title is drawn";
  }
}

// Where a frame's labels go (render/label_layout.h): the first free candidate place, clear of
// placed labels and of what is blocked, kept inside the field; the least covering place when
// none is free; and, on a drawn frame, robots' goal boxes and machines' labels that cover no
// other label even when robots crowd around a machine.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "render/label_layout.h"
#include "render/render.h"
#include "render/scene.h"
#include "tests/render/fixture.h"

using rcll::render::detail::Box;
using rcll::render::detail::box_at;
using rcll::render::detail::LabelLayout;

namespace {
LabelLayout field() {
  LabelLayout l;
  l.reset(Box{0, 0, 400, 200});
  return l;
}
}  // namespace

// Tests that a label goes to its first candidate place when nothing is there.
TEST(LabelLayout, FirstFreeSpotWins) {
  LabelLayout l = field();
  const Box b = l.place(40, 10, {{100, 50}, {100, 80}});
  EXPECT_DOUBLE_EQ(b.cx(), 100);
  EXPECT_DOUBLE_EQ(b.cy(), 50);
  EXPECT_DOUBLE_EQ(b.width(), 40);
  ASSERT_EQ(l.placed().size(), 1u);
}

// Tests that a second label does not cover the first (it takes its next candidate), and that a
// blocked box (a machine's body, a robot) is avoided the same way.
TEST(LabelLayout, AvoidsPlacedLabelsAndBlockedBoxes) {
  LabelLayout l = field();
  const Box a = l.place(60, 12, {{100, 50}});
  const Box b = l.place(60, 12, {{110, 52}, {110, 70}});
  EXPECT_DOUBLE_EQ(b.overlap(a), 0.0);
  EXPECT_DOUBLE_EQ(b.cy(), 70);
  l.block(box_at(300, 100, 30, 30), 0.5);
  const Box c = l.place(20, 10, {{300, 100}, {300, 130}});
  EXPECT_DOUBLE_EQ(c.cy(), 130);
}

// Tests that a label near the edge is moved inside the field, and one wider than it starts at
// its left edge.
TEST(LabelLayout, KeptInsideTheBounds) {
  LabelLayout l = field();
  const Box b = l.place(40, 10, {{5, 198}});
  EXPECT_DOUBLE_EQ(b.x0, 0);
  EXPECT_DOUBLE_EQ(b.y1, 200);
  const Box wide = l.place(500, 10, {{300, 20}});
  EXPECT_DOUBLE_EQ(wide.x0, 0);
}

// Tests that when every place covers something, the least covered one wins (weights count:
// covering a machine at weight 0.5 beats covering a label), and that no candidate is an error.
TEST(LabelLayout, LeastCoveringPlaceWhenNoneIsFree) {
  LabelLayout l = field();
  l.place(40, 10, {{100, 50}});          // a label at (80..120, 45..55)
  l.block(box_at(100, 80, 40, 10), 0.5);  // a machine, same size
  const Box b = l.place(40, 10, {{100, 50}, {100, 80}});
  EXPECT_DOUBLE_EQ(b.cy(), 80) << "half the weight of covering a label";
  l.reset(Box{0, 0, 400, 200});
  EXPECT_TRUE(l.placed().empty());
  EXPECT_THROW(l.place(10, 10, {}), std::logic_error);
}

// Tests that a kept spot wins while it covers nothing, even when an earlier spot is free, and that
// it loses as soon as it covers something; `chosen` names the spot that won.
TEST(LabelLayout, KeptSpotWinsWhileFree) {
  LabelLayout l = field();
  std::size_t chosen = 9;
  Box b = l.choose(40, 10, {{100, 50}, {100, 80}}, 1, &chosen);
  EXPECT_EQ(chosen, 1u);
  EXPECT_DOUBLE_EQ(b.cy(), 80);
  l.block(box_at(100, 80, 20, 20), 0.5);  // something on the kept spot: the first free one again
  b = l.choose(40, 10, {{100, 50}, {100, 80}}, 1, &chosen);
  EXPECT_EQ(chosen, 0u);
  EXPECT_DOUBLE_EQ(b.cy(), 50);
  b = l.choose(40, 10, {{100, 50}, {100, 80}}, 7, &chosen);  // out of range: no kept spot
  EXPECT_EQ(chosen, 0u);
}

namespace {
// Cyan robots 1..n get the goal `cls` running `action` (and no robot info).
void with_goals(rcll::render::Scene& sc, int n, const char* cls, const char* action) {
  sc.robot_info.clear();
  sc.views.clear();
  for (int i = 1; i <= n; ++i) {
    rcll::robot_view_t v{};
    v.team = 0;
    v.robot = i;
    v.goal_class = cls;
    v.action = action;
    sc.views[{0, i}] = v;
  }
}

// Robot 1 stands still; robot 2 drives past it at 0.5 m above, then at 0.5 m below (each time
// covering one of robot 1's goal-box places for a while). Returns, per frame, whether robot 1's
// goal box is above it (true) or below it (false), and checks it covers no other label.
std::vector<bool> pass_by(bool steady) {
  const auto layout = rcll::render::fixture::full_layout();
  rcll::render::Scene sc = rcll::render::fixture::full_scene();
  using rcll::render::fixture::robot;
  with_goals(sc, 2, "FILL-CAP", "move");
  rcll::render::FrameOptions o;
  o.steady_labels = steady;
  rcll::render::FrameRenderer fr(o);
  const rcll::render::FieldView v = rcll::render::field_view(o);
  std::vector<bool> above;
  const double x1 = 4.5, y1 = 4.0;  // C_Z55: free floor in the fixture's layout
  for (double dy : {0.5, -0.5})
    for (int k = 0; k <= 20; ++k) {
      sc.ws.robots = {robot(0, 1, x1, y1, 0), robot(0, 2, x1 - 2.0 + 0.2 * k, y1 + dy, 0)};
      sc.ws.nrobots = 2;
      fr.draw(layout, sc);
      const auto& ls = fr.labels();
      const auto& me = ls[ls.size() - 2];  // robot 1's goal box (robot 2's is last)
      above.push_back((me.y0 + me.y1) / 2 < v.py(y1));
      for (std::size_t j = 0; j < ls.size(); ++j) {
        if (j == ls.size() - 2) continue;
        const Box a{me.x0, me.y0, me.x1, me.y1}, b{ls[j].x0, ls[j].y0, ls[j].x1, ls[j].y1};
        EXPECT_DOUBLE_EQ(a.overlap(b), 0.0) << "frame " << above.size() << " '" << ls[j].text << "'";
      }
    }
  return above;
}
int changes(const std::vector<bool>& v, std::size_t from, std::size_t to) {
  int n = 0;
  for (std::size_t i = from + 1; i < to; ++i) n += v[i] != v[i - 1];
  return n;
}
}  // namespace

// Tests FrameOptions::steady_labels on a replay-like sequence. While robot 2 passes above robot 1,
// robot 1's goal box goes below; without steady labels it hops back above once robot 2 has
// passed (2 hops), with them it stays below (1 hop). When robot 2 then passes below, the
// stateless box never moves, the steady one moves once, because its place is covered. Neither
// ever covers another label.
TEST(LabelLayout, SteadyGoalBoxesMoveOnlyWhenCovered) {
  if (!rcll::render::text_available()) GTEST_SKIP() << "labels need FreeType and DejaVuSans";
  const std::vector<bool> free = pass_by(false), steady = pass_by(true);
  ASSERT_EQ(free.size(), 42u);
  ASSERT_EQ(steady.size(), 42u);
  EXPECT_TRUE(free.front() && steady.front()) << "above it, where nothing is";
  EXPECT_EQ(changes(free, 0, 21), 2);
  EXPECT_EQ(changes(steady, 0, 21), 1);
  EXPECT_TRUE(free[20]) << "a frame on its own puts it above again";
  EXPECT_FALSE(steady[20]) << "after the pass above the steady box stays below";
  EXPECT_EQ(changes(free, 20, 42), 0);
  EXPECT_EQ(changes(steady, 20, 42), 1);
  EXPECT_TRUE(steady.back()) << "the pass below moved it back above";
}

// Tests a drawn frame: three robots wait in a row, 0.6 m apart, beside C-BS (where every goal
// box used to go above its robot, over its neighbours'): each goal box covers no other label and
// no machine's labels, every label stays on the field, and machine labels come first.
TEST(LabelLayout, CrowdedFrameLabelsDoNotOverlap) {
  if (!rcll::render::text_available()) GTEST_SKIP() << "labels need FreeType and DejaVuSans";
  const auto layout = rcll::render::fixture::full_layout();
  rcll::render::Scene sc = rcll::render::fixture::full_scene();
  using rcll::render::fixture::robot;
  // C-BS stands in C_Z33 (2.5, 2.5), turned 90 degrees
  sc.ws.robots = {robot(0, 1, 1.9, 1.7, 0), robot(0, 2, 2.5, 1.7, 0), robot(0, 3, 3.1, 1.7, 0)};
  sc.ws.nrobots = 3;
  with_goals(sc, 3, "WAIT-FOR-MPS-PROCESS", "go-wait");
  rcll::render::FrameOptions o;
  rcll::render::FrameRenderer fr(o);
  fr.draw(layout, sc);
  const auto& ls = fr.labels();
  ASSERT_EQ(ls.size(), layout.machines.size() + 3) << "a label per machine, a goal box per robot";
  for (std::size_t i = 0; i < layout.machines.size(); ++i) EXPECT_EQ(ls[i].text, layout.machines[i].name);
  const rcll::render::FieldView v = rcll::render::field_view(o);
  for (std::size_t i = 0; i < ls.size(); ++i) {
    const Box a{ls[i].x0, ls[i].y0, ls[i].x1, ls[i].y1};
    EXPECT_GE(a.x0, v.px(-7.0) - 1e-9) << ls[i].text;
    EXPECT_LE(a.x1, v.px(7.0) + 1e-9) << ls[i].text;
    EXPECT_GE(a.y0, v.py(8.0) - 1e-9) << ls[i].text;
    for (std::size_t j = layout.machines.size(); j < ls.size(); ++j) {
      if (j == i) continue;
      const Box b{ls[j].x0, ls[j].y0, ls[j].x1, ls[j].y1};
      EXPECT_DOUBLE_EQ(a.overlap(b), 0.0) << "'" << ls[i].text << "' #" << i << " and '" << ls[j].text << "' #" << j;
    }
  }
}

// Tests that two machines side by side get labels that do not cover each other (the second one's
// go above it), and that a machine's labels stay where they are when its state line grows from
// IDLE to PROCESSING RETRIEVE CAP (they are placed with a fixed width, so a replay does not see
// them jump).
TEST(LabelLayout, NeighbouringMachinesAndStableMachineLabels) {
  if (!rcll::render::text_available()) GTEST_SKIP() << "labels need FreeType and DejaVuSans";
  rcll::domain::FieldLayout layout;  // C_Z12 and M_Z12: 1 m apart across the centre line
  layout.machines.push_back({"C-CS1", *rcll::domain::zone_from_name("C_Z12"), 90, 0});
  layout.machines.push_back({"M-CS1", *rcll::domain::zone_from_name("M_Z12"), 90, 0});
  rcll::render::Scene sc = rcll::render::fixture::full_scene();
  sc.ws.robots.clear();
  sc.ws.nrobots = 0;
  sc.machines.clear();
  for (const char* n : {"C-CS1", "M-CS1"}) {
    rcll::machine_t m{};
    m.name = n;
    m.state = "IDLE";
    sc.machines[n] = m;
  }
  rcll::render::FrameOptions o;
  rcll::render::FrameRenderer fr(o);
  fr.draw(layout, sc);
  const std::vector<rcll::render::LabelBox> idle = fr.labels();
  ASSERT_EQ(idle.size(), 2u);
  const Box a{idle[0].x0, idle[0].y0, idle[0].x1, idle[0].y1}, b{idle[1].x0, idle[1].y0, idle[1].x1, idle[1].y1};
  EXPECT_DOUBLE_EQ(a.overlap(b), 0.0);
  EXPECT_LT(b.y1, a.y0) << "M-CS1's labels go above its machine, C-CS1's stay below";
  sc.machines["C-CS1"].state = "PROCESSING";
  sc.prepared["C-CS1"] = "RETRIEVE CAP";
  fr.draw(layout, sc);
  const std::vector<rcll::render::LabelBox> busy = fr.labels();
  ASSERT_EQ(busy.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_DOUBLE_EQ(busy[i].y0, idle[i].y0) << busy[i].text;
  EXPECT_GT(busy[0].x1 - busy[0].x0, idle[0].x1 - idle[0].x0) << "the longer state line is wider";
}


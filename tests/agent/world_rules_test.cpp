// The executive's world-model rules outside the goal lifecycle (agent/world_rules.cpp), played
// against the fake refbox/sim: unknown machine outputs, broken machines, the gripper sensor.
#include <gtest/gtest.h>

#include "agent/executive.h"
#include "fact_helper.h"
#include "fake_world.h"

namespace rcll::agent {
namespace {

using test::F;
using test::FakeWorld;

ExecConfig idle_robot() {
  ExecConfig c = test::single_robot_config();
  c.enable_bot = false;  // only NO-PROGRESS: nothing clears or fetches what the rules create
  return c;
}

TEST(WorldRules, UnknownOutputAdoptedAfter20s) {
  FakeWorld w;
  Executive ex(idle_robot());
  w.run(ex, 3.0);
  const double t0 = w.now;
  w.machines["C-CS1"].state = "READY-AT-OUTPUT";
  w.machines["C-CS1"].t_state = t0;
  w.machines["C-CS1"].wp_out = true;
  const Fact unk = F("wp-at(WP-UNK-C-CS1,C-CS1,OUTPUT)");
  w.run(ex, t0 + 19.5);
  EXPECT_FALSE(ex.state().wm.has(unk));
  w.run(ex, t0 + 21.0);
  EXPECT_TRUE(ex.state().wm.has(unk));
  for (Pred p : kColourPreds) EXPECT_FALSE(ex.state().wm.find(p, 0, "WP-UNK-C-CS1")) << to_string(p);  // colours unknown: none
  // the machine is no longer READY-AT-OUTPUT: the unknown piece is forgotten
  w.machines["C-CS1"].state = "IDLE";
  w.machines["C-CS1"].wp_out = false;
  w.run(ex, w.now + 0.3);
  EXPECT_FALSE(ex.state().wm.has(unk));
  EXPECT_FALSE(ex.state().wm.has(F("wp-usable(WP-UNK-C-CS1)")));
}

TEST(WorldRules, BrokenMachineForgetsWhatWasThere) {
  FakeWorld w;
  Executive ex(idle_robot());
  w.run(ex, 3.0);
  FactStore& wm = ex.mutable_state().wm;
  for (const char* k : {"wp-usable(WP-Z)", "wp-base-color(WP-Z,BASE_RED)", "wp-at(WP-Z,C-CS1,INPUT)", "cs-buffered(C-CS1,CAP_GREY)",
                        "reset-mps(C-CS1)", "cs-buffered(C-CS2,CAP_BLACK)"})
    wm.assert_fact(F(k));
  w.machines["C-CS1"].state = "BROKEN";
  w.machines["C-CS1"].t_state = w.now;
  w.run(ex, w.now + 0.3);
  for (const char* k : {"wp-usable(WP-Z)", "wp-base-color(WP-Z,BASE_RED)", "wp-at(WP-Z,C-CS1,INPUT)", "cs-buffered(C-CS1,CAP_GREY)",
                        "reset-mps(C-CS1)"})
    EXPECT_FALSE(ex.state().wm.has(F(k))) << k;
  EXPECT_TRUE(ex.state().wm.has(F("cs-buffered(C-CS2,CAP_BLACK)")));  // another machine's facts stay
}

TEST(WorldRules, GripperSensorWinsAfter3s) {
  FakeWorld w;
  Executive ex(idle_robot());
  w.run(ex, 3.0);
  w.set_holding(1, false);
  FactStore& wm = ex.mutable_state().wm;
  for (const char* k : {"wp-usable(WP-Q)", "wp-base-color(WP-Q,BASE_BLACK)", "holding(R-1,WP-Q)"}) wm.assert_fact(F(k));
  const double t0 = w.now;
  w.run(ex, t0 + 2.5);
  EXPECT_EQ(ex.held_wp(), "WP-Q");  // a mismatch is judged only after 3 s
  w.run(ex, t0 + 3.5);
  EXPECT_EQ(ex.held_wp(), "");
  EXPECT_FALSE(ex.state().wm.has(F("wp-usable(WP-Q)")));
  // an unknown piece in the gripper becomes WP-UNK-R-1
  w.set_holding(1, true);
  w.run(ex, w.now + 3.5);
  EXPECT_EQ(ex.held_wp(), "WP-UNK-R-1");
}

}  // namespace
}  // namespace rcll::agent

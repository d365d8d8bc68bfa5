// Tests of the PDDL domain in the executive's loop (agent/pddl_bridge.h): projection of the
// world into the domain, executability decided by the domain, effects written back, and the
// wait for sensed effects.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "agent/executive.h"
#include "agent/pddl_bridge.h"
#include "fact_helper.h"
#include "fake_world.h"

namespace rcll::agent {
namespace {

using test::FakeWorld;
using Strings = std::vector<std::string>;

Action make(const std::string& name, Params p) {
  Action a;
  a.name = name;
  a.params = std::move(p);
  return a;
}

// An executive that has seen the fake world's machines, orders and ring costs.
struct Loop : ::testing::Test {
  FakeWorld w;
  Executive ex{test::single_robot_config()};
  double t = 0;
  void SetUp() override {
    w.add_order(1, 0, /*RED*/ 1, /*GREY*/ 2);
    w.run(ex, 0.5);
    t = w.now;
  }
  ExecState& st() { return ex.mutable_state(); }
  Ctx ctx() { return Ctx{ex, ex.config(), ex.state(), t, t}; }
  PddlView view(const Action& a, const std::set<pddl::Atom>& priv = {}) {
    return pddl_view(ex.action_model(), a, ctx(), ex.locks(), priv);
  }
  // Applies the domain effects of `a` the way the executive does.
  void apply(const Action& a, std::set<pddl::Atom>& priv) {
    PddlView v = view(a, priv);
    pddl::Effects e = ex.action_model().effects(v.action, v.state);
    write_back(ex.action_model(), v, e, PddlSink{st().wm, st().at_place, st().entered_field, priv});
  }
};

// Tests that a wp-get is judged on the projected state: robot place, workpiece, machine state.
TEST_F(Loop, WpGetDecidedByDomain) {
  st().wm.assert_fact(test::F("wp-usable(WP-1)"));
  st().wm.assert_fact(test::F("wp-base-color(WP-1,BASE_RED)"));
  st().wm.assert_fact(test::F("wp-at(WP-1,C-BS,OUTPUT)"));
  st().refbox.machines["C-BS"].state = domain::MachineState::ReadyAtOutput;
  st().at_place = RobotPlace{"C-BS", "OUTPUT"};
  const Action get = make("wp-get", {{"m", "C-BS"}, {"side", "OUTPUT"}, {"wp", "WP-1"}});
  PddlView v = view(get);
  EXPECT_EQ(v.action.str(), "wp-get(R-1,WP-1,C-BS,OUTPUT)");
  EXPECT_TRUE(v.state.holds("wp-base-color(WP-1,BASE_RED)"));
  EXPECT_TRUE(v.state.holds("wp-ring1-color(WP-1,RING_NONE)"));
  EXPECT_TRUE(v.state.holds("can-hold(R-1)"));
  EXPECT_FALSE(v.state.holds("mps-side-free(C-BS,OUTPUT)"));
  EXPECT_TRUE(v.state.holds("mps-side-free(C-BS,INPUT)"));
  EXPECT_TRUE(ex.not_executable(0, get, t).empty());

  st().refbox.machines["C-BS"].state = domain::MachineState::Idle;
  EXPECT_EQ(ex.not_executable(0, get, t), (Strings{"mps-state(C-BS,READY-AT-OUTPUT)"}));
  st().at_place = RobotPlace{"WAIT-C-BS-OUTPUT", "WAIT"};
  EXPECT_EQ(ex.not_executable(0, get, t), (Strings{"at(R-1,C-BS,OUTPUT)", "mps-state(C-BS,READY-AT-OUTPUT)"}));

  // effects: the robot holds it, the side is free, the colour is kept
  st().at_place = RobotPlace{"C-BS", "OUTPUT"};
  std::set<pddl::Atom> priv;
  apply(get, priv);
  EXPECT_TRUE(st().wm.has(test::F("holding(R-1,WP-1)")));
  EXPECT_FALSE(st().wm.has(test::F("wp-at(WP-1,C-BS,OUTPUT)")));
  EXPECT_TRUE(st().wm.has(test::F("wp-base-color(WP-1,BASE_RED)")));
  EXPECT_EQ(ex.held_wp(), "WP-1");
  // holding now: a second get is refused for want of a free gripper
  st().refbox.machines["C-BS"].state = domain::MachineState::ReadyAtOutput;
  st().wm.assert_fact(test::F("wp-usable(WP-2)"));
  st().wm.assert_fact(test::F("wp-base-color(WP-2,BASE_RED)"));
  st().wm.assert_fact(test::F("wp-at(WP-2,C-BS,OUTPUT)"));
  EXPECT_EQ(ex.not_executable(0, make("wp-get", {{"m", "C-BS"}, {"side", "OUTPUT"}, {"wp", "WP-2"}}), t),
            (Strings{"can-hold(R-1)"}));
}

// Tests a ring mount: the goal's private rs-prepared-color is needed, and the effects move the
// workpiece to the output with its second ring and take the bases off the slide.
TEST_F(Loop, RingMountNeedsPreparedColourAndUpdatesSlide) {
  st().wm.assert_fact(test::F("wp-usable(WP-2)"));
  st().wm.assert_fact(test::F("wp-base-color(WP-2,BASE_BLACK)"));  // BLACK base, GREEN first ring
  st().wm.assert_fact(test::F("wp-ring1-color(WP-2,RING_GREEN)"));
  st().wm.assert_fact(test::F("wp-at(WP-2,C-RS1,INPUT)"));
  st().wm.assert_fact(test::F("rs-filled-with(C-RS1,TWO)"));
  st().refbox.machines["C-RS1"].state = domain::MachineState::ReadyAtOutput;
  ASSERT_EQ(ex.locks().request("C-RS1", t), LockState::Acquired);  // no peers: granted at once
  // BLUE costs one base in the fake world
  const Action mount = make("rs-mount-ring", {{"m", "C-RS1"}, {"wp", "WP-2"}, {"color", "1"}, {"ring-pos", "2"}, {"cost", "1"}});
  EXPECT_EQ(ex.not_executable(7, mount, t), (Strings{"rs-prepared-color(C-RS1,RING_BLUE)"}));
  st().goal_atoms[7] = {pddl::Atom{"rs-prepared-color", {"C-RS1", "RING_BLUE"}}};
  EXPECT_TRUE(ex.not_executable(7, mount, t).empty());
  EXPECT_EQ(view(mount).action.str(), "rs-mount-ring2(C-RS1,WP-2,RING_BLUE,RING_GREEN,TWO,ONE,ONE)");

  apply(mount, st().goal_atoms[7]);
  EXPECT_TRUE(st().wm.has(test::F("wp-base-color(WP-2,BASE_BLACK)")));
  EXPECT_TRUE(st().wm.has(test::F("wp-ring1-color(WP-2,RING_GREEN)")));
  EXPECT_TRUE(st().wm.has(test::F("wp-ring2-color(WP-2,RING_BLUE)")));
  EXPECT_TRUE(st().wm.has(test::F("wp-at(WP-2,C-RS1,OUTPUT)")));
  EXPECT_FALSE(st().wm.has(test::F("wp-at(WP-2,C-RS1,INPUT)")));
  EXPECT_TRUE(st().wm.has(test::F("rs-filled-with(C-RS1,ONE)")));
  EXPECT_FALSE(st().wm.has(test::F("rs-filled-with(C-RS1,TWO)")));
  EXPECT_TRUE(st().goal_atoms[7].empty());  // the prepared colour is used up
  // a third ring on a product whose slide has no base for it
  st().wm.retract(test::F("rs-filled-with(C-RS1,ONE)"));
  st().goal_atoms[8] = {pddl::Atom{"rs-prepared-color", {"C-RS1", "RING_BLUE"}}};
  st().wm.retract(test::F("wp-at(WP-2,C-RS1,OUTPUT)"));
  st().wm.assert_fact(test::F("wp-at(WP-2,C-RS1,INPUT)"));
  const Action third = make("rs-mount-ring", {{"m", "C-RS1"}, {"wp", "WP-2"}, {"color", "1"}, {"ring-pos", "3"}, {"cost", "1"}});
  EXPECT_EQ(ex.not_executable(8, third, t), (Strings{"rs-sub(ZERO,ONE,ZERO)"}));
}

// Tests the slide: a base goes onto it (the workpiece is used up) until it holds three.
TEST_F(Loop, SlideCountsToThree) {
  st().wm.assert_fact(test::F("wp-usable(WP-3)"));
  st().wm.assert_fact(test::F("wp-base-color(WP-3,BASE_SILVER)"));
  st().wm.assert_fact(test::F("holding(R-1,WP-3)"));
  st().at_place = RobotPlace{"C-RS2", "INPUT"};
  const Action slide = make("wp-put-slide-cc", {{"m", "C-RS2"}, {"wp", "WP-3"}});
  EXPECT_EQ(view(slide).action.str(), "wp-put-slide-cc(R-1,WP-3,C-RS2,ZERO,ONE)");
  std::set<pddl::Atom> priv;
  apply(slide, priv);
  EXPECT_FALSE(st().wm.has(test::F("wp-usable(WP-3)")));
  EXPECT_FALSE(st().wm.has(test::F("holding(R-1,WP-3)")));
  EXPECT_FALSE(st().wm.has(test::F("wp-base-color(WP-3,BASE_SILVER)")));
  EXPECT_TRUE(st().wm.has(test::F("rs-filled-with(C-RS2,ONE)")));
  st().wm.retract(test::F("rs-filled-with(C-RS2,ONE)"));
  st().wm.assert_fact(test::F("rs-filled-with(C-RS2,THREE)"));
  st().wm.assert_fact(test::F("wp-usable(WP-4)"));
  st().wm.assert_fact(test::F("holding(R-1,WP-4)"));
  EXPECT_EQ(ex.not_executable(0, make("wp-put-slide-cc", {{"m", "C-RS2"}, {"wp", "WP-4"}}), t), (Strings{"rs-inc(THREE,NA)"}));
  st().refbox.machines["C-RS2"].state = domain::MachineState::Broken;
  EXPECT_EQ(ex.not_executable(0, make("wp-put-slide-cc", {{"m", "C-RS2"}, {"wp", "WP-4"}}), t),
            (Strings{"!mps-state(C-RS2,BROKEN)", "rs-inc(THREE,NA)"}));
}

// Tests a shelf pick: the carrier of the chosen slot is the action's, it leaves the shelf and
// is held with a CLEAR base and the shelf's cap colour.
TEST_F(Loop, ShelfPickTakesTheSlot) {
  st().at_place = RobotPlace{"C-CS1", "INPUT"};
  const Action pick = make("wp-get-shelf", {{"m", "C-CS1"}, {"slot", "1"}, {"wp", "CC-X"}, {"color", "2"}});
  PddlView v = view(pick);
  EXPECT_EQ(v.action.str(), "wp-get-shelf(R-1,CC-X,C-CS1,MIDDLE)");
  EXPECT_TRUE(v.state.holds("wp-on-shelf(CC-X,C-CS1,MIDDLE)"));
  EXPECT_TRUE(v.state.holds("wp-on-shelf(CC-C-CS1-0,C-CS1,LEFT)"));
  EXPECT_TRUE(ex.not_executable(0, pick, t).empty());
  std::set<pddl::Atom> priv;
  apply(pick, priv);
  EXPECT_TRUE(st().wm.has(test::F("spot-free(C-CS1,MIDDLE)")));
  EXPECT_FALSE(st().wm.has(test::F("spot-free(C-CS1,LEFT)")));
  EXPECT_TRUE(st().wm.has(test::F("holding(R-1,CC-X)")));
  EXPECT_TRUE(st().wm.has(test::F("wp-base-color(CC-X,BASE_CLEAR)")));
  EXPECT_TRUE(st().wm.has(test::F("wp-cap-color(CC-X,CAP_GREY)")));
  EXPECT_EQ(ex.not_executable(0, make("wp-get-shelf", {{"m", "C-CS1"}, {"slot", "1"}, {"wp", "CC-Y"}, {"color", "2"}}), t),
            (Strings{"can-hold(R-1)", "wp-on-shelf(CC-Y,C-CS1,MIDDLE)"}));
}

// Tests that an action the domain cannot ground is refused with the reason, not run.
TEST_F(Loop, UngroundableActionIsNotExecutable) {
  const Strings why = ex.not_executable(0, make("prepare-bs", {{"m", "C-BS"}, {"side", "INPUT"}, {"color", "9"}}), t);
  ASSERT_EQ(why.size(), 1u);
  EXPECT_NE(why[0].find("base colour 9"), std::string::npos) << why[0];
}

std::vector<nlohmann::json> actions_named(const FakeWorld& w, const std::string& name) {
  std::vector<nlohmann::json> v;
  for (const auto& r : w.reports)
    if (r.section == "actions") {
      auto j = nlohmann::json::parse(r.json);
      if (j["name"] == name) v.push_back(j);
    }
  return v;
}

// Tests the sensed-effects wait: reset-mps is FINAL only once the refbox reports the machine
// BROKEN; it resends the reset meanwhile and fails after 30 s if the machine never breaks.
TEST(PddlSensed, ResetWaitsForBrokenMachine) {
  for (bool ignore : {false, true}) {
    FakeWorld w;
    w.ignore_resets = ignore;
    Executive ex(test::single_robot_config());
    w.run(ex, 0.5);
    ex.mutable_state().wm.assert_fact(test::F("reset-mps(C-CS2)"));
    w.run(ex, 60);
    int sent = 0;
    for (const auto& r : w.reset_log) sent += r.machine == "C-CS2";
    auto rec = actions_named(w, "reset-mps");
    ASSERT_FALSE(rec.empty()) << "ignore=" << ignore;
    if (!ignore) {
      EXPECT_EQ(rec[0]["outcome"], "FINAL");
      EXPECT_EQ(sent, 1);
      EXPECT_LT(rec[0]["end"].get<double>() - rec[0]["start"].get<double>(), 0.5);
    } else {
      EXPECT_EQ(rec[0]["outcome"], "FAILED");
      EXPECT_EQ(rec[0]["reason"], "SENSED-EFFECTS-TIMEOUT mps-state(C-CS2,BROKEN)");
      const double waited = rec[0]["end"].get<double>() - rec[0]["start"].get<double>();
      EXPECT_GT(waited, 30.0);
      EXPECT_LT(waited, 31.0);
      EXPECT_GE(sent, 29);  // resent every second while waiting
    }
  }
}

}  // namespace
}  // namespace rcll::agent

namespace rcll::agent {
namespace {

// Tests that an order vanishing from ORDER_INFO while its delivery runs does not stop the
// executive: the fulfill-order of an unknown order is not executable (with the reason), and
// the DELIVER goal ends instead of hanging.
TEST(PddlSensed, VanishedOrderDoesNotStopTheExecutive) {
  test::FakeWorld w;
  w.add_order(1, 0, 1, 2);
  Executive ex(test::single_robot_config());
  bool removed = false;
  for (int i = 0; i < 4000 && !removed; ++i) {
    w.run(ex, w.now + 0.1);
    if (w.machines["C-DS"].state == "PROCESSING") {
      w.orders.clear();  // the refbox no longer lists it
      removed = true;
    }
  }
  ASSERT_TRUE(removed) << "no delivery reached the DS";
  Action f;
  f.name = "fulfill-order";
  f.params = {{"m", "C-DS"}, {"order", "1"}, {"wp", "X"}, {"complexity", "0"}};
  EXPECT_NO_THROW(w.run(ex, w.now + 0.2));
  const auto why = ex.not_executable(0, f, w.now);
  ASSERT_FALSE(why.empty());
  EXPECT_NE(why[0].find("order 1 is unknown"), std::string::npos) << why[0];
  EXPECT_NO_THROW(w.run(ex, w.now + 120));
  bool deliver_ended = false;
  for (const auto& r : w.reports)
    if (r.section == "goals") {
      auto j = nlohmann::json::parse(r.json);
      deliver_ended |= j["class"] == "DELIVER";
    }
  EXPECT_TRUE(deliver_ended);
}

}  // namespace
}  // namespace rcll::agent

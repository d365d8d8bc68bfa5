// Tests of the executive through its step function against a fake refbox/sim (fake_world.h).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <iostream>

#include "agent/executive.h"
#include "agent/plan_library.h"
#include "fact_helper.h"
#include "fake_world.h"

namespace rcll::agent {
namespace {

using test::FakeWorld;

std::vector<nlohmann::json> records(const FakeWorld& w, const std::string& section) {
  std::vector<nlohmann::json> v;
  for (const auto& r : w.reports)
    if (r.section == section) v.push_back(nlohmann::json::parse(r.json));
  return v;
}

bool has_goal(const FakeWorld& w, const std::string& cls, const std::string& outcome, const std::string& reason_prefix = "") {
  for (const auto& j : records(w, "goals"))
    if (j["class"] == cls && j["outcome"] == outcome &&
        j["reason"].get<std::string>().rfind(reason_prefix, 0) == 0)
      return true;
  return false;
}

// Tests that the robot sends a beacon about every second with a growing sequence number.
TEST(Executive, BeaconEverySecond) {
  FakeWorld w;
  Executive ex(test::single_robot_config());
  w.run(ex, 10.0);
  ASSERT_GE(w.beacons.size(), 9u);
  ASSERT_LE(w.beacons.size(), 11u);
  for (std::size_t i = 1; i < w.beacons.size(); ++i) EXPECT_EQ(w.beacons[i].seq, w.beacons[i - 1].seq + 1);
  EXPECT_EQ(w.beacons[0].peer_name, "R-1");
  EXPECT_EQ(w.beacons[0].team_name, "Carologistics");
}

// Tests that ENTER-FIELD is the first skill and that robot 2 waits 10 s before it.
TEST(Executive, EnterFieldFirstWithRobotDelay) {
  FakeWorld w;
  ExecConfig c = test::single_robot_config();
  c.robot = 2;
  Executive ex(c);
  w.run(ex, 9.5);
  EXPECT_EQ(w.skill_log.size(), 0u);
  w.run(ex, 12.0);
  ASSERT_GE(w.skill_log.size(), 1u);
  EXPECT_EQ(w.skill_log[0].skill, skill_command_t::ENTER_FIELD);
  EXPECT_EQ(w.skill_log[0].robot, 2);
  EXPECT_TRUE(ex.state().entered_field);
}

// Tests that one robot fills a CS with a cap, fetches a base, mounts the cap and delivers a C0 order.
TEST(Executive, SingleRobotDeliversC0) {
  FakeWorld w;
  w.add_order(1, 0, /*base RED*/ 1, /*cap GREY*/ 2);
  Executive ex(test::single_robot_config());
  for (int i = 0; i < 4000 && w.delivered(1) == 0; ++i) w.run(ex, w.now + 0.1);
  if (w.delivered(1) == 0)
    for (const auto& r : w.reports) std::cerr << r.section << " " << r.json << "\n";
  ASSERT_EQ(w.delivered(1), 1) << "no delivery by t=" << w.now;
  EXPECT_LT(w.now, 300.0);
  w.run(ex, w.now + 10);
  // the machine sequence of a C0: retrieve cap at CS1, base at BS, mount cap, deliver
  std::vector<std::string> seq;
  for (const auto& p : w.prepare_log) {
    if (p.machine == "C-CS2") continue;  // the other CS is filled with its black cap meanwhile
    std::string s = p.machine;
    if (p.machine == "C-CS1") s += p.cs_operation == prepare_machine_t::CS_RETRIEVE_CAP ? ":RETRIEVE" : ":MOUNT";
    if (seq.empty() || seq.back() != s) seq.push_back(s);
  }
  std::vector<std::string> want{"C-CS1:RETRIEVE", "C-BS", "C-CS1:MOUNT", "C-DS"};
  seq.resize(std::min<std::size_t>(seq.size(), 4));
  EXPECT_EQ(seq, want);
  for (const auto& p : w.prepare_log)
    if (p.machine == "C-DS") {
      EXPECT_EQ(p.ds_order_id, 1);
    }
  EXPECT_TRUE(has_goal(w, "FILL-CAP", "COMPLETED"));
  EXPECT_TRUE(has_goal(w, "PRODUCE-C0", "COMPLETED"));
  EXPECT_TRUE(has_goal(w, "DELIVER", "COMPLETED"));
  EXPECT_TRUE(has_goal(w, "PROCESS-MPS", "COMPLETED"));
  EXPECT_TRUE(has_goal(w, "CLEAR-MPS", "COMPLETED"));      // the capless carrier
  EXPECT_TRUE(has_goal(w, "DISCARD-UNKNOWN", "COMPLETED"));
}

// Tests that goal and action records carry the keys report.json needs.
TEST(Executive, RecordsGoalsAndActions) {
  FakeWorld w;
  w.add_order(1, 0, 1, 2);
  Executive ex(test::single_robot_config());
  w.run(ex, 60.0);
  auto goals = records(w, "goals");
  auto actions = records(w, "actions");
  ASSERT_FALSE(goals.empty());
  ASSERT_FALSE(actions.empty());
  for (const char* k : {"robot", "class", "params", "start", "end", "outcome", "reason"}) EXPECT_TRUE(goals[0].contains(k)) << k;
  for (const char* k : {"robot", "name", "params", "start", "end", "outcome", "reason"}) EXPECT_TRUE(actions[0].contains(k)) << k;
  EXPECT_EQ(goals[0]["robot"], "C-R1");
  EXPECT_EQ(goals[0]["class"], "ENTER-FIELD");
  bool entered = false;
  for (const auto& a : actions) entered |= a["name"] == "enter-field" && a["outcome"] == "FINAL";
  EXPECT_TRUE(entered);
  EXPECT_LE(goals[0]["start"].get<double>(), goals[0]["end"].get<double>());
}

// Tests that a failed wp-get is retried twice (three attempts) and the product still gets delivered.
TEST(Executive, WpGetRetriedTwice) {
  FakeWorld w;
  w.add_order(1, 0, 1, 2);
  w.fail_next[skill_command_t::GET_FROM_CONVEYOR] = 2;
  Executive ex(test::single_robot_config());
  for (int i = 0; i < 4000 && w.delivered(1) == 0; ++i) w.run(ex, w.now + 0.1);
  EXPECT_EQ(w.delivered(1), 1);
  EXPECT_TRUE(w.reset_log.empty());
  int failed_gets = 0;
  for (const auto& a : records(w, "actions")) failed_gets += a["name"] == "wp-get" && a["outcome"] == "FAILED";
  EXPECT_EQ(failed_gets, 0);  // the retries are inside one action
}

// The go-waits a robot sent before its first move to a machine side (the first plan's S(m, s):
// go-wait to the side's waiting point, location-lock, move), and whether that move went out.
std::pair<int, bool> go_waits_before_first_side_move(FakeWorld& w, int8_t error, int failures) {
  w.add_order(1, 0, 1, 2);
  w.fail_next[skill_command_t::MOVE_TO_POINT] = failures;
  w.fail_error[skill_command_t::MOVE_TO_POINT] = error;
  Executive ex(test::single_robot_config());
  w.run(ex, 120.0);
  int n = 0;
  for (const auto& c : w.skill_log) {
    if (c.skill == skill_command_t::MOVE_TO_MACHINE) return {n, true};
    n += c.skill == skill_command_t::MOVE_TO_POINT;
  }
  return {n, false};
}

// Tests that a go-wait to the waiting point of a side the plan locks next is tried again (three
// times) when it failed in passing (unreachable for now, an injected move failure): a robot that
// waited for the lock where it had stopped stood on the lock holder's way in (robocup-2019 seed
// 11: 90 s until the holder's move timed out). A go-wait that failed because the way was blocked
// for the whole move timeout, or that still fails after the retries, is accepted as before:
// the plan goes on from where the robot stands.
TEST(Executive, GoWaitBeforeALocationLockIsTriedAgain) {
  {
    FakeWorld w;
    auto [n, moved] = go_waits_before_first_side_move(w, skill_status_t::ERR_UNREACHABLE, 2);
    EXPECT_EQ(n, 3);  // failed, failed, arrived
    EXPECT_TRUE(moved);
  }
  {
    FakeWorld w;
    auto [n, moved] = go_waits_before_first_side_move(w, skill_status_t::ERR_MOVE_FAILED, 10);
    EXPECT_EQ(n, 4);  // the go-wait and three retries, then accepted
    EXPECT_TRUE(moved);
  }
  {
    FakeWorld w;
    auto [n, moved] = go_waits_before_first_side_move(w, skill_status_t::ERR_MOVE_TIMEOUT, 1);
    EXPECT_EQ(n, 1);  // blocked for 90 s: trying again would repeat it
    EXPECT_TRUE(moved);
  }
}

// Tests that a wp-get failing three times fails the goal and leads to RESET-MPS of that machine.
TEST(Executive, WpGetExhaustedResetsMachine) {
  FakeWorld w;
  w.add_order(1, 0, 1, 2);
  w.fail_next[skill_command_t::GET_FROM_CONVEYOR] = 3;
  Executive ex(test::single_robot_config());
  w.run(ex, 200.0);
  EXPECT_TRUE(has_goal(w, "CLEAR-MPS", "FAILED", "wp-get"));
  ASSERT_FALSE(w.reset_log.empty());
  EXPECT_EQ(w.reset_log[0].machine.substr(0, 4), "C-CS");  // where the capless carrier was
  EXPECT_TRUE(has_goal(w, "RESET-MPS", "COMPLETED"));
}

// Tests that a get which failed for good because the piece left the output (the refbox shows
// the machine emptied: READY-AT-OUTPUT -> WAIT-IDLE -> IDLE while the get is retried) makes the
// team forget the piece instead of believing it there for the rest of the game: no reset, the
// machine's output is free again and the machine is used again.
TEST(Executive, GetOfAPieceThatLeftTheOutputForgetsIt) {
  FakeWorld w;
  w.add_order(1, 0, 1, 2);
  w.fail_next[skill_command_t::GET_FROM_CONVEYOR] = 1;
  Executive ex(test::single_robot_config());
  std::string cs;  // where the first get failed: its carrier falls off the conveyor
  while (w.now < 400.0 && w.delivered(1) == 0) {
    w.run(ex, w.now + 0.1);
    if (cs.empty() && w.fail_next[skill_command_t::GET_FROM_CONVEYOR] == 0) {
      for (const auto& c : w.skill_log)
        if (c.skill == skill_command_t::GET_FROM_CONVEYOR) cs = c.machine;
      ASSERT_EQ(cs.substr(0, 4), "C-CS");
      test::FakeMachine& m = w.machines[cs];
      m.wp_out = false;
      m.state = "WAIT-IDLE";  // the refbox's view of an output emptied
      m.t_state = w.now;
    }
  }
  ASSERT_FALSE(cs.empty());
  EXPECT_TRUE(has_goal(w, "CLEAR-MPS", "FAILED", "wp-get NOT-EXECUTABLE"));
  EXPECT_TRUE(w.reset_log.empty());  // the machine is fine: only the belief was wrong
  for (const auto& f : ex.state().wm.query(Pred::WpAt)) EXPECT_FALSE(f.is(1, cs) && f.is(2, domain::Side::Output)) << f.key();
  EXPECT_EQ(w.delivered(1), 1);  // the cap station served the order after all
}

// Tests that a prepare the refbox ignores is resent every 3 s and aborted after 30 s.
TEST(Executive, PrepareResentAndTimesOut) {
  FakeWorld w;
  w.add_order(1, 0, 1, 2);
  w.ignore_prepares = true;
  Executive ex(test::single_robot_config());
  w.run(ex, 120.0);
  ASSERT_TRUE(has_goal(w, "PROCESS-MPS", "FAILED", "prepare-cs PREPARE-TIMEOUT"));
  // first prepare and its resends within one 30 s window
  int n = 0;
  double first = -1;
  for (const auto& r : records(w, "actions"))
    if (r["name"] == "prepare-cs" && first < 0) first = r["start"].get<double>();
  for (const auto& p : w.prepare_log) n += p.machine == "C-CS1";
  EXPECT_GE(n, 10);
  EXPECT_GT(first, 0);
}

// Tests that a goal whose machine breaks is aborted with MACHINE-BROKEN.
TEST(Executive, BrokenMachineAbortsGoal) {
  FakeWorld w;
  w.add_order(1, 0, 1, 2);
  Executive ex(test::single_robot_config());
  // run until a FILL-CAP is under way, then break its CS
  std::string cs;
  for (int i = 0; i < 600 && cs.empty(); ++i) {
    w.run(ex, w.now + 0.1);
    for (const auto& [id, g] : ex.state().goals.goals())
      if (g.cls == "FILL-CAP" && g.mode == GoalMode::Dispatched) cs = g.params.at("mps");
  }
  ASSERT_FALSE(cs.empty());
  w.machines[cs].state = "BROKEN";
  w.machines[cs].t_state = w.now;
  w.run(ex, w.now + 3.0);
  EXPECT_TRUE(has_goal(w, "FILL-CAP", "FAILED", "MACHINE-BROKEN " + cs));
}

// A team mutex service that grants nothing but "C-" resources and plain locks until told to,
// and records what was released: a location lock stays pending for as long as the test likes.
class PendingLocationLocks : public LockService {
 public:
  LockState request(const std::string& name, double) override {
    auto& s = st_[name];
    if (s == LockState::None) s = name.rfind("loc:", 0) == 0 && !grant_locations ? LockState::Pending : LockState::Acquired;
    return s;
  }
  LockState state(const std::string& name) const override {
    auto it = st_.find(name);
    return it == st_.end() ? LockState::None : it->second;
  }
  void release(const std::string& name, double) override {
    released.push_back(name);
    st_.erase(name);
  }
  bool held_by_other(const std::string&) const override { return false; }
  void expire(double, double) override {}
  void step(const std::vector<mutex_t>&, double, std::vector<mutex_t>&) override {
    if (grant_locations)
      for (auto& [n, s] : st_)
        if (s == LockState::Pending) s = LockState::Acquired;
  }
  void flush() override { st_.clear(); }
  bool grant_locations = false;  // pending location locks are granted at the next step
  std::vector<std::string> released;

 private:
  std::map<std::string, LockState> st_;
};

// Tests that a goal failing while its location lock is still being asked for (the machine broke
// meanwhile) withdraws the request: a grant that came later used to be held, and renewed, by no
// plan at all, keeping every teammate off that machine side for the rest of the game (seen on the
// bench: two robots waited 7 and 9 minutes at a base station side).
TEST(Executive, FailedGoalWithdrawsItsPendingLocationLock) {
  FakeWorld w;
  w.add_order(1, 0, 1, 2);
  auto owned = std::make_unique<PendingLocationLocks>();
  PendingLocationLocks* locks = owned.get();
  Executive ex(test::single_robot_config(), std::move(owned));
  std::string m, side;
  int goal = 0;
  for (int i = 0; i < 1200 && m.empty(); ++i) {
    w.run(ex, w.now + 0.1);
    for (const auto& [id, g] : ex.state().goals.goals()) {
      if (g.mode != GoalMode::Dispatched) continue;
      auto pit = ex.state().plans.find(id);
      if (pit == ex.state().plans.end()) continue;
      for (const auto& a : pit->second)
        if (a.name == "location-lock" && a.state == ActionState::Running && a.params.at("m").rfind("C-", 0) == 0 &&
            domain::is_machine_name(a.params.at("m"))) {
          m = a.params.at("m");
          side = a.params.at("side");
          goal = id;
        }
    }
  }
  ASSERT_FALSE(m.empty()) << "no location lock was asked for";
  const std::string name = "loc:" + m + "-" + side;
  w.machines[m].state = "BROKEN";
  w.machines[m].t_state = w.now;
  w.run(ex, w.now + 3.0);
  const Goal* g = ex.state().goals.find(goal);
  ASSERT_TRUE(g == nullptr || g->outcome == GoalOutcome::Failed) << "the goal did not fail";
  EXPECT_NE(std::find(locks->released.begin(), locks->released.end(), name), locks->released.end())
      << name << " was not withdrawn when its goal failed";
}

// Tests that no new action starts while the game is paused, and work resumes afterwards.
TEST(Executive, PauseStopsNewActions) {
  FakeWorld w;
  w.add_order(1, 0, 1, 2);
  Executive ex(test::single_robot_config());
  w.run(ex, 5.0);
  w.game_state = game_state_t::STATE_PAUSED;
  w.run(ex, 7.0);
  const std::size_t n = w.skill_log.size();
  w.run(ex, 30.0);
  EXPECT_EQ(w.skill_log.size(), n);
  w.game_state = game_state_t::STATE_RUNNING;
  w.run(ex, 40.0);
  EXPECT_GT(w.skill_log.size(), n);
}

// Tests that a skill the sim never starts fails after 5 s (SKILL-NOT-STARTED).
TEST(Executive, SkillStartTimeout) {
  FakeWorld w;
  Executive ex(test::single_robot_config());
  double now = 0;
  for (; now < 8.0; now += 0.1) {
    Inputs in = w.inputs();
    in.skill_status.clear();  // the sim says nothing
    Outputs o = ex.step(in, now);
    for (auto& r : o.reports) w.reports.push_back(r);
  }
  bool found = false;
  for (const auto& a : records(w, "actions")) found |= a["name"] == "enter-field" && a["reason"] == "SKILL-NOT-STARTED";
  EXPECT_TRUE(found);
  // a failed enter-field counts as entered (as in the 2019 agent)
  EXPECT_TRUE(ex.state().entered_field);
}

// Tests that a wp-put at a machine that never frees its input times out after 30 s.
TEST(Executive, PendingActionTimesOut) {
  FakeWorld w;
  Executive ex(test::single_robot_config());
  ExecState& st = ex.mutable_state();
  w.run(ex, 3.0);
  // the robot holds a workpiece and the DS input is occupied: DISCARD is fine, put is not
  st.wm.assert_fact(test::F("wp-usable(WPX)"));
  st.wm.assert_fact(test::F("wp-base-color(WPX,BASE_RED)"));
  st.wm.assert_fact(test::F("wp-cap-color(WPX,CAP_GREY)"));
  st.wm.assert_fact(test::F("holding(R-1,WPX)"));
  st.wm.assert_fact(test::F("wp-order(WPX,1)"));
  st.wm.assert_fact(test::F("wp-at(WPY,C-DS,INPUT)"));
  st.wm.assert_fact(test::F("wp-usable(WPY)"));
  w.add_order(1, 0, 1, 2);
  w.machines["C-DS"].state = "IDLE";
  w.run(ex, 80.0);
  EXPECT_TRUE(has_goal(w, "DELIVER", "FAILED", "wp-put NOT-EXECUTABLE"));
  // the put waited its 30 s (kActionTimeout; the DS is IDLE, so not the 120 s of a busy
  // machine) and failed on the first tick after them
  int puts = 0;
  for (const auto& j : records(w, "actions")) {
    if (j["name"] != "wp-put" || j["params"]["m"] != "C-DS") continue;
    ++puts;
    EXPECT_EQ(j["outcome"], "FAILED");
    EXPECT_EQ(j["reason"].get<std::string>().rfind("NOT-EXECUTABLE mps-side-free(C-DS,INPUT)", 0), 0u) << j["reason"];
    const double waited = j["end"].get<double>() - j["start"].get<double>();
    EXPECT_GT(waited, 30.0);
    EXPECT_LE(waited, 30.0 + 0.1 + 1e-6);
  }
  EXPECT_EQ(puts, 1);
}

// Tests that a product finished before its delivery window waits at the DS and is delivered inside it.
TEST(Executive, DeliveryWaitsForWindow) {
  FakeWorld w;
  order_t& o = w.add_order(1, 0, 1, 2);
  o.delivery_period_begin = 110;
  o.delivery_period_end = 300;
  Executive ex(test::single_robot_config());
  for (int i = 0; i < 4000 && w.delivered(1) == 0; ++i) w.run(ex, w.now + 0.1);
  ASSERT_EQ(w.delivered(1), 1);
  for (std::size_t i = 0; i < w.prepare_log.size(); ++i)
    if (w.prepare_log[i].machine == "C-DS") {
      EXPECT_GE(w.prepare_times[i], 109.0);
    }
  EXPECT_FALSE(has_goal(w, "DELIVER", "FAILED"));
}

// Tests that a held product of an open order is not discarded at once when nothing can use it.
TEST(Executive, KeepsHeldProductBeforeDiscarding) {
  FakeWorld w;
  w.add_order(4, 2, 1, 2, {1, 3});
  Executive ex(test::single_robot_config());
  w.run(ex, 3.0);
  ExecState& st = ex.mutable_state();
  st.wm.assert_fact(test::F("wp-usable(WPX)"));
  st.wm.assert_fact(test::F("wp-base-color(WPX,BASE_RED)"));
  st.wm.assert_fact(test::F("wp-ring1-color(WPX,RING_BLUE)"));
  st.wm.assert_fact(test::F("holding(R-1,WPX)"));
  st.wm.assert_fact(test::F("wp-order(WPX,4)"));
  w.set_holding(1, true);
  w.machines["C-RS2"].state = "BROKEN";  // the RS of ring 2 cannot take it
  w.machines["C-RS2"].t_state = 1e9;
  w.run(ex, 60.0);
  EXPECT_FALSE(has_goal(w, "DISCARD-UNKNOWN", "COMPLETED"));
  w.run(ex, 120.0);
  EXPECT_TRUE(has_goal(w, "DISCARD-UNKNOWN", "COMPLETED"));
}

// Tests that a machine left READY-AT-OUTPUT with no workpiece anyone knows of gets cleared.
TEST(Executive, ClearsUnknownWorkpieceAtStuckMachine) {
  FakeWorld w;
  Executive ex(test::single_robot_config());
  w.machines["C-BS"].state = "READY-AT-OUTPUT";
  w.machines["C-BS"].wp_out = true;
  w.run(ex, 60.0);
  EXPECT_TRUE(has_goal(w, "CLEAR-MPS", "COMPLETED"));
  EXPECT_EQ(w.machines["C-BS"].state, "IDLE");
}

// Tests that the gripper sensor wins over the world model: a piece the model does not know
// becomes WP-UNK-R-1 and is discarded; a piece the model thinks held while the gripper is empty
// is forgotten (no goal keeps waiting for it).
TEST(Executive, GripperSensorReconcilesWorldModel) {
  {
    FakeWorld w;
    ExecConfig c = test::single_robot_config();
    c.enable_bot = false;  // nothing but NO-PROGRESS: the robot fetches nothing itself
    Executive ex(c);
    w.run(ex, 3.0);
    w.set_holding(1, true);
    w.run(ex, 30.0);
    EXPECT_TRUE(has_goal(w, "DISCARD-UNKNOWN", "COMPLETED"));
    bool discarded_unknown = false;
    for (const auto& j : records(w, "goals"))
      discarded_unknown |= j["class"] == "DISCARD-UNKNOWN" && j["params"]["wp"] == "WP-UNK-R-1";
    EXPECT_TRUE(discarded_unknown);
    EXPECT_EQ(w.count_skill(skill_command_t::DISCARD), 1);
  }
  {
    FakeWorld w;
    ExecConfig c = test::single_robot_config();
    c.enable_bot = false;  // nothing but NO-PROGRESS: the robot fetches nothing itself
    Executive ex(c);
    w.run(ex, 3.0);
    ex.mutable_state().wm.assert_fact(test::F("wp-usable(WPY)"));
    ex.mutable_state().wm.assert_fact(test::F("wp-base-color(WPY,BASE_RED)"));
    ex.mutable_state().wm.assert_fact(test::F("holding(R-1,WPY)"));
    w.run(ex, 4.0);
    EXPECT_EQ(ex.held_wp(), "WPY");  // not yet: the sensor gets 3 s
    w.run(ex, 8.0);
    EXPECT_EQ(ex.held_wp(), "");
    EXPECT_FALSE(ex.state().wm.has(test::F("wp-usable(WPY)")));
  }
}

// Tests that a robot out of order (sim outage) gives up production goals that need it to move,
// takes no new ones while out, and produces again once it is back.
TEST(Executive, InactiveRobotGivesUpProductionGoals) {
  FakeWorld w;
  w.add_order(1, 0, 1, 2);
  Executive ex(test::single_robot_config());
  w.run(ex, 8.0);
  w.set_active(1, false);
  w.run(ex, 40.0);
  bool aborted = false;
  for (const auto& j : records(w, "goals")) aborted |= j["outcome"] == "FAILED" && j["reason"] == "ROBOT-INACTIVE";
  EXPECT_TRUE(aborted);
  const std::size_t skills = w.skill_log.size();
  w.run(ex, 100.0);
  EXPECT_EQ(w.skill_log.size(), skills) << "no skills while the robot is out";
  for (const auto& [id, g] : ex.state().goals.goals())
    if (g.sub == SubType::Simple && g.mode == GoalMode::Dispatched) {
      EXPECT_FALSE(is_production_critical_class(g.cls)) << g.cls;
    }
  w.set_active(1, true);
  for (int i = 0; i < 4000 && w.delivered(1) == 0; ++i) w.run(ex, w.now + 0.1);
  EXPECT_EQ(w.delivered(1), 1);
}

// Tests that a machine process that does not finish (the machine shows PROCESSING for 45 s,
// about twice the longest process) fails as MACHINE-STUCK and the machine gets reset, rather
// than waiting for the refbox to break it at 90 s.
TEST(Executive, StuckMachineIsResetAfter45s) {
  FakeWorld w;
  w.add_order(1, 0, 1, 2);
  w.process_time = 1e6;  // nothing ever finishes
  Executive ex(test::single_robot_config());
  w.run(ex, 200.0);
  bool stuck = false;
  for (const auto& j : records(w, "actions"))
    if (j["outcome"] == "FAILED" && j["reason"] == "MACHINE-STUCK PROCESSING") {
      stuck = true;
      const double waited = j["end"].get<double>() - j["start"].get<double>();
      EXPECT_GT(waited, 45.0);
      EXPECT_LT(waited, 48.0);
    }
  EXPECT_TRUE(stuck);
  EXPECT_FALSE(w.reset_log.empty());
  EXPECT_TRUE(has_goal(w, "RESET-MPS", "COMPLETED"));
}

// Tests EXPLORATION: after entering the field the robot explores its look-outs, reports every
// own machine it has seen with the zone and rotation it saw, and stops once all are found.
TEST(Executive, ExplorationFindsAndReportsMachines) {
  FakeWorld w;
  w.phase = game_state_t::PHASE_EXPLORATION;
  Executive ex(test::single_robot_config());  // alone: all 24 look-outs are its own
  w.run(ex, 180.0);
  std::map<std::string, std::pair<int, int>> reported;
  for (const auto& r : w.machine_reports) {
    EXPECT_EQ(r.team, 0);
    for (int i = 0; i < r.nentries; ++i) reported[r.machine[i]] = {r.zone[i], r.rotation[i]};
  }
  ASSERT_EQ(reported.size(), w.machines.size());
  for (const auto& [n, m] : w.machines) {
    EXPECT_EQ(reported[n].first, m.zone) << n;
    EXPECT_EQ(reported[n].second, m.rotation) << n;
  }
  EXPECT_LT(w.count_skill(skill_command_t::EXPLORE), 24) << "stops once every own machine is found";
  // what the refbox has on record (MACHINE_REPORT_INFO) is not sent again
  std::map<std::string, int> sent;
  for (const auto& r : w.machine_reports)
    for (const auto& m : r.machine) ++sent[m];
  for (const auto& [m, n] : sent) EXPECT_EQ(n, 1) << m;
  EXPECT_TRUE(has_goal(w, "EXPLORATION", "COMPLETED"));
  EXPECT_EQ(w.count_skill(skill_command_t::GET_FROM_SHELF), 0) << "no production in EXPLORATION";
}

// Tests the look-outs: split without overlap among the robots, 24 in all, each team starting
// on its own half.
TEST(PlanLibrary, ExplorationZonesCoverTheField) {
  std::set<std::string> all;
  for (int r = 1; r <= 3; ++r) {
    auto z = exploration_zones(domain::Team::Cyan, r, 3);
    EXPECT_EQ(z.size(), 8u);
    for (const auto& x : z) EXPECT_TRUE(all.insert(x).second) << x;
  }
  EXPECT_EQ(all.size(), 24u);
  EXPECT_EQ(exploration_zones(domain::Team::Cyan, 1, 3).front().substr(0, 2), "C_");
  EXPECT_EQ(exploration_zones(domain::Team::Magenta, 1, 3).front().substr(0, 2), "M_");
  for (double x = -6.9; x < 7; x += 0.25)
    for (double y = 0.1; y < 8; y += 0.25) {
      double best = 1e9;
      for (const auto& n : all) {
        auto z = domain::zone_from_name(n);
        best = std::min(best, std::hypot(z->cx() - x, z->cy() - y));
      }
      EXPECT_LE(best, 1.81) << x << "," << y;
    }
}

}  // namespace
}  // namespace rcll::agent

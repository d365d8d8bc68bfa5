// Tests of the game audit on small hand-made logs: each invariant holds on a consistent log and
// is reported broken (naming what broke) when the log or the report contradicts it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <lcm/lcm-cpp.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "bench/audit.h"
#include "tests/common/lcm_messages.h"
#include "tests/common/log_writer.h"
#include "rcll/game_state_t.hpp"
#include "rcll/mutex_t.hpp"
#include "rcll/world_state_t.hpp"
#include "tests/common/scratch.h"

using namespace rcll::bench;
using nlohmann::json;

namespace {
// removes its log when the test is done
class LogWriter : public rcll::test::LogWriter {
 public:
  explicit LogWriter(const std::string& name) : rcll::test::LogWriter(fresh_path("audit-" + name)) {}
  ~LogWriter() { std::filesystem::remove(path()); }

 private:
  static std::string fresh_path(const std::string& name) {
    const std::string p = rcll_test::scratch(name).string();
    std::filesystem::remove(p);
    return p;
  }
};

rcll::workpiece_t wp(int id, int8_t at, const std::string& holder, int8_t slot = 0) {
  rcll::workpiece_t w = rcll::test::piece(id, at, 0, 0, 0, {}, holder);
  w.slot = slot;
  return w;
}

rcll::world_state_t world(std::vector<rcll::workpiece_t> wps, int holding = 0) {
  rcll::world_state_t w{};
  w.robots = {rcll::test::robot(0, 1, 0, 0, 0, holding)};
  w.nrobots = 1;
  w.workpieces = std::move(wps);
  w.nworkpieces = static_cast<int32_t>(w.workpieces.size());
  w.nmachines = 0;
  return w;
}

rcll::game_state_t game(int cyan) {
  rcll::game_state_t g{};
  g.points_cyan = cyan;
  g.team_cyan = "A";
  return g;
}

using rcll::test::mutex;

rcll::domain::Scenario scenario() {
  return rcll::domain::load_scenario_string(
      "teams: {cyan: {name: A, robots: 3}}\nfield: {machines: {C-BS: {zone: C_Z44, rotation: 90}}}\n", "t.yaml", "");
}

Report points(std::vector<std::pair<std::string, int>> awards) {
  Report r;
  for (auto& [phase, p] : awards) {
    PointAward a;
    a.team = "CYAN";
    a.kind = "delivery";
    a.points = p;
    a.phase = phase;
    r.points.push_back(a);
  }
  return r;
}

bool mentions(const Audit& a, const std::string& what) {
  for (const auto& b : a.broken)
    if (b.find(what) != std::string::npos) return true;
  return false;
}
}  // namespace

// Tests that a consistent little game passes every check and reports where the pieces are.
TEST(Audit, ConsistentGamePasses) {
  LogWriter w("ok");
  w.add("WORLD_STATE", 0.2, world({wp(1001, rcll::workpiece_t::AT_MACHINE, "C-BS", 2)}));
  w.add("WORLD_STATE", 0.4, world({wp(1001, rcll::workpiece_t::AT_GRIPPER, "C-R1"), wp(2001, rcll::workpiece_t::AT_DELIVERED, "C-DS")}, 1001));
  w.add("GAME_STATE", 0.4, game(25));
  Audit a = audit_game(scenario(), w.close(), points({{"PRODUCTION", 20}, {"PRODUCTION", 5}}));
  EXPECT_TRUE(a.ok()) << a.summary();
  EXPECT_EQ(a.details["workpieces"]["made"], 2);
  EXPECT_EQ(a.details["workpieces"]["places"]["gripper"], 1);
  EXPECT_EQ(a.details["score"]["CYAN"]["final"], 25);
}

// Tests that a vanished piece, a piece on the floor without a cause and a gripper mismatch break the audit.
TEST(Audit, WorkpieceInvariants) {
  LogWriter w("wp");
  w.add("WORLD_STATE", 0.2, world({wp(1001, rcll::workpiece_t::AT_MACHINE, "C-BS", 2), wp(1002, rcll::workpiece_t::AT_SHELF, "C-CS1", 0)}));
  w.add("WORLD_STATE", 0.4, world({wp(1002, rcll::workpiece_t::AT_FLOOR, ""), wp(1003, rcll::workpiece_t::AT_GRIPPER, "C-R1")}, 0));
  w.add("GAME_STATE", 0.4, game(0));
  Audit a = audit_game(scenario(), w.close(), points({}));
  EXPECT_TRUE(mentions(a, "workpiece 1001 vanished")) << a.summary();
  EXPECT_TRUE(mentions(a, "workpiece 1002 lies on the floor without a fault")) << a.summary();
  EXPECT_TRUE(mentions(a, "workpiece 1003 is in the gripper of C-R1, which holds nothing")) << a.summary();
}

// Tests that a drop fault accounts for a piece on the floor (lost, with its cause).
TEST(Audit, DroppedPieceIsLostWithItsCause) {
  LogWriter w("drop");
  w.add("WORLD_STATE", 0.4, world({wp(1002, rcll::workpiece_t::AT_FLOOR, "")}));
  w.add("GAME_STATE", 0.4, game(0));
  Report r = points({});
  FaultRecord f;
  f.kind = "move";
  f.effect = "drop";
  f.workpiece = 1002;
  r.faults.push_back(f);
  Audit a = audit_game(scenario(), w.close(), r);
  EXPECT_TRUE(a.ok()) << a.summary();
  EXPECT_EQ(a.details["workpieces"]["lost"][0]["cause"]["kind"], "move");
}

// Tests that a slide put that missed the slide (effect misalign on slide_put) accounts for a
// piece on the floor, and that a misaligned conveyor put (the piece stays on the input) does not.
TEST(Audit, MissedSlidePutIsLostWithItsCause) {
  LogWriter w("missed");
  w.add("WORLD_STATE", 0.4, world({wp(1002, rcll::workpiece_t::AT_FLOOR, ""), wp(1003, rcll::workpiece_t::AT_FLOOR, "")}));
  w.add("GAME_STATE", 0.4, game(0));
  Report r = points({});
  for (auto [kind, id] : {std::pair<const char*, int>{"slide_put", 1002}, {"conveyor_put", 1003}}) {
    FaultRecord f;
    f.kind = kind;
    f.effect = "misalign";
    f.workpiece = id;
    r.faults.push_back(f);
  }
  Audit a = audit_game(scenario(), w.close(), r);
  EXPECT_FALSE(mentions(a, "workpiece 1002 lies on the floor")) << a.summary();
  EXPECT_TRUE(mentions(a, "workpiece 1003 lies on the floor without a fault")) << a.summary();
  EXPECT_EQ(a.details["workpieces"]["lost"][0]["cause"]["kind"], "slide_put");
}

// Tests that the score must equal the awards summed per phase, each phase floored at 0.
TEST(Audit, ScoreEqualsAwardsPerPhase) {
  LogWriter w("score");
  w.add("WORLD_STATE", 0.4, world({}));
  w.add("GAME_STATE", 0.4, game(30));
  const std::string log = w.close();
  EXPECT_TRUE(audit_game(scenario(), log, points({{"EXPLORATION", -5}, {"PRODUCTION", 30}})).ok());
  Audit a = audit_game(scenario(), log, points({{"PRODUCTION", 20}, {"PRODUCTION", 5}}));
  EXPECT_TRUE(mentions(a, "score of CYAN: the awards add up to 25 but the final score is 30")) << a.summary();
}

// Tests that a voter promising a mutex to two owners at once is a broken invariant, and that a
// release or 30 s of silence frees the vote.
TEST(Audit, MutexVotesHaveOneOwnerAtATime) {
  using M = rcll::mutex_t;
  {
    LogWriter w("mx-ok");
    w.add("WORLD_STATE", 0.2, world({}));
    w.add("GAME_STATE", 0.2, game(0));
    w.add("CYAN/MUTEX", 1.0, mutex(1, M::REQUEST, 1, 10));
    w.add("CYAN/MUTEX", 1.2, mutex(2, M::GRANT, 1, 10));
    w.add("CYAN/MUTEX", 5.0, mutex(1, M::RELEASE, 1, 11));
    w.add("CYAN/MUTEX", 6.0, mutex(3, M::REQUEST, 3, 20));
    w.add("CYAN/MUTEX", 6.2, mutex(2, M::GRANT, 3, 20));
    w.add("CYAN/MUTEX", 40.0, mutex(1, M::REQUEST, 1, 12, "C-CS1"));  // vote of 2 for 3 lapsed at 36.2
    w.add("CYAN/MUTEX", 40.0, mutex(2, M::GRANT, 1, 12, "C-CS1"));
    w.add("CYAN/MUTEX", 70.0, mutex(2, M::GRANT, 1, 12, "C-BS"));
    Audit a = audit_game(scenario(), w.close(), points({}));
    EXPECT_TRUE(a.ok()) << a.summary();
    EXPECT_EQ(a.details["mutexes"]["grants"], 4);
  }
  {
    LogWriter w("mx-bad");
    w.add("WORLD_STATE", 0.2, world({}));
    w.add("GAME_STATE", 0.2, game(0));
    w.add("CYAN/MUTEX", 1.0, mutex(1, M::REQUEST, 1, 10));
    w.add("CYAN/MUTEX", 1.2, mutex(2, M::GRANT, 1, 10));
    w.add("CYAN/MUTEX", 2.0, mutex(3, M::REQUEST, 3, 20));
    w.add("CYAN/MUTEX", 2.2, mutex(2, M::GRANT, 3, 20));  // 2's vote is still promised to 1
    Audit a = audit_game(scenario(), w.close(), points({}));
    EXPECT_TRUE(mentions(a, "mutex C-BS: C-R2 gave its vote to C-R3 at 2.2 s while it was promised to C-R1")) << a.summary();
  }
}

// Tests that an agent restarted mid-game votes again only in sessions it began after its quiet
// time: the resends of a session it began inside it, sent after it, are not a vote of its own
// (fault scenario 5247 of scripts/fault-scenarios: a false "two holders possible"), nor is a
// resend that the log shows after its sender's RELEASE; a session it begins later with its vote
// promised elsewhere still is a conflict.
TEST(Audit, RejoinedAgentsResendsAreNotItsVote) {
  using M = rcll::mutex_t;
  auto at = [](int sender, int8_t kind, int owner, int64_t id, double session) {
    auto m = mutex(sender, kind, owner, id, "res:WAIT");
    m.time = session;
    return m;
  };
  auto s = rcll::domain::load_scenario_string(
      "teams: {cyan: {name: A, robots: 3}}\nfield: {machines: {C-BS: {zone: C_Z44, rotation: 90}}}\n"
      "restarts: [{node: agent-cyan-1, kill_at_s: 450, restart_after_s: 60}]\n",
      "t.yaml", "");
  for (bool later_session : {false, true}) {
    LogWriter w(later_session ? "rejoin-bad" : "rejoin-ok");
    w.add("WORLD_STATE", 0.2, world({}));
    w.add("GAME_STATE", 0.2, game(0));
    w.add("CYAN/MUTEX", 539.8, at(1, M::REQUEST, 1, 5001, 539.8));  // quiet until 541: no own vote
    w.add("CYAN/MUTEX", 540.0, at(2, M::REQUEST, 2, 626, 540.0));
    w.add("CYAN/MUTEX", 540.2, at(1, M::GRANT, 2, 626, 540.2));     // its vote goes to R2
    w.add("CYAN/MUTEX", 541.0, at(1, M::REQUEST, 1, 5002, 539.8));  // a resend, after the quiet time
    w.add("CYAN/MUTEX", 541.4, at(1, M::GRANT, 2, 626, 541.4));
    w.add("CYAN/MUTEX", 541.8, at(1, M::RELEASE, 1, 5003, 541.8));
    // R3 (never restarted): a resend that the bus delayed past its RELEASE, when R3's vote has
    // gone to R2, is no vote
    w.add("CYAN/MUTEX", 541.8, at(3, M::REQUEST, 3, 7001, 541.8));
    w.add("CYAN/MUTEX", 542.0, at(3, M::REQUEST, 3, 7002, 541.8));
    w.add("CYAN/MUTEX", 542.0, at(3, M::RELEASE, 3, 7003, 542.0));
    w.add("CYAN/MUTEX", 542.0, at(2, M::REQUEST, 2, 640, 542.0));
    w.add("CYAN/MUTEX", 542.0, at(3, M::GRANT, 2, 640, 542.0));
    w.add("CYAN/MUTEX", 542.2, at(3, M::REQUEST, 3, 7002, 541.8));
    if (later_session) w.add("CYAN/MUTEX", 542.4, at(1, M::REQUEST, 1, 5004, 542.4));
    Audit a = audit_game(s, w.close(), points({}));
    if (later_session)
      EXPECT_TRUE(mentions(a, "mutex res:WAIT: C-R1 gave its vote to C-R1 at 542.4 s while it was promised to C-R2"))
          << a.summary();
    else
      EXPECT_TRUE(a.ok()) << a.summary();
  }
}

// Tests that an agent section (with or without peer_locks) is read for the mutex check.
TEST(Audit, PeerLocksAreNotVoteAudited) {
  LogWriter w("peer");
  w.add("WORLD_STATE", 0.2, world({}));
  w.add("GAME_STATE", 0.2, game(0));
  const std::string log = w.close();
  const std::string base = "teams: {cyan: {name: A, robots: 3}}\nfield: {machines: {C-BS: {zone: C_Z44, rotation: 90}}}\n";
  auto peer = rcll::domain::load_scenario_string(base + "agent: {peer_locks: true}\n", "t.yaml", "");
  EXPECT_FALSE(audit_game(peer, log, points({})).details["mutexes"]["checked"].get<bool>());
  auto special = rcll::domain::load_scenario_string(base + "agent: {special_role_robot: 1}\n", "t.yaml", "");
  EXPECT_TRUE(audit_game(special, log, points({})).details["mutexes"]["checked"].get<bool>());
}

// Tests that a damaged log is itself a broken invariant naming the byte offset.
TEST(Audit, DamagedLogIsReported) {
  LogWriter w("damaged");
  w.add("WORLD_STATE", 0.2, world({}));
  const std::string p = w.close();
  std::filesystem::resize_file(p, std::filesystem::file_size(p) - 3);
  Audit a = audit_game(scenario(), p, points({}));
  EXPECT_TRUE(mentions(a, "game log: truncated at byte")) << a.summary();
}

// Tests that expectations compare the report with the scenario's bounds.
TEST(Audit, Expectations) {
  rcll::domain::Expectations e;
  e.min_score[0] = 50;
  e.min_deliveries[0] = 1;
  Report r;
  r.score.cyan = 40;
  auto unmet = check_expectations(e, r);
  ASSERT_EQ(unmet.size(), 2u);
  EXPECT_EQ(unmet[0], "expect.min_score.cyan: 40 < 50");
  r.score.cyan = 60;
  DeliveryRecord d;
  d.team = "CYAN";
  r.deliveries.push_back(d);
  EXPECT_TRUE(check_expectations(e, r).empty());
}

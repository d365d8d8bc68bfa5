// Tests of the executive's lock services (built-in peer locks and the agent/coord adapter).
#include <gtest/gtest.h>

#include "agent/coord_adapters.h"
#include "agent/locks.h"

namespace rcll::agent {
namespace {

// Runs two lock services for `ticks` steps of 0.1 s, delivering each one's messages to the other.
void exchange(LockService& a, LockService& b, double& now, int ticks) {
  std::vector<mutex_t> to_a, to_b;
  for (int i = 0; i < ticks; ++i) {
    std::vector<mutex_t> out_a, out_b;
    a.step(to_a, now, out_a);
    b.step(to_b, now, out_b);
    to_a = out_b;
    to_b = out_a;
    now += 0.1;
  }
}

// Tests that of two simultaneous requests of the built-in peer locks exactly one wins.
TEST(PeerLocks, SimultaneousRequestsOneWinner) {
  PeerLocks a({0, 1, true}), b({0, 2, true});
  double now = 0;
  a.request("C-BS", now);
  b.request("C-BS", now);
  exchange(a, b, now, 5);
  EXPECT_EQ(a.state("C-BS"), LockState::Acquired);
  EXPECT_EQ(b.state("C-BS"), LockState::Rejected);
  EXPECT_TRUE(b.held_by_other("C-BS"));
  a.release("C-BS", now);
  exchange(a, b, now, 2);
  EXPECT_FALSE(b.held_by_other("C-BS"));
  b.request("C-BS", now);
  exchange(a, b, now, 5);
  EXPECT_EQ(b.state("C-BS"), LockState::Acquired);
}

// Tests that a lock of a silent owner expires after 30 s.
TEST(PeerLocks, SilentOwnerExpires) {
  PeerLocks a({0, 1, true}), b({0, 2, true});
  double now = 0;
  a.request("X", now);
  exchange(a, b, now, 5);
  EXPECT_TRUE(b.held_by_other("X"));
  // a dies: b steps alone
  std::vector<mutex_t> out;
  for (int i = 0; i < 320; ++i, now += 0.1) b.step({}, now, out);
  b.expire(now, 30);
  EXPECT_FALSE(b.held_by_other("X"));
}

// Tests that the coord adapter grants a lock to one of two robots of a two-robot team... of three.
TEST(CoordLocks, MajorityLockOneWinner) {
  ExecConfig c1, c2;
  c1.robot = 1;
  c2.robot = 2;
  c1.team_size = c2.team_size = 3;
  auto a = make_coord_locks(c1);
  auto b = make_coord_locks(c2);
  double now = 0;
  exchange(*a, *b, now, 1);
  a->request("res:C-CS1-INPUT", now);
  b->request("res:C-CS1-INPUT", now);
  EXPECT_EQ(a->state("res:C-CS1-INPUT"), LockState::Pending);
  exchange(*a, *b, now, 30);
  const bool a_won = a->state("res:C-CS1-INPUT") == LockState::Acquired;
  const bool b_won = b->state("res:C-CS1-INPUT") == LockState::Acquired;
  EXPECT_NE(a_won, b_won);
  EXPECT_TRUE(a_won ? b->held_by_other("res:C-CS1-INPUT") : a->held_by_other("res:C-CS1-INPUT"));
}

}  // namespace
}  // namespace rcll::agent

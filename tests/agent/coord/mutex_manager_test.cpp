#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "agent/coord/mutex_manager.h"
#include "domain/random.h"

using namespace rcll::agent::coord;
using rcll::mutex_t;

namespace {

constexpr double kTick = 0.1;  // s

// Tests that a mutex message carries every field it is given (both lock services build theirs so).
TEST(MutexMessage, EveryFieldSet) {
  const mutex_t m = mutex_message(1, 3, mutex_t::RENEW, "loc:M-CS2-INPUT", 2, int64_t(1) << 40, 12.5);
  EXPECT_EQ(m.team, 1);
  EXPECT_EQ(m.sender, 3);
  EXPECT_EQ(m.kind, mutex_t::RENEW);
  EXPECT_EQ(m.name, "loc:M-CS2-INPUT");
  EXPECT_EQ(m.owner, 2);
  EXPECT_EQ(m.request_id, int64_t(1) << 40);
  EXPECT_DOUBLE_EQ(m.time, 12.5);
}

// Three (or n) managers on a simulated team network: every message is broadcast to the
// peers, each copy may be lost, is delayed 1..max_delay ticks, and is dropped between agents
// in different partition groups. Inboxes are delivered in (sender, seq) order like the bus.
class Net {
 public:
  explicit Net(int n = 3, uint64_t seed = 1) : rng_(seed, "test/mutex/net") {
    for (int i = 1; i <= n; ++i) {
      MutexConfig c;
      c.self = i;
      c.team_size = n;
      agents_.push_back(std::make_unique<MutexManager>(c));
      alive_.push_back(true);
      group_.push_back(0);
    }
  }
  MutexManager& operator[](int robot) { return *agents_[static_cast<std::size_t>(robot - 1)]; }
  int size() const { return static_cast<int>(agents_.size()); }
  double now() const { return static_cast<double>(tick_) * kTick; }
  bool alive(int robot) const { return alive_[static_cast<std::size_t>(robot - 1)]; }

  double loss = 0.0;
  int max_delay = 1;  // ticks, >= 1

  void kill(int robot) { alive_[static_cast<std::size_t>(robot - 1)] = false; }
  // A fresh manager for the robot (all state lost), joining mid-game.
  void restart(int robot, bool rejoining = true) {
    MutexConfig c = (*this)[robot].config();
    c.rejoining = rejoining;
    agents_[static_cast<std::size_t>(robot - 1)] = std::make_unique<MutexManager>(c);
    alive_[static_cast<std::size_t>(robot - 1)] = true;
  }
  void set_group(int robot, int g) { group_[static_cast<std::size_t>(robot - 1)] = g; }
  void heal() { std::fill(group_.begin(), group_.end(), 0); }

  // One tick for every live agent. Returns the messages sent in it.
  std::vector<mutex_t> step() {
    std::vector<mutex_t> all;
    for (int i = 1; i <= size(); ++i) {
      std::vector<Flight> mine;
      for (auto it = flight_.begin(); it != flight_.end();) {
        if (it->to == i && it->at <= tick_) {
          mine.push_back(*it);
          it = flight_.erase(it);
        } else {
          ++it;
        }
      }
      std::sort(mine.begin(), mine.end(), [](const Flight& a, const Flight& b) {
        return std::tie(a.from, a.seq) < std::tie(b.from, b.seq);
      });
      if (!alive(i)) continue;
      std::vector<mutex_t> inbox;
      for (auto& f : mine) inbox.push_back(f.msg);
      for (auto& m : (*this)[i].step(now(), inbox)) {
        all.push_back(m);
        int64_t seq = seq_++;
        for (int j = 1; j <= size(); ++j) {
          if (j == i) continue;
          bool lost = loss > 0 && rng_.chance(loss);
          int delay = static_cast<int>(rng_.uniform_int(1, max_delay));
          if (lost || group_[static_cast<std::size_t>(i - 1)] != group_[static_cast<std::size_t>(j - 1)]) continue;
          flight_.push_back({tick_ + delay, i, j, seq, m});
        }
      }
    }
    ++tick_;
    return all;
  }
  void run(double seconds) {
    int n = static_cast<int>(seconds / kTick + 0.5);
    for (int k = 0; k < n; ++k) step();
  }
  // Runs until pred() or the time runs out; true if pred() became true.
  template <class P>
  bool run_until(P pred, double seconds) {
    int n = static_cast<int>(seconds / kTick + 0.5);
    for (int k = 0; k < n; ++k) {
      step();
      if (pred()) return true;
    }
    return false;
  }
  // Live agents whose state for `name` is LOCKED.
  std::vector<int> holders(const std::string& name) {
    std::vector<int> v;
    for (int i = 1; i <= size(); ++i)
      if (alive(i) && (*this)[i].state(name) == MutexState::LOCKED) v.push_back(i);
    return v;
  }

 private:
  struct Flight {
    int64_t at;
    int from, to;
    int64_t seq;
    mutex_t msg;
  };
  rcll::domain::Rng rng_;
  std::vector<std::unique_ptr<MutexManager>> agents_;
  std::vector<bool> alive_;
  std::vector<int> group_;
  std::vector<Flight> flight_;
  int64_t tick_ = 0;
  int64_t seq_ = 0;
};

}  // namespace

// Tests the channel and location-lock naming conventions.
TEST(MutexManager, Names) {
  EXPECT_EQ(mutex_channel(0), "CYAN/MUTEX");
  EXPECT_EQ(mutex_channel(1), "MAGENTA/MUTEX");
  EXPECT_EQ(location_mutex("C-BS", "INPUT"), "loc:C-BS-INPUT");
  EXPECT_EQ(MutexManager(MutexConfig{}).majority(), 2);
}

// Tests that a request is granted by a majority and the peers learn the holder.
TEST(MutexManager, GrantedByMajority) {
  Net net;
  net.step();
  net[1].request("C-BS");
  EXPECT_EQ(net[1].state("C-BS"), MutexState::PENDING);
  ASSERT_TRUE(net.run_until([&] { return net[1].state("C-BS") == MutexState::LOCKED; }, 1.0));
  EXPECT_EQ(net[1].holder("C-BS"), 1);
  EXPECT_EQ(net[2].holder("C-BS"), 1);
  EXPECT_EQ(net[3].holder("C-BS"), 1);
  EXPECT_EQ(net[1].held(), std::vector<std::string>{"C-BS"});
  EXPECT_GE(net[1].info("C-BS").grants, 2);
}

// Tests that two of three agents suffice when the third is down, and one alone never locks.
TEST(MutexManager, MajorityWithOneAgentDown) {
  Net net;
  net.kill(3);
  net.step();
  net[1].request("C-BS");
  ASSERT_TRUE(net.run_until([&] { return net[1].state("C-BS") == MutexState::LOCKED; }, 1.0));
  net.kill(2);
  net[1].request("C-CS1");
  net.run(3.0);
  EXPECT_EQ(net[1].state("C-CS1"), MutexState::REJECTED);  // timed out without a majority
  EXPECT_EQ(net[1].info("C-CS1").vote_owner, 0);           // own vote given back
}

// Tests that a request for a held mutex is denied and the requester learns the holder.
TEST(MutexManager, DeniedOnConflict) {
  Net net;
  net.step();
  net[1].request("C-DS");
  ASSERT_TRUE(net.run_until([&] { return net[1].state("C-DS") == MutexState::LOCKED; }, 1.0));
  net[2].request("C-DS");
  net.run(1.0);
  EXPECT_EQ(net[2].state("C-DS"), MutexState::REJECTED);
  EXPECT_EQ(net[1].state("C-DS"), MutexState::LOCKED);
  EXPECT_EQ(net[2].holder("C-DS"), 1);
  // a local request while our vote is promised elsewhere is rejected at once (fast reject)
  net[2].request("C-DS");
  net.step();
  EXPECT_EQ(net[2].state("C-DS"), MutexState::REJECTED);
}

// Tests that simultaneous requests are decided deterministically: the lower robot number wins.
TEST(MutexManager, TieGoesToLowerRobotNumber) {
  for (int third_alive = 0; third_alive < 2; ++third_alive) {
    Net net;
    if (!third_alive) net.kill(1);
    net.step();
    net[2].request("wp");
    net[3].request("wp");
    net.run(1.0);
    EXPECT_EQ(net.holders("wp"), std::vector<int>{2}) << third_alive;
    EXPECT_EQ(net[3].state("wp"), MutexState::REJECTED);
  }
}

// Tests that a holder renews every 5 s and keeps the lock far beyond 30 s.
TEST(MutexManager, RenewsEveryFiveSeconds) {
  Net net;
  net.step();
  net[1].request("C-RS1");
  int renews = 0;
  for (int k = 0; k < 1200; ++k) {  // 120 s
    for (auto& m : net.step())
      if (m.kind == mutex_t::RENEW && m.sender == 1) ++renews;
    if (k > 10) {
      ASSERT_EQ(net[1].state("C-RS1"), MutexState::LOCKED) << "at " << net.now();
    }
  }
  EXPECT_GE(renews, 23);
  EXPECT_LE(renews, 25);
  EXPECT_EQ(net[3].holder("C-RS1"), 1);
  EXPECT_GT(net[2].info("C-RS1").vote_expiry, net.now() + 20.0);
}

// Tests that a cut-off holder loses the lock within 30 s and only then another agent gets it.
TEST(MutexManager, ExpiresAfterThirtySecondsWithoutRenewal) {
  Net net;
  net.step();
  net[1].request("C-BS");
  ASSERT_TRUE(net.run_until([&] { return net[1].state("C-BS") == MutexState::LOCKED; }, 1.0));
  double cut = net.now();
  net.set_group(1, 1);  // robot 1 alone
  double lost_at = -1;
  double got_at = -1;
  for (int k = 0; k < 500; ++k) {
    if (k % 20 == 0 && net[2].state("C-BS") != MutexState::LOCKED && net[2].state("C-BS") != MutexState::PENDING)
      net[2].request("C-BS");
    net.step();
    ASSERT_LE(net.holders("C-BS").size(), 1u) << "at " << net.now();
    if (lost_at < 0 && net[1].state("C-BS") != MutexState::LOCKED) lost_at = net.now();
    if (got_at < 0 && net[2].state("C-BS") == MutexState::LOCKED) got_at = net.now();
  }
  ASSERT_GT(lost_at, 0);
  ASSERT_GT(got_at, 0);
  EXPECT_LE(lost_at - cut, 30.0 + 1e-9);
  EXPECT_GE(lost_at - cut, 25.0);  // renewed until the cut
  EXPECT_GE(got_at, lost_at);
  EXPECT_LE(got_at - cut, 33.0);
  EXPECT_EQ(net[1].state("C-BS"), MutexState::REJECTED);  // "lost lock"
}

// Tests that a released mutex can be taken by another agent at once.
TEST(MutexManager, ReleaseLetsOthersLock) {
  Net net;
  net.step();
  net[1].request("C-CS1");
  ASSERT_TRUE(net.run_until([&] { return net[1].state("C-CS1") == MutexState::LOCKED; }, 1.0));
  net[1].release("C-CS1");
  EXPECT_EQ(net[1].state("C-CS1"), MutexState::FREE);
  net.step();
  net.step();
  EXPECT_EQ(net[2].holder("C-CS1"), 0);
  net[3].request("C-CS1");
  ASSERT_TRUE(net.run_until([&] { return net[3].state("C-CS1") == MutexState::LOCKED; }, 1.0));
  // releasing something free is harmless and immediate
  net[2].release("C-CS1");
  net[2].release("never-seen");
  EXPECT_EQ(net[2].state("C-CS1"), MutexState::FREE);
}

// Tests that a crashed holder's lock expires after 30 s so another agent can take it over.
TEST(MutexManager, CrashedHolderExpires) {
  Net net;
  net.step();
  net[1].request("C-BS");
  ASSERT_TRUE(net.run_until([&] { return net[1].state("C-BS") == MutexState::LOCKED; }, 1.0));
  net.run(12.0);  // a couple of renewals
  net.kill(1);
  double crash = net.now();
  net[2].request("C-BS");
  net.run(1.0);
  EXPECT_EQ(net[2].state("C-BS"), MutexState::REJECTED);
  ASSERT_TRUE(net.run_until(
      [&] {
        if (net[2].state("C-BS") == MutexState::REJECTED) net[2].request("C-BS");
        return net[2].state("C-BS") == MutexState::LOCKED;
      },
      40.0));
  EXPECT_GE(net.now() - crash, 25.0);
  EXPECT_LE(net.now() - crash, 31.0);
}

// Tests that a restarted agent casts no vote for 30 s (it may have forgotten a promise).
TEST(MutexManager, RejoiningAgentAbstainsForMaxAge) {
  Net net;
  net.kill(3);
  net.step();
  net.restart(3, /*rejoining=*/true);
  net.kill(2);
  net[1].request("x");
  net.run(2.5);  // 3 denies, 2 is silent: rejected at the 2 s timeout
  EXPECT_EQ(net[1].state("x"), MutexState::REJECTED);  // robot 3 denies while rejoining
  net.run(28.0);
  net[1].request("x");
  ASSERT_TRUE(net.run_until([&] { return net[1].state("x") == MutexState::LOCKED; }, 1.0));
}

// Tests that messages of the other team and own echoes are ignored.
TEST(MutexManager, IgnoresOtherTeamAndSelf) {
  MutexManager m(MutexConfig{});
  mutex_t req;
  req.team = 1;
  req.sender = 2;
  req.kind = mutex_t::REQUEST;
  req.name = "C-BS";
  req.owner = 2;
  req.request_id = 5;
  req.time = 0;
  EXPECT_TRUE(m.step(0.0, {req}).empty());
  req.team = 0;
  req.sender = 1;
  req.owner = 1;
  EXPECT_TRUE(m.step(0.1, {req}).empty());
  req.sender = 2;
  req.owner = 2;
  auto out = m.step(0.2, {req});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].kind, mutex_t::GRANT);
  EXPECT_EQ(out[0].owner, 2);
  EXPECT_EQ(out[0].request_id, 5);
  EXPECT_EQ(m.holder("C-BS"), 2);
}

// Tests the safety property under random loss, delay, partitions, crashes and restarts over
// several seeds: never two holders at the same step; every lock ends (release or expiry).
TEST(MutexManager, PropertyNeverTwoHoldersUnderFaults) {
  const std::vector<std::string> names = {"C-BS", "C-CS1", "loc:C-DS-INPUT"};
  int total_locks = 0;
  for (uint64_t seed = 1; seed <= 24; ++seed) {
    Net net(3, seed);
    rcll::domain::Rng rng(seed, "test/mutex/workload");
    net.loss = 0.05 * static_cast<double>(seed % 4);  // 0 .. 15 %
    net.max_delay = 1 + static_cast<int>(seed % 5);   // up to 5 ticks
    const double request_rate = 0.01 + 0.05 * static_cast<double>(seed % 3);  // per tick and name
    std::map<std::pair<int, std::string>, double> release_at;
    double partition_until = -1;
    std::map<int, double> dead_until;
    for (int k = 0; k < 6000; ++k) {  // 600 s
      double now = net.now();
      // partitions: sometimes isolate one agent or split the team for a while
      if (partition_until >= 0 && now >= partition_until) {
        net.heal();
        partition_until = -1;
      } else if (partition_until < 0 && rng.chance(0.002)) {
        int who = static_cast<int>(rng.uniform_int(1, 3));
        for (int i = 1; i <= 3; ++i) net.set_group(i, i == who ? 1 : 0);
        partition_until = now + static_cast<double>(rng.uniform_int(5, 60));
      }
      // crashes and restarts (state lost, rejoining)
      for (int i = 1; i <= 3; ++i) {
        if (net.alive(i) && rng.chance(0.0003)) {
          net.kill(i);
          dead_until[i] = now + static_cast<double>(rng.uniform_int(1, 50));
        } else if (!net.alive(i) && now >= dead_until[i]) {
          net.restart(i, true);
        }
      }
      // workload
      for (int i = 1; i <= 3; ++i) {
        if (!net.alive(i)) continue;
        for (const auto& n : names) {
          MutexState st = net[i].state(n);
          auto key = std::make_pair(i, n);
          if (st == MutexState::LOCKED) {
            if (!release_at.count(key)) release_at[key] = now + static_cast<double>(rng.uniform_int(1, 40));
            if (now >= release_at[key] || rng.chance(0.01)) {
              net[i].release(n);
              release_at.erase(key);
            }
          } else {
            release_at.erase(key);
            if (st != MutexState::PENDING && rng.chance(request_rate)) net[i].request(n);
          }
        }
      }
      std::map<std::string, std::vector<int>> before;
      for (const auto& n : names) before[n] = net.holders(n);
      net.step();
      for (const auto& n : names) {
        auto h = net.holders(n);
        ASSERT_LE(h.size(), 1u) << "seed " << seed << " t=" << net.now() << " " << n << " held by " << h[0] << " and "
                                << h[1];
        if (!h.empty() && (before[n].empty() || before[n][0] != h[0])) ++total_locks;
      }
    }
    // End: robot 1 crashes holding whatever it holds, the others release; heal the network.
    net.heal();
    net.loss = 0;
    net.kill(1);
    for (int i = 1; i <= 3; ++i) {
      if (!net.alive(i)) net.restart(i, true);
    }
    net.kill(1);
    net[2].release_all();
    net[3].release_all();
    net.run(35.0);
    for (const auto& n : names) {
      for (int i = 2; i <= 3; ++i) {
        EXPECT_NE(net[i].state(n), MutexState::LOCKED) << "seed " << seed << " " << n;
        EXPECT_EQ(net[i].info(n).vote_owner, 0) << "seed " << seed << " robot " << i << " " << n;
      }
    }
    // and the survivors can lock everything again
    for (const auto& n : names) net[2].request(n);
    net.run(1.0);
    for (const auto& n : names) EXPECT_EQ(net[2].state(n), MutexState::LOCKED) << "seed " << seed << " " << n;
  }
  EXPECT_GT(total_locks, 200);  // the workload really took locks
}

// Tests that the same seed gives the same message trace (no hidden state, no clock).
TEST(MutexManager, DeterministicTrace) {
  auto trace = [](uint64_t seed) {
    Net net(3, seed);
    net.loss = 0.1;
    net.max_delay = 3;
    rcll::domain::Rng rng(seed, "test/mutex/trace");
    std::string t;
    for (int k = 0; k < 2000; ++k) {
      for (int i = 1; i <= 3; ++i) {
        if (rng.chance(0.05)) net[i].request("m" + std::to_string(rng.uniform_int(1, 2)));
        if (rng.chance(0.02)) net[i].release("m" + std::to_string(rng.uniform_int(1, 2)));
      }
      for (auto& m : net.step())
        t += std::to_string(m.sender) + ":" + std::to_string(m.kind) + ":" + m.name + ":" + std::to_string(m.owner) +
             ":" + std::to_string(m.request_id) + ";";
    }
    return t;
  };
  std::string a = trace(5);
  EXPECT_EQ(a, trace(5));
  EXPECT_NE(a, trace(6));
  EXPECT_GT(a.size(), 1000u);
}

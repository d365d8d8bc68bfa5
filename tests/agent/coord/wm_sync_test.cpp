#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "agent/coord/wm_sync.h"
#include "domain/random.h"

using namespace rcll::agent::coord;
using rcll::wm_update_t;

namespace {

constexpr double kTick = 0.1;  // s

// n replicas on a simulated team network with seeded loss and 1..max_delay ticks of delay.
class WmNet {
 public:
  explicit WmNet(int n = 3, uint64_t seed = 1, double dump_period = 10.0) : rng_(seed, "test/wm/net") {
    for (int i = 1; i <= n; ++i) {
      WmSyncConfig c;
      c.self = i;
      c.full_dump_period_s = dump_period;
      agents_.push_back(std::make_unique<WmSync>(c));
      alive_.push_back(true);
    }
  }
  WmSync& operator[](int robot) { return *agents_[static_cast<std::size_t>(robot - 1)]; }
  double now() const { return static_cast<double>(tick_) * kTick; }
  double loss = 0;
  int max_delay = 1;
  void kill(int robot) { alive_[static_cast<std::size_t>(robot - 1)] = false; }
  void restart(int robot) {
    WmSyncConfig c = (*this)[robot].config();
    c.rejoining = true;
    agents_[static_cast<std::size_t>(robot - 1)] = std::make_unique<WmSync>(c);
    alive_[static_cast<std::size_t>(robot - 1)] = true;
  }
  void step() {
    int n = static_cast<int>(agents_.size());
    for (int i = 1; i <= n; ++i) {
      std::vector<wm_update_t> inbox;
      for (auto it = flight_.begin(); it != flight_.end();) {
        if (it->to == i && it->at <= tick_) {
          inbox.push_back(it->msg);
          it = flight_.erase(it);
        } else {
          ++it;
        }
      }
      if (!alive_[static_cast<std::size_t>(i - 1)]) continue;
      for (auto& m : (*this)[i].step(now(), inbox))
        for (int j = 1; j <= n; ++j) {
          if (j == i || (loss > 0 && rng_.chance(loss))) continue;
          flight_.push_back({tick_ + rng_.uniform_int(1, max_delay), j, m});
        }
    }
    ++tick_;
  }
  void run(double s) {
    for (int k = 0; k < static_cast<int>(s / kTick + 0.5); ++k) step();
  }

 private:
  struct Flight {
    int64_t at;
    int to;
    wm_update_t msg;
  };
  rcll::domain::Rng rng_;
  std::vector<std::unique_ptr<WmSync>> agents_;
  std::vector<bool> alive_;
  std::vector<Flight> flight_;
  int64_t tick_ = 0;
};

wm_update_t update(int sender, int64_t seq, std::vector<std::tuple<std::string, bool, int64_t>> facts) {
  wm_update_t m;
  m.team = 0;
  m.sender = sender;
  m.seq = seq;
  m.full = false;
  m.request_sync = false;
  for (auto& [k, p, s] : facts) {
    m.key.push_back(k);
    m.present.push_back(p);
    m.stamp.push_back(s);
  }
  m.nfacts = static_cast<int32_t>(m.key.size());
  return m;
}

}  // namespace

// Tests the channel name and the key helpers.
TEST(WmSync, Names) {
  EXPECT_EQ(wm_channel(0), "CYAN/WM_UPDATE");
  EXPECT_EQ(wm_channel(1), "MAGENTA/WM_UPDATE");
  EXPECT_EQ(key_predicate("wp-at(WP1,C-CS1,OUTPUT)"), "wp-at");
  EXPECT_TRUE(rcll_synced_predicates().count("wp-at"));
  EXPECT_TRUE(rcll_synced_predicates().count("bs-prepared-color"));  // the 2019 misnaming fixed
  EXPECT_FALSE(rcll_synced_predicates().count("holding"));
  EXPECT_FALSE(rcll_synced_predicates().count("locked"));
}

// Tests that local changes are published as one delta with tick*8+self stamps.
TEST(WmSync, PublishesDeltas) {
  WmSyncConfig c;
  c.self = 2;
  c.full_dump_period_s = 0;
  WmSync wm(c);
  wm.assert_fact("wp-at(WP1,C-BS,OUTPUT)");
  wm.assert_fact("wp-usable(WP1)");
  auto out = wm.step(1.0, {});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_FALSE(out[0].full);
  EXPECT_EQ(out[0].sender, 2);
  EXPECT_EQ(out[0].seq, 1);
  ASSERT_EQ(out[0].nfacts, 2);
  EXPECT_EQ(out[0].key[0], "wp-at(WP1,C-BS,OUTPUT)");
  EXPECT_EQ(out[0].stamp[0], 10 * 8 + 2);
  EXPECT_TRUE(wm.step(1.1, {}).empty());  // nothing new
  wm.assert_fact("wp-usable(WP1)");       // already so: no-op
  EXPECT_TRUE(wm.step(1.2, {}).empty());
  wm.retract_fact("wp-usable(WP1)");
  out = wm.step(1.3, {});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_FALSE(out[0].present[0]);
  EXPECT_EQ(wm.present_keys(), std::vector<std::string>{"wp-at(WP1,C-BS,OUTPUT)"});
}

// Tests that last-writer-wins by stamp (then writer) gives the same result in any arrival order.
TEST(WmSync, LastWriterWinsIndependentOfOrder) {
  auto a = update(1, 1, {{"wp-at(WP1,C-CS1,INPUT)", true, 100 * 8 + 1}, {"spot-free(C-CS1,LEFT)", true, 90 * 8 + 1}});
  auto b = update(3, 7, {{"wp-at(WP1,C-CS1,INPUT)", false, 100 * 8 + 3}});  // same tick, robot 3 wins
  auto c = update(2, 4, {{"spot-free(C-CS1,LEFT)", false, 80 * 8 + 2}});    // older: ignored
  std::vector<std::vector<wm_update_t>> orders = {{a, b, c}, {c, b, a}, {b, c, a}};
  std::vector<std::map<std::string, WmFact>> results;
  for (auto& o : orders) {
    WmSyncConfig cfg;
    cfg.self = 2;
    WmSync wm(cfg);
    wm.step(10.0, {o[0]});
    wm.step(10.1, {o[1], o[2]});
    results.push_back(wm.facts());
    EXPECT_FALSE(wm.present("wp-at(WP1,C-CS1,INPUT)"));
    EXPECT_TRUE(wm.present("spot-free(C-CS1,LEFT)"));
    EXPECT_EQ(wm.facts().at("wp-at(WP1,C-CS1,INPUT)").writer, 3);
  }
  for (auto& [k, f] : results[0]) {
    for (std::size_t i = 1; i < results.size(); ++i) {
      EXPECT_EQ(results[i].at(k).present, f.present);
      EXPECT_EQ(results[i].at(k).stamp, f.stamp);
    }
  }
}

// Tests that changes() reports applied remote changes, in (sender, seq) order.
TEST(WmSync, ReportsRemoteChanges) {
  WmSync wm(WmSyncConfig{});
  auto m3 = update(3, 1, {{"wp-usable(WP2)", true, 5 * 8 + 3}});
  auto m2b = update(2, 2, {{"wp-usable(WP1)", false, 6 * 8 + 2}});
  auto m2a = update(2, 1, {{"wp-usable(WP1)", true, 5 * 8 + 2}});
  wm.step(1.0, {m3, m2b, m2a});
  ASSERT_EQ(wm.changes().size(), 3u);  // WP1 asserted then retracted (2:1, 2:2), WP2 asserted (3:1)
  EXPECT_EQ(wm.changes()[0].key, "wp-usable(WP1)");
  EXPECT_TRUE(wm.changes()[0].present);
  EXPECT_EQ(wm.changes()[1].key, "wp-usable(WP1)");
  EXPECT_FALSE(wm.changes()[1].present);
  EXPECT_EQ(wm.changes()[1].writer, 2);
  EXPECT_EQ(wm.changes()[2].key, "wp-usable(WP2)");
  EXPECT_FALSE(wm.present("wp-usable(WP1)"));
  wm.step(1.1, {});
  EXPECT_TRUE(wm.changes().empty());
  // other team: ignored
  auto other = update(3, 2, {{"wp-usable(WP9)", true, 9 * 8 + 3}});
  other.team = 1;
  wm.step(1.2, {other});
  EXPECT_FALSE(wm.present("wp-usable(WP9)"));
}

// Tests that a local change overrides a newer-stamped remote fact the agent has seen.
TEST(WmSync, LocalChangeOverridesWhatWasSeen) {
  WmSyncConfig c;
  c.self = 1;
  WmSync wm(c);
  wm.step(1.0, {update(3, 1, {{"wp-at(WP1,C-BS,OUTPUT)", true, 500 * 8 + 3}})});  // stamp ahead of our tick
  wm.retract_fact("wp-at(WP1,C-BS,OUTPUT)");
  auto out = wm.step(1.1, {});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].stamp[0], 501 * 8 + 1);
  EXPECT_FALSE(wm.present("wp-at(WP1,C-BS,OUTPUT)"));
}

// Tests that three replicas converge under loss, delay and a restart (deltas, dumps, resync).
TEST(WmSync, ConvergesUnderLossAndDelay) {
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    WmNet net(3, seed, 5.0);
    net.loss = 0.2;
    net.max_delay = 4;
    rcll::domain::Rng rng(seed, "test/wm/workload");
    for (int k = 0; k < 1500; ++k) {
      if (k == 400 + 100 * static_cast<int>(seed)) net.kill(static_cast<int>(seed % 3) + 1);
      if (k == 700 + 100 * static_cast<int>(seed)) net.restart(static_cast<int>(seed % 3) + 1);  // rebuilds
      for (int i = 1; i <= 3; ++i)
        if (rng.chance(0.3)) {
          std::string key = "wp-at(WP" + std::to_string(rng.uniform_int(1, 12)) + ",C-CS1,INPUT)";
          net[i].set(key, rng.chance(0.5));
        }
      net.step();
    }
    net.loss = 0;
    net.run(12.0);  // two dump periods
    EXPECT_EQ(net[1].present_keys(), net[2].present_keys()) << seed;
    EXPECT_EQ(net[1].present_keys(), net[3].present_keys()) << seed;
    for (auto& [k, f] : net[1].facts()) {
      EXPECT_EQ(net[2].facts().at(k).stamp, f.stamp);
      EXPECT_EQ(net[3].facts().at(k).stamp, f.stamp);
    }
  }
}

// Tests that without loss, replicas agree one tick after the last change (no dumps needed).
TEST(WmSync, ConvergesFromDeltasAlone) {
  WmNet net(3, 7, 0.0);
  net.step();
  net[1].assert_fact("wp-usable(WP1)");
  net[2].assert_fact("wp-usable(WP1)");
  net[2].assert_fact("wp-at(WP1,C-BS,OUTPUT)");
  net[3].retract_fact("wp-usable(WP1)");  // unknown to 3: no-op
  net.step();
  net.step();
  for (int i = 1; i <= 3; ++i)
    EXPECT_EQ(net[i].present_keys(), (std::vector<std::string>{"wp-at(WP1,C-BS,OUTPUT)", "wp-usable(WP1)"})) << i;
  net[3].retract_fact("wp-usable(WP1)");
  net.step();
  net.step();
  for (int i = 1; i <= 3; ++i) EXPECT_FALSE(net[i].present("wp-usable(WP1)")) << i;
}

// Tests that a restarted agent asks for a sync and rebuilds its replica from peers' dumps.
TEST(WmSync, RebuildsAfterRestart) {
  WmNet net(3, 3, 0.0);
  net.step();
  net[1].assert_fact("wp-at(WP1,C-RS1,OUTPUT)");
  net[2].assert_fact("wp-ring1-color(WP1,RING_BLUE)");
  net[3].assert_fact("rs-filled-with(C-RS1,ONE)");
  net.run(1.0);
  net[1].retract_fact("wp-at(WP1,C-RS1,OUTPUT)");
  net.run(1.0);
  auto expected = net[1].present_keys();
  ASSERT_EQ(expected.size(), 2u);
  net.kill(2);
  net[3].assert_fact("wp-usable(WP1)");  // while 2 is away
  net.run(5.0);
  net.restart(2);
  EXPECT_FALSE(net[2].synced());
  EXPECT_TRUE(net[2].present_keys().empty());
  net.run(1.0);
  EXPECT_TRUE(net[2].synced());
  EXPECT_EQ(net[2].present_keys(), net[1].present_keys());
  EXPECT_EQ(net[2].present_keys(), net[3].present_keys());
  EXPECT_TRUE(net[2].present("wp-usable(WP1)"));
  EXPECT_EQ(net[2].facts().at("wp-at(WP1,C-RS1,OUTPUT)").present, false);  // tombstone came along
  // and it takes part again
  net[2].assert_fact("wp-usable(WP2)");
  net.run(0.3);
  EXPECT_TRUE(net[1].present("wp-usable(WP2)"));
}

// Tests that a rejoining agent alone in the game stops waiting after resync_timeout_s.
TEST(WmSync, RejoiningAloneGivesUp) {
  WmSyncConfig c;
  c.rejoining = true;
  WmSync wm(c);
  int requests = 0;
  double t = 0;
  for (; t < 6.0 && !wm.synced(); t += kTick)
    for (auto& m : wm.step(t, {})) requests += m.request_sync ? 1 : 0;
  EXPECT_TRUE(wm.synced());
  EXPECT_NEAR(t, 5.1, 0.15);
  EXPECT_EQ(requests, 5);  // every 1 s
}

// Tests that clear() empties the replica without asking peers (SETUP flush).
TEST(WmSync, ClearFlushes) {
  WmSync wm(WmSyncConfig{});
  wm.assert_fact("wp-usable(WP1)");
  wm.step(0.0, {});
  wm.clear();
  EXPECT_TRUE(wm.facts().empty());
  EXPECT_TRUE(wm.synced());
  EXPECT_TRUE(wm.step(0.1, {}).empty());
}

// Tests that a large dump is split into messages below max_message_bytes, and still rebuilds.
TEST(WmSync, SplitsLargeMessages) {
  WmSyncConfig c;
  c.self = 1;
  c.max_message_bytes = 4096;
  WmSync a(c);
  for (int i = 0; i < 500; ++i) a.assert_fact("wp-at(WP" + std::to_string(i) + ",C-CS1,INPUT)");
  auto delta = a.step(1.0, {});
  ASSERT_GT(delta.size(), 3u);
  std::size_t n = 0;
  for (auto& m : delta) {
    EXPECT_LE(static_cast<std::size_t>(m.getEncodedSize()), c.max_message_bytes);
    EXPECT_FALSE(m.full);
    n += static_cast<std::size_t>(m.nfacts);
  }
  EXPECT_EQ(n, 500u);
  for (std::size_t i = 1; i < delta.size(); ++i) EXPECT_EQ(delta[i].seq, delta[i - 1].seq + 1);
  WmSyncConfig rc;
  rc.self = 2;
  rc.rejoining = true;
  WmSync b(rc);
  auto req = b.step(2.0, {});
  ASSERT_EQ(req.size(), 1u);
  EXPECT_TRUE(req[0].request_sync);
  auto dump = a.step(2.1, req);
  ASSERT_GT(dump.size(), 3u);
  for (auto& m : dump) {
    EXPECT_TRUE(m.full);
    EXPECT_LE(static_cast<std::size_t>(m.getEncodedSize()), c.max_message_bytes);
  }
  b.step(2.2, dump);
  EXPECT_TRUE(b.synced());
  EXPECT_EQ(b.present_keys(), a.present_keys());
}

// Tests of the lockstep bus over memq: barrier, canonical order, stop, outages, log, liveness.
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "bus/exit_codes.h"
#include "bus/inproc.h"
#include "bus/master.h"
#include "bus/participant.h"
#include "rcll/attention_t.hpp"
#include "rcll/bus_join_t.hpp"
#include "rcll/bus_tick_t.hpp"
#include "tests/common/scratch.h"

using namespace rcll;
using namespace rcll::bus;

namespace {

// Publishes one "PING" per tick carrying (node, tick) and records what it receives.
struct PingNode : Node {
  int id;
  int per_tick = 1;
  int stop_at = -1;
  int throw_at = -1;
  std::vector<std::tuple<int64_t, int, int64_t, int32_t>>* log;  // (tick, sender, sent_tick, seq)
  std::vector<int64_t>* stepped;
  PingNode(int i, decltype(log) l, std::vector<int64_t>* s) : id(i), log(l), stepped(s) {}
  void step(const StepContext& ctx, const std::vector<Message>& inbox, Outbox& out) override {
    if (ctx.tick == throw_at) throw std::runtime_error("boom");
    if (stepped) stepped->push_back(ctx.tick);
    for (const auto& m : inbox) {
      rcll::attention_t a;
      EXPECT_TRUE(m.decode(a));
      if (log) log->emplace_back(ctx.tick, m.sender, m.sent_tick, m.seq);
    }
    for (int i = 0; i < per_tick; ++i) {
      rcll::attention_t a;
      a.team = static_cast<int8_t>(id);
      a.message = "ping " + std::to_string(ctx.tick);
      a.time_to_show = ctx.t();
      out.publish("PING", a);
    }
    if (ctx.tick == stop_at) out.request_stop();
  }
};

std::string temp_path(const std::string& name) {
  return rcll_test::scratch(name).string();
}

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

MasterOptions opts(std::vector<int> nodes, int64_t max_ticks) {
  MasterOptions o;
  o.nodes = nodes;
  o.tick_us = 100000;
  o.max_ticks = max_ticks;
  o.dead_timeout_s = 5;
  o.join_timeout_s = 5;
  return o;
}

}  // namespace

// Tests that every message sent in tick k arrives in tick k+1, in (sender, seq) order.
TEST(Bus, DeliversPreviousTickInCanonicalOrder) {
  std::vector<std::tuple<int64_t, int, int64_t, int32_t>> got2, got5;
  std::vector<InprocNode> nodes;
  nodes.push_back({5, "n5", [&] { auto n = std::make_unique<PingNode>(5, &got5, nullptr); n->per_tick = 2; return n; }});
  nodes.push_back({2, "n2", [&] { auto n = std::make_unique<PingNode>(2, &got2, nullptr); n->per_tick = 3; return n; }});
  nodes.push_back({0, "n0", [&] { return std::make_unique<PingNode>(0, nullptr, nullptr); }});
  MasterResult r = run_inproc(opts({0, 2, 5}, 10), nodes, FaultConfig{});
  EXPECT_EQ(r.exit_code, kExitOk);
  EXPECT_EQ(r.ticks, 10);
  // node 5 hears node 0 (1 msg) and node 2 (3 msgs) each tick from tick 1 on.
  ASSERT_EQ(got5.size(), 9u * 4u);
  for (std::size_t i = 0; i < got5.size(); ++i) {
    auto [tick, sender, sent, seq] = got5[i];
    EXPECT_EQ(sent, tick - 1);
    EXPECT_EQ(sender, i % 4 == 0 ? 0 : 2);
    if (i > 0 && std::get<0>(got5[i - 1]) == tick && std::get<1>(got5[i - 1]) == sender) {
      EXPECT_LT(std::get<3>(got5[i - 1]), seq);
    }
  }
  ASSERT_EQ(got2.size(), 9u * 3u);
}

// Tests that a node's stop request ends the game after that tick.
TEST(Bus, StopRequestEndsGame) {
  std::vector<int64_t> stepped;
  std::vector<InprocNode> nodes;
  nodes.push_back({1, "n1", [&] { auto n = std::make_unique<PingNode>(1, nullptr, &stepped); n->stop_at = 7; return n; }});
  MasterResult r = run_inproc(opts({1}, 1000), nodes, FaultConfig{});
  EXPECT_EQ(r.exit_code, kExitOk);
  EXPECT_EQ(stepped.back(), 7);
  EXPECT_NE(r.stop_reason.find("stop requested"), std::string::npos);
}

// Tests that the game log holds every message in tick order with simulated timestamps.
TEST(Bus, WritesGameLogWithSimulatedTimestamps) {
  std::string path = temp_path("bus-log.lcmlog");
  std::vector<InprocNode> nodes;
  nodes.push_back({0, "n0", [&] { return std::make_unique<PingNode>(0, nullptr, nullptr); }});
  nodes.push_back({1, "n1", [&] { auto n = std::make_unique<PingNode>(1, nullptr, nullptr); n->per_tick = 2; return n; }});
  auto o = opts({0, 1}, 5);
  o.log_path = path;
  MasterResult r = run_inproc(o, nodes, FaultConfig{});
  EXPECT_EQ(r.log_events, 15u);
  lcm::LogFile log(path, "r");
  ASSERT_TRUE(log.good());
  int n = 0;
  int64_t last_ts = -1;
  while (const lcm::LogEvent* ev = log.readNextEvent()) {
    EXPECT_EQ(ev->channel, "PING");
    EXPECT_GE(ev->timestamp, last_ts);
    EXPECT_EQ(ev->timestamp % 100000, 0);
    last_ts = ev->timestamp;
    ++n;
  }
  EXPECT_EQ(n, 15);
  EXPECT_EQ(last_ts, 400000);
  std::filesystem::remove(path);
}

// Tests that a scheduled outage removes a node at its kill tick and readmits a fresh node at
// the restart tick, and that two runs give the same log.
TEST(Bus, ScheduledOutageIsDeterministic) {
  auto run = [](std::vector<int64_t>& stepped, int& made, const std::string& path) {
    std::vector<InprocNode> nodes;
    nodes.push_back({0, "n0", [] { return std::make_unique<PingNode>(0, nullptr, nullptr); }});
    nodes.push_back({3, "n3", [&] { ++made; return std::make_unique<PingNode>(3, nullptr, &stepped); }});
    auto o = opts({0, 3}, 40);
    o.outages.push_back({3, 10, 25});
    o.log_path = path;
    return run_inproc(o, nodes, FaultConfig{});
  };
  std::vector<int64_t> s1, s2;
  int m1 = 0, m2 = 0;
  std::string p1 = temp_path("out1.lcmlog"), p2 = temp_path("out2.lcmlog");
  run(s1, m1, p1);
  run(s2, m2, p2);
  EXPECT_EQ(m1, 2);
  ASSERT_FALSE(s1.empty());
  for (int64_t t : s1) EXPECT_TRUE(t < 10 || t >= 25) << t;
  EXPECT_EQ(s1.front(), 0);
  EXPECT_EQ(std::count(s1.begin(), s1.end(), 25), 1);
  EXPECT_EQ(s1.back(), 39);
  EXPECT_EQ(s1, s2);
  EXPECT_EQ(slurp(p1), slurp(p2));
  std::filesystem::remove(p1);
  std::filesystem::remove(p2);
}

// Tests that a node that throws is declared dead; the game goes on unless it is critical.
TEST(Bus, CrashedNodeIsDeclaredDead) {
  std::vector<InprocNode> nodes;
  nodes.push_back({0, "n0", [] { return std::make_unique<PingNode>(0, nullptr, nullptr); }});
  nodes.push_back({4, "n4", [] { auto n = std::make_unique<PingNode>(4, nullptr, nullptr); n->throw_at = 3; return n; }});
  MasterResult r = run_inproc(opts({0, 4}, 20), nodes, FaultConfig{});
  EXPECT_EQ(r.exit_code, kExitOk);
  EXPECT_EQ(r.ticks, 20);
  ASSERT_EQ(r.deaths.count(4), 1u);
  EXPECT_NE(r.deaths[4].find("boom"), std::string::npos);

  auto o = opts({0, 4}, 20);
  o.critical = {4};
  MasterResult r2 = run_inproc(o, nodes, FaultConfig{});
  EXPECT_EQ(r2.exit_code, kExitComponentDied);
  EXPECT_NE(r2.stop_reason.find("died"), std::string::npos);
  EXPECT_LT(r2.ticks, 20);
}

// Tests that the master declares a silent node dead after the wall-clock timeout.
TEST(Bus, SilentNodeTimesOut) {
  lcm::LCM lcm("memq://");
  auto o = opts({1, 2}, 100);
  o.dead_timeout_s = 0.2;
  o.critical = {1};
  Master m(lcm, lcm, o);
  rcll::bus_join_t j1, j2;
  j1.node = 1; j1.name = "quiet"; j1.pid = 0;
  j2.node = 2; j2.name = "quiet2"; j2.pid = 0;
  lcm.publish(kChanJoin, &j1);
  lcm.publish(kChanJoin, &j2);
  MasterResult r = m.run();
  EXPECT_EQ(r.exit_code, kExitComponentDied);
  EXPECT_EQ(r.deaths.count(1), 1u);
  EXPECT_NE(r.deaths[1].find("silent"), std::string::npos);
}

// Tests that the master gives up, naming the missing nodes, when they never join.
TEST(Bus, MissingJoinIsReported) {
  lcm::LCM lcm("memq://");
  auto o = opts({0, 6}, 100);
  o.join_timeout_s = 0.2;
  Master m(lcm, lcm, o);
  MasterResult r = m.run();
  EXPECT_EQ(r.exit_code, kExitComponentDied);
  EXPECT_NE(r.stop_reason.find("agent-magenta-2"), std::string::npos);
}

// Tests that a participant reports a lost part of a tick with a clear error instead of going on.
TEST(Bus, LostPacketIsDetected) {
  lcm::LCM lcm("memq://");
  PingNode node(2, nullptr, nullptr);
  ParticipantOptions po;
  po.node_id = 2;
  po.name = "agent-cyan-1";
  po.loss_timeout_s = 0.2;
  Participant p(lcm, lcm, node, po);
  auto tick = [&](int64_t k, int16_t part, int16_t nparts) {
    rcll::bus_tick_t t;
    t.tick = k;
    t.time_us = k * 100000;
    t.part = part;
    t.nparts = nparts;
    t.nnodes = 2;
    t.node_ids = {0, 2};
    t.alive = {true, true};
    t.packets = {0, 0};
    t.stop = false;
    t.npkts = 0;
    lcm.publish(kChanTick, &t);
  };
  tick(0, 0, 1);
  while (lcm.handleTimeout(0) > 0) {}
  EXPECT_TRUE(p.try_step());
  tick(1, 0, 2);  // the master says tick 1 has two parts; the second never arrives
  try {
    p.run();
    FAIL() << "expected a BusError";
  } catch (const BusError& e) {
    EXPECT_EQ(e.code(), kExitBusError);
    EXPECT_NE(std::string(e.what()).find("lost message"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("got 1 of 2 parts"), std::string::npos) << e.what();
  }
}

// Tests that the master's URL is the bus URL with the next port (memq stays memq).
TEST(Bus, MasterUrl) {
  EXPECT_EQ(master_url("udpm://239.255.76.67:7667?ttl=0"), "udpm://239.255.76.67:7668?ttl=0");
  EXPECT_EQ(master_url("memq://"), "memq://");
}

// Tests that outputs larger than one packet are split and reassembled in order.
TEST(Bus, LargeOutputsSpanSeveralPackets) {
  struct Big : Node {
    std::vector<std::size_t>* sizes;
    explicit Big(std::vector<std::size_t>* s) : sizes(s) {}
    void step(const StepContext&, const std::vector<Message>& inbox, Outbox& out) override {
      if (sizes) for (const auto& m : inbox) sizes->push_back(m.data.size());
      for (int i = 0; i < 5; ++i) out.publish_raw("BIG", std::vector<uint8_t>(20000, static_cast<uint8_t>(i)));
    }
  };
  std::vector<std::size_t> sizes;
  std::vector<InprocNode> nodes;
  nodes.push_back({0, "a", [] { return std::make_unique<Big>(nullptr); }});
  nodes.push_back({1, "b", [&] { return std::make_unique<Big>(&sizes); }});
  MasterResult r = run_inproc(opts({0, 1}, 4), nodes, FaultConfig{});
  EXPECT_EQ(r.exit_code, kExitOk);
  EXPECT_EQ(sizes.size(), 15u);
}

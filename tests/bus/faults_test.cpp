// Tests of seeded network fault injection (loss, delay, partitions) on the bus.
#include <gtest/gtest.h>

#include "bus/exit_codes.h"
#include "bus/faults.h"
#include "bus/inproc.h"
#include "domain/error.h"
#include "domain/scenario.h"
#include "rcll/attention_t.hpp"

using namespace rcll;
using namespace rcll::bus;

namespace {
struct Talker : Node {
  int id;
  std::map<int64_t, int>* received;                // tick -> messages received
  std::vector<std::pair<int64_t, int64_t>>* ages;  // (tick, sent_tick)
  Talker(int i, std::map<int64_t, int>* r, std::vector<std::pair<int64_t, int64_t>>* a) : id(i), received(r), ages(a) {}
  void step(const StepContext& ctx, const std::vector<Message>& inbox, Outbox& out) override {
    if (received) (*received)[ctx.tick] += static_cast<int>(inbox.size());
    if (ages) for (const auto& m : inbox) ages->emplace_back(ctx.tick, m.sent_tick);
    for (int i = 0; i < 10; ++i) {
      rcll::attention_t a;
      a.team = 0;
      a.message = "x";
      a.time_to_show = 0;
      out.publish("TALK", a);
    }
  }
};

MasterResult run_pair(const FaultConfig& f, std::map<int64_t, int>* rx, std::vector<std::pair<int64_t, int64_t>>* ages,
                      int64_t ticks = 200) {
  MasterOptions o;
  o.nodes = {2, 3};
  o.max_ticks = ticks;
  std::vector<InprocNode> nodes;
  nodes.push_back({2, "a", [] { return std::make_unique<Talker>(2, nullptr, nullptr); }});
  nodes.push_back({3, "b", [=] { return std::make_unique<Talker>(3, rx, ages); }});
  return run_inproc(o, nodes, f);
}

FaultConfig base() {
  FaultConfig f;
  f.seed = 42;
  f.nodes = {1, 2, 3, 4};
  return f;
}
}  // namespace

// Tests that the loss rate drops about that share of messages, the same ones every run.
TEST(Faults, LossIsSeededAndProportional) {
  FaultConfig f = base();
  f.loss = 0.3;
  std::map<int64_t, int> rx1, rx2;
  run_pair(f, &rx1, nullptr);
  run_pair(f, &rx2, nullptr);
  int total = 0;
  for (auto& [t, n] : rx1) total += n;
  EXPECT_EQ(rx1, rx2);
  EXPECT_NEAR(total / (199.0 * 10), 0.7, 0.05);
}

// Tests that delayed messages arrive 1..delay_ticks ticks late, never early.
TEST(Faults, DelayShiftsDelivery) {
  FaultConfig f = base();
  f.delay_ticks = 3;
  f.delay_rate = 0.5;
  std::vector<std::pair<int64_t, int64_t>> ages;
  run_pair(f, nullptr, &ages);
  int late = 0;
  for (auto [tick, sent] : ages) {
    int64_t age = tick - sent;
    EXPECT_GE(age, 1);
    EXPECT_LE(age, 4);
    late += age > 1;
  }
  EXPECT_GT(late, 700);
  EXPECT_LT(late, 1300);
}

// Tests that a partition drops everything between its two sides inside its window only.
TEST(Faults, PartitionWindow) {
  FaultConfig f = base();
  f.partitions.push_back({5.0, 10.0, {2}, {3}});
  std::map<int64_t, int> rx;
  run_pair(f, &rx, nullptr);
  for (auto& [tick, n] : rx) {
    double sent_s = (tick - 1) * 0.1;
    if (tick == 0) continue;
    if (sent_s >= 5.0 - 1e-9 && sent_s < 10.0 - 1e-9) EXPECT_EQ(n, 0) << tick;
    else EXPECT_EQ(n, 10) << tick;
  }
}

// Tests that nodes outside the fault set (the sim) are never affected.
TEST(Faults, OnlyBetweenListedNodes) {
  FaultConfig f = base();
  f.loss = 1.0;
  EXPECT_EQ(f.fate(0, 2, 5, 1, 0.5), 0);
  EXPECT_EQ(f.fate(2, 3, 5, 1, 0.5), -1);
}

// Tests that the network section is read strictly, naming the bad key.
TEST(Faults, ParsesNetworkSection) {
  auto s = domain::load_scenario_string(
      "teams: {cyan: {name: A, robots: 3}}\nfield: {machines: {C-BS: {zone: C_Z44, rotation: 90}}}\n"
      "network: {loss: 0.1, partitions: [{from_s: 1, to_s: 2, a: [agent-cyan-1], b: [refbox]}]}\n",
      "t.yaml", "");
  FaultConfig f = parse_faults(s);
  EXPECT_DOUBLE_EQ(f.loss, 0.1);
  ASSERT_EQ(f.partitions.size(), 1u);
  EXPECT_EQ(*f.partitions[0].a.begin(), 2);
  auto bad = domain::load_scenario_string(
      "teams: {cyan: {name: A, robots: 3}}\nfield: {machines: {C-BS: {zone: C_Z44, rotation: 90}}}\n"
      "network: {los: 0.1}\n",
      "t.yaml", "");
  try {
    parse_faults(bad);
    FAIL();
  } catch (const domain::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.yaml:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("network.los"), std::string::npos) << e.what();
  }
  // a node that is not in the game, or on both sides, would make a fault that never happens
  auto error = [](const std::string& network) {
    try {
      parse_faults(domain::load_scenario_string(
          "teams: {cyan: {name: A, robots: 2}}\nfield: {machines: {C-BS: {zone: C_Z44, rotation: 90}}}\nnetwork: " + network + "\n",
          "t.yaml", ""));
    } catch (const domain::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("{partitions: [{from_s: 1, to_s: 2, a: [agent-cyan-3], b: [refbox]}]}")
                .find("key 'network.partitions[0].a': node 'agent-cyan-3' is not in this game"),
            std::string::npos);
  EXPECT_NE(error("{partitions: [{from_s: 1, to_s: 2, a: [agent-cyan-1], b: [agent-magenta-1]}]}")
                .find("node 'agent-magenta-1' is not in this game"),
            std::string::npos);
  EXPECT_NE(error("{loss: 0.1, nodes: [refbox, gateway]}").find("key 'network.nodes': node 'gateway' is not in this game"),
            std::string::npos);
  EXPECT_NE(error("{partitions: [{from_s: 1, to_s: 2, a: [agent-cyan-1, refbox], b: [refbox]}]}")
                .find("key 'network.partitions[0].b': node 'refbox' is on both sides"),
            std::string::npos);
  EXPECT_EQ(error("{partitions: [{from_s: 1, to_s: 2, a: [agent-cyan-1, sim], b: [agent-cyan-2, refbox]}]}"), "");
}

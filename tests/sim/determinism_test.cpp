#include <gtest/gtest.h>

#include <rcll/skill_command_t.hpp>

#include <set>

#include "bus/node.h"
#include "scripted_game.h"
#include "sim/sim_node.h"

namespace rcll::sim {
namespace {
using namespace test;

uint64_t run_game(uint64_t seed) {
  auto s = make_scenario(kScriptedSim, 3, 3, seed);
  World w(read_config(s), domain::game_layout(s));
  scripted_game(w, 1020);
  return w.hash();
}

// Tests that a scripted 1020 s six-robot game with failures hashes the same twice and to the golden value.
TEST(Determinism, ScriptedGameHash) {
  uint64_t a = run_game(3);
  uint64_t b = run_game(3);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, 0xe689d1b1347eb216ULL) << std::hex << "hash 0x" << a;
}

// Tests that the scripted game did real work: robots moved, workpieces went through machines.
TEST(Determinism, ScriptedGameDoesWork) {
  auto s = make_scenario(kScriptedSim, 3, 3, 3);
  World w(read_config(s), domain::game_layout(s));
  int succeeded = 0;
  std::vector<int> last_id(w.robots().size(), -1);
  scripted_game(w, 300, [&] {
    for (std::size_t i = 0; i < w.robots().size(); ++i)
      if (w.robots()[i].status == skill::kSucceeded && w.robots()[i].cmd.id != last_id[i]) {
        last_id[i] = w.robots()[i].cmd.id;
        ++succeeded;
      }
  });
  EXPECT_GT(succeeded, 40);
  int rings = 0;
  for (const auto& [id, wp] : w.workpieces()) rings += static_cast<int>(wp.rings.size());
  EXPECT_GT(rings, 0);
}

// Tests that every failed skill of a scripted game with failures carries a failure code, and no other status does.
TEST(Determinism, EveryFailureHasACode) {
  auto s = make_scenario(kScriptedSim, 3, 3, 3);
  World w(read_config(s), domain::game_layout(s));
  int failed = 0;
  std::set<int> codes;
  scripted_game(w, 300, [&] {
    for (std::size_t i = 0; i < w.robots().size(); ++i) {
      const SkillStatus st = w.status(i);
      if (st.status == skill::kFailed) {
        ++failed;
        EXPECT_NE(st.error, skill_error::kNone) << st.reason;
        codes.insert(st.error);
      } else {
        EXPECT_EQ(st.error, skill_error::kNone) << st.reason;
      }
    }
  });
  EXPECT_GT(failed, 0);
  EXPECT_GE(codes.size(), 2u);  // the script's failures are of more than one kind
}

// Hash of every byte the node publishes over 60 s with a few commands and failures on.
uint64_t node_output_hash() {
  auto node = make_node(make_scenario(kScriptedSim, 3, 3, 5), 0);
  uint64_t h = 1469598103934665603ULL;
  bus::Outbox out;
  for (int k = 0; k < 600; ++k) {
    std::vector<bus::Message> in;
    if (k % 50 == 1) {
      for (int r = 1; r <= 3; ++r) {
        rcll::skill_command_t c{};
        c.team = 0;
        c.robot = r;
        c.id = k * 10 + r;
        c.skill = k == 1 ? skill::kEnterField : skill::kMoveToMachine;
        c.machine = r == 1 ? "C-BS" : r == 2 ? "C-CS2" : "C-DS";
        c.side = 1;
        bus::Message m;
        m.channel = "CYAN/SKILL_COMMAND";
        m.data.resize(static_cast<std::size_t>(c.getEncodedSize()));
        c.encode(m.data.data(), 0, static_cast<int>(m.data.size()));
        in.push_back(m);
      }
    }
    bus::StepContext ctx;
    ctx.tick = k;
    ctx.time_us = int64_t(k) * 100000;
    out.clear();
    node->step(ctx, in, out);
    for (auto& [ch, data] : out.items()) {
      for (char c : ch) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
      for (uint8_t b : data) h = (h ^ b) * 1099511628211ULL;
    }
  }
  return h;
}

// Tests that two runs of the bus node publish byte-identical messages (the game log's content),
// and the same bytes as when the golden value was taken (it changes only with the log hashes).
TEST(Determinism, NodeOutputBytes) {
  const uint64_t a = node_output_hash();
  EXPECT_EQ(a, node_output_hash());
  EXPECT_EQ(a, 0xb91c5629fda96948ULL) << std::hex << "hash 0x" << a;
}

}  // namespace
}  // namespace rcll::sim

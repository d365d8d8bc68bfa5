#include <gtest/gtest.h>

#include "scripted_game.h"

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
  EXPECT_EQ(a, 0xc0e599065ca6d70cULL) << std::hex << "hash 0x" << a;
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

}  // namespace
}  // namespace rcll::sim

// sim_bench: median wall time of one 100 ms tick with six robots driving, and the physics
// wall time of a whole scripted 1020 s game. Not a test: prints figures only.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "bus/node.h"
#include "scripted_game.h"
#include "sim/sim_node.h"

int main() {
  using namespace rcll::sim;
  using clock = std::chrono::steady_clock;
  auto s = test::make_scenario(test::kScriptedSim, 3, 3, 3);
  SimConfig cfg = read_config(s);
  auto layout = rcll::domain::game_layout(s);
  for (int rep = 0; rep < 3; ++rep) {
    World w(cfg, layout);
    std::vector<double> ticks;
    std::map<std::string, int> outcomes;  // skill outcomes of the run, by reason
    std::vector<int> seen(w.robots().size(), -1);
    ticks.reserve(10200);
    auto t_prev = clock::now();
    test::scripted_game(w, 1020, [&] {
      auto now = clock::now();
      ticks.push_back(std::chrono::duration<double, std::micro>(now - t_prev).count());
      for (std::size_t i = 0; i < w.robots().size(); ++i) {
        const RobotState& r = w.robots()[i];
        if (r.status != skill::kRunning && r.cmd.id != seen[i]) {
          seen[i] = r.cmd.id;
          outcomes[r.status == skill::kSucceeded ? "succeeded" : "failed: " + r.reason]++;
        }
      }
      t_prev = clock::now();
    });
    double total = 0;  // the world's steps only (the script's bookkeeping is left out)
    for (double us : ticks) total += us * 1e-6;
    std::vector<double> sorted = ticks;
    std::sort(sorted.begin(), sorted.end());
    std::printf("run %d: robots %zu, ticks %zu, median tick %.1f us, p99 %.1f us, max %.1f us, 1020 s game %.3f s\n",
                rep + 1, w.robots().size(), ticks.size(), sorted[sorted.size() / 2],
                sorted[sorted.size() * 99 / 100], sorted.back(), total);
    if (rep == 0)
      for (const auto& [k, n] : outcomes) std::printf("  %5d  %s\n", n, k.c_str());
  }
  // the bus node: six robots entering the field, then standing; includes the LCM encoding of
  // statuses, sensors and the world state
  {
    auto node = make_node(s, 0);
    rcll::bus::Outbox out;
    std::vector<double> ticks;
    for (int k = 0; k < 2000; ++k) {
      rcll::bus::StepContext ctx;
      ctx.tick = k;
      ctx.time_us = int64_t(k) * 100000;
      out.clear();
      auto t0 = clock::now();
      node->step(ctx, {}, out);
      ticks.push_back(std::chrono::duration<double, std::micro>(clock::now() - t0).count());
    }
    std::sort(ticks.begin(), ticks.end());
    std::printf("node: median tick %.1f us (step + LCM encoding of %zu messages)\n", ticks[ticks.size() / 2],
                out.items().size());
  }
  return 0;
}

// Decision-step benchmark of the executive (not a test): one robot's Executive plays a scripted
// 1020 s production game against the fake refbox/sim of tests/agent/fake_world.h (C0..C3 orders
// with staggered delivery windows, some injected skill failures), in ticks of 0.1 s. Only
// Executive::step is timed (std::chrono::steady_clock, here only); prints median, p90 and max
// of a step in microseconds. Usage: agent_bench [games=3] [seconds=1020]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "tests/agent/fake_world.h"
#include "tests/common/bench_args.h"

using namespace rcll::agent;
using rcll::skill_command_t;

int main(int argc, char** argv) {
  const int games = static_cast<int>(rcll_test::bench_arg(argc, argv, 1, 3, 1, 1000, true, "games"));
  const double seconds = rcll_test::bench_arg(argc, argv, 2, 1020, 1, 1e5, false, "seconds");
  std::vector<double> us;
  int delivered = 0;
  for (int game = 0; game < games; ++game) {
    test::FakeWorld w;
    // orders as a refbox game would post them: complexities C0..C3, windows spread over the game
    w.add_order(1, 0, 1, 2);
    w.add_order(2, 1, 2, 1, {1});
    w.add_order(3, 2, 3, 2, {3, 2});
    w.add_order(4, 3, 1, 1, {4, 1, 3});
    w.add_order(5, 0, 2, 1).delivery_period_begin = 300;
    w.add_order(6, 1, 1, 2, {2}).delivery_period_begin = 450;
    w.add_order(7, 0, 3, 2).delivery_period_begin = 600;
    w.add_order(8, 2, 2, 1, {1, 4}).delivery_period_begin = 700;
    w.fail_next[skill_command_t::GET_FROM_CONVEYOR] = 1 + game;
    w.fail_next[skill_command_t::PUT_ON_CONVEYOR] = 1;
    ExecConfig cfg = test::single_robot_config();
    cfg.seed = 1 + game;
    Executive ex(cfg);
    while (w.now < seconds - 1e-9) {
      Inputs in = w.inputs();
      const auto t0 = std::chrono::steady_clock::now();
      Outputs o = ex.step(in, w.now);
      const auto t1 = std::chrono::steady_clock::now();
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      w.apply(o, w.now + 0.1);
    }
    for (const auto& [id, o] : w.orders) delivered += o.quantity_delivered_cyan;
  }
  std::sort(us.begin(), us.end());
  if (us.empty()) return 1;
  auto at = [&](double q) { return us[std::min(us.size() - 1, static_cast<std::size_t>(q * (us.size() - 1) + 0.5))]; };
  std::printf("agent_bench: %d game(s) x %.0f s, %zu decision steps, %d products delivered\n", games, seconds, us.size(), delivered);
  std::printf("step_us median %.1f p90 %.1f max %.1f\n", at(0.5), at(0.9), us.back());
  return 0;
}

#pragma once
// `rcll-bench sweep SCENARIO --param k=v1,v2,... [--param k2=w1,w2,...] --seeds 1-20`:
// failure-injection experiments over a grid of one or two scenario keys. Every grid point is a
// batch scenario with `--set k=v` overrides (all checked before any game starts); writes the
// batch (results.csv, summary.json), sweep.csv (one row per grid point: n, mean, stdev, 95 %
// interval, median, min, max of the metric) and sweep.png (the mean with its 95 % interval
// against the first key, one line per value of the second). With `--against paper|FILE` also
// fidelity.csv and its table: per grid point the games' goal classes and score held against the
// reference as `report --against` does (classes on target; rate, d-rate and t-ratio per target
// class; relative deviation, C0 productions in range, and all targets met, game_targets()): a
// recalibration's many-game statistics in one command.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace rcll::bench {

struct SweepParam {
  std::string key;
  std::vector<std::string> values;
};
/// "sim.failures.shelf_get.p=0,0.1,0.35" -> key and values; throws domain::InputError naming it.
SweepParam parse_sweep_param(const std::string& arg);

struct SweepOptions {
  std::string scenario, seeds = "1-20", out, metric, layouts;
  std::string against;  // "paper", a reference file, or "" (no fidelity table)
  std::vector<std::string> params, overrides;
  int jobs = 0;
  bool frames = false, multi_process = false, keep_logs = true;
};
int cmd_sweep(const SweepOptions& o);
void add_sweep_command(CLI::App& app, std::function<int()>& selected);

}  // namespace rcll::bench

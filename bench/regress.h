#pragma once
// `rcll-bench regress SUITE.yaml --baseline FILE`: play a suite (scenarios, seeds, layouts)
// as a batch and hold its metrics against a committed baseline; exit 1 with a table of what
// got worse. JUnit XML (one test case per scenario and metric), --update-baseline, and
// --exact (every game's log hash must match; names the first game that differs).
//
// Suite file (paths relative to the suite's folder):
//   name: ci
//   seeds: 1-6                       # default for every scenario
//   layouts: ../../field-layouts/x   # optional folder of layouts (as batch --layouts)
//   scenarios:
//     - file: ../default.yaml
//     - {file: ../paper-failures.yaml, seeds: 1-4, set: [sim.failures.move.p=0.1], label: pf}
//   metrics:                         # per metric: how much worse the mean may get
//     score_cyan: {tolerance: 10}            # points (absolute, in the metric's worse direction)
//     deliveries_cyan: {tolerance_pct: 10}   # percent of the baseline mean
//     goal_failures: {alpha: 0.05}           # fail only when significantly worse (paired test)
//   (tolerance and alpha together: fail when beyond the tolerance AND significant)
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "bench/batch.h"

namespace rcll::bench {

struct SuiteMetric {
  std::string name;
  double tolerance = -1;      // absolute; < 0 = not set
  double tolerance_pct = -1;  // percent of the baseline mean; < 0 = not set
  double alpha = -1;          // < 0 = not set
  int direction = 0;          // +1 higher is better, -1 lower is better (default: metric_direction)
};

struct Suite {
  std::string file, name;
  BatchSpec batch;            // scenarios, seeds (per scenario via jobs), layouts
  std::vector<BatchSpec> parts;  // one per scenario entry (each its seeds/layouts)
  std::vector<SuiteMetric> metrics;
};

/// Reads and checks a suite (throws domain::InputError naming file, line and key).
Suite load_suite(const std::string& file);

struct RegressOptions {
  std::string suite, baseline, junit, out;
  bool update = false, exact = false;
  int jobs = 0;
};
int cmd_regress(const RegressOptions& o);
void add_regress_command(CLI::App& app, std::function<int()>& selected);

}  // namespace rcll::bench

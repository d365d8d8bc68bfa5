#pragma once
// Running one game: in-process over memq, or multi-process over udpm inside a private network
// namespace, with one process per component. Leaves a run directory (architecture.md section 8).
#include <cstdint>
#include <string>
#include <vector>

#include "domain/scenario.h"

namespace rcll::bench {

struct RunOptions {
  std::string scenario_file;
  long long seed = -1;          // -1: the scenario's
  std::string out_dir;          // "" = runs/<name>-seed<seed>
  bool realtime = false;
  bool inproc = false;
  bool quiet = false;           // no progress output
  std::string bin_dir;          // where rcll-sim, rcll-refbox, rcll-agent live ("" = next to rcll-bench)
  std::vector<std::string> overrides;  // `--set key.path=value`, applied to the scenario in order
  bool frames = true;           // write the end-of-game PNG snapshot
};

struct ProcessRecord {
  std::string name;             // "sim", "agent-cyan-2"
  std::string exit_status;      // "exit 0", "killed by SIGKILL (scheduled outage)", ...
  int exit_code = 0;            // -signal if killed
  long max_rss_kb = 0;          // peak resident set size
  int starts = 1;
};

struct RunResult {
  int exit_code = 0;            // ExitCode
  std::string out_dir;
  std::string message;          // why it failed, "" if fine
  double wall_seconds = 0;
  std::vector<ProcessRecord> processes;
};

/// Loads and validates everything first (no process starts on bad input), then plays.
RunResult run_game(const RunOptions& opts);

/// Checks a scenario (with `--set` overrides) and every component section without running
/// anything (throws InputError; errors about an overridden key name the `--set` argument).
domain::Scenario load_and_validate(const std::string& file, long long seed,
                                   const std::vector<std::string>& overrides = {});

}  // namespace rcll::bench

#pragma once
// `rcll-bench batch`: the cross product scenarios x layouts x seeds, N games at a time, one run
// directory per game, then results.csv and summary.json (bench/results.h).
//
// Each game runs in its own forked child process (in-process components over memq:// by
// default, or the multi-process game with --multi-process). Why not threads of one process:
// the component libraries are not written for threads (the render library is documented as
// not thread-safe, run_game keeps its signal state and progress throttle in globals, and a
// crash or abort in one game would take every game with it). A fork costs about a
// millisecond per ~1 s game, isolates crashes (a crashed game is a row with its signal), and
// gives an exact peak RSS per game from wait4.
#include <string>
#include <vector>

#include "bench/results.h"

namespace rcll::bench {

struct BatchScenario {
  std::string file;                    // scenario YAML
  std::vector<std::string> overrides;  // `--set` arguments for this scenario
  std::string label;                   // "" = the scenario's name
};

struct BatchSpec {
  std::vector<BatchScenario> scenarios;
  std::string seeds;                   // "1-100", "1,4,9", "1-5,10"; "" = each scenario's own seed
  std::string layouts_dir;             // "" = each scenario's own field; else every *.json / *.yaml in it
  int jobs = 0;                        // games at a time; 0 = number of cores
  bool multi_process = false;          // one process per component (private network namespace per game)
  bool frames = false;                 // end-of-game PNG per game
  bool keep_logs = true;               // keep game.lcmlog (~15 MB per 17-minute game); report.json keeps its hash
  std::string out;                     // batch directory
  std::string bin_dir;                 // component executables for --multi-process ("" = next to rcll-bench)
  bool progress = true;                // live progress line on stderr
  bool summary_line = true;            // per-scenario result lines and the throughput figure at the end
};

/// One planned game.
struct Job {
  std::string dir;                     // relative to the batch directory: <label>[/<layout>]/seed<NNNN>
  std::string label, scenario_file, layout;
  std::vector<std::string> overrides;  // the scenario's plus the layout's
  long long seed = 0;
  std::string resolved;                // the resolved scenario.yaml it will write (a changed one is replayed)
  bool host_ports = false;             // its gateway binds ports on the host's loopback: one such game at a time
};

/// "1-100" -> 1..100; throws domain::InputError naming `what` (e.g. "--seeds 1-x").
std::vector<long long> parse_seeds(const std::string& spec, const std::string& what);

/// Loads and checks every scenario x layout before any game starts (throws domain::InputError
/// naming the file, line and key, or the `--set` argument) and lists the games.
std::vector<Job> plan_batch(const BatchSpec& spec);

struct BatchOutcome {
  int exit_code = 0;                   // 0 all played fine, 1 some game failed, 6 interrupted
  int played = 0, skipped = 0, failed = 0, unplayed = 0;
  std::vector<GameRow> rows;           // every finished (or failed) game of the plan
  std::vector<Gap> gaps;
  double wall_s = 0;
};

/// Plays the planned games not yet finished in spec.out (resume), then writes batch.json,
/// results.csv and summary.json. SIGINT/SIGTERM stop it after the running games; finished ones stay.
BatchOutcome run_batch(const BatchSpec& spec, const std::vector<Job>& jobs);

/// Plays jobs[first..last] one after another in this process's children, without the merge
/// step (for GNU parallel / Slurm: `batch ... --job K`). Returns the worst exit code.
int run_batch_jobs(const BatchSpec& spec, const std::vector<Job>& jobs, std::size_t first, std::size_t last);

/// The whole command: plan, then emit (parallel / slurm), --job, or play.
struct BatchCli {
  BatchSpec spec;
  std::vector<std::string> files, overrides;
  std::string emit;                    // "", "parallel", "slurm"
  std::string job;                     // "", "K" or "K-L"
};
int cmd_batch(BatchCli& cli);

int default_jobs();

}  // namespace rcll::bench

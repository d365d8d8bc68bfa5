#pragma once
// The one-game-one-directory contract of batches and its merge step: a run directory holds
// report.json (every game) and status.json (games played by `batch`: label, layout, seed, exit
// status, wall time, peak RSS). `collect` reads run directories made anywhere (a batch, GNU
// parallel, a Slurm array, plain `rcll-bench run`) into rows; `write_results_csv` and
// `summary_json` turn rows into results.csv and summary.json.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/report_schema.h"

namespace rcll::bench {

/// One game. Metric names: score_<team>, deliveries_<team>, deliveries_<team>_C0..C3,
/// points_<team>.<kind> (sum of awards of that kind), faults.<kind> (injected faults),
/// goal_failures, action_failures. Teams without robots have no columns.
struct GameRow {
  std::string dir;            // run directory (as found)
  std::string label;          // scenario label (batch: scenario name, sweep: "name k=v")
  std::string layout;         // layout stem ("default", "benchmark_003") or "-"
  long long seed = -1;
  int exit_code = 0;          // ExitCode of the game (0 = played to its end)
  std::string status;         // "ok", "exit 3", "killed by SIGSEGV", ...
  std::string message;        // why it failed ("" if fine)
  double wall_s = 0;
  long peak_rss_kb = 0;
  std::string log_sha256;
  std::map<std::string, double> metrics;
  // for the summary's tables (not in results.csv)
  std::map<std::string, GoalTally> goals;  // per goal class
  struct ActionClass { int n = 0, failed = 0; };
  std::map<std::string, ActionClass> actions;
  bool ok() const { return exit_code == 0; }
  std::string key() const { return layout + "/seed" + std::to_string(seed); }  // pairs games of two batches
};

/// A run directory that should hold a game but does not (missing, unreadable, corrupt).
struct Gap {
  std::string dir;
  std::string why;
};

/// Reads one run directory; throws std::runtime_error naming the file when it is corrupt.
GameRow read_run_dir(const std::string& dir);

/// Every game under the given paths: a batch directory (its batch.json names the run
/// directories it expects: missing ones are gaps), a run directory, or any folder (searched
/// for run directories). Rows in a stable order (label, layout, seed, dir).
void collect(const std::vector<std::string>& paths, std::vector<GameRow>& rows, std::vector<Gap>& gaps);

/// Metric orientation: +1 higher is better (scores, deliveries, points), -1 lower is better
/// (goal and action failures), 0 neutral (injected faults).
int metric_direction(const std::string& metric);
/// A name results.csv can have as a metric: score_<team>, deliveries_<team>[_C0..C3],
/// goal_failures, action_failures, points_<team>.<kind>, faults.<kind> (team cyan or magenta).
bool known_metric(const std::string& metric);
/// What known_metric accepts, for refusals ("expected ...").
extern const char* const kMetricNames;

void write_results_csv(const std::string& path, const std::vector<GameRow>& rows);
/// Reads a results.csv written by write_results_csv (throws std::runtime_error naming file:line).
std::vector<GameRow> read_results_csv(const std::string& path);
nlohmann::json summary_json(const std::vector<GameRow>& rows, const std::vector<Gap>& gaps);

/// Writes results.csv and summary.json into out_dir; prints gaps to stderr. Returns the
/// number of gaps.
int write_merged(const std::string& out_dir, const std::vector<GameRow>& rows, const std::vector<Gap>& gaps);

/// `rcll-bench merge DIR... [--out DIR]`: exit 0, or 1 when a run directory is missing or corrupt.
int cmd_merge(const std::vector<std::string>& dirs, std::string out);

}  // namespace rcll::bench

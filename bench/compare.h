#pragma once
// `rcll-bench compare A B`: per scenario and metric, the difference B - A with a 95 % interval,
// a test suited to game scores and a verdict (better / worse / no significant change at alpha).
// Games of A and B that share every (layout, seed) are paired (paired t and Wilcoxon signed-rank);
// otherwise Welch's t and Mann-Whitney U. A summary.json holds only moments: Welch's t alone.
// The verdicts hold the p values of all the comparisons made together: Holm-adjusted by default
// (a family-wise false alarm of at most alpha over the 14 default metrics of two teams, not up to 1 - 0.95^14),
// leaving out the metrics whose two sides hold the same values; or each on its own with
// `--correction none`.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/results.h"
#include "bench/stats.h"

namespace rcll::bench {

/// One side of a comparison: a batch directory (results.csv, or its run directories), a folder
/// of run directories, a results.csv, or a summary.json.
struct Side {
  std::string path;
  bool moments_only = false;   // a summary.json: n, mean, stdev per metric
  std::vector<GameRow> rows;
  nlohmann::json summary;      // moments_only: the summary.json
  std::vector<Gap> gaps;
  std::vector<std::string> labels() const;
};
/// Throws std::runtime_error naming the file when it cannot be read.
Side load_side(const std::string& path);

struct CompareOptions {
  double alpha = 0.05;
  bool all_metrics = false;              // also points_<team>.<kind> and faults.<kind>
  std::vector<std::string> metrics;      // only these ("" = default set)
  bool holm = true;                      // verdicts on Holm-adjusted p (false: each p on its own)
};

struct MetricComparison {
  std::string label_a, label_b, metric;
  int na = 0, nb = 0;
  double mean_a = 0, mean_b = 0;
  bool paired = false;
  stats::Test test;          // paired t / Welch t
  stats::Test rank;          // Wilcoxon signed-rank / Mann-Whitney U (name empty for summaries)
  int direction = 0;         // metric_direction
  double p_adjusted = 1;     // test.p adjusted over all the comparisons made together (= test.p without)
  std::string verdict;       // "better", "worse", "changed" (neutral metric), "no significant change"
};

std::vector<MetricComparison> compare_sides(const Side& a, const Side& b, const CompareOptions& o);
/// A comparison whose sides hold the same values (game for game when paired, one constant value
/// when not): no difference and no spread, so no test can call it changed. Holm's family leaves
/// it out (it can raise no false alarm), so that a metric all games agree on costs no power.
bool same_values(const MetricComparison& c);
/// Compares two sets of games of one scenario on one metric (missing values count as 0).
MetricComparison compare_metric(const std::vector<const GameRow*>& a, const std::vector<const GameRow*>& b,
                                const std::string& metric, double alpha);
std::string verdict_of(const stats::Test& t, int direction, double alpha);
/// The verdict of a difference whose p (adjusted or not) is held against alpha.
std::string verdict_at(double p, double diff, int direction, double alpha);

std::string compare_table(const std::vector<MetricComparison>& c, const Side& a, const Side& b, const CompareOptions& o);
nlohmann::json compare_json(const std::vector<MetricComparison>& c, const Side& a, const Side& b, const CompareOptions& o);

/// Exit 0 when nothing got worse, 1 when some metric got worse, 2 on bad input.
int cmd_compare(const std::string& a, const std::string& b, const CompareOptions& o, const std::string& json_out);

}  // namespace rcll::bench

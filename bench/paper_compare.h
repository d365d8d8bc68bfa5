#pragma once
// `rcll-bench report RUN_DIR... --against paper|FILE`: the goal classes and game figures of
// one or many runs beside reference numbers from real games — the paper's Figure 6 and
// section 7 (built in), or a team's own numbers in the same format (a YAML file):
//
//   goals:                     # per goal class, once (paper or bench names; MOUNT-CAP = PRODUCE-CX,
//     FILL-CAP: {finished: 108, failed: 113, time_finished: 7152.17, time_failed: 3474.16}
//     ...                      # DISCARD = DISCARD-UNKNOWN, WAIT-FOR-MPS = WAIT-FOR-MPS-PROCESS;
//                              #  failed and time_failed optional: without time_failed, failed
//                              #  goals have no time, shown as "-", never taken as 0 s)
//   game:                      # each figure optional: one left out is shown, not judged
//     score_mean: 123          # points per game of the team
//     score_median: 135
//     score_reldev: 0.43       # standard deviation / mean of the score per game
//     deliveries: {C0: 33, C1: 3, C2: 6, C3: 0}   # over all games (shares are compared)
//     c0_production_s: [150, 240]                 # where most C0 productions lie, s
//   actions:                   # optional, a team's own skill logs: per action of the bench
//     wp-get: {finished: 480, failed: 90, time_finished: 8100, time_failed: 1400}
//     ...                      # (finished = executed successfully; times: summed seconds)
//   monitoring:                # optional, the paper's section 7 "Execution Monitoring"
//     retried_plans: 134       # plans with at least one action retry
//     retried_finished_share: 0.22   # of those, the share whose goal succeeded
//     stuck_actions: 422       # actions aborted as stuck (preconditions not met before the timeout)
//     stuck_machine_share: 0.83      # of those, machine steps
//
// `rcll-bench report --print-reference` writes the paper's numbers in that format.
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bench/report_schema.h"
#include "domain/yaml_reader.h"

namespace rcll::bench {

/// The paper's section 7 "Execution Monitoring" figures (bench/monitoring.cpp), for reading (no
/// target): plans with at least one action retry (a goal whose wp-get was tried again, the one
/// action the 2019 agent retries) and the share of those goals that finished; actions aborted
/// as stuck (their preconditions or the machine's state did not come before the timeout) and the
/// share of them that are machine steps (the exogenous operators: bs-dispense, cs-mount-cap, ...).
struct Monitoring {
  bool given = false;               // a reference file without `monitoring:` has none
  int retried_plans = 0;
  double retried_finished_share = 0;
  int stuck = 0;
  double stuck_machine_share = 0;
};

struct Reference {
  std::string name;                            // "paper" or the file
  std::vector<std::string> order;              // goal classes in table order
  std::map<std::string, GoalTally> goals;      // by reference class name
  std::vector<std::string> targets;            // classes with the fidelity targets
  // The game figures (`game:`); a team's file may leave any out (not judged then, not 0).
  std::optional<double> score_mean, score_median, score_reldev;
  std::optional<std::map<std::string, int>> deliveries;   // C0..C3 over all games
  std::optional<std::pair<double, double>> c0_range;      // most C0 productions lie in [lo, hi] s
  std::vector<std::string> action_order;       // the reference's own actions (none in the paper's)
  std::map<std::string, GoalTally> actions;    // by action name: finished = executed successfully
  Monitoring monitoring;                       // the paper's: 134 plans with a retry, 22 % finished; 422 stuck, 83 % machine steps
};

/// The team of a goal's robot by its prefix: "cyan" (C-), "magenta" (M-), "" otherwise.
std::string robot_team(const GoalRecord& g);

/// The paper's Figure 6 and section 7 (Carologistics, RoboCup 2019).
Reference paper_reference();
/// A reference file in the format above; throws domain::InputError (file:line:col: key ...).
Reference load_reference(const std::string& file);
/// The paper's reference in the file format.
std::string reference_yaml(const Reference& r);
/// A reference made of the bench's own runs (`report RUN_DIR... --print-reference`): every goal
/// class they have goals of, under the bench's names, the score figures, the deliveries and the
/// execution monitoring (when it has retried plans and stuck actions); no C0 range. To freeze a
/// calibration, or to hold another build's or agent's games against these.
Reference reference_from_runs(const std::vector<Report>& reports, const std::string& name);
/// One class's (or action's) line of the file format; without time_failed when the file that
/// gave it had none for its failed goals (t_failed NaN: printed "-", null in the JSON).
std::string tally_yaml(const std::string& name, const GoalTally& t);

/// The target for a goal class (and the mark of an action row): the bench's mean time of
/// finished ones within 0.75..1.33 of the reference's and its failure rate within 0.12.
bool on_target(double time_ratio, double rate_delta);
/// A d-rate and a t-ratio as the tables print them: two decimals, or as many more (up to six) as
/// it takes for the printed value to fall on the same side of the target as the value itself
/// (a d-rate of -0.124 misses |d-rate| <= 0.12: "-0.124", not "-0.12").
std::string delta_text(double rate_delta);
std::string ratio_text(double time_ratio);
/// bench / reference mean time of the finished ones (0 when either has none).
double time_ratio(const GoalTally& bench, const GoalTally& ref);

/// The bench class a reference class is measured on (MOUNT-CAP -> PRODUCE-CX, ...).
std::string bench_class(const std::string& reference_class);
/// Whether a class (the paper's or the bench's name) is one of the nine target classes.
bool target_class(const std::string& cls);

struct Comparison {
  struct Row {
    std::string cls;
    GoalTally bench, ref;
    bool target = false;
    double time_ratio = 0;  // bench / reference mean time of finished goals (0: no data)
    double rate_delta = 0;  // bench - reference failure rate
    bool ok = false;        // target class: ratio in [0.75, 1.33] and |delta| <= 0.12
    // The bench failure rate's 95 % interval over the runs (games resampled with replacement,
    // rate_interval()); both -1 with fewer than two runs or no goal of the class.
    double rate_lo = -1, rate_hi = -1;
  };
  std::vector<Row> rows;
  int runs = 0, team_games = 0;
  std::map<std::string, int> scenarios;        // runs per scenario name (several: a note that they are pooled)
  std::vector<double> scores;                  // per team and game
  double score_mean = 0, score_median = 0, score_reldev = 0;
  double score_lo = -1, score_hi = -1;         // the score mean's 95 % interval over the runs (as rate_lo)
  std::map<std::string, int> deliveries;       // C0..C3, summed over the team-games
  struct ActionRow {
    std::string group;      // a task type (move, conveyor+discard, shelf+slide) or one of its skills
    int n = 0, failed = 0;
    double time = 0;        // summed seconds
    double lo = 0, hi = 1;  // the paper's section 7 range for the failure rate
    double rate() const { return n ? static_cast<double>(failed) / n : 0.0; }
    bool ok() const { return n && rate() >= lo && rate() <= hi; }
  };
  /// The paper's three task types (section 7 "Action Level": moves, conveyor belt operations
  /// and discards, CS shelf and RS slide operations), each with its range: what is judged.
  std::vector<ActionRow> actions;
  /// The skills inside them (conveyor, discard, shelf, slide), for reading, not judged: the paper
  /// gives its rates per task type only.
  std::vector<ActionRow> action_skills;
  std::vector<double> c0_times;                // production time of each delivered C0, s
  double c0_median = 0;                        // of c0_times (0 without any)
  double c0_in_range = 0;                      // share of c0_times within the reference range
  /// Per action of the reference's own `actions:` (a team's skill logs): the bench's successful
  /// (FINAL) and failed ones beside the reference's; marked as a goal class would be (t-ratio of
  /// the successful ones in 0.75..1.33, |d-rate| <= 0.12), not part of the verdict.
  struct ActionRefRow {
    std::string action;
    GoalTally bench, ref;
    double time_ratio = 0, rate_delta = 0;
    bool ok = false;
  };
  std::vector<ActionRefRow> action_refs;
  /// The bench's execution monitoring, summed over the runs (given is true; the shares from the
  /// counts below).
  Monitoring monitoring;
  int retried_finished = 0, stuck_machine = 0;
};

/// The 95 % percentile bootstrap interval of a pooled failure rate, resampling whole runs
/// (games) with replacement: a game's goals are correlated (one broken machine fails several), so
/// the spread between sets of games is wider than a binomial interval says. Deterministic (a
/// fixed seed, `resamples` draws); {-1, -1} with fewer than two runs or no goals at all.
std::pair<double, double> rate_interval(const std::vector<GoalTally>& per_run, int resamples = 2000);
/// The Wilson score 95 % interval of a rate of `failed` in `failed + finished` goals: how sure a
/// reference's own rate is for its goal count (the paper's MOUNT-CAP: 12 of 29, 0.26..0.59);
/// {-1, -1} without goals.
std::pair<double, double> wilson_interval(int failed, int finished);

/// A reference file's {finished, failed, time_finished, time_failed} (failed and time_failed
/// default to 0), checked (counts and seconds >= 0, no other key).
GoalTally read_tally(domain::YamlMap& m);
/// The reference's own action numbers (action_reference.cpp): reads `actions:` of a reference
/// file (refusing an action the bench does not have, with the list of its actions); the rows of
/// the bench's actions beside them; their table; their lines in the file format.
void read_reference_actions(domain::YamlMap& root, Reference& r);
std::vector<Comparison::ActionRefRow> action_ref_rows(const std::vector<Report>& reports, const Reference& ref);
std::string format_action_refs(const Comparison& c, const Reference& ref);
std::string reference_actions_yaml(const Reference& r);

/// Execution monitoring (bench/monitoring.cpp): adds one game's retried plans and stuck actions
/// to c (its shares are set by finish_monitoring); the per-production-goal rates, both sides
/// divided by their finished and failed goals of the reference's classes but WAIT, GO-WAIT and
/// WAIT-FOR-MPS (the paper's 1132); the block of format_comparison; the reference file's
/// optional `monitoring:` (read, checked, written).
void add_monitoring(const Report& rep, Comparison& c);
void finish_monitoring(Comparison& c);
int production_goals(const std::vector<Comparison::Row>& rows, bool bench);
/// n per production goal of the bench's (or the reference's) side; 0 without goals.
double per_production_goal(const std::vector<Comparison::Row>& rows, int n, bool bench);
std::string format_monitoring(const Comparison& c, const Reference& ref);
void read_reference_monitoring(domain::YamlMap& root, Reference& r);
std::string reference_monitoring_yaml(const Reference& r);

/// Aggregates report.json objects (teams that scored or acted count as team-games).
Comparison compare(const std::vector<Report>& reports, const Reference& ref);
/// The target classes of a comparison and how many of them are on target: {on target, targets}.
std::pair<int, int> classes_on_target(const Comparison& c);
/// A game target's verdict; None when the reference gives no number to judge by.
enum class Verdict { None, Ok, Miss };
/// The three game-level targets of a comparison: the score mean within 30 of the
/// reference's; the score's relative deviation within the 30..60 % around the paper's
/// 43 %, scaled to the reference's own deviation (exactly 30..60 % against the paper; 14..28 %
/// against a team's 20 %); and most (over half) of the delivered C0s produced within the
/// reference's C0 range (none delivered: a miss). Each is judged only when the reference has its
/// figure (bench/game_figures.cpp).
struct GameTargets {
  // the bands; kPaperReldev is the paper's score_reldev (section 7: 43 %, paper_reference())
  static constexpr double kScoreBand = 30, kPaperReldev = 0.43, kReldevLo = 0.30, kReldevHi = 0.60;
  Verdict score = Verdict::None, reldev = Verdict::None, c0 = Verdict::None;
  double reldev_lo = 0, reldev_hi = 0;  // the deviation's band (with a reference deviation)
  int met() const { return (score == Verdict::Ok) + (reldev == Verdict::Ok) + (c0 == Verdict::Ok); }
  int count() const { return (score != Verdict::None) + (reldev != Verdict::None) + (c0 != Verdict::None); }
};
GameTargets game_targets(const Comparison& c, const Reference& ref);
/// The deliveries of one complexity: the bench's count, per team-game and share of all its
/// deliveries, beside the reference's count and share (the table's and the JSON's rows).
struct DeliveryShare {
  std::string complexity;  // C0..C3
  int bench = 0, ref = 0;
  double per_team_game = 0, bench_share = 0, ref_share = 0;
};
std::vector<DeliveryShare> delivery_shares(const Comparison& c, const Reference& ref);
/// All targets of a comparison and how many of them are met: the classes on target and the game
/// targets together, {met, targets}.
std::pair<int, int> targets_met(const Comparison& c, const Reference& ref);
std::string format_comparison(const Comparison& c, const Reference& ref);
/// The game level (bench/game_figures.cpp): the reference's `game:` section read and written, the
/// bench's score and C0 figures computed, and their lines with the targets met.
void read_reference_game(domain::YamlMap& root, Reference& r);
std::string reference_game_yaml(const Reference& r);
void game_figures(const Reference& ref, Comparison& c);
std::string format_game_figures(const Comparison& c, const Reference& ref);

/// One set of games of `report --against` (a run_dir argument) and its own comparison.
struct SetColumn {
  std::string name;
  Comparison c;
};
/// The per-set table (bench/per_set.cpp): per target class the d-rate on each set, a miss marked,
/// and the spread of the rate between sets; then classes on target, the game figures with their
/// verdicts (game_targets) and all targets met, per set and summed over the sets.
/// Every set must be compared with `ref`. "" for no set.
std::string format_per_set(const std::vector<SetColumn>& sets, const Reference& ref);

/// `report --against ... --json FILE` (bench/paper_compare_json.cpp): the numbers the tables print,
/// from the same Comparison. One comparison: runs, team_games, classes (bench and reference tallies
/// with their 95 % intervals, time_ratio (null without data), rate_delta, target, ok), task_types,
/// skills, reference_actions, game (each figure with its reference and verdict), targets (met, of).
nlohmann::json comparison_json(const Comparison& c, const Reference& ref);
/// {reference, pooled}; with sets also `sets` (each a comparison_json with its name) and
/// `sets_targets`, the targets met summed over the sets as the per-set table's last column.
nlohmann::json against_json(const Comparison& pooled, const std::vector<SetColumn>& sets, const Reference& ref);

/// The reports of every run_dir argument (a run, or a folder of runs found at their depth), in
/// order; reports[set_end[i-1], set_end[i]) came from dirs[i]. Exit code (bad input names the file).
int load_report_sets(const std::vector<std::string>& dirs, std::vector<Report>& reports, std::vector<std::size_t>& set_end);

/// CLI: `report RUN_DIR... --against WHAT [--causes]` (WHAT = paper or a reference file). RUN_DIRs
/// without a report.json but with run directories inside are expanded; with `causes`, why the
/// goals failed follows (bench/failure_causes.h); with `json_out`, against_json() is written there
/// too (a FILE that cannot be written: exit 2, after the tables). Exit code.
int report_against(const std::vector<std::string>& dirs, const std::string& against, bool causes = false,
                   const std::string& json_out = "");

}  // namespace rcll::bench

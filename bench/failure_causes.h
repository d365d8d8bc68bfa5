#pragma once
// `rcll-bench report RUN_DIR... --causes`: why the goals of each class failed, pooled over one or
// many runs. A failed goal's cause is the reason its agent recorded (the plan's failed action and
// its error, "bs-dispense MACHINE-STUCK PROCESSING", or why the goal was aborted,
// "MACHINE-BROKEN C-BS"), with numbers written as N and machines without their team prefix, so
// that the same cause of both teams and of every game falls into one row. Each row says how many
// goals it failed, its share of all finished and failed goals of the class (the shares add up to
// the class's failure rate, the figure `--against` judges) and how long those goals ran: what a
// team recalibrating a profile needs to see which physics makes a class fail. A class whose plan
// fetches its workpiece unless the robot holds it already (PRODUCE-C0, MOUNT-FIRST-RING, ...) is
// also split into the goals that fetched it and those that skipped the pick-up.
#include <string>
#include <vector>

#include "bench/paper_compare.h"
#include "bench/report_schema.h"

namespace rcll::bench {

/// One cause of failed goals of a class: the normalized reason, how many goals, their seconds.
struct CauseRow {
  std::string cause;
  int goals = 0;
  double seconds = 0;  // summed end - start of those goals
};

/// The failed goals of one class by cause, the most frequent first (ties by cause text).
struct ClassCauses {
  std::string cls;
  GoalTally tally;  // all finished and failed goals of the class
  std::vector<CauseRow> causes;
  // Classes whose plan fetches the workpiece unless the robot already holds it (pickup_param):
  // the goals whose robot went to the pick-up machine, and those that skipped the pick-up.
  GoalTally fetched, held;
};

/// The goal parameter that names where a class fetches its workpiece when the robot does not
/// hold it yet (cx-agent-2019.md: PRODUCE-C0 and MOUNT-FIRST-RING "bs", PRODUCE-CX "rs",
/// MOUNT-NEXT-RING "prev-rs", DELIVER "mps"); "" for the other classes.
std::string pickup_param(const std::string& cls);

/// Whether the goal's robot went to the pick-up machine `machine`: one of its actions that began
/// while the goal ran names it (parameter m or name, or a waiting point WAIT-<machine>-...).
/// `robot_actions`: the actions of the goal's robot, by start time.
bool went_to(const GoalRecord& g, const std::string& machine, const std::vector<const ActionRecord*>& robot_actions);

/// A goal's reason as a cause: numbers (with a sign that no word precedes) -> N, a machine's team
/// prefix dropped (C-BS -> BS), workpiece and cap carrier names -> WP / CC; "" -> "(no reason given)".
std::string normalize_cause(const std::string& reason);

/// Every class with at least one failed goal over `reports`: with a reference, in its order
/// first (its classes measured on the bench's, MOUNT-CAP on PRODUCE-CX), then the others by
/// failed goals, most first (ties by name).
std::vector<ClassCauses> failure_causes(const std::vector<Report>& reports, const Reference* ref = nullptr);

/// The causes as text: per class its goals, failures and mean time of a failed goal (with a
/// reference: the reference's too), then at most `top` causes, the rest summed in one line.
std::string format_failure_causes(const std::vector<ClassCauses>& classes, int runs, const Reference* ref = nullptr,
                                  int top = 8);

/// What asked for the machine resets: the CX resets a machine after a goal failed on it (a wp-get
/// failed after its retries, an exogenous machine step failed: cx-agent-2019.md "Re-evaluating"),
/// as an URGENT RESET-MPS goal of the team. Each finished or failed RESET-MPS goal is put down to
/// the failed goal of the same team that ended last in the kResetLookbackS before the reset began
/// and names the machine (in its reason or a parameter), as "<class>: <normalized cause>", or to
/// kNoResetCause. The paper counts 66 RESET-MPS goals over its games (Figure 6): the bench resets
/// far more often, and this says which physics asks for the resets.
inline constexpr double kResetLookbackS = 5.0;
inline constexpr const char* kNoResetCause = "(no failed goal on the machine just before)";
struct ResetCauses {
  int resets = 0;
  int team_games = 0;           // per run, the teams whose robots ran goals
  std::vector<CauseRow> after;  // most first (ties by text); seconds: the resets' own durations
};
ResetCauses reset_causes(const std::vector<Report>& reports);

/// The resets as text (nothing when there were none): the count per team-game, with a reference its
/// RESET-MPS goals, then at most `top` causes, the rest summed in one line.
std::string format_reset_causes(const ResetCauses& rc, int runs, const Reference* ref = nullptr, int top = 8);

/// CLI: `report RUN_DIR... --causes` without --against: the causes of every run pooled (a
/// RUN_DIR may be a folder of runs). Exit code.
int report_causes(const std::vector<std::string>& dirs);

}  // namespace rcll::bench

#pragma once
// report.json: derived from the game log (score, REPORT records) plus run facts, in the typed
// schema of bench/report_schema.h. The log is read once: the report and the audit
// (bench/audit.h) are fed from the same pass.
#include <functional>
#include <string>

#include "bench/audit.h"
#include "bench/game.h"
#include "bench/report_schema.h"
#include "bus/log_reader.h"
#include "domain/scenario.h"

namespace rcll::bench {

std::string sha256_file(const std::string& path);

/// Reads the game log once, handing each event to `on_event`. Returns "" after a clean end, else
/// what stopped the reading (a truncation, a corruption, a file that cannot be opened).
std::string scan_game_log(const std::string& log_path, const std::function<void(const bus::LogEvent&)>& on_event);

/// The report's part of the pass over the log: the score and phase from GAME_STATE, the REPORT
/// records by section (a record of a typed section that does not fit the schema goes to
/// rejected_records), the event counts per channel.
class ReportCollector {
 public:
  ReportCollector();
  void on_event(const bus::LogEvent& ev);
  /// The report (deterministic except wall_seconds and processes), the run facts added.
  Report finish(const domain::Scenario& scenario, const RunResult& run, int64_t ticks, const std::string& stop_reason,
                const std::string& mode, const std::string& log_problem, const std::string& log_sha256);

 private:
  Report r_;
};

/// The report of a finished game from its log (one pass, the report only).
Report build_report(const domain::Scenario& scenario, const std::string& log_path, const RunResult& run,
                    int64_t ticks, const std::string& stop_reason, const std::string& mode);

/// The report and the audit of a finished game from one pass over its log; report.audit holds
/// the audit's record.
struct ReportAndAudit {
  Report report;
  Audit audit;
};
ReportAndAudit report_and_audit(const domain::Scenario& scenario, const std::string& log_path, const RunResult& run,
                                int64_t ticks, const std::string& stop_reason, const std::string& mode);

/// Reads RUN_DIR/report.json (bounded, through the schema) and verifies RUN_DIR/game.lcmlog against
/// its log_sha256 (a mismatch or a missing log is exit 2 unless `force`). Returns kExitOk or prints
/// why not and returns the exit code.
int load_run_report(const std::string& dir, bool force, Report& rep);
/// The paper's Figure 6 table (per goal class: finished, failed, times, failure rate, mean time).
std::string goal_table(const Report& report);
/// Per action (by name): done (FINAL) and failed, failure rate, and the mean, median and 90th
/// percentile time of the done ones: the numbers to set beside a team's skill logs (the
/// `actions:` of a reference file) and what Figure 8 draws.
std::string action_table(const Report& report);

}  // namespace rcll::bench

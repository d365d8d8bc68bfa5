#pragma once
// report.json's schema: the typed records of a game's report, written and read through this one
// module (bench/README.md documents every key). Each record keeps the keys the schema types
// (checked on reading) and passes any further key its producer wrote through unchanged (`extra`).
// Outcomes are enums with one spelling each (the agent's: upper case); a reader meets any other
// spelling with a SchemaError naming the key and what was expected, never with a guess.
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bench/game.h"
#include "domain/report_records.h"

namespace rcll::bench {

/// report.json (or one of its records) does not fit the schema (record_io.h); the readers of
/// files put the file in front.
using domain::SchemaError;

// The REPORT channel's records (domain/report_records.h), as report.json holds them.
using domain::ActionOutcome;
using domain::ActionRecord;
using domain::DeliveryRecord;
using domain::FaultRecord;
using domain::GoalOutcome;
using domain::GoalRecord;
using domain::OrderRecord;
using domain::PhaseTotal;
using domain::PointAward;
using domain::RecordParams;
using domain::to_json;
using domain::to_string;

/// "audit" (bench/audit.h): ok, broken, and the details (workpieces, score, mutexes).
struct AuditRecord {
  bool ok = true;
  std::vector<std::string> broken;
  nlohmann::json details = nlohmann::json::object();
};

/// "expectations": the scenario's `expect:` checks.
struct ExpectationsRecord {
  bool checked = false;
  std::vector<std::string> unmet;
};

struct Score {
  int cyan = 0, magenta = 0;
};

/// One game's report.json.
struct Report {
  std::string scenario, scenario_file, mode;  // mode: "inproc" / "multi-process"
  uint64_t seed = 0;
  int64_t ticks = 0;
  int tick_ms = 0;
  double sim_seconds = 0, wall_seconds = 0, realtime_factor = 0;
  std::string stop_reason, log_sha256;
  std::optional<int> final_phase;             // the last GAME_STATE's phase (40: POST_GAME)
  std::optional<bool> overtime;
  std::optional<std::string> log_problem;     // the log could not be read to its end
  Score score;
  uint64_t log_events = 0;
  std::map<std::string, uint64_t> channels;   // channel -> events
  // The typed REPORT sections, in the order the components write them.
  std::vector<PointAward> points;          // refbox
  std::vector<OrderRecord> orders;         // refbox, at the end
  std::vector<FaultRecord> faults;         // sim
  std::vector<GoalRecord> goals;           // agents
  /// agents
  std::vector<ActionRecord> actions;
  std::vector<DeliveryRecord> deliveries;  // refbox
  std::vector<PhaseTotal> phase_totals;    // refbox, at the end
  /// The other REPORT sections (attention, game, machines, robots, setup, ...): records as written.
  std::map<std::string, nlohmann::json> sections;
  /// Records of a typed section that did not fit the schema: {section, record, why}.
  std::vector<nlohmann::json> rejected_records;
  std::vector<ProcessRecord> processes;
  std::optional<AuditRecord> audit;
  std::optional<ExpectationsRecord> expectations;
};

/// Finished and failed goals of one class, with their summed durations (end - start, seconds):
/// of one game, of many (+=), or of a reference such as the paper's Figure 6 (paper_compare.h).
struct GoalTally {
  int finished = 0, failed = 0;
  double t_finished = 0, t_failed = 0;
  void add(const GoalRecord& g);  // COMPLETED counts as finished, FAILED as failed, the rest not
  int n() const { return finished + failed; }
  double failure_rate() const { return n() ? static_cast<double>(failed) / n() : 0.0; }
  double mean_finished() const { return finished ? t_finished / finished : 0.0; }
  double mean_failed() const { return failed ? t_failed / failed : 0.0; }
  double mean_all() const { return n() ? (t_finished + t_failed) / n() : 0.0; }
  GoalTally& operator+=(const GoalTally& o) {
    finished += o.finished;
    failed += o.failed;
    t_finished += o.t_finished;
    t_failed += o.t_failed;
    return *this;
  }
};
/// Per goal class.
std::map<std::string, GoalTally> tally_goals(const std::vector<GoalRecord>& goals);

/// report.json's own records and the whole report (the REPORT records: domain::to_json).
nlohmann::json to_json(const ProcessRecord& p);
nlohmann::json to_json(const Report& r);
/// Reads a report (throws SchemaError naming the key). Keys the schema types are checked; every
/// key the current writer always writes and the readers need is required (scenario, seed, score,
/// log_sha256, sim_seconds, wall_seconds, realtime_factor, processes); records are checked in full.
Report report_from_json(const nlohmann::json& j);
/// Only the records and the game's identity (scenario, seed, score; sections as above): for
/// inputs that are not a run's report.json (the paper comparison's reference games).
Report records_from_json(const nlohmann::json& j);

/// One REPORT record of a typed section read into r (false: not a typed section, nothing done).
/// Throws SchemaError (key path "<section>[<index>]...") if the record does not fit.
bool add_record(Report& r, const std::string& section, const nlohmann::json& record);

/// Reads and checks PATH (bounded size): SchemaError / InputError with the file in the message.
Report read_report_file(const std::string& path);

}  // namespace rcll::bench

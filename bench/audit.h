#pragma once
// The game audit: invariants checked at the end of every game from the ground truth in the game
// log (the sim's WORLD_STATE, the refbox's GAME_STATE and REPORT records, the team MUTEX
// traffic). It reads the log only, so it never changes it. report.json carries the result under
// "audit"; a broken invariant makes `rcll-bench run` exit 1 (kExitFailure) naming it.
//
// Invariants:
// - workpieces: every workpiece the sim ever made appears in its final state exactly once, in
//   one place (delivered, discarded, in a machine, on a shelf, on a slide, in a gripper, or lost
//   on the floor with the injected fault that dropped it); a gripper's piece is the one its robot
//   says it holds; no two pieces share a machine position or shelf slot; every delivery the
//   refbox recorded is a delivered piece.
// - score: per team and phase, the point awards add up to the refbox's phase totals, and the
//   final score is the sum of the phase totals, each floored at 0 (game_state_t).
// - mutexes (agent/coord majority leases): a vote is promised to one owner at a time (each
//   GRANT, and an agent's vote for its own request, lasts until the owner's RELEASE or 30 s after
//   it was given or renewed); with a majority needed, no two agents ever hold a mutex at once.
//   An agent votes for itself when it begins a request session (the REQUEST's time field is the
//   session's start), not at its resends, and not in a session begun in its quiet time after a
//   restart (max_age_s: it may have forgotten a promise).
//   The log shows when votes were sent; a vote's interval taken from it is never longer than
//   the voter's own, so a reported overlap is a real one.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/report_schema.h"
#include "bus/log_reader.h"
#include "domain/scenario.h"

namespace rcll::bench {

struct Audit {
  std::vector<std::string> broken;  // one sentence per broken invariant (empty: all hold)
  nlohmann::json details = nlohmann::json::object();
  bool ok() const { return broken.empty(); }
  /// The first broken invariants, for one line of output.
  std::string summary() const;
  /// report.json's "audit" record.
  AuditRecord to_record() const { return {ok(), broken, details}; }
};

struct AuditLog;

/// The audit's part of the one pass over the game log (bench/report.h scan_game_log): fed every
/// event in order, then `finish` audits with the report built from the same pass. Not copyable.
class AuditCollector {
 public:
  explicit AuditCollector(const domain::Scenario& scenario);
  ~AuditCollector();
  void on_event(const bus::LogEvent& ev);
  /// log_problem: what stopped the reading ("" after a clean end; itself a broken invariant).
  Audit finish(const Report& report, const std::string& log_problem);

 private:
  std::unique_ptr<AuditLog> L_;
};

/// Audits a finished game on its own pass over the log. report: the report of the same log.
/// A log that cannot be read completely is itself a broken invariant.
Audit audit_game(const domain::Scenario& scenario, const std::string& log_path, const Report& report);

/// The scenario's `expect:` checks against a report; one sentence per unmet expectation.
std::vector<std::string> check_expectations(const domain::Expectations& e, const Report& report);

}  // namespace rcll::bench

#pragma once
// The typed records of the REPORT channel (lcmtypes report_event_t: a section and one JSON
// record): what the components report as the game goes, and what report.json collects per
// section. The agents write goals and actions, the refbox points, orders, deliveries and
// phase totals, the sim faults; bench (report.json, bench/report_schema.h) and render read them.
// Each record keeps the keys its description types (checked on reading) and passes any further
// key its producer wrote through unchanged (`extra`). Outcomes are enums with one spelling each
// (the agent's: upper case); a reader meets any other spelling with a SchemaError naming the
// key and what was expected, never with a guess.
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "domain/record_io.h"

namespace rcll::domain {

/// How a goal ended (agent/goal.h GoalOutcome; written "COMPLETED", "FAILED", "REJECTED", "UNKNOWN").
enum class GoalOutcome { Completed, Failed, Rejected, Unknown };
/// How an action ended ("FINAL", "FAILED").
enum class ActionOutcome { Final, Failed };
const char* to_string(GoalOutcome o);
const char* to_string(ActionOutcome o);

using RecordParams = std::map<std::string, std::string>;  // goal/action parameter -> value

/// "goals": one per evaluated goal, written by the agent when it evaluates it.
struct GoalRecord {
  std::string cls;                     // key "class": the goal class, "DELIVER"
  std::optional<std::string> robot;    // "C-R1" (team prefix C/M and robot number)
  double start = 0, end = 0;           // game seconds: dispatched (or formulated), evaluated
  GoalOutcome outcome = GoalOutcome::Unknown;
  std::optional<std::string> reason;   // why it failed ("wp-put NOT-EXECUTABLE"), "" if it did not
  std::optional<RecordParams> params;  // the goal's parameters ("order": "1")
  std::optional<double> t;             // game seconds of the record
  nlohmann::json extra = nlohmann::json::object();
};

/// "actions": one per finished action of a plan.
struct ActionRecord {
  std::string name;                    // "move", "wp-get"
  std::optional<std::string> robot;
  double start = 0, end = 0;           // game seconds
  ActionOutcome outcome = ActionOutcome::Final;
  std::optional<std::string> reason;
  std::optional<RecordParams> params;
  std::optional<double> t;
  nlohmann::json extra = nlohmann::json::object();
};

/// "points": one per point award of the refbox (extra: the award's details, e.g. order, complexity).
struct PointAward {
  std::string team;                    // "CYAN" / "MAGENTA"
  std::string kind;                    // "delivery", "cap-mounted", ...
  long long points = 0;                // may be negative (penalties)
  std::optional<std::string> phase;    // "PRODUCTION"
  std::optional<double> t;             // game seconds
  nlohmann::json extra = nlohmann::json::object();
};

/// "deliveries": one per delivery the refbox recorded (extra: by_referee).
struct DeliveryRecord {
  double t = 0;                        // game seconds
  int id = 0;                          // delivery id
  std::string team;                    // "CYAN" / "MAGENTA"
  int order = 0;                       // order id
  int workpiece = 0;                   // 0: unknown (a referee's delivery)
  nlohmann::json extra = nlohmann::json::object();
};

/// "orders": one per order at the end of the game (extra: base, rings, cap, times, deliveries, ...).
struct OrderRecord {
  int id = 0;
  std::string complexity;              // "C0" .. "C3"
  int delivered_cyan = 0, delivered_magenta = 0;  // counted deliveries per team
  nlohmann::json extra = nlohmann::json::object();
};

/// "faults": one per injected fault of the sim (extra: robot or machine, detail).
struct FaultRecord {
  double t = 0;                        // game seconds
  std::string kind;                    // "move", "shelf_get", "hiccup", ...
  std::string effect;                  // "drop", "retry", ...
  std::optional<int> workpiece;        // the piece it concerned
  nlohmann::json extra = nlohmann::json::object();
};

/// "phase_totals": one per team at the end of the game.
struct PhaseTotal {
  std::string team;                           // "CYAN" / "MAGENTA"
  std::map<std::string, long long> phases;    // phase name -> points of the phase
  long long total = 0;                        // final score (each phase floored at 0)
  nlohmann::json extra = nlohmann::json::object();
};

/// Each record as written on the REPORT channel and in report.json (its typed keys and `extra`).
/// The text of a REPORT line or of report.json (indent -1: one line). Never throws on a string
/// that is not UTF-8 (a name from an outside program): such bytes become U+FFFD, and valid text
/// is written byte for byte as json::dump writes it.
std::string dump_report(const nlohmann::json& j, int indent = -1);

nlohmann::json to_json(const GoalRecord& g);
nlohmann::json to_json(const ActionRecord& a);
nlohmann::json to_json(const PointAward& p);
nlohmann::json to_json(const DeliveryRecord& d);
nlohmann::json to_json(const OrderRecord& o);
nlohmann::json to_json(const FaultRecord& f);
nlohmann::json to_json(const PhaseTotal& p);

/// Reads one record (throws SchemaError; `where` is the key path of the record, "goals[3]").
template <class R>
R record_from_json(const nlohmann::json& j, const std::string& where);

// The descriptions (record_io.h): keys in one chain, where the further keys go, enum spellings.
template <class Io, class R>
void step_fields(Io& io, R& r) {  // what goals and actions share
  io("robot", r.robot)("start", r.start)("end", r.end)("outcome", r.outcome)("reason", r.reason)("params", r.params)("t", r.t);
}
template <class Io>
void fields(Io& io, GoalRecord& g) {
  io("class", g.cls);
  step_fields(io, g);
}
template <class Io>
void fields(Io& io, ActionRecord& a) {
  io("name", a.name);
  step_fields(io, a);
}
template <class Io>
void fields(Io& io, PointAward& p) {
  io("team", p.team)("kind", p.kind)("points", p.points)("phase", p.phase)("t", p.t);
}
template <class Io>
void fields(Io& io, DeliveryRecord& d) {
  io("t", d.t)("id", d.id)("team", d.team)("order", d.order)("workpiece", d.workpiece);
}
template <class Io>
void fields(Io& io, OrderRecord& o) {
  io("id", o.id)("complexity", o.complexity)("delivered_cyan", o.delivered_cyan)("delivered_magenta", o.delivered_magenta);
}
template <class Io>
void fields(Io& io, FaultRecord& f) {
  io("t", f.t)("kind", f.kind)("effect", f.effect)("workpiece", f.workpiece);
}
template <class Io>
void fields(Io& io, PhaseTotal& p) {
  io("team", p.team)("phases", p.phases)("total", p.total);
}
template <class R>
nlohmann::json* extra_of(R& r) {
  return &r.extra;
}
inline std::vector<GoalOutcome> enum_values(GoalOutcome) {
  return {GoalOutcome::Completed, GoalOutcome::Failed, GoalOutcome::Rejected, GoalOutcome::Unknown};
}
inline std::vector<ActionOutcome> enum_values(ActionOutcome) { return {ActionOutcome::Final, ActionOutcome::Failed}; }

}  // namespace rcll::domain

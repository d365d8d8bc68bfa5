#include "bench/report_schema.h"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <set>
#include <type_traits>

#include "domain/bounded_file.h"

// Each record is described once, by `fields(io, record)` (domain/record_io.h): the keys it
// types, in one chain. The REPORT records are described in domain/report_records.h; here the
// records of report.json itself and the top level.
namespace rcll::bench {
using nlohmann::json;
using namespace domain::record_io;

// report.json's own records (found by the record_io templates through argument-dependent
// lookup: in this namespace, not an unnamed one).
template <class Io>
void fields(Io& io, ProcessRecord& p) {
  io("name", p.name)("max_rss_kb", p.max_rss_kb)("exit_status", def(p.exit_status))("exit_code", def(p.exit_code));
  io("starts", def(p.starts));
}
template <class Io>
void fields(Io& io, AuditRecord& a) {
  io("ok", a.ok)("broken", a.broken);
}
template <class Io>
void fields(Io& io, ExpectationsRecord& e) {
  io("checked", e.checked)("unmet", e.unmet);
}
template <class Io>
void fields(Io& io, Score& s) {
  io("cyan", s.cyan)("magenta", s.magenta);
}
// Where they keep the keys their descriptions do not name.
json* extra_of(AuditRecord& a) { return &a.details; }
json* extra_of(ProcessRecord&) { return nullptr; }
json* extra_of(ExpectationsRecord&) { return nullptr; }
json* extra_of(Score&) { return nullptr; }

namespace {
// The game's identity and its records (all a paper-comparison input needs).
template <class Io>
void identity_fields(Io& io, Report& r) {
  io("scenario", r.scenario)("seed", r.seed)("score", r.score);
  io("points", def(r.points))("orders", def(r.orders))("faults", def(r.faults))("goals", def(r.goals));
  io("actions", def(r.actions))("deliveries", def(r.deliveries))("phase_totals", def(r.phase_totals));
}
// The run's facts: required where every reader needs them, else written always and defaulted.
template <class Io>
void run_fields(Io& io, Report& r) {
  io("log_sha256", r.log_sha256)("sim_seconds", r.sim_seconds)("wall_seconds", r.wall_seconds);
  io("realtime_factor", r.realtime_factor)("processes", r.processes);
  io("scenario_file", def(r.scenario_file))("mode", def(r.mode))("ticks", def(r.ticks))("tick_ms", def(r.tick_ms));
  io("stop_reason", def(r.stop_reason))("log_events", def(r.log_events))("channels", def(r.channels));
  io("final_phase", r.final_phase)("overtime", Legacy01{r.overtime})("log_problem", r.log_problem);
  io("audit", r.audit)("expectations", r.expectations);
}

template <class R>
void add(std::vector<R>& v, const std::string& section, const json& rec) {
  R r;
  read(rec, section + "[" + std::to_string(v.size()) + "]", r);
  v.push_back(std::move(r));
}

// Only collects the keys a description names.
struct Namer {
  std::set<std::string> keys;
  template <class T>
  Namer& operator()(const char* k, const T&) {
    keys.insert(k);
    return *this;
  }
};

const std::set<std::string>& described_keys() {
  static const std::set<std::string> keys = [] {
    Namer n;
    Report r;
    identity_fields(n, r);
    run_fields(n, r);
    n.keys.insert("rejected_records");
    return n.keys;
  }();
  return keys;
}

// The top level: the described keys (run_facts: the run's too), then every other key as a free
// section (an array of records as written).
Report read_top(const json& j, bool run_facts) {
  if (!j.is_object()) throw SchemaError("expected a JSON object at the top level");
  Report r;
  Reader top(j, "");
  identity_fields(top, r);
  if (std::abs(r.score.cyan) > 1000000 || std::abs(r.score.magenta) > 1000000)
    fail("score", "expected integers of at most 1000000");
  if (run_facts) {
    run_fields(top, r);
    if (r.log_sha256.size() != 64 || r.log_sha256.find_first_not_of("0123456789abcdef") != std::string::npos)
      fail("log_sha256", "expected a SHA-256 hex string");
    top("rejected_records", def(r.rejected_records));
  }
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!described_keys().count(it.key())) {
      if (!it.value().is_array()) fail(it.key(), "expected an array (a REPORT section)");
      r.sections[it.key()] = it.value();
    }
  return r;
}

}  // namespace

void GoalTally::add(const GoalRecord& g) {
  const double d = g.end - g.start;
  if (g.outcome == GoalOutcome::Completed) {
    ++finished;
    t_finished += d;
  } else if (g.outcome == GoalOutcome::Failed) {
    ++failed;
    t_failed += d;
  }
}

std::map<std::string, GoalTally> tally_goals(const std::vector<GoalRecord>& goals) {
  std::map<std::string, GoalTally> t;
  for (const auto& g : goals) t[g.cls].add(g);
  return t;
}

bool add_record(Report& r, const std::string& section, const json& rec) {
  if (section == "points") add(r.points, section, rec);
  else if (section == "orders") add(r.orders, section, rec);
  else if (section == "faults") add(r.faults, section, rec);
  else if (section == "goals") add(r.goals, section, rec);
  else if (section == "actions") add(r.actions, section, rec);
  else if (section == "deliveries") add(r.deliveries, section, rec);
  else if (section == "phase_totals") add(r.phase_totals, section, rec);
  else return false;
  return true;
}

json to_json(const ProcessRecord& p) { return write(p); }

json to_json(const Report& report) {
  Report& r = const_cast<Report&>(report);  // the writer only reads it
  json j = json::object();
  Writer w(j);
  identity_fields(w, r);
  run_fields(w, r);
  for (const auto& [k, v] : r.sections) j[k] = v;
  if (!r.rejected_records.empty()) j["rejected_records"] = r.rejected_records;
  return j;
}

Report report_from_json(const json& j) { return read_top(j, true); }
Report records_from_json(const json& j) { return read_top(j, false); }

Report read_report_file(const std::string& path) {
  const std::string text = domain::read_bounded_file(path, "report.json", std::size_t{256} << 20);
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded()) throw SchemaError(path + ": not valid JSON");
  try {
    return report_from_json(j);
  } catch (const SchemaError& e) {
    throw SchemaError(path + ": " + e.what());
  }
}

}  // namespace rcll::bench

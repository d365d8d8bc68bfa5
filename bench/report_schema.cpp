#include "bench/report_schema.h"

#include <algorithm>
#include <cstdlib>

#include "domain/bounded_file.h"

namespace rcll::bench {
using nlohmann::json;

const char* to_string(GoalOutcome o) {
  switch (o) {
    case GoalOutcome::Completed: return "COMPLETED";
    case GoalOutcome::Failed: return "FAILED";
    case GoalOutcome::Rejected: return "REJECTED";
    case GoalOutcome::Unknown: return "UNKNOWN";
  }
  return "UNKNOWN";
}

const char* to_string(ActionOutcome o) { return o == ActionOutcome::Final ? "FINAL" : "FAILED"; }

namespace {

// Reads the keys of one JSON object, checking each key's type; what it did not read is `rest()`.
class Fields {
 public:
  Fields(const json& j, std::string where) : j_(j), where_(std::move(where)) {
    if (!j_.is_object()) fail(where_, "expected an object");
  }
  [[noreturn]] static void fail(const std::string& key, const std::string& what) {
    throw SchemaError("key '" + key + "': " + what);
  }
  std::string key(const char* k) const { return where_.empty() ? k : where_ + "." + k; }
  const json* find(const char* k) {
    read_.push_back(k);
    auto it = j_.find(k);
    return it == j_.end() ? nullptr : &*it;
  }
  const json& need(const char* k, const char* what) {
    const json* v = find(k);
    if (!v) fail(key(k), std::string("expected ") + what + " (missing)");
    return *v;
  }
  std::string str(const char* k) { return as_str(need(k, "a string"), k); }
  std::optional<std::string> opt_str(const char* k) {
    const json* v = find(k);
    return v ? std::optional<std::string>(as_str(*v, k)) : std::nullopt;
  }
  double num(const char* k) { return as_num(need(k, "a number"), k); }
  std::optional<double> opt_num(const char* k) {
    const json* v = find(k);
    return v ? std::optional<double>(as_num(*v, k)) : std::nullopt;
  }
  long long integer(const char* k) { return as_int(need(k, "an integer"), k); }
  std::optional<long long> opt_int(const char* k) {
    const json* v = find(k);
    return v ? std::optional<long long>(as_int(*v, k)) : std::nullopt;
  }
  bool boolean(const char* k) {
    const json& v = need(k, "true or false");
    if (!v.is_boolean()) fail(key(k), "expected true or false");
    return v.get<bool>();
  }
  std::vector<std::string> strings(const char* k) {
    const json& v = need(k, "an array of strings");
    std::vector<std::string> out;
    if (!v.is_array()) fail(key(k), "expected an array of strings");
    for (const auto& s : v) {
      if (!s.is_string()) fail(key(k), "expected an array of strings");
      out.push_back(s.get<std::string>());
    }
    return out;
  }
  std::optional<RecordParams> opt_params(const char* k) {
    const json* v = find(k);
    if (!v) return std::nullopt;
    if (!v->is_object()) fail(key(k), "expected an object of strings");
    RecordParams p;
    for (auto it = v->begin(); it != v->end(); ++it) {
      if (!it.value().is_string()) fail(key(k) + "." + it.key(), "expected a string");
      p[it.key()] = it.value().get<std::string>();
    }
    return p;
  }
  /// The keys not read, as written.
  json rest() const {
    json r = json::object();
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (std::find(read_.begin(), read_.end(), it.key()) == read_.end()) r[it.key()] = it.value();
    return r;
  }

 private:
  std::string as_str(const json& v, const char* k) const {
    if (!v.is_string()) fail(key(k), "expected a string");
    return v.get<std::string>();
  }
  double as_num(const json& v, const char* k) const {
    if (!v.is_number()) fail(key(k), "expected a number");
    return v.get<double>();
  }
  long long as_int(const json& v, const char* k) const {
    if (!v.is_number_integer()) fail(key(k), "expected an integer");
    return v.get<long long>();
  }
  const json& j_;
  std::string where_;
  std::vector<std::string> read_;
};

template <class E, std::size_t N>
E parse_enum(Fields& f, const char* k, const E (&values)[N]) {
  const std::string s = f.str(k);
  std::string expected;
  for (E v : values) {
    if (s == to_string(v)) return v;
    expected += std::string(expected.empty() ? "" : ", ") + to_string(v);
  }
  Fields::fail(f.key(k), "expected one of " + expected + " (got \"" + s + "\")");
}

constexpr GoalOutcome kGoalOutcomes[] = {GoalOutcome::Completed, GoalOutcome::Failed, GoalOutcome::Rejected,
                                         GoalOutcome::Unknown};
constexpr ActionOutcome kActionOutcomes[] = {ActionOutcome::Final, ActionOutcome::Failed};

template <class T>
void put(json& j, const char* k, const std::optional<T>& v) {
  if (v) j[k] = *v;
}

}  // namespace

// --- records: from JSON and back ----------------------------------------------------------------
namespace {
GoalRecord goal_from(const json& j, const std::string& where) {
  Fields f(j, where);
  GoalRecord g;
  g.cls = f.str("class");
  g.robot = f.opt_str("robot");
  g.start = f.num("start");
  g.end = f.num("end");
  g.outcome = parse_enum(f, "outcome", kGoalOutcomes);
  g.reason = f.opt_str("reason");
  g.params = f.opt_params("params");
  g.t = f.opt_num("t");
  g.extra = f.rest();
  return g;
}

ActionRecord action_from(const json& j, const std::string& where) {
  Fields f(j, where);
  ActionRecord a;
  a.name = f.str("name");
  a.robot = f.opt_str("robot");
  a.start = f.num("start");
  a.end = f.num("end");
  a.outcome = parse_enum(f, "outcome", kActionOutcomes);
  a.reason = f.opt_str("reason");
  a.params = f.opt_params("params");
  a.t = f.opt_num("t");
  a.extra = f.rest();
  return a;
}

template <class R>
json step_to_json(const R& r, const char* name_key, const std::string& name, const char* outcome) {
  json j = r.extra;
  j[name_key] = name;
  put(j, "robot", r.robot);
  j["start"] = r.start;
  j["end"] = r.end;
  j["outcome"] = outcome;
  put(j, "reason", r.reason);
  put(j, "params", r.params);
  put(j, "t", r.t);
  return j;
}

PointAward points_from(const json& j, const std::string& where) {
  Fields f(j, where);
  PointAward p;
  p.team = f.str("team");
  p.kind = f.str("kind");
  p.points = f.integer("points");
  p.phase = f.opt_str("phase");
  p.t = f.opt_num("t");
  p.extra = f.rest();
  return p;
}

}  // namespace

json to_json(const PointAward& p) {
  json j = p.extra;
  j["team"] = p.team;
  j["kind"] = p.kind;
  j["points"] = p.points;
  put(j, "phase", p.phase);
  put(j, "t", p.t);
  return j;
}

namespace {

DeliveryRecord delivery_from(const json& j, const std::string& where) {
  Fields f(j, where);
  DeliveryRecord d;
  d.t = f.num("t");
  d.id = static_cast<int>(f.integer("id"));
  d.team = f.str("team");
  d.order = static_cast<int>(f.integer("order"));
  d.workpiece = static_cast<int>(f.integer("workpiece"));
  d.extra = f.rest();
  return d;
}

}  // namespace

json to_json(const DeliveryRecord& d) {
  json j = d.extra;
  j["t"] = d.t;
  j["id"] = d.id;
  j["team"] = d.team;
  j["order"] = d.order;
  j["workpiece"] = d.workpiece;
  return j;
}

namespace {

OrderRecord order_from(const json& j, const std::string& where) {
  Fields f(j, where);
  OrderRecord o;
  o.id = static_cast<int>(f.integer("id"));
  o.complexity = f.str("complexity");
  o.delivered_cyan = static_cast<int>(f.integer("delivered_cyan"));
  o.delivered_magenta = static_cast<int>(f.integer("delivered_magenta"));
  o.extra = f.rest();
  return o;
}

}  // namespace

json to_json(const OrderRecord& o) {
  json j = o.extra;
  j["id"] = o.id;
  j["complexity"] = o.complexity;
  j["delivered_cyan"] = o.delivered_cyan;
  j["delivered_magenta"] = o.delivered_magenta;
  return j;
}

namespace {

FaultRecord fault_from(const json& j, const std::string& where) {
  Fields f(j, where);
  FaultRecord r;
  r.t = f.num("t");
  r.kind = f.str("kind");
  r.effect = f.str("effect");
  if (auto w = f.opt_int("workpiece")) r.workpiece = static_cast<int>(*w);
  r.extra = f.rest();
  return r;
}

}  // namespace

json to_json(const FaultRecord& r) {
  json j = r.extra;
  j["t"] = r.t;
  j["kind"] = r.kind;
  j["effect"] = r.effect;
  put(j, "workpiece", r.workpiece);
  return j;
}

namespace {

PhaseTotal phase_total_from(const json& j, const std::string& where) {
  Fields f(j, where);
  PhaseTotal p;
  p.team = f.str("team");
  const json& ph = f.need("phases", "an object phase -> points");
  if (!ph.is_object()) Fields::fail(f.key("phases"), "expected an object phase -> points");
  for (auto it = ph.begin(); it != ph.end(); ++it) {
    if (!it.value().is_number_integer()) Fields::fail(f.key("phases") + "." + it.key(), "expected an integer");
    p.phases[it.key()] = it.value().get<long long>();
  }
  p.total = f.integer("total");
  p.extra = f.rest();
  return p;
}

}  // namespace

json to_json(const PhaseTotal& p) {
  json j = p.extra;
  j["team"] = p.team;
  j["phases"] = p.phases;
  j["total"] = p.total;
  return j;
}

namespace {

ProcessRecord process_from(const json& j, const std::string& where) {
  Fields f(j, where);
  ProcessRecord p;
  p.name = f.str("name");
  p.max_rss_kb = static_cast<long>(f.integer("max_rss_kb"));
  p.exit_status = f.opt_str("exit_status").value_or("");
  p.exit_code = static_cast<int>(f.opt_int("exit_code").value_or(0));
  p.starts = static_cast<int>(f.opt_int("starts").value_or(1));
  return p;
}

}  // namespace

json to_json(const ProcessRecord& p) {
  return {{"name", p.name}, {"exit_status", p.exit_status}, {"exit_code", p.exit_code}, {"max_rss_kb", p.max_rss_kb},
          {"starts", p.starts}};
}

namespace {

template <class T, class From>
void read_array(const json& top, const char* k, std::vector<T>& out, From from) {
  auto it = top.find(k);
  if (it == top.end()) return;
  if (!it->is_array()) Fields::fail(k, "expected an array");
  for (std::size_t i = 0; i < it->size(); ++i) out.push_back(from((*it)[i], std::string(k) + "[" + std::to_string(i) + "]"));
}

template <class T, class To>
json write_array(const std::vector<T>& v, To to) {
  json a = json::array();
  for (const auto& x : v) a.push_back(to(x));
  return a;
}

}  // namespace

json to_json(const GoalRecord& g) { return step_to_json(g, "class", g.cls, to_string(g.outcome)); }
json to_json(const ActionRecord& a) { return step_to_json(a, "name", a.name, to_string(a.outcome)); }

namespace {

// The typed record sections, read from a report's top level (absent: empty).
void read_records(const json& j, Report& r) {
  read_array(j, "points", r.points, points_from);
  read_array(j, "orders", r.orders, order_from);
  read_array(j, "faults", r.faults, fault_from);
  read_array(j, "goals", r.goals, goal_from);
  read_array(j, "actions", r.actions, action_from);
  read_array(j, "deliveries", r.deliveries, delivery_from);
  read_array(j, "phase_totals", r.phase_totals, phase_total_from);
}

bool is_fixed_key(const std::string& k) {
  for (const auto& d : report_keys())
    if (k == d.key) return true;
  return false;
}

Score score_from(Fields& top) {
  const json& s = top.need("score", "an object {cyan, magenta}");
  if (!s.is_object()) Fields::fail("score", "expected an object {cyan, magenta}");
  Fields f(s, "score");
  Score out;
  for (auto [team, v] : {std::pair{"cyan", &out.cyan}, std::pair{"magenta", &out.magenta}}) {
    const long long n = f.integer(team);
    if (std::llabs(n) > 1000000) Fields::fail(f.key(team), "expected an integer (|n| <= 1000000)");
    *v = static_cast<int>(n);
  }
  return out;
}

// Identity and records; the free sections: any other top-level array.
Report identity_and_records(const json& j, Fields& f) {
  Report r;
  r.scenario = f.str("scenario");
  const json& seed = f.need("seed", "an integer >= 0");
  if (!seed.is_number_unsigned()) Fields::fail("seed", "expected an integer >= 0");
  r.seed = seed.get<uint64_t>();
  r.score = score_from(f);
  read_records(j, r);
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!is_fixed_key(it.key())) {
      if (!it.value().is_array()) Fields::fail(it.key(), "expected an array (a REPORT section)");
      r.sections[it.key()] = it.value();
    }
  return r;
}

void read_run_facts(const json& j, Fields& f, Report& r) {
  r.log_sha256 = f.str("log_sha256");
  if (r.log_sha256.size() != 64 || r.log_sha256.find_first_not_of("0123456789abcdef") != std::string::npos)
    Fields::fail("log_sha256", "expected a SHA-256 hex string");
  r.sim_seconds = f.num("sim_seconds");
  r.wall_seconds = f.num("wall_seconds");
  r.realtime_factor = f.num("realtime_factor");
  r.scenario_file = f.opt_str("scenario_file").value_or("");
  r.mode = f.opt_str("mode").value_or("");
  r.stop_reason = f.opt_str("stop_reason").value_or("");
  r.ticks = f.opt_int("ticks").value_or(0);
  r.tick_ms = static_cast<int>(f.opt_int("tick_ms").value_or(0));
  if (auto p = f.opt_int("final_phase")) r.final_phase = static_cast<int>(*p);
  if (const json* o = f.find("overtime")) {
    // reports before the typed schema wrote the LCM boolean as 0 / 1
    const bool legacy = o->is_number_unsigned() && o->get<uint64_t>() <= 1;
    if (!o->is_boolean() && !legacy) Fields::fail("overtime", "expected true or false");
    r.overtime = legacy ? o->get<uint64_t>() == 1 : o->get<bool>();
  }
  r.log_problem = f.opt_str("log_problem");
  r.log_events = static_cast<uint64_t>(f.opt_int("log_events").value_or(0));
  if (const json* c = f.find("channels")) {
    if (!c->is_object()) Fields::fail("channels", "expected an object channel -> events");
    for (auto it = c->begin(); it != c->end(); ++it) {
      if (!it.value().is_number_unsigned()) Fields::fail("channels." + it.key(), "expected an integer >= 0");
      r.channels[it.key()] = it.value().get<uint64_t>();
    }
  }
  const json& procs = f.need("processes", "an array");
  if (!procs.is_array()) Fields::fail("processes", "expected an array");
  for (std::size_t i = 0; i < procs.size(); ++i) r.processes.push_back(process_from(procs[i], "processes[" + std::to_string(i) + "]"));
  if (const json* a = f.find("audit")) {
    Fields af(*a, "audit");
    r.audit = AuditRecord{af.boolean("ok"), af.strings("broken"), af.rest()};
  }
  if (const json* e = f.find("expectations")) {
    Fields ef(*e, "expectations");
    r.expectations = ExpectationsRecord{ef.boolean("checked"), ef.strings("unmet")};
  }
  if (const json* rr = f.find("rejected_records")) {
    if (!rr->is_array()) Fields::fail("rejected_records", "expected an array");
    r.rejected_records.assign(rr->begin(), rr->end());
  }
  (void)j;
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
  auto where = [&](std::size_t n) { return section + "[" + std::to_string(n) + "]"; };
  if (section == "points") r.points.push_back(points_from(rec, where(r.points.size())));
  else if (section == "orders") r.orders.push_back(order_from(rec, where(r.orders.size())));
  else if (section == "faults") r.faults.push_back(fault_from(rec, where(r.faults.size())));
  else if (section == "goals") r.goals.push_back(goal_from(rec, where(r.goals.size())));
  else if (section == "actions") r.actions.push_back(action_from(rec, where(r.actions.size())));
  else if (section == "deliveries") r.deliveries.push_back(delivery_from(rec, where(r.deliveries.size())));
  else if (section == "phase_totals") r.phase_totals.push_back(phase_total_from(rec, where(r.phase_totals.size())));
  else return false;
  return true;
}

json to_json(const Report& r) {
  json j;
  j["seed"] = r.seed;
  j["scenario"] = r.scenario;
  j["scenario_file"] = r.scenario_file;
  j["mode"] = r.mode;
  j["ticks"] = r.ticks;
  j["tick_ms"] = r.tick_ms;
  j["sim_seconds"] = r.sim_seconds;
  j["wall_seconds"] = r.wall_seconds;
  j["realtime_factor"] = r.realtime_factor;
  j["stop_reason"] = r.stop_reason;
  j["log_sha256"] = r.log_sha256;
  put(j, "final_phase", r.final_phase);
  put(j, "overtime", r.overtime);
  put(j, "log_problem", r.log_problem);
  j["score"] = {{"cyan", r.score.cyan}, {"magenta", r.score.magenta}};
  j["log_events"] = r.log_events;
  j["channels"] = r.channels;
  j["points"] = write_array(r.points, [](const PointAward& p) { return to_json(p); });
  j["orders"] = write_array(r.orders, [](const OrderRecord& o) { return to_json(o); });
  j["faults"] = write_array(r.faults, [](const FaultRecord& f) { return to_json(f); });
  j["goals"] = write_array(r.goals, [](const GoalRecord& g) { return to_json(g); });
  j["actions"] = write_array(r.actions, [](const ActionRecord& a) { return to_json(a); });
  j["deliveries"] = write_array(r.deliveries, [](const DeliveryRecord& d) { return to_json(d); });
  j["phase_totals"] = write_array(r.phase_totals, [](const PhaseTotal& p) { return to_json(p); });
  for (const auto& [k, v] : r.sections) j[k] = v;
  if (!r.rejected_records.empty()) j["rejected_records"] = r.rejected_records;
  j["processes"] = write_array(r.processes, [](const ProcessRecord& p) { return to_json(p); });
  if (r.audit) {
    json a = r.audit->details;
    a["ok"] = r.audit->ok;
    a["broken"] = r.audit->broken;
    j["audit"] = a;
  }
  if (r.expectations) j["expectations"] = {{"checked", r.expectations->checked}, {"unmet", r.expectations->unmet}};
  return j;
}

Report report_from_json(const json& j) {
  if (!j.is_object()) throw SchemaError("expected a JSON object at the top level");
  Fields f(j, "");
  Report r = identity_and_records(j, f);
  read_run_facts(j, f, r);
  return r;
}

Report records_from_json(const json& j) {
  if (!j.is_object()) throw SchemaError("expected a JSON object at the top level");
  Fields f(j, "");
  return identity_and_records(j, f);
}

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

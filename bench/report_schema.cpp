#include "bench/report_schema.h"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <set>
#include <type_traits>

#include "domain/bounded_file.h"

// Each record is described once, by `fields(io, record)`: the keys it types, in one chain. The
// same description reads (Reader: checks each key's type, names the key path) and writes (Writer).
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

// A key written always but optional on reading (files that lack it keep the default).
template <class T>
struct Def {
  T& v;
};
template <class T>
Def<T> def(T& v) {
  return {v};
}
// overtime: a boolean; reports before the typed schema wrote the LCM boolean as 0 / 1.
struct Legacy01 {
  std::optional<bool>& v;
};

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

// Where a record keeps the keys its description does not name (none: dropped on reading).
template <class R>
json* extra_of(R& r) {
  if constexpr (std::is_same_v<R, AuditRecord>) return &r.details;
  else if constexpr (std::is_same_v<R, ProcessRecord> || std::is_same_v<R, ExpectationsRecord> || std::is_same_v<R, Score>)
    return nullptr;
  else return &r.extra;
}

[[noreturn]] void fail(const std::string& key, const std::string& what) { throw SchemaError("key '" + key + "': " + what); }

template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {};
template <class T>
struct IsMap : std::false_type {};
template <class V>
struct IsMap<std::map<std::string, V>> : std::true_type {};

template <class T>
std::string what() {
  if constexpr (std::is_same_v<T, GoalOutcome>) return "one of COMPLETED, FAILED, REJECTED, UNKNOWN";
  else if constexpr (std::is_same_v<T, ActionOutcome>) return "one of FINAL, FAILED";
  else if constexpr (IsVector<T>::value) return "an array";
  else if constexpr (std::is_same_v<T, std::string>) return "a string";
  else if constexpr (std::is_same_v<T, bool>) return "true or false";
  else if constexpr (std::is_floating_point_v<T>) return "a number";
  else if constexpr (std::is_unsigned_v<T>) return "an integer >= 0";
  else if constexpr (std::is_integral_v<T>) return "an integer";
  else if constexpr (std::is_same_v<T, Score>) return "an object {cyan, magenta}";
  else return "an object";
}

class Reader;
template <class T>
void read(const json& v, const std::string& key, T& out);

// Reads the keys of one JSON object; what it did not name is `rest()`.
class Reader {
 public:
  Reader(const json& j, std::string where) : j_(j), where_(std::move(where)) {
    if (!j_.is_object()) fail(where_, "expected an object");
  }
  std::string key(const char* k) const { return where_.empty() ? k : where_ + "." + k; }
  template <class T>
  Reader& operator()(const char* k, T& v) {
    const json* x = find(k);
    if (!x) fail(key(k), "expected " + what<T>() + " (missing)");
    read(*x, key(k), v);
    return *this;
  }
  template <class T>
  Reader& operator()(const char* k, std::optional<T>& v) {
    if (const json* x = find(k)) read(*x, key(k), v.emplace());
    return *this;
  }
  template <class T>
  Reader& operator()(const char* k, Def<T> d) {
    if (const json* x = find(k)) read(*x, key(k), d.v);
    return *this;
  }
  Reader& operator()(const char* k, Legacy01 d) {
    const json* x = find(k);
    if (x && x->is_number_unsigned() && x->get<uint64_t>() <= 1) d.v = x->get<uint64_t>() == 1;
    else if (x) read(*x, key(k), d.v.emplace());
    return *this;
  }
  json rest() const {
    json r = json::object();
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (std::find(read_.begin(), read_.end(), it.key()) == read_.end()) r[it.key()] = it.value();
    return r;
  }

 private:
  const json* find(const char* k) {
    read_.push_back(k);
    auto it = j_.find(k);
    return it == j_.end() ? nullptr : &*it;
  }
  const json& j_;
  std::string where_;
  std::vector<std::string> read_;
};

template <class E, std::size_t N>
void read_enum(const json& v, const std::string& key, E& out, const E (&values)[N]) {
  std::string expected;
  for (E e : values) expected += std::string(expected.empty() ? "" : ", ") + to_string(e);
  if (!v.is_string()) fail(key, "expected one of " + expected);
  for (E e : values)
    if (v.get<std::string>() == to_string(e)) {
      out = e;
      return;
    }
  fail(key, "expected one of " + expected + " (got \"" + v.get<std::string>() + "\")");
}

template <class T>
void read(const json& v, const std::string& key, T& out) {
  if constexpr (std::is_same_v<T, json>) {
    out = v;
  } else if constexpr (std::is_same_v<T, GoalOutcome>) {
    read_enum(v, key, out, {GoalOutcome::Completed, GoalOutcome::Failed, GoalOutcome::Rejected, GoalOutcome::Unknown});
  } else if constexpr (std::is_same_v<T, ActionOutcome>) {
    read_enum(v, key, out, {ActionOutcome::Final, ActionOutcome::Failed});
  } else if constexpr (std::is_same_v<T, std::string> || std::is_same_v<T, bool> || std::is_floating_point_v<T>) {
    const bool ok = std::is_same_v<T, std::string> ? v.is_string() : std::is_same_v<T, bool> ? v.is_boolean() : v.is_number();
    if (!ok) fail(key, "expected " + what<T>());
    out = v.get<T>();
  } else if constexpr (std::is_integral_v<T>) {
    const bool ok = std::is_unsigned_v<T> ? v.is_number_unsigned() : v.is_number_integer();
    if (!ok) fail(key, "expected " + what<T>());
    using Wide = std::conditional_t<std::is_unsigned_v<T>, uint64_t, int64_t>;
    const Wide n = v.get<Wide>();
    if (n < static_cast<Wide>(std::numeric_limits<T>::min()) || n > static_cast<Wide>(std::numeric_limits<T>::max()))
      fail(key, "expected " + what<T>() + " (out of range)");
    out = static_cast<T>(n);
  } else if constexpr (IsVector<T>::value) {
    if (!v.is_array()) fail(key, "expected an array");
    out.clear();
    for (std::size_t i = 0; i < v.size(); ++i) read(v[i], key + "[" + std::to_string(i) + "]", out.emplace_back());
  } else if constexpr (IsMap<T>::value) {
    if (!v.is_object()) fail(key, "expected an object");
    for (auto it = v.begin(); it != v.end(); ++it) read(it.value(), key + "." + it.key(), out[it.key()]);
  } else {  // a record
    Reader r(v, key);
    fields(r, out);
    if (json* e = extra_of(out)) *e = r.rest();
  }
}

template <class T>
json write(const T& v);

class Writer {
 public:
  explicit Writer(json& j) : j_(j) {}
  template <class T>
  Writer& operator()(const char* k, const T& v) {
    j_[k] = write(v);
    return *this;
  }
  template <class T>
  Writer& operator()(const char* k, const std::optional<T>& v) {
    if (v) j_[k] = write(*v);
    return *this;
  }
  template <class T>
  Writer& operator()(const char* k, Def<T> d) {
    return (*this)(k, d.v);
  }
  Writer& operator()(const char* k, Legacy01 d) { return (*this)(k, d.v); }

 private:
  json& j_;
};

template <class T>
json write(const T& v) {
  if constexpr (std::is_same_v<T, json>) {
    return v;
  } else if constexpr (std::is_enum_v<T>) {
    return to_string(v);
  } else if constexpr (IsVector<T>::value) {
    json a = json::array();
    for (const auto& x : v) a.push_back(write(x));
    return a;
  } else if constexpr (IsMap<T>::value) {
    json o = json::object();
    for (const auto& [k, x] : v) o[k] = write(x);
    return o;
  } else if constexpr (std::is_same_v<T, std::string> || std::is_arithmetic_v<T>) {
    return v;
  } else {  // a record: its further keys, then the described ones (the writer only reads the record)
    T& r = const_cast<T&>(v);
    json j = json::object();
    if (json* e = extra_of(r)) j = *e;
    Writer w(j);
    fields(w, r);
    return j;
  }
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

json to_json(const GoalRecord& g) { return write(g); }
json to_json(const ActionRecord& a) { return write(a); }
json to_json(const PointAward& p) { return write(p); }
json to_json(const DeliveryRecord& d) { return write(d); }
json to_json(const OrderRecord& o) { return write(o); }
json to_json(const FaultRecord& f) { return write(f); }
json to_json(const PhaseTotal& p) { return write(p); }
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

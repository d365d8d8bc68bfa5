#include "bench/regress.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "bench/cli_checks.h"
#include "bench/compare.h"
#include "bench/json_file.h"
#include "bus/exit_codes.h"
#include "domain/error.h"
#include "domain/yaml_reader.h"

namespace rcll::bench {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') ? ' ' : c;
    }
  }
  return o;
}

std::string seeds_of(domain::YamlMap& m, const std::string& key, const std::string& def) {
  if (!m.has(key)) return def;
  std::string s = m.get<std::string>(key);
  try {
    parse_seeds(s, "seeds");
  } catch (const domain::InputError& e) {
    m.fail(key, std::string(e.what()).substr(7));
  }
  return s;
}

struct Case {
  std::string classname, name, failure, detail;
};

}  // namespace

Suite load_suite(const std::string& file) {
  Suite s;
  s.file = file;
  domain::YamlMap root = domain::YamlMap::load_file(file);
  const fs::path base = fs::path(file).parent_path();
  auto rel = [&](const std::string& p) { return fs::path(p).is_absolute() ? p : (base / p).lexically_normal().string(); };
  s.name = root.get<std::string>("name", fs::path(file).stem().string());
  const std::string seeds = seeds_of(root, "seeds", "");
  const std::string layouts = root.has("layouts") ? rel(root.get<std::string>("layouts")) : "";
  if (!layouts.empty() && !fs::is_directory(layouts)) root.fail("layouts", "folder '" + layouts + "' not found");
  auto entries = root.maps("scenarios");
  if (entries.empty()) root.fail("scenarios", "expected a sequence of {file: SCENARIO} entries");
  std::set<std::string> labels;
  for (auto& e : entries) {
    BatchSpec part;
    BatchScenario sc;
    sc.file = rel(e.get<std::string>("file"));
    if (!fs::exists(sc.file)) e.fail("file", "scenario file '" + sc.file + "' not found");
    sc.overrides = e.list<std::string>("set");
    sc.label = e.get<std::string>("label", "");
    part.seeds = seeds_of(e, "seeds", seeds);
    part.layouts_dir = e.has("layouts") ? rel(e.get<std::string>("layouts")) : layouts;
    if (!part.layouts_dir.empty() && !fs::is_directory(part.layouts_dir))
      e.fail("layouts", "folder '" + part.layouts_dir + "' not found");
    e.finish();
    part.scenarios.push_back(sc);
    s.parts.push_back(part);
  }
  domain::YamlMap metrics = root.map("metrics");
  for (const auto& k : metrics.keys()) {
    domain::YamlMap m = metrics.map(k);
    SuiteMetric sm;
    sm.name = k;
    if (!known_metric(k))
      metrics.fail(k, std::string("unknown metric (expected ") + kMetricNames + ")");
    sm.tolerance = m.get<double>("tolerance", -1.0);
    sm.tolerance_pct = m.get<double>("tolerance_pct", -1.0);
    sm.alpha = m.get<double>("alpha", -1.0);
    if (m.has("tolerance") && sm.tolerance < 0) m.fail("tolerance", "expected a number >= 0");
    if (m.has("tolerance_pct") && sm.tolerance_pct < 0) m.fail("tolerance_pct", "expected a percentage >= 0");
    if (m.has("alpha") && !(sm.alpha > 0 && sm.alpha < 1)) m.fail("alpha", "expected 0 < alpha < 1");
    std::string dir = m.get<std::string>("direction", "");
    if (dir == "higher") sm.direction = 1;
    else if (dir == "lower") sm.direction = -1;
    else if (!dir.empty()) m.fail("direction", "expected higher or lower (which way is better)");
    else sm.direction = metric_direction(k);
    if (sm.direction == 0) m.fail("direction", "this metric is neutral: say which way is better (higher or lower)");
    if (sm.tolerance < 0 && sm.tolerance_pct < 0 && sm.alpha < 0)
      metrics.fail(k, "expected at least one of tolerance, tolerance_pct, alpha");
    m.finish();
    s.metrics.push_back(sm);
  }
  metrics.finish();
  root.finish();
  if (s.metrics.empty()) root.fail("metrics", "expected at least one metric");
  return s;
}

namespace {
constexpr const char* kMe = "rcll-bench regress";

// The suite and its games; false (after saying why) on bad input.
bool plan_suite(const RegressOptions& o, Suite& suite, std::vector<Job>& jobs) {
  try {
    suite = load_suite(o.suite);
    std::set<std::string> labels;
    for (std::size_t i = 0; i < suite.parts.size(); ++i) {
      std::vector<Job> js;
      try {
        js = plan_batch(suite.parts[i]);
      } catch (const domain::InputError& e) {
        throw domain::InputError(o.suite + ": scenarios[" + std::to_string(i) + "]: " + e.what());
      }
      if (!js.empty() && !labels.insert(js.front().label).second)
        throw domain::InputError(o.suite + ": scenarios[" + std::to_string(i) + "]: label '" + js.front().label +
                                 "' is used twice (give the entry a label:)");
      jobs.insert(jobs.end(), js.begin(), js.end());
    }
  } catch (const domain::InputError& e) {
    std::fprintf(stderr, "%s: %s\n", kMe, e.what());
    return false;
  }
  return true;
}

bool read_baseline(const std::string& path, json& base) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "%s: %s: cannot read the baseline (make one with --update-baseline)\n", kMe, path.c_str());
    return false;
  }
  base = json::parse(in, nullptr, false);
  if (base.is_discarded() || !base.is_object() || !base.contains("games") || !base["games"].is_array()) {
    std::fprintf(stderr, "%s: %s: not a baseline of rcll-bench regress (no 'games' list)\n", kMe, path.c_str());
    return false;
  }
  return true;
}

// Always fresh games: a batch directory left from an older build would otherwise be resumed.
bool clear_out_dir(const std::string& out) {
  if (!fs::exists(out)) return true;
  if (!fs::exists(fs::path(out) / "batch.json") && !fs::is_empty(out)) {
    std::fprintf(stderr, "%s: %s exists and is not a batch directory; give another --out\n", kMe, out.c_str());
    return false;
  }
  fs::remove_all(out);
  return true;
}

int write_baseline(const RegressOptions& o, const Suite& suite, const BatchOutcome& bo) {
  json b;
  b["suite"] = suite.name;
  b["note"] = "baseline of rcll-bench regress " + o.suite + "; regenerate with --update-baseline";
  json games = json::array();
  for (const auto& r : bo.rows)
    if (r.ok())
      games.push_back({{"scenario", r.label}, {"layout", r.layout}, {"seed", r.seed}, {"log_sha256", r.log_sha256},
                       {"metrics", r.metrics}});
  b["games"] = games;
  errno = 0;
  std::ofstream f(o.baseline);
  if (!f) {
    std::fprintf(stderr, "%s: %s: cannot write (%s)\n", kMe, o.baseline.c_str(), errno ? std::strerror(errno) : "unknown reason");
    return kExitBadInput;
  }
  f << b.dump(1) << "\n";
  std::printf("baseline %s: %zu games written\n", o.baseline.c_str(), games.size());
  return bo.failed ? kExitFailure : kExitOk;
}

std::vector<GameRow> baseline_rows(const json& base) {
  std::vector<GameRow> brows;
  for (const auto& g : base["games"]) {
    GameRow r;
    r.label = g.value("scenario", "");
    r.layout = g.value("layout", "-");
    r.seed = g.value("seed", -1LL);
    r.log_sha256 = g.value("log_sha256", "");
    if (g.contains("metrics") && g["metrics"].is_object())
      for (auto& [k, v] : g["metrics"].items())
        if (v.is_number()) r.metrics[k] = v.get<double>();
    brows.push_back(r);
  }
  return brows;
}

// What the checks found: JUnit cases, a line per failure, the table printed.
struct Findings {
  std::vector<Case> cases;
  std::vector<std::string> worse_lines;
  std::string table;
};

// One metric of one scenario against the baseline: a table line and a case.
void check_metric(const std::string& label, const std::string& cls, const SuiteMetric& m,
                  const std::vector<const GameRow*>& a, const std::vector<const GameRow*>& b, Findings& f) {
  MetricComparison mc = compare_metric(a, b, m.name, m.alpha > 0 ? m.alpha : 0.05);
  const double worsening = (mc.mean_b - mc.mean_a) * -m.direction;
  double allowed = -1;
  if (m.tolerance >= 0) allowed = std::max(allowed, m.tolerance);
  if (m.tolerance_pct >= 0) allowed = std::max(allowed, m.tolerance_pct / 100.0 * std::fabs(mc.mean_a));
  bool tol_bad = allowed < 0 || worsening > allowed + 1e-9;
  bool stat_bad = m.alpha < 0 || (mc.test.p < m.alpha && worsening > 0);
  bool bad = tol_bad && stat_bad && worsening > 0;
  char al[32], pv[32], line[512];
  if (allowed >= 0) std::snprintf(al, sizeof al, "%.2f", allowed); else std::snprintf(al, sizeof al, "-");
  std::snprintf(pv, sizeof pv, "%.4f", mc.test.p);
  std::snprintf(line, sizeof line, "%-22s %-22s %10.2f %10.2f %+9.2f %9s %8s  %s\n", label.c_str(), m.name.c_str(),
                mc.mean_a, mc.mean_b, mc.mean_b - mc.mean_a, al, pv, bad ? "WORSE" : "ok");
  f.table += line;
  Case c{cls, m.name, "", ""};
  char d[400];
  std::snprintf(d, sizeof d, "baseline mean %.3f (n %d), now %.3f (n %d), change %+.3f, allowed worsening %s, %s p %.4g%s",
                mc.mean_a, mc.na, mc.mean_b, mc.nb, mc.mean_b - mc.mean_a, al, mc.test.name.c_str(), mc.test.p,
                mc.paired ? " (paired by layout and seed)" : "");
  c.detail = d;
  if (bad) {
    c.failure = m.name + " got worse: " + d;
    f.worse_lines.push_back(label + " " + m.name);
  }
  f.cases.push_back(c);
}

// --exact: every game's log hash of one scenario against the baseline's.
void check_hashes(const std::string& label, const std::string& cls, const std::vector<const GameRow*>& a,
                  const BatchOutcome& bo, const std::string& out_dir, Findings& f) {
  Case c{cls, "log_hashes", "", ""};
  std::map<std::string, const GameRow*> now;
  for (const auto& r : bo.rows)
    if (r.label == label) now[r.key()] = &r;
  std::map<std::string, const GameRow*> was;
  for (const auto* r : a) was[r->key()] = r;
  int differ = 0;
  for (const auto& [k, r] : was) {
    auto it = now.find(k);
    std::string why;
    if (it == now.end())
      why = "not played now";
    else if (it->second->log_sha256 != r->log_sha256)
      why = "log " + it->second->log_sha256.substr(0, 16) + " instead of " + r->log_sha256.substr(0, 16) + " (" +
            (fs::path(out_dir) / it->second->dir).string() + ")";
    if (!why.empty()) {
      if (!differ) c.failure = "first differing game: " + label + " layout " + r->layout + " seed " +
                               std::to_string(r->seed) + ": " + why;
      ++differ;
    }
  }
  for (const auto& [k, r] : now)
    if (!was.count(k)) {
      if (!differ) c.failure = "first differing game: " + label + " " + k + ": not in the baseline";
      ++differ;
    }
  if (differ) {
    c.detail = std::to_string(differ) + " of " + std::to_string(was.size()) + " games differ";
    f.worse_lines.push_back(label + ": " + c.failure + " (" + c.detail + ")");
  }
  f.cases.push_back(c);
}

// Every check of one scenario (label): its games ended normally, each metric, the hashes.
void check_scenario(const RegressOptions& o, const Suite& suite, const std::string& label,
                    const std::vector<GameRow>& brows, const BatchOutcome& bo, const std::string& out_dir, Findings& f) {
  std::vector<const GameRow*> a, b;
  for (const auto& r : brows)
    if (r.label == label) a.push_back(&r);
  std::vector<std::string> failed_games;
  for (const auto& r : bo.rows)
    if (r.label == label) {
      if (r.ok())
        b.push_back(&r);
      else
        failed_games.push_back(r.dir + ": " + r.status + (r.message.empty() ? "" : ": " + r.message));
    }
  const std::string cls = suite.name + "." + label;
  Case games{cls, "games", "", ""};
  if (!failed_games.empty()) {
    games.failure = std::to_string(failed_games.size()) + " game(s) did not end normally";
    for (const auto& g : failed_games) games.detail += g + "\n";
    f.worse_lines.push_back(label + ": " + games.failure);
  }
  f.cases.push_back(games);
  if (a.empty()) {
    Case c{cls, "baseline", "no baseline games for scenario '" + label + "' (run with --update-baseline)", ""};
    f.cases.push_back(c);
    f.worse_lines.push_back(label + ": " + c.failure);
    return;
  }
  for (const auto& m : suite.metrics) check_metric(label, cls, m, a, b, f);
  if (o.exact) check_hashes(label, cls, a, bo, out_dir, f);
}

bool write_junit(const std::string& path, const std::string& suite, const std::vector<Case>& cases, int failures,
                 double secs) {
  errno = 0;
  std::ofstream x(path);
  if (!x) {
    std::fprintf(stderr, "%s: %s: cannot write (%s)\n", kMe, path.c_str(), errno ? std::strerror(errno) : "unknown reason");
    return false;
  }
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x << "<testsuites name=\"rcll-bench regress\" tests=\"" << cases.size() << "\" failures=\"" << failures
    << "\" time=\"" << secs << "\">\n";
  x << "  <testsuite name=\"" << xml_escape(suite) << "\" tests=\"" << cases.size() << "\" failures=\""
    << failures << "\" errors=\"0\" skipped=\"0\" time=\"" << secs << "\">\n";
  for (const auto& c : cases) {
    x << "    <testcase classname=\"" << xml_escape(c.classname) << "\" name=\"" << xml_escape(c.name)
      << "\" time=\"0\">";
    if (!c.failure.empty())
      x << "\n      <failure type=\"regression\" message=\"" << xml_escape(c.failure) << "\">" << xml_escape(c.detail)
        << "</failure>\n    ";
    else if (!c.detail.empty())
      x << "<system-out>" << xml_escape(c.detail) << "</system-out>";
    x << "</testcase>\n";
  }
  x << "  </testsuite>\n</testsuites>\n";
  return true;
}
}  // namespace

int cmd_regress(const RegressOptions& o) {
  Suite suite;
  std::vector<Job> jobs;
  if (!plan_suite(o, suite, jobs)) return kExitBadInput;
  // the files written after the games, checked before them (a typo cost a whole suite's games)
  for (const auto& [flag, file] : {std::pair<const char*, std::string>{"--baseline", o.update ? o.baseline : ""},
                                   std::pair<const char*, std::string>{"--junit", o.junit}}) {
    std::string why;
    if (!file.empty() && !output_file_writable(file, why)) {
      std::fprintf(stderr, "%s: %s %s: cannot write (%s)\n", kMe, flag, file.c_str(), why.c_str());
      return kExitBadInput;
    }
  }
  json base;
  if (!o.update && !read_baseline(o.baseline, base)) return kExitBadInput;
  BatchSpec run;
  run.out = o.out.empty() ? "runs/regress/" + suite.name : o.out;
  if (!clear_out_dir(run.out)) return kExitBadInput;
  run.jobs = o.jobs;
  auto t0 = std::chrono::steady_clock::now();
  std::printf("regress %s: %zu games\n", suite.name.c_str(), jobs.size());
  std::fflush(stdout);
  BatchOutcome bo = run_batch(run, jobs);
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (bo.exit_code == kExitInterrupted) return kExitInterrupted;
  if (o.update) return write_baseline(o, suite, bo);

  const std::vector<GameRow> brows = baseline_rows(base);
  std::vector<std::string> labels;
  for (const auto& j : jobs)
    if (std::find(labels.begin(), labels.end(), j.label) == labels.end()) labels.push_back(j.label);
  Findings f;
  char line[512];
  std::snprintf(line, sizeof line, "%-22s %-22s %10s %10s %9s %9s %8s  %s\n", "scenario", "metric", "baseline", "now",
                "change", "allowed", "p", "result");
  f.table += line;
  for (const auto& label : labels) check_scenario(o, suite, label, brows, bo, run.out, f);
  std::printf("\n%s", f.table.c_str());
  int failures = 0;
  for (const auto& c : f.cases) failures += !c.failure.empty();
  if (!o.junit.empty() && !write_junit(o.junit, suite.name, f.cases, failures, secs)) return kExitBadInput;
  if (failures) {
    std::printf("\nREGRESSION: %d of %zu checks failed against %s:\n", failures, f.cases.size(), o.baseline.c_str());
    for (const auto& w : f.worse_lines) std::printf("  %s\n", w.c_str());
    return kExitFailure;
  }
  std::printf("\nregress %s: all %zu checks passed against %s (%.0f s)\n", suite.name.c_str(), f.cases.size(),
              o.baseline.c_str(), secs);
  return kExitOk;
}

void add_regress_command(CLI::App& app, std::function<int()>& selected) {
  auto ro = std::make_shared<RegressOptions>();
  auto* r = app.add_subcommand("regress", "play a suite and hold its metrics against a baseline: exit 1 with a table "
                                          "of what got worse; JUnit XML; --exact compares every log hash");
  r->add_option("suite", ro->suite, "suite YAML, e.g. scenarios/suites/ci.yaml")->required();
  r->add_option("--baseline", ro->baseline, "baseline JSON (committed next to the suite)")->required();
  r->add_flag("--update-baseline", ro->update, "play the suite and write the baseline instead of checking");
  r->add_option("--junit", ro->junit, "write JUnit XML (one test case per scenario and metric) to FILE");
  r->add_flag("--exact", ro->exact, "also fail on any changed game log hash (names the first differing game)");
  r->add_option("--out", ro->out, "batch directory (default runs/regress/<suite name>; replaced on every run)");
  r->add_option("-j,--jobs", ro->jobs, "games at a time (default: the number of cores)")->check(whole_at_least(1));
  r->callback([&selected, ro] { selected = [ro] { return cmd_regress(*ro); }; });
}

}  // namespace rcll::bench

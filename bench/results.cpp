#include "bench/results.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "bench/report_schema.h"
#include "bench/run_dir.h"
#include "bench/stats.h"
#include "bus/exit_codes.h"

namespace rcll::bench {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error(p.string() + ": cannot read");
  json j = json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw std::runtime_error(p.string() + ": not a valid JSON object (corrupt?)");
  return j;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool is_run_dir(const fs::path& d) { return fs::exists(d / "report.json") || fs::exists(d / "status.json"); }

// Which teams play, from the run's resolved scenario (a team without robots has no columns).
std::vector<std::string> teams_of(const fs::path& dir) {
  std::vector<std::string> t = {"cyan"};
  try {
    YAML::Node s = YAML::LoadFile((dir / "scenario.yaml").string());
    if (s["teams"] && s["teams"]["cyan"] && s["teams"]["cyan"]["robots"] && s["teams"]["cyan"]["robots"].as<int>() == 0)
      t.clear();
    if (s["teams"] && s["teams"]["magenta"] && s["teams"]["magenta"]["robots"] &&
        s["teams"]["magenta"]["robots"].as<int>() > 0)
      t.push_back("magenta");
  } catch (const std::exception&) {
  }
  return t;
}

std::string layout_of(const fs::path& dir) {
  try {
    YAML::Node s = YAML::LoadFile((dir / "scenario.yaml").string());
    if (s["field"] && s["field"]["layout"]) return fs::path(s["field"]["layout"].as<std::string>()).stem().string();
    if (s["field"] && s["field"]["generate"]) return "generated";
    if (s["field"] && s["field"]["machines"]) return "inline";
  } catch (const std::exception&) {
  }
  return "-";
}

int metric_rank(const std::string& m) {
  static const char* order[] = {"score_", "deliveries_", "goal_failures", "action_failures", "points_", "faults."};
  for (int i = 0; i < 6; ++i)
    if (m.rfind(order[i], 0) == 0) return i;
  return 6;
}

std::vector<std::string> metric_columns(const std::vector<GameRow>& rows) {
  std::set<std::string> all;
  for (const auto& r : rows)
    for (const auto& [k, v] : r.metrics) all.insert(k);
  std::vector<std::string> cols(all.begin(), all.end());
  std::stable_sort(cols.begin(), cols.end(), [](const std::string& a, const std::string& b) {
    int ra = metric_rank(a), rb = metric_rank(b);
    return ra != rb ? ra < rb : a < b;
  });
  return cols;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) {
    if (c == '"') o += '"';
    o += c == '\n' || c == '\r' ? ' ' : c;
  }
  return o + "\"";
}

std::vector<std::string> csv_split(const std::string& line, const std::string& where) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (quoted) throw std::runtime_error(where + ": unterminated quoted field");
  out.push_back(cur);
  return out;
}

std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

json stats_json(const std::vector<double>& v) {
  stats::Summary s = stats::summarize(v);
  return {{"n", s.n}, {"mean", s.mean}, {"median", s.median}, {"stdev", s.stdev}, {"min", s.min}, {"max", s.max},
          {"ci95", {s.ci_lo, s.ci_hi}}};
}

const std::vector<std::string> kFixedColumns = {"scenario", "layout", "seed", "exit_code", "status", "message",
                                                "wall_s", "peak_rss_kb", "log_sha256", "dir"};

}  // namespace

bool known_metric(const std::string& m) {
  for (const char* team : {"cyan", "magenta"}) {
    std::string t = team;
    if (m == "score_" + t || m == "deliveries_" + t) return true;
    for (const char* c : {"C0", "C1", "C2", "C3"})
      if (m == "deliveries_" + t + "_" + c) return true;
    if (m.rfind("points_" + t + ".", 0) == 0 && m.size() > t.size() + 8) return true;
  }
  if (m == "goal_failures" || m == "action_failures") return true;
  return m.rfind("faults.", 0) == 0 && m.size() > 7;
}

const char* const kMetricNames =
    "score_<team>, deliveries_<team>[_C0..C3], goal_failures, action_failures, points_<team>.<kind> or faults.<kind>";

int metric_direction(const std::string& m) {
  if (m.rfind("score_", 0) == 0 || m.rfind("deliveries_", 0) == 0 || m.rfind("points_", 0) == 0) return 1;
  if (m == "goal_failures" || m == "action_failures") return -1;
  return 0;
}

// The metrics of one game: score, deliveries and points per team, faults, goal and action failures.
void add_metrics(const Report& rep, const std::vector<std::string>& teams, GameRow& row) {
  for (const auto& team : teams) {
    row.metrics["score_" + team] = team == "cyan" ? rep.score.cyan : team == "magenta" ? rep.score.magenta : 0;
    double total = 0;
    for (const char* c : {"C0", "C1", "C2", "C3"}) row.metrics["deliveries_" + team + "_" + c] = 0;
    for (const auto& o : rep.orders) {
      const double n = team == "cyan" ? o.delivered_cyan : o.delivered_magenta;
      row.metrics["deliveries_" + team + "_" + o.complexity] += n;
      total += n;
    }
    row.metrics["deliveries_" + team] = total;
    for (const auto& p : rep.points)
      if (lower(p.team) == team) row.metrics["points_" + team + "." + p.kind] += static_cast<double>(p.points);
  }
  for (const auto& f : rep.faults) row.metrics["faults." + f.kind] += 1;
  double gf = 0, af = 0;
  for (const auto& g : rep.goals) row.goals[g.cls].add(g);
  for (const auto& [cls, t] : row.goals) gf += t.failed;
  for (const auto& a : rep.actions) {
    auto& ac = row.actions[a.name];
    ++ac.n;
    if (a.outcome == ActionOutcome::Failed) {
      ++ac.failed;
      ++af;
    }
  }
  row.metrics["goal_failures"] = gf;
  row.metrics["action_failures"] = af;
}

GameRow read_run_dir(const std::string& dir_s) {
  fs::path dir(dir_s);
  GameRow row;
  row.dir = dir_s;
  bool have_status = fs::exists(dir / "status.json"), have_report = fs::exists(dir / "report.json");
  if (!have_status && !have_report) throw std::runtime_error(dir_s + ": no report.json or status.json (not a finished game)");
  if (have_status) {
    json st = read_json(dir / "status.json");
    row.label = st.value("label", "");
    row.layout = st.value("layout", "-");
    row.seed = st.value("seed", -1LL);
    row.exit_code = st.value("exit_code", static_cast<int>(kExitInternal));
    row.status = st.value("status", "");
    row.message = st.value("message", "");
    row.wall_s = st.value("wall_s", 0.0);
    row.peak_rss_kb = st.value("peak_rss_kb", 0L);
  }
  if (row.exit_code != 0 && !have_report) return row;
  if (!have_report) throw std::runtime_error((dir / "report.json").string() + ": missing although status.json says the game ended");
  const Report rep = read_report_file((dir / "report.json").string());
  if (!have_status) {
    row.label = rep.scenario;
    row.layout = layout_of(dir);
    row.seed = static_cast<long long>(rep.seed);
    row.wall_s = rep.wall_seconds;
    for (const auto& p : rep.processes) row.peak_rss_kb += p.max_rss_kb;
  }
  if (row.status.empty()) row.status = row.exit_code == 0 ? "ok" : "exit " + std::to_string(row.exit_code);
  row.log_sha256 = rep.log_sha256;
  add_metrics(rep, teams_of(dir), row);
  return row;
}

void collect(const std::vector<std::string>& paths, std::vector<GameRow>& rows, std::vector<Gap>& gaps) {
  std::set<std::string> seen;
  auto add = [&](const fs::path& d) {
    std::error_code ec;
    std::string canon = fs::weakly_canonical(d, ec).string();
    if (!seen.insert(ec ? d.string() : canon).second) return;
    try {
      rows.push_back(read_run_dir(d.string()));
    } catch (const std::exception& e) {
      gaps.push_back({d.string(), e.what()});
    }
  };
  for (const auto& p : paths) {
    fs::path root(p);
    if (!fs::exists(root)) {
      gaps.push_back({p, "no such file or directory"});
      continue;
    }
    if (fs::exists(root / "batch.json")) {
      json plan;
      try {
        plan = read_json(root / "batch.json");
      } catch (const std::exception& e) {
        gaps.push_back({(root / "batch.json").string(), e.what()});
        continue;
      }
      for (const auto& j : plan.value("jobs", json::array())) {
        fs::path d = root / j.value("dir", "");
        if (!fs::exists(d))
          gaps.push_back({d.string(), "missing: planned in batch.json but never played (or deleted)"});
        else
          add(d);
      }
      continue;
    }
    if (is_run_dir(root)) {
      add(root);
      continue;
    }
    if (!fs::is_directory(root)) {
      gaps.push_back({p, "neither a run directory nor a folder of run directories"});
      continue;
    }
    const std::vector<fs::path> found = find_dirs_with(root, {"report.json", "status.json"});  // as is_run_dir
    if (found.empty()) gaps.push_back({p, "no run directories (report.json / status.json) below it"});
    for (const auto& d : found) add(d);
  }
  std::stable_sort(rows.begin(), rows.end(), [](const GameRow& a, const GameRow& b) {
    return std::tie(a.label, a.layout, a.seed, a.dir) < std::tie(b.label, b.layout, b.seed, b.dir);
  });
}

void write_results_csv(const std::string& path, const std::vector<GameRow>& rows) {
  std::vector<std::string> cols = metric_columns(rows);
  std::ofstream o(path);
  if (!o) throw std::runtime_error(path + ": cannot write");
  for (std::size_t i = 0; i < kFixedColumns.size(); ++i) o << (i ? "," : "") << kFixedColumns[i];
  for (const auto& c : cols) o << "," << c;
  o << "\n";
  for (const auto& r : rows) {
    o << csv_field(r.label) << "," << csv_field(r.layout) << "," << r.seed << "," << r.exit_code << ","
      << csv_field(r.status) << "," << csv_field(r.message) << "," << num(r.wall_s) << "," << r.peak_rss_kb << ","
      << r.log_sha256 << "," << csv_field(r.dir);
    for (const auto& c : cols) {
      auto it = r.metrics.find(c);
      o << ",";
      if (it != r.metrics.end()) o << num(it->second);
    }
    o << "\n";
  }
}

std::vector<GameRow> read_results_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty");
  std::vector<std::string> head = csv_split(line, path + ":1");
  if (head.size() < kFixedColumns.size() || !std::equal(kFixedColumns.begin(), kFixedColumns.end(), head.begin()))
    throw std::runtime_error(path + ":1: not a results.csv of rcll-bench (expected columns " + kFixedColumns[0] + ", " +
                             kFixedColumns[1] + ", ...)");
  std::vector<GameRow> rows;
  int ln = 1;
  while (std::getline(in, line)) {
    ++ln;
    if (line.empty()) continue;
    const std::string where = path + ":" + std::to_string(ln);
    auto f = csv_split(line, where);
    if (f.size() != head.size())
      throw std::runtime_error(where + ": " + std::to_string(f.size()) + " fields, expected " + std::to_string(head.size()));
    GameRow r;
    try {
      r.label = f[0];
      r.layout = f[1];
      r.seed = std::stoll(f[2]);
      r.exit_code = std::stoi(f[3]);
      r.status = f[4];
      r.message = f[5];
      r.wall_s = std::stod(f[6]);
      r.peak_rss_kb = std::stol(f[7]);
      r.log_sha256 = f[8];
      r.dir = f[9];
      for (std::size_t i = kFixedColumns.size(); i < f.size(); ++i)
        if (!f[i].empty()) r.metrics[head[i]] = std::stod(f[i]);
    } catch (const std::logic_error&) {
      throw std::runtime_error(where + ": a number field does not parse");
    }
    rows.push_back(r);
  }
  return rows;
}

namespace {
// Per metric of a scenario's good games: statistics, the scores, deliveries per complexity.
void add_metric_stats(json& s, const std::vector<const GameRow*>& ok) {
  std::set<std::string> names;
  for (const auto* r : ok)
    for (const auto& [k, v] : r->metrics) names.insert(k);
  json metrics = json::object(), score = json::object(), dpc = json::object();
  for (const auto& m : names) {
    std::vector<double> v;
    for (const auto* r : ok) {
      auto it = r->metrics.find(m);
      v.push_back(it == r->metrics.end() ? 0.0 : it->second);
    }
    metrics[m] = stats_json(v);
    if (m.rfind("score_", 0) == 0) score[m.substr(6)] = metrics[m];
    if (m.rfind("deliveries_", 0) == 0 && m.size() > 14 && m[m.size() - 3] == '_')
      dpc[m.substr(11, m.size() - 14)][m.substr(m.size() - 2)] = metrics[m]["mean"];
  }
  s["score"] = score;
  s["deliveries_per_complexity"] = dpc;  // mean per game
  s["metrics"] = metrics;
}

// Per goal class and action class of a scenario's good games: counts, times, failure rates.
void add_class_tables(json& s, const std::vector<const GameRow*>& ok) {
  std::map<std::string, GoalTally> goals;
  std::map<std::string, GameRow::ActionClass> actions;
  for (const auto* r : ok) {
    for (const auto& [k, g] : r->goals) goals[k] += g;
    for (const auto& [k, a] : r->actions) {
      actions[k].n += a.n;
      actions[k].failed += a.failed;
    }
  }
  json gt = json::object();
  for (const auto& [k, g] : goals) {
    int n = g.finished + g.failed;
    gt[k] = {{"finished", g.finished}, {"failed", g.failed}, {"t_finished_s", g.t_finished}, {"t_failed_s", g.t_failed},
             {"fail_rate", n ? static_cast<double>(g.failed) / n : 0.0},
             {"mean_time_s", n ? (g.t_finished + g.t_failed) / n : 0.0},
             {"per_game_finished", ok.empty() ? 0.0 : static_cast<double>(g.finished) / ok.size()}};
  }
  s["goal_classes"] = gt;
  json at = json::object();
  for (const auto& [k, a] : actions)
    at[k] = {{"n", a.n}, {"failed", a.failed}, {"fail_rate", a.n ? static_cast<double>(a.failed) / a.n : 0.0}};
  s["action_failure_rates"] = at;
}
}  // namespace

json summary_json(const std::vector<GameRow>& rows, const std::vector<Gap>& gaps) {
  json out;
  std::map<std::string, std::vector<const GameRow*>> by_label;
  for (const auto& r : rows) by_label[r.label].push_back(&r);
  json scen = json::object();
  int failed_total = 0;
  for (const auto& [label, rs] : by_label) {
    json s;
    std::vector<const GameRow*> ok;
    json failed = json::array();
    for (const auto* r : rs) {
      if (r->ok())
        ok.push_back(r);
      else
        failed.push_back({{"dir", r->dir}, {"seed", r->seed}, {"layout", r->layout}, {"status", r->status},
                          {"message", r->message}});
    }
    failed_total += static_cast<int>(failed.size());
    s["n"] = static_cast<int>(ok.size());
    s["games"] = static_cast<int>(rs.size());
    s["failed"] = failed;
    add_metric_stats(s, ok);
    add_class_tables(s, ok);
    std::vector<double> walls;
    long rss = 0;
    for (const auto* r : ok) {
      walls.push_back(r->wall_s);
      rss = std::max(rss, r->peak_rss_kb);
    }
    s["wall_seconds"] = stats_json(walls);
    s["peak_rss_kb_max"] = rss;
    scen[label] = s;
  }
  out["scenarios"] = scen;
  out["games"] = static_cast<int>(rows.size());
  out["failed"] = failed_total;
  json g = json::array();
  for (const auto& x : gaps) g.push_back({{"dir", x.dir}, {"why", x.why}});
  out["gaps"] = g;
  return out;
}

int write_merged(const std::string& out_dir, const std::vector<GameRow>& rows, const std::vector<Gap>& gaps) {
  fs::create_directories(out_dir);
  write_results_csv((fs::path(out_dir) / "results.csv").string(), rows);
  std::ofstream((fs::path(out_dir) / "summary.json")) << summary_json(rows, gaps).dump(2) << "\n";
  for (const auto& g : gaps) std::fprintf(stderr, "rcll-bench: gap: %s: %s\n", g.dir.c_str(), g.why.c_str());
  return static_cast<int>(gaps.size());
}

int cmd_merge(const std::vector<std::string>& dirs, std::string out) {
  if (out.empty()) out = dirs.size() == 1 && fs::is_directory(dirs[0]) ? dirs[0] : "merged";
  std::vector<GameRow> rows;
  std::vector<Gap> gaps;
  collect(dirs, rows, gaps);
  if (rows.empty()) {
    for (const auto& g : gaps) std::fprintf(stderr, "rcll-bench: gap: %s: %s\n", g.dir.c_str(), g.why.c_str());
    std::fprintf(stderr, "rcll-bench merge: no games found\n");
    return kExitBadInput;
  }
  int ng = 0;
  try {
    ng = write_merged(out, rows, gaps);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rcll-bench merge: %s\n", e.what());
    return kExitBadInput;
  }
  int failed = 0;
  for (const auto& r : rows) failed += !r.ok();
  std::printf("merged %zu games (%d failed) into %s/results.csv and summary.json", rows.size(), failed, out.c_str());
  if (ng) std::printf("; %d gap%s (named above)", ng, ng == 1 ? "" : "s");
  std::printf("\n");
  return ng ? kExitFailure : kExitOk;
}

}  // namespace rcll::bench

#include "bench/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "bench/batch.h"
#include "bench/cli_checks.h"
#include "bench/paper_compare.h"
#include "bench/report_schema.h"
#include "bench/stats.h"
#include "bus/exit_codes.h"
#include "domain/error.h"
#include "render/chart.h"

namespace rcll::bench {
namespace fs = std::filesystem;

namespace {
// "lo:hi:step" of three numbers (step > 0, lo <= hi): lo, lo + step, ... up to hi, written
// as the shortest decimal that reads back as the value (0.3, not 0.30000000000000004); anything
// else is no range (an empty vector), so a value with a colon in it stays a value.
std::vector<std::string> expand_range(const std::string& x, const std::string& arg) {
  double n[3];
  std::size_t from = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t to = i < 2 ? x.find(':', from) : x.size();
    if (to == std::string::npos) return {};
    const std::string part = x.substr(from, to - from);
    char* end = nullptr;
    n[i] = std::strtod(part.c_str(), &end);
    if (part.empty() || !end || *end != '\0' || !std::isfinite(n[i])) return {};
    from = to + 1;
  }
  const double lo = n[0], hi = n[1], step = n[2];
  if (!(step > 0) || !(hi >= lo))
    throw domain::InputError("--param " + arg + ": range " + x + ": expected lo:hi:step with lo <= hi and step > 0");
  const double count = std::floor((hi - lo) / step + 1e-9) + 1;
  if (count > 1000) throw domain::InputError("--param " + arg + ": range " + x + " has more than 1000 values");
  std::vector<std::string> out;
  for (int k = 0; k < static_cast<int>(count); ++k) {
    const double v = lo + k * step;
    char b[32];
    for (int digits = 1; digits <= 17; ++digits) {  // the shortest that reads back within a 1e-9 step
      std::snprintf(b, sizeof b, "%.*g", digits, v);
      if (std::fabs(std::strtod(b, nullptr) - v) <= 1e-9 * std::max(1.0, std::fabs(step))) break;
    }
    out.push_back(b);
  }
  return out;
}
}  // namespace

SweepParam parse_sweep_param(const std::string& arg) {
  SweepParam p;
  auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size())
    throw domain::InputError("--param " + arg + ": expected key.path=v1,v2,...");
  p.key = arg.substr(0, eq);
  std::string v = arg.substr(eq + 1);
  for (std::size_t s = 0, e; s <= v.size(); s = e + 1) {
    e = v.find(',', s);
    if (e == std::string::npos) e = v.size();
    std::string x = v.substr(s, e - s);
    if (x.empty()) throw domain::InputError("--param " + arg + ": an empty value in the list");
    std::vector<std::string> xs = expand_range(x, arg);
    if (xs.empty()) xs.push_back(x);
    for (const auto& y : xs) {
      if (std::find(p.values.begin(), p.values.end(), y) != p.values.end())
        throw domain::InputError("--param " + arg + ": value " + y + " given twice");
      p.values.push_back(y);
    }
  }
  return p;
}

namespace {
bool all_numeric(const std::vector<std::string>& v) {
  for (const auto& s : v) {
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    if (!end || *end != '\0') return false;
  }
  return true;
}
std::string short_key(const std::string& k) {
  // "sim.failures.shelf_get.p" -> "shelf_get.p": the last two segments name it well enough
  auto last = k.rfind('.');
  if (last == std::string::npos) return k;
  auto prev = k.rfind('.', last - 1);
  return prev == std::string::npos ? k : k.substr(prev + 1);
}
}  // namespace

namespace {
// The grid of a sweep: one batch scenario per grid point, the values of each point.
struct SweepPlan {
  std::vector<SweepParam> ps;
  BatchSpec spec;
  std::vector<Job> jobs;
  std::vector<std::vector<std::string>> grid;  // values per grid point
};

void plan_sweep(const SweepOptions& o, SweepPlan& p) {
  std::vector<SweepParam>& ps = p.ps;
  if (o.params.empty() || o.params.size() > 2) throw domain::InputError("sweep: give one or two --param k=v1,v2,...");
  for (const auto& a : o.params) ps.push_back(parse_sweep_param(a));
  if (ps.size() == 2 && ps[0].key == ps[1].key) throw domain::InputError("sweep: the two --param name the same key");
  std::vector<std::string> second = ps.size() == 2 ? ps[1].values : std::vector<std::string>{""};
  for (const auto& v1 : ps[0].values)
    for (const auto& v2 : second) {
      BatchScenario sc;
      sc.file = o.scenario;
      sc.overrides = o.overrides;
      sc.overrides.push_back(ps[0].key + "=" + v1);
      sc.label = ps[0].key + "=" + v1;
      if (ps.size() == 2) {
        sc.overrides.push_back(ps[1].key + "=" + v2);
        sc.label += "," + ps[1].key + "=" + v2;
      }
      p.spec.scenarios.push_back(sc);
      p.grid.push_back(ps.size() == 2 ? std::vector<std::string>{v1, v2} : std::vector<std::string>{v1});
    }
  p.spec.seeds = o.seeds;
  p.spec.layouts_dir = o.layouts;
  p.spec.jobs = o.jobs;
  p.spec.frames = o.frames;
  p.spec.multi_process = o.multi_process;
  p.spec.keep_logs = o.keep_logs;
  p.spec.out = o.out;
  try {
    p.jobs = plan_batch(p.spec);
  } catch (const domain::InputError& e) {
    std::string m = e.what();
    // name the --param the value came from
    for (const auto& q : ps)
      if (m.rfind("--set " + q.key + "=", 0) == 0) m = "--param " + q.key + "=...: value " + m.substr(6 + q.key.size() + 1);
    throw domain::InputError(m);
  }
}

// sweep.csv and the table on stdout, one line per grid point; fills the chart's series.
void write_sweep_table(const SweepPlan& p, const std::string& metric, const BatchOutcome& bo, const fs::path& csv,
                       render::ChartSpec& chart) {
  const std::vector<SweepParam>& ps = p.ps;
  std::map<std::string, std::vector<double>> vals;
  std::map<std::string, int> failed;
  for (const auto& r : bo.rows) {
    if (!r.ok()) {
      ++failed[r.label];
      continue;
    }
    auto it = r.metrics.find(metric);
    if (it != r.metrics.end()) vals[r.label].push_back(it->second);
  }
  std::ofstream f(csv);
  f << ps[0].key;
  if (ps.size() == 2) f << "," << ps[1].key;
  f << ",metric,n,failed,mean,stdev,ci95_lo,ci95_hi,median,min,max\n";
  std::map<std::string, render::ChartSeries> series;  // by second value
  std::vector<std::string> order2;
  const bool numeric = all_numeric(ps[0].values);
  std::printf("\n%-28s %-14s %5s %9s %9s %21s\n", ps[0].key.c_str(), ps.size() == 2 ? short_key(ps[1].key).c_str() : "",
              "n", "mean", "stdev", "95% CI");
  for (std::size_t i = 0; i < p.spec.scenarios.size(); ++i) {
    const std::string& label = p.spec.scenarios[i].label;
    const std::vector<std::string>& g = p.grid[i];
    stats::Summary s = stats::summarize(vals[label]);
    f << g[0];
    if (ps.size() == 2) f << "," << g[1];
    f << "," << metric << "," << s.n << "," << failed[label] << "," << s.mean << "," << s.stdev << "," << s.ci_lo << ","
      << s.ci_hi << "," << s.median << "," << s.min << "," << s.max << "\n";
    std::printf("%-28s %-14s %5d %9.1f %9.1f   [%8.1f, %8.1f]%s\n", g[0].c_str(), ps.size() == 2 ? g[1].c_str() : "",
                s.n, s.mean, s.stdev, s.ci_lo, s.ci_hi,
                failed[label] ? (" (" + std::to_string(failed[label]) + " failed)").c_str() : "");
    const std::string k2 = ps.size() == 2 ? g[1] : "";
    if (!series.count(k2)) order2.push_back(k2);
    auto& se = series[k2];
    se.name = ps.size() == 2 ? short_key(ps[1].key) + " = " + k2 : "";
    if (s.n == 0) continue;
    std::size_t xi = static_cast<std::size_t>(std::find(ps[0].values.begin(), ps[0].values.end(), g[0]) - ps[0].values.begin());
    se.x.push_back(numeric ? std::strtod(g[0].c_str(), nullptr) : static_cast<double>(xi));
    se.y.push_back(s.mean);
    se.lo.push_back(s.ci_lo);
    se.hi.push_back(s.ci_hi);
  }
  if (!numeric) chart.x_categories = ps[0].values;
  for (const auto& k : order2) chart.series.push_back(series[k]);
}

// fidelity.csv and its table on stdout: per grid point its games beside the reference (compare()).
void write_fidelity_table(const SweepPlan& p, const Reference& ref, const BatchOutcome& bo, const fs::path& csv) {
  std::map<std::string, std::vector<Report>> reports;  // by grid point label
  for (const auto& r : bo.rows)  // (a row's dir is the batch's: below spec.out)
    if (r.ok()) reports[r.label].push_back(read_report_file((fs::path(p.spec.out) / r.dir / "report.json").string()));
  const std::vector<SweepParam>& ps = p.ps;
  std::ofstream f(csv);
  f << ps[0].key;
  if (ps.size() == 2) f << "," << ps[1].key;
  f << ",runs,team_games,on_target,targets,score_mean";
  for (const auto& c : ref.targets) f << "," << c << ".rate," << c << ".d_rate," << c << ".t_ratio," << c << ".ok";
  f << ",score_reldev,c0_in_range,game_targets_met,targets_met,targets_all"
       ",retried_plans_per_goal,retried_finished_share,stuck_actions_per_goal,stuck_machine_share\n";
  // column widths: the keys' short names and their values
  const std::string k1 = short_key(ps[0].key), k2 = ps.size() == 2 ? short_key(ps[1].key) : "";
  int w1 = static_cast<int>(k1.size()), w2 = static_cast<int>(k2.size());
  for (const auto& g : p.grid) {
    w1 = std::max(w1, static_cast<int>(g[0].size()));
    if (g.size() == 2) w2 = std::max(w2, static_cast<int>(g[1].size()));
  }
  std::printf("\nagainst %s: goal classes on target, all targets met (classes, score mean, relative deviation, C0 time),\n"
              "score mean, d-rate per target class (* off target, - no goal)\n%-*s %-*s %-9s %-9s %7s",
              ref.name.c_str(), w1, k1.c_str(), w2, k2.c_str(), "on target", "targets", "score");
  for (const auto& c : ref.targets) std::printf(" %*s", static_cast<int>(std::max<std::size_t>(6, c.size())), c.c_str());
  std::printf("\n");
  for (std::size_t i = 0; i < p.spec.scenarios.size(); ++i) {
    const std::vector<std::string>& g = p.grid[i];
    const std::vector<Report>& rs = reports[p.spec.scenarios[i].label];
    const Comparison c = compare(rs, ref);
    const auto [ok, targets] = classes_on_target(c);
    f << g[0];
    if (ps.size() == 2) f << "," << g[1];
    f << "," << c.runs << "," << c.team_games << "," << ok << "," << targets << "," << c.score_mean;
    const GameTargets game = game_targets(c, ref);
    char on[32], met[32];
    std::snprintf(on, sizeof on, "%d of %d", ok, targets);
    const auto [all_ok, all] = targets_met(c, ref);
    std::snprintf(met, sizeof met, "%d of %d", all_ok, all);
    std::printf("%-*s %-*s %-9s %-9s %7.1f", w1, g[0].c_str(), w2, ps.size() == 2 ? g[1].c_str() : "",
                rs.empty() ? "no games" : on, rs.empty() ? "" : met, c.score_mean);
    for (const auto& cls : ref.targets)
      for (const auto& row : c.rows) {
        if (row.cls != cls) continue;
        char cell[32] = "-";  // no goal of the class at this point: no rate (empty in the csv)
        if (row.bench.n() == 0) {
          f << ",,,,";
        } else {
          f << "," << row.bench.failure_rate() << "," << row.rate_delta << "," << row.time_ratio << "," << (row.ok ? 1 : 0);
          std::snprintf(cell, sizeof cell, "%s%s", delta_text(row.rate_delta).c_str(), row.ok ? " " : "*");
        }
        std::printf(" %*s", static_cast<int>(std::max<std::size_t>(6, cls.size())), cell);
      }
    f << "," << c.score_reldev << ",";
    if (ref.c0_range) f << c.c0_in_range;  // a reference without a C0 range: no share in it (empty)
    f << "," << game.met() << "," << all_ok << "," << all;
    // the execution monitoring (report --against's block), per production goal of the point
    f << "," << per_production_goal(c.rows, c.monitoring.retried_plans, true) << "," << c.monitoring.retried_finished_share
      << "," << per_production_goal(c.rows, c.monitoring.stuck, true) << "," << c.monitoring.stuck_machine_share << "\n";
    std::printf("\n");
  }
}
}  // namespace

int cmd_sweep(const SweepOptions& o) {
  SweepPlan p;
  Reference ref;
  try {
    if (!o.metric.empty() && !known_metric(o.metric))
      throw domain::InputError("--metric " + o.metric + ": unknown metric (expected " + kMetricNames + ")");
    plan_sweep(o, p);
    if (!o.against.empty()) ref = o.against == "paper" ? paper_reference() : load_reference(o.against);
  } catch (const domain::InputError& e) {
    std::fprintf(stderr, "rcll-bench sweep: %s\n", e.what());
    return kExitBadInput;
  }
  BatchOutcome bo = run_batch(p.spec, p.jobs);
  if (bo.exit_code == kExitInterrupted) return bo.exit_code;

  std::string metric = o.metric;
  if (metric.empty()) {
    metric = "score_cyan";
    for (const auto& r : bo.rows)
      if (r.ok() && !r.metrics.count("score_cyan") && r.metrics.count("score_magenta")) metric = "score_magenta";
  }
  const fs::path csv = fs::path(o.out) / "sweep.csv";
  render::ChartSpec chart;
  write_sweep_table(p, metric, bo, csv, chart);
  const fs::path fid = fs::path(o.out) / "fidelity.csv";
  if (!o.against.empty()) try {
      write_fidelity_table(p, ref, bo, fid);
    } catch (const std::exception& e) {  // a report the batch read went bad since
      std::fprintf(stderr, "rcll-bench sweep: %s\n", e.what());
      return kExitBadInput;
    }
  std::string scen_name = p.jobs.empty() ? o.scenario : fs::path(o.scenario).stem().string();
  chart.title = scen_name + ": " + metric + " against " + p.ps[0].key;
  chart.subtitle = "mean and 95 % interval over " + std::to_string(parse_seeds(o.seeds, "--seeds").size()) +
                   " seeds per point" + (o.layouts.empty() ? "" : " and layout");
  chart.x_label = p.ps[0].key;
  chart.y_label = metric;
  if (p.ps.size() == 2) chart.legend_title = p.ps[1].key;
  fs::path png = fs::path(o.out) / "sweep.png";
  try {
    render::write_chart_png(png.string(), chart);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rcll-bench sweep: no plot: %s\n", e.what());
    return kExitInternal;
  }
  std::printf("sweep: %s, %s%s\n", csv.string().c_str(), png.string().c_str(),
              o.against.empty() ? "" : (", " + fid.string()).c_str());
  return bo.exit_code;
}

void add_sweep_command(CLI::App& app, std::function<int()>& selected) {
  auto so = std::make_shared<SweepOptions>();
  auto* s = app.add_subcommand("sweep", "failure-injection experiment over a grid of one or two scenario keys: "
                                        "sweep.csv and sweep.png (mean with 95 % interval)");
  s->add_option("scenario", so->scenario, "scenario YAML")->required();
  s->add_option("--param", so->params, "key.path=v1,v2,... (a value lo:hi:step is a range: 0:0.5:0.1 = 0,0.1,...,0.5); once or twice, the second "
                "draws one line per value")->required()->allow_extra_args(false);
  s->add_option("--seeds", so->seeds, "seeds per grid point (default 1-20)");
  s->add_option("--layouts", so->layouts, "also over every layout in DIR");
  s->add_option("--set", so->overrides, "fixed overrides for every grid point (repeatable)")->allow_extra_args(false);
  s->add_option("--metric", so->metric, "the metric to plot (default score_cyan)");
  s->add_option("--against", so->against,
                "'paper' or a reference YAML (as report --against): per grid point the goal classes on target, "
                "score mean and each target class's rate, d-rate and t-ratio, in fidelity.csv and on stdout");
  s->add_option("-j,--jobs", so->jobs, "games at a time (default: the number of cores)")->check(whole_at_least(1));
  s->add_option("--out", so->out, "output directory (the batch, sweep.csv, sweep.png)")->required();
  s->add_flag("--frames", so->frames, "write each game's end-of-game PNG");
  s->add_flag("--multi-process", so->multi_process, "one process per component per game");
  s->add_flag_callback("--no-logs", [so] { so->keep_logs = false; }, "delete each game.lcmlog once its report is written");
  s->callback([&selected, so] { selected = [so] { return cmd_sweep(*so); }; });
}

}  // namespace rcll::bench

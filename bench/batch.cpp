#include "bench/batch.h"
#include "bench/run_dir.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "bench/emit.h"
#include "bench/game.h"
#include "bench/report.h"
#include "bench/stats.h"
#include "bus/exit_codes.h"
#include "domain/error.h"
#include "domain/layout_rules.h"
#include "domain/scenario.h"

namespace rcll::bench {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
std::atomic<int> g_stop{0};
void on_stop(int sig) { g_stop = sig; }

std::string fmt_duration(double s) {
  if (!(s >= 0) || std::isinf(s)) return "?";
  long t = std::lround(s);
  char b[32];
  if (t >= 3600)
    std::snprintf(b, sizeof b, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else
    std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
  return b;
}

// The executable's identity: a finished game of another build is played again on resume.
const std::string& build_id() {
  static const std::string id = sha256_file("/proc/self/exe").substr(0, 16);
  return id;
}

bool finished_ok(const fs::path& dir, const std::string& resolved) {
  std::ifstream st(dir / "status.json");
  if (!st) return false;
  json j = json::parse(st, nullptr, false);
  if (j.is_discarded() || j.value("exit_code", -1) != 0 || !fs::exists(dir / "report.json")) return false;
  if (j.value("build", "") != build_id()) return false;
  std::ifstream sc(dir / "scenario.yaml");
  std::stringstream ss;
  ss << sc.rdbuf();
  return ss.str() == resolved;  // a changed scenario (or override) is played again
}

struct Running {
  const Job* job;
  std::chrono::steady_clock::time_point t0;
};

// The child: one game, its stderr in bench.log, its result in .result.json.
[[noreturn]] void child_game(const BatchSpec& spec, const Job& job, const fs::path& dir) {
  int fd = ::open((dir / "bench.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    dup2(fd, 2);
    close(fd);
  }
  int nul = ::open("/dev/null", O_WRONLY);
  if (nul >= 0) {
    dup2(nul, 1);
    close(nul);
  }
  int code = kExitInternal;
  std::string msg;
  try {
    RunOptions o;
    o.scenario_file = job.scenario_file;
    o.seed = job.seed;
    o.out_dir = dir.string();
    o.inproc = !spec.multi_process;
    o.quiet = true;
    o.bin_dir = spec.bin_dir;
    o.overrides = job.overrides;
    o.frames = spec.frames;
    RunResult r = run_game(o);
    code = r.exit_code;
    msg = r.message;
    std::error_code ec;
    if (!spec.keep_logs && code == 0) fs::remove(dir / "game.lcmlog", ec);
  } catch (const std::exception& e) {
    msg = std::string("internal error: ") + e.what();
  }
  std::ofstream(dir / ".result.json") << json{{"exit_code", code}, {"message", msg}}.dump();
  std::fflush(stderr);
  _exit(code);
}

std::string last_line(const fs::path& p) {
  std::ifstream in(p);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

// After the child is reaped: status.json, the record `merge` reads.
void write_status(const BatchSpec& spec, const Job& job, const fs::path& dir, int st, const struct rusage& ru,
                  double wall) {
  json j;
  j["label"] = job.label;
  j["scenario_file"] = job.scenario_file;
  j["layout"] = job.layout;
  j["seed"] = job.seed;
  j["overrides"] = job.overrides;
  j["mode"] = spec.multi_process ? "multi-process" : "inproc";
  j["build"] = build_id();
  int code;
  std::string status, message;
  json res;
  {
    std::ifstream rf(dir / ".result.json");
    if (rf) res = json::parse(rf, nullptr, false);
  }
  if (WIFEXITED(st)) {
    code = WEXITSTATUS(st);
    status = code == 0 ? "ok" : "exit " + std::to_string(code);
    if (res.is_object()) message = res.value("message", "");
  } else {
    int sig = WIFSIGNALED(st) ? WTERMSIG(st) : 0;
    code = sig == SIGINT || sig == SIGTERM ? kExitInterrupted : kExitComponentDied;
    const char* name = sig ? sigabbrev_np(sig) : nullptr;
    status = std::string("killed by SIG") + (name ? name : std::to_string(sig).c_str());
    message = "the game process died (" + status + ")";
    std::string l = last_line(dir / "bench.log");
    if (!l.empty()) message += ": " + l;
  }
  if (code != 0 && message.empty()) message = last_line(dir / "bench.log");
  std::error_code ec;
  fs::remove(dir / ".result.json", ec);
  long rss = ru.ru_maxrss;
  if (spec.multi_process && code == 0) {
    try {
      const Report rep = read_report_file((dir / "report.json").string());
      rss = 0;
      for (const auto& p : rep.processes) rss += p.max_rss_kb;
    } catch (const domain::InputError&) {  // merge names the unreadable report
    }
  }
  j["exit_code"] = code;
  j["status"] = status;
  j["message"] = message;
  j["wall_s"] = wall;
  j["peak_rss_kb"] = rss;
  std::ofstream(dir / "status.json") << j.dump(2) << "\n";
}

struct Progress {
  bool tty = isatty(2);
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now(), last{};
  std::map<std::string, std::vector<double>> scores;  // first team's score per label
  void line(int done, int total, int failed, int running, int played_now, bool force) {
    auto now = std::chrono::steady_clock::now();
    if (!tty && !force && now - last < std::chrono::seconds(10) && done != total) return;
    last = now;
    double el = std::chrono::duration<double>(now - t0).count();
    double eta = played_now > 0 ? el / played_now * (total - done) : -1;
    std::string s = "batch " + std::to_string(done) + "/" + std::to_string(total) + "  failed " +
                    std::to_string(failed) + "  running " + std::to_string(running) + "  ETA " + fmt_duration(eta);
    int shown = 0;
    for (const auto& [label, v] : scores) {
      if (shown++ == 3) {
        s += "  ...";
        break;
      }
      char b[160];
      // long labels (sweeps: "sim.failures.shelf_get.p=0.35,...") keep their informative end
      std::string l = label.size() > 32 ? "..." + label.substr(label.size() - 29) : label;
      std::snprintf(b, sizeof b, "  | %s %.1f", l.c_str(), stats::summarize(v).mean);
      s += b;
    }
    if (tty)
      std::fprintf(stderr, "\r%-100s", s.c_str());
    else
      std::fprintf(stderr, "%s\n", s.c_str());
    std::fflush(stderr);
  }
  void end() {
    if (tty) std::fprintf(stderr, "\n");
  }
};

double first_score(const GameRow& r) {
  for (const auto& [k, v] : r.metrics)
    if (k.rfind("score_", 0) == 0) return v;
  return 0;
}

// SIGINT/SIGTERM set g_stop while a batch plays (no SA_RESTART: wait4 returns on a signal).
// The handlers from before come back when it ends, and in each forked game.
struct StopSignals {
  struct sigaction oi {}, ot {};
  StopSignals() {
    struct sigaction sa {};
    sa.sa_handler = on_stop;
    sigaction(SIGINT, &sa, &oi);
    sigaction(SIGTERM, &sa, &ot);
    g_stop = 0;
  }
  ~StopSignals() { restore(); }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  void restore() const {
    sigaction(SIGINT, &oi, nullptr);
    sigaction(SIGTERM, &ot, nullptr);
  }
};

// Forks one game into its run directory; -1 (after saying why) if the fork failed.
pid_t start_game(const BatchSpec& spec, const Job& j, const fs::path& root, const StopSignals& signals) {
  fs::path dir = root / j.dir;
  std::error_code ec;
  // A run directory of the bench's own (marker; stale outputs of an earlier game removed).
  // When it cannot be one, the game's run_game says why and the game is a failed row.
  prepare_run_dir(dir.string());
  fs::remove(dir / "status.json", ec);
  std::fflush(stdout);
  std::fflush(stderr);
  pid_t pid = fork();
  if (pid < 0) {
    std::fprintf(stderr, "rcll-bench batch: fork failed: %s\n", std::strerror(errno));
    return -1;
  }
  if (pid == 0) {
    signals.restore();
    prctl(PR_SET_PDEATHSIG, SIGTERM);  // a killed batch stops its games too
    if (getppid() == 1) _exit(kExitInterrupted);
    child_game(spec, j, dir);
  }
  return pid;
}

// A finished game's status.json and its row.
GameRow finish_game(const BatchSpec& spec, const Job& j, const fs::path& dir, int st, const struct rusage& ru, double wall) {
  write_status(spec, j, dir, st, ru, wall);
  GameRow row;
  try {
    row = read_run_dir(dir.string());
  } catch (const std::exception& e) {
    row.exit_code = kExitInternal;
    row.message = e.what();
  }
  return row;
}

// Plays `todo` with at most `jobs` children at a time. Returns (played, interrupted).
std::pair<int, bool> play(const BatchSpec& spec, const std::vector<const Job*>& todo, int jobs, Progress* prog,
                          int total, int* done, int* failed, std::vector<long>* rss, std::vector<double>* walls,
                          bool echo) {
  StopSignals signals;
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  int played = 0;
  bool interrupted = false;
  fs::path root(spec.out);
  // games whose gateway binds the host's loopback ports wait for one another (the same ports);
  // the others go on meanwhile, in the plan's order
  std::vector<bool> started(todo.size(), false);
  auto host_busy = [&running] {
    return std::any_of(running.begin(), running.end(), [](const auto& r) { return r.second.job->host_ports; });
  };
  auto next_startable = [&]() -> std::size_t {
    for (std::size_t i = next; i < todo.size(); ++i)
      if (!started[i] && (!todo[i]->host_ports || !host_busy())) return i;
    return todo.size();
  };
  while (next < todo.size() || !running.empty()) {
    while (!g_stop && static_cast<int>(running.size()) < jobs) {
      const std::size_t i = next_startable();
      if (i == todo.size()) break;
      started[i] = true;
      while (next < todo.size() && started[next]) ++next;
      const Job* j = todo[i];
      pid_t pid = start_game(spec, *j, root, signals);
      if (pid < 0) {
        g_stop = SIGTERM;
        break;
      }
      running[pid] = {j, std::chrono::steady_clock::now()};
    }
    if (running.empty()) break;
    int st = 0;
    struct rusage ru {};
    pid_t pid = wait4(-1, &st, 0, &ru);
    if (pid < 0) {
      if (errno == EINTR) {
        if (g_stop && !interrupted) {
          interrupted = true;
          std::fprintf(stderr, "\nrcll-bench batch: interrupted; stopping %zu running game%s (finished games are kept)\n",
                       running.size(), running.size() == 1 ? "" : "s");
          for (const auto& [p, r] : running) ::kill(p, SIGTERM);
        }
        continue;
      }
      break;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const Job& j = *it->second.job;
    double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.t0).count();
    running.erase(it);
    GameRow row = finish_game(spec, j, root / j.dir, st, ru, wall);
    if (row.exit_code == kExitInterrupted) {
      interrupted = true;
      continue;
    }
    ++played;
    ++*done;
    if (!row.ok()) ++*failed;
    if (row.ok()) {
      rss->push_back(row.peak_rss_kb);
      walls->push_back(wall);
      if (prog) prog->scores[j.label].push_back(first_score(row));
    }
    if (echo)
      std::printf("%s: %s%s%s\n", j.dir.c_str(), row.status.c_str(), row.message.empty() ? "" : ": ",
                  row.message.c_str());
    if (prog) prog->line(*done, total, *failed, static_cast<int>(running.size()), played, !row.ok());
  }
  return {played, interrupted || g_stop != 0};
}

}  // namespace

int default_jobs() {
  long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? static_cast<int>(n) : 1;
}

static json plan_json(const BatchSpec& spec, const std::vector<Job>& jobs) {
  json p;
  p["version"] = 1;
  p["mode"] = spec.multi_process ? "multi-process" : "inproc";
  p["seeds"] = spec.seeds;
  p["layouts"] = spec.layouts_dir;
  json js = json::array();
  for (const auto& j : jobs)
    js.push_back({{"dir", j.dir}, {"label", j.label}, {"scenario_file", j.scenario_file}, {"layout", j.layout},
                  {"seed", j.seed}, {"overrides", j.overrides}});
  p["jobs"] = js;
  return p;
}

namespace {
// The rows of every game that has a status (unplayed and interrupted ones counted apart).
void collect_rows(const BatchSpec& spec, const std::vector<Job>& jobs, BatchOutcome& out) {
  for (const auto& j : jobs) {
    fs::path d = fs::path(spec.out) / j.dir;
    if (!fs::exists(d / "status.json")) {
      ++out.unplayed;
      continue;
    }
    try {
      GameRow r = read_run_dir(d.string());
      if (r.exit_code == kExitInterrupted) {
        ++out.unplayed;
        continue;
      }
      r.dir = j.dir;
      out.rows.push_back(std::move(r));
    } catch (const std::exception& e) {
      out.gaps.push_back({d.string(), e.what()});
    }
  }
}

// The batch's summary on stdout: scores per label, throughput, what was resumed or failed.
void print_summary(const BatchSpec& spec, const std::vector<Job>& jobs, const BatchOutcome& out, int played,
                   bool interrupted, int jn, const std::vector<long>& rss, const std::vector<double>& walls) {
  std::map<std::string, std::vector<double>> sc;
  std::map<std::string, std::string> metric;
  for (const auto& r : out.rows)
    if (r.ok())
      for (const auto& [k, v] : r.metrics)
        if (k.rfind("score_", 0) == 0) {
          sc[r.label + " " + k].push_back(v);
        }
  for (const auto& [k, v] : sc) {
    stats::Summary s = stats::summarize(v);
    std::printf("%-40s n %4d  mean %7.1f  95%% CI [%.1f, %.1f]  median %.1f  sd %.1f  min %.0f  max %.0f\n",
                k.c_str(), s.n, s.mean, s.ci_lo, s.ci_hi, s.median, s.stdev, s.min, s.max);
  }
  if (played > 0) {
    stats::Summary w = stats::summarize(walls);
    long peak = rss.empty() ? 0 : *std::max_element(rss.begin(), rss.end());
    std::vector<double> rd(rss.begin(), rss.end());
    std::printf("played %d games in %.1f s with %d at a time: %.0f games/hour, mean wall %.2f s per game, "
                "peak RSS per game %.1f MB (median %.1f MB)\n",
                played, out.wall_s, jn, played / out.wall_s * 3600.0, w.mean, peak / 1024.0,
                stats::summarize(rd).median / 1024.0);
  }
  if (out.skipped) std::printf("resumed: %d finished games were not played again\n", out.skipped);
  if (out.failed) std::printf("%d game%s failed (rows with their exit status in results.csv)\n", out.failed, out.failed == 1 ? "" : "s");
  if (interrupted)
    std::printf("interrupted: %d of %zu games not played; run the same command again to resume\n", out.unplayed,
                jobs.size());
  std::printf("results: %s/results.csv, %s/summary.json\n", spec.out.c_str(), spec.out.c_str());
}
}  // namespace

BatchOutcome run_batch(const BatchSpec& spec, const std::vector<Job>& jobs) {
  BatchOutcome out;
  auto t0 = std::chrono::steady_clock::now();
  fs::create_directories(spec.out);
  std::ofstream(fs::path(spec.out) / "batch.json") << plan_json(spec, jobs).dump(1) << "\n";
  std::vector<const Job*> todo;
  Progress prog;
  for (const auto& j : jobs) {
    if (finished_ok(fs::path(spec.out) / j.dir, j.resolved)) {
      ++out.skipped;
      try {
        prog.scores[j.label].push_back(first_score(read_run_dir((fs::path(spec.out) / j.dir).string())));
      } catch (const std::exception&) {
      }
    } else {
      todo.push_back(&j);
    }
  }
  int jn = spec.jobs > 0 ? spec.jobs : default_jobs();
  if (spec.progress)
    std::fprintf(stderr, "rcll-bench batch: %zu games (%d already finished), %d at a time, %s -> %s\n", jobs.size(),
                 out.skipped, jn, spec.multi_process ? "multi-process" : "in-process", spec.out.c_str());
  const auto hosted = std::count_if(todo.begin(), todo.end(), [](const Job* j) { return j->host_ports; });
  if (spec.progress && jn > 1 && hosted > 1)
    std::fprintf(stderr, "rcll-bench batch: %ld games with a gateway on the host's loopback ports: one at a time%s\n",
                 static_cast<long>(hosted), spec.multi_process ? "" : " (--multi-process gives each its own network namespace)");
  int done = out.skipped, failed = 0;
  std::vector<long> rss;
  std::vector<double> walls;
  auto [played, interrupted] = play(spec, todo, jn, spec.progress ? &prog : nullptr, static_cast<int>(jobs.size()),
                                    &done, &failed, &rss, &walls, false);
  if (spec.progress) prog.end();
  out.played = played;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  collect_rows(spec, jobs, out);
  for (const auto& r : out.rows) out.failed += !r.ok();
  write_merged(spec.out, out.rows, out.gaps);
  out.exit_code = interrupted ? kExitInterrupted : (out.failed || !out.gaps.empty()) ? kExitFailure : kExitOk;
  if (spec.summary_line) print_summary(spec, jobs, out, played, interrupted, jn, rss, walls);
  return out;
}

int run_batch_jobs(const BatchSpec& spec, const std::vector<Job>& jobs, std::size_t first, std::size_t last) {
  std::vector<const Job*> todo;
  int skipped = 0;
  for (std::size_t i = first; i <= last && i < jobs.size(); ++i) {
    if (finished_ok(fs::path(spec.out) / jobs[i].dir, jobs[i].resolved)) {
      std::printf("%s: finished earlier, not played again\n", jobs[i].dir.c_str());
      ++skipped;
    } else {
      todo.push_back(&jobs[i]);
    }
  }
  int done = 0, failed = 0;
  std::vector<long> rss;
  std::vector<double> walls;
  auto [played, interrupted] = play(spec, todo, 1, nullptr, static_cast<int>(todo.size()), &done, &failed, &rss, &walls, true);
  if (interrupted) return kExitInterrupted;
  return failed ? kExitFailure : kExitOk;
}

int cmd_batch(BatchCli& cli) {
  BatchSpec& spec = cli.spec;
  for (const auto& f : cli.files) spec.scenarios.push_back({f, cli.overrides, ""});
  std::vector<Job> jobs;
  try {
    if (!cli.emit.empty() && cli.emit != "parallel" && cli.emit != "slurm")
      throw domain::InputError("--emit " + cli.emit + ": expected parallel or slurm");
    jobs = plan_batch(spec);
  } catch (const domain::InputError& e) {
    std::fprintf(stderr, "rcll-bench batch: %s\n", e.what());
    return kExitBadInput;
  }
  if (!cli.emit.empty()) {
    fs::create_directories(spec.out);
    std::ofstream(fs::path(spec.out) / "batch.json") << plan_json(spec, jobs).dump(1) << "\n";
    std::fputs(emit_script(cli, jobs.size()).c_str(), stdout);
    const auto hosted = std::count_if(jobs.begin(), jobs.end(), [](const Job& j) { return j.host_ports; });
    if (hosted > 1)
      std::fprintf(stderr,
                   "rcll-bench batch: note: %ld games open a gateway on the host's loopback ports; two of them on one "
                   "machine at a time collide (give them one job per machine, or --multi-process with bind: namespace)\n",
                   static_cast<long>(hosted));
    return kExitOk;
  }
  if (!cli.job.empty()) {
    std::vector<long long> r;
    try {
      r = parse_seeds(cli.job, "--job " + cli.job);
    } catch (const domain::InputError& e) {
      std::fprintf(stderr, "rcll-bench batch: %s\n", e.what());
      return kExitBadInput;
    }
    if (static_cast<std::size_t>(r.front()) >= jobs.size()) {
      std::fprintf(stderr, "rcll-bench batch: --job %s: the batch has games 0..%zu\n", cli.job.c_str(), jobs.size() - 1);
      return kExitBadInput;
    }
    return run_batch_jobs(spec, jobs, static_cast<std::size_t>(r.front()), static_cast<std::size_t>(r.back()));
  }
  return run_batch(spec, jobs).exit_code;
}

}  // namespace rcll::bench

#include "bench/game.h"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>

#include "agent/agent_node.h"
#include "bench/audit.h"
#include "bench/gateway_launch.h"
#include "bench/netns.h"
#include "bench/report.h"
#include "bench/run_dir.h"
#include "bench/supervisor.h"
#include "bus/exit_codes.h"
#include "bus/faults.h"
#include "bus/inproc.h"
#include "bus/master.h"
#include "bus/participant.h"
#include "domain/error.h"
#include "domain/report_records.h"
#include "domain/layout_rules.h"
#include "gateway/gateway_node.h"
#include "refbox/refbox_node.h"
#include "render/render.h"
#include "render/snapshots.h"
#include "sim/sim_node.h"

namespace rcll::bench {
namespace fs = std::filesystem;

namespace {
std::atomic<int> g_signal{0};
void on_signal(int sig) { g_signal = sig; }

struct Interrupted {
  int sig;
};

const char* const kUdpmUrl = bus::kDefaultBusUrl;


bus::MasterOptions master_options(const domain::Scenario& s, const std::string& log_path, bool realtime) {
  bus::MasterOptions o;
  o.nodes = domain::game_nodes(s);
  o.critical = {domain::kNodeSim, domain::kNodeRefbox};
  if (s.has_gateway()) o.critical.insert(domain::kNodeGateway);  // the refbox of the outside world
  o.tick_us = s.tick_ms * 1000;
  // The refbox ends the game; this is only a safety net (every phase plus overtime plus 10 s).
  o.max_ticks = static_cast<int64_t>(std::ceil((s.max_game_seconds() + 10.0) * 1000.0 / s.tick_ms));
  o.dead_timeout_s = s.dead_timeout_s;
  o.realtime = realtime;
  // An outside referee starts the game when it likes: no tick limit (the refbox still ends it).
  if (s.external_referee()) o.max_ticks = 0;
  o.log_path = log_path;
  for (const auto& r : s.restarts) {
    bus::ScheduledOutage out;
    out.node = domain::node_id_from_name(r.node);
    out.kill_tick = std::llround(r.kill_at_s * 1000.0 / s.tick_ms);
    // At least 3 ticks: the restarted node is started one tick and must have joined the next.
    out.restart_tick = r.restart_after_s < 0 ? -1 : out.kill_tick + std::max<int64_t>(3, std::llround(r.restart_after_s * 1000.0 / s.tick_ms));
    o.outages.push_back(out);
  }
  return o;
}

std::unique_ptr<bus::Node> make_component(const domain::Scenario& s, int id) {
  if (id == domain::kNodeSim) return sim::make_node(s, id);
  if (id == domain::kNodeRefbox) return refbox::make_node(s, id);
  if (id == domain::kNodeGateway) return gateway::make_node(s);
  return agent::make_node(s, id);
}

void progress_line(bool quiet, int64_t tick, int64_t time_us, double total_s, std::chrono::steady_clock::time_point t0) {
  if (quiet) return;
  static int64_t last_reported = -1;
  int64_t every_s = 60;
  int64_t sec = time_us / 1000000;
  if (tick == 0) last_reported = -1;
  if (sec / every_s == last_reported) return;
  last_reported = sec / every_s;
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "  game time %5lld / %.0f s   tick %7lld   wall %6.2f s\n", static_cast<long long>(sec),
               total_s, static_cast<long long>(tick), wall);
}

std::string self_dir() {
  std::error_code ec;
  fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : p.parent_path().string();
}

}  // namespace

domain::Scenario load_and_validate(const std::string& file, long long seed, const std::vector<std::string>& overrides) {
  const std::vector<domain::Override> ov = domain::parse_overrides(overrides);
  domain::Scenario s = domain::load_scenario(file, ov);
  if (seed >= 0) s.seed = static_cast<uint64_t>(seed);
  if (s.layout_generate) {
    s.setup.layout = domain::generate_layout(s.seed);
    s.layout_generate = false;  // the resolved scenario names the machines
  }
  // Every machine of a team that plays must be on the field (a team without its base station
  // cannot score; a layout with machines missing used to play and score 0).
  std::string missing;
  for (const auto& m : domain::all_machine_names()) {
    const bool plays = domain::machine_team(m) == domain::Team::Cyan ? s.cyan.robots > 0 : s.magenta.robots > 0;
    if (plays && !s.setup.layout.find(m)) missing += (missing.empty() ? "" : ", ") + m;
  }
  if (!missing.empty())
    throw domain::InputError(domain::format_location(s.layout_file.empty() ? s.file : s.layout_file, 0, 0, "field",
                                                     "the layout lacks machines of a team that plays: " + missing));
  try {
    sim::validate_config(s);
    refbox::validate_config(s);
    agent::validate_config(s);
    gateway::validate_config(s);
    bus::parse_faults(s);
    render::read_snapshot_config(s);
  } catch (const domain::InputError& e) {
    std::string m = domain::attribute_to_override(e.what(), ov);
    if (m == e.what()) throw;
    throw domain::InputError(m + " (scenario " + file + ")");
  }
  return s;
}

namespace {
// The handlers are installed for the whole of run_game (from before the scenario is read to
// after the report is written), so SIGINT/SIGTERM at any point ends in kExitInterrupted.
struct SignalScope {
  struct sigaction old_int {}, old_term {};
  SignalScope() {
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    g_signal = 0;
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
  }
  ~SignalScope() {
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
  }
};

RunResult interrupted(RunResult res) {
  res.exit_code = kExitInterrupted;
  res.message = "interrupted by " + signal_name(g_signal) + "; every child was stopped";
  return res;
}
}  // namespace

namespace {
// A run made ready to play: the run directory holds the resolved scenario, which every
// process (and this one) reads, so they all see the same game.
struct PreparedRun {
  domain::Scenario rs;
  std::string bin_dir, scen_path, log_path;
  GatewayPlan gw;
  bus::MasterOptions mo;
  double total_s = 0;
  std::chrono::steady_clock::time_point t0;
};

RunResult failed(RunResult res, int code, std::string message) {
  res.exit_code = code;
  res.message = std::move(message);
  return res;
}

// Reads and checks the scenario, checks the executables, prepares the run directory and writes
// the resolved scenario into it. Fills `res` and returns false when the run cannot start.
bool prepare_run(const RunOptions& opts, RunResult& res, PreparedRun& p) {
  domain::Scenario s;
  try {
    s = load_and_validate(opts.scenario_file, opts.seed, opts.overrides);
  } catch (const domain::InputError& e) {
    res = failed(res, kExitBadInput, e.what());
    return false;
  }
  if (g_signal) return res = interrupted(res), false;
  p.bin_dir = opts.bin_dir.empty() ? self_dir() : opts.bin_dir;
  if (!opts.inproc) {
    for (const char* prog : {"rcll-sim", "rcll-refbox", "rcll-agent"}) {
      const std::string path = (fs::path(p.bin_dir) / prog).string();
      if (access(path.c_str(), X_OK) != 0) {
        res = failed(res, kExitBadInput, "--bin-dir " + p.bin_dir + ": no executable " + prog + " there (" + std::strerror(errno) + ")");
        return false;
      }
    }
  }
  res.out_dir = opts.out_dir.empty() ? "runs/" + s.name + "-seed" + std::to_string(s.seed) : opts.out_dir;
  if (std::string why = prepare_run_dir(res.out_dir); !why.empty()) {
    res = failed(res, kExitBadInput, why);
    res.out_dir.clear();
    return false;
  }
  p.scen_path = (fs::path(res.out_dir) / "scenario.yaml").string();
  {
    std::ofstream f(p.scen_path);
    f << s.resolved_yaml();
    f.flush();
    if (!f) return res = failed(res, kExitBadInput, "cannot write " + p.scen_path), false;
  }
  try {
    p.rs = domain::load_scenario(p.scen_path);
  } catch (const domain::InputError& e) {
    res = failed(res, kExitInternal, std::string("the resolved scenario does not load again: ") + e.what());
    return false;
  }
  if (g_signal) return res = interrupted(res), false;
  p.log_path = (fs::path(res.out_dir) / "game.lcmlog").string();
  try {
    p.gw = gateway_plan(p.rs);
    gateway_preflight(p.rs, opts.inproc);
  } catch (const domain::InputError& e) {
    res = failed(res, kExitBadInput, e.what());
    return false;
  }
  p.mo = master_options(p.rs, p.log_path, opts.realtime || p.gw.realtime);
  p.total_s = p.rs.setup_s + p.rs.exploration_s + p.rs.production_s;
  return true;
}

// Every component in this process over memq.
bus::MasterResult run_in_process(const RunOptions& opts, const PreparedRun& p, RunResult& res) {
  std::vector<bus::InprocNode> nodes;
  const domain::Scenario& rs = p.rs;
  for (int id : p.mo.nodes) nodes.push_back({id, domain::node_name(id), [&rs, id] { return make_component(rs, id); }});
  bus::MasterResult mr = bus::run_inproc(p.mo, nodes, bus::parse_faults(rs), [&](bus::Master& m) {
    m.on_progress = [&](int64_t tick, int64_t us) {
      if (g_signal) throw Interrupted{g_signal};
      progress_line(opts.quiet, tick, us, p.total_s, p.t0);
    };
  });
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  ProcessRecord pr;
  pr.name = "rcll-bench (in-process)";
  pr.exit_status = "exit 0";
  pr.max_rss_kb = ru.ru_maxrss;
  res.processes.push_back(pr);
  return mr;
}

// The supervisor's result, handed to the parent through a small file in the run directory.
nlohmann::json supervisor_json(const bus::MasterResult& r, const Supervisor& sup) {
  nlohmann::json j;
  j["exit_code"] = r.exit_code;
  j["ticks"] = r.ticks;
  j["stop_reason"] = r.stop_reason;
  j["processes"] = nlohmann::json::array();
  for (const auto& pr : sup.records())
    j["processes"].push_back({{"name", pr.name}, {"exit_status", pr.exit_status}, {"exit_code", pr.exit_code},
                              {"max_rss_kb", pr.max_rss_kb}, {"starts", pr.starts}});
  std::map<std::string, std::string> deaths;
  for (const auto& [n, why] : r.deaths) deaths[domain::node_name(n)] = why;
  j["deaths"] = deaths;
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  j["supervisor_max_rss_kb"] = ru.ru_maxrss;
  return j;
}

// The forked game supervisor: alone in a private network namespace with its children; plays
// the game as the bus master and exits with the game's code.
[[noreturn]] void supervise_game(const RunOptions& opts, const PreparedRun& p, const std::string& out_dir) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  int code = kExitInternal;
  try {
    // bind: host-loopback: the gateway's sockets are opened here, in the host's namespace,
    // and handed to rcll-gateway; the bus itself stays inside the private namespace.
    gateway::Sockets host_sockets;
    if (p.gw.enabled && p.gw.host_loopback) host_sockets = open_host_sockets(p.rs);
    enter_private_netns();
    Supervisor sup(p.bin_dir, out_dir, p.scen_path);
    if (host_sockets.tcp >= 0)
      sup.set_extra(domain::kNodeGateway, {"--fds", gateway::to_arg(host_sockets)}, host_sockets.all());
    lcm::LCM tx(kUdpmUrl);
    lcm::LCM rx(bus::master_url(kUdpmUrl));
    if (!tx.good() || !rx.good()) throw bus::BusError(kExitBusError, "cannot open the bus " + std::string(kUdpmUrl));
    bus::Master master(rx, tx, p.mo);
    master.on_kill = [&](int n) { sup.kill_node(n); };
    master.on_restart = [&](int n) { sup.start(n); };
    master.on_progress = [&](int64_t tick, int64_t us) {
      if (g_signal) throw Interrupted{g_signal};
      progress_line(opts.quiet, tick, us, p.total_s, p.t0);
    };
    master.process_gone = [&](int n) {
      if (g_signal) throw Interrupted{g_signal};
      return sup.gone(n);
    };
    for (int n : p.mo.nodes) sup.start(n);
    host_sockets.close_all();  // rcll-gateway holds them now
    bus::MasterResult r = master.run();
    sup.wait_all(5.0);
    std::ofstream(fs::path(out_dir) / ".supervisor.json") << supervisor_json(r, sup).dump();
    code = r.exit_code;
  } catch (const Interrupted& i) {
    std::fprintf(stderr, "rcll-bench: interrupted by %s; stopping every component\n", signal_name(i.sig).c_str());
    code = kExitInterrupted;
  } catch (const bus::BusError& e) {
    std::fprintf(stderr, "rcll-bench: %s\n", e.what());
    code = e.code();
  } catch (const domain::InputError& e) {
    std::fprintf(stderr, "rcll-bench: %s\n", e.what());
    code = kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rcll-bench: internal error: %s\n", e.what());
  }
  std::fflush(stderr);
  _exit(code);
}

// Reads the supervisor's .supervisor.json into `mr` and the process records.
void read_supervisor_result(const nlohmann::json& j, int st, int code, bus::MasterResult& mr, RunResult& res) {
  mr.exit_code = j["exit_code"];
  mr.ticks = j["ticks"];
  mr.stop_reason = j["stop_reason"];
  for (const auto& p : j["processes"]) {
    ProcessRecord pr;
    pr.name = p["name"];
    pr.exit_status = p["exit_status"];
    pr.exit_code = p["exit_code"];
    pr.max_rss_kb = p["max_rss_kb"];
    pr.starts = p["starts"];
    res.processes.push_back(pr);
  }
  ProcessRecord sup;
  sup.name = "rcll-bench (supervisor)";
  sup.exit_status = describe_status(st);
  sup.exit_code = code;
  sup.max_rss_kb = j["supervisor_max_rss_kb"];
  res.processes.push_back(sup);
  for (auto& [name, why] : j["deaths"].items()) mr.deaths[domain::node_id_from_name(name)] = why;
}

// One process per component, under a forked supervisor in a private network namespace.
// Returns false (with `res` filled) when the supervisor left no result.
bool run_supervised(const RunOptions& opts, const PreparedRun& p, const std::function<void()>& start_snapshots,
                    bus::MasterResult& mr, RunResult& res) {
  pid_t game = fork();
  if (game < 0) throw bus::BusError(kExitInternal, "fork failed");
  if (game == 0) supervise_game(opts, p, res.out_dir);
  start_snapshots();  // in the parent only: no thread crosses the fork
  int st = 0;
  bool forwarded = false;
  while (true) {
    // The signal may have come between the fork and here: pass it on (the same one).
    if (g_signal && !forwarded) {
      ::kill(game, g_signal);
      forwarded = true;
    }
    if (waitpid(game, &st, 0) >= 0) break;
    if (errno != EINTR) throw bus::BusError(kExitInternal, std::string("waitpid: ") + std::strerror(errno));
  }
  int code = WIFEXITED(st) ? WEXITSTATUS(st) : kExitComponentDied;
  if (g_signal) return res = interrupted(res), false;
  std::ifstream sj(fs::path(res.out_dir) / ".supervisor.json");
  if (!sj) {
    res.exit_code = code == kExitOk ? kExitInternal : code;
    res.message = WIFSIGNALED(st) ? "the game supervisor died (" + describe_status(st) + "); its components died with it"
                                  : "the game supervisor failed (" + describe_status(st) + ")";
    return false;
  }
  nlohmann::json j = nlohmann::json::parse(sj, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw bus::BusError(kExitInternal, "the game supervisor left an unreadable .supervisor.json");
  std::error_code ec;
  fs::remove(fs::path(res.out_dir) / ".supervisor.json", ec);
  read_supervisor_result(j, st, code, mr, res);
  return true;
}

// Plays the game in either mode; a failure to play ends up in `res`. Returns false when the
// run ends here (interrupted, or the supervisor left no result).
bool play(const RunOptions& opts, const PreparedRun& p, std::unique_ptr<render::LiveSnapshots>& snaps,
          bus::MasterResult& mr, RunResult& res) {
  // Snapshots while the game is played (scenario `render:` section), drawn from the growing log.
  const render::SnapshotConfig snap_cfg = render::read_snapshot_config(p.rs);
  auto start_snapshots = [&] {
    if (snap_cfg.enabled())
      snaps = std::make_unique<render::LiveSnapshots>(p.log_path, p.rs.setup.layout, snap_cfg,
                                                      (fs::path(res.out_dir) / "snapshots").string());
  };
  try {
    if (opts.inproc) {
      start_snapshots();
      mr = run_in_process(opts, p, res);
    } else if (!run_supervised(opts, p, start_snapshots, mr, res)) {
      return false;
    }
  } catch (const Interrupted& i) {
    res = failed(res, kExitInterrupted, "interrupted by " + signal_name(i.sig) + "; every child was stopped");
  } catch (const bus::BusError& e) {
    res = failed(res, e.code(), e.what());
  } catch (const domain::InputError& e) {
    res = failed(res, kExitBadInput, e.what());
  } catch (const nlohmann::json::exception& e) {
    res = failed(res, kExitInternal, std::string("the game supervisor's result is malformed: ") + e.what());
  }
  return true;
}

void finish_snapshots(const RunOptions& opts, render::LiveSnapshots* snaps) {
  if (!snaps) return;
  try {
    const int n = snaps->finish();
    if (!opts.quiet) std::fprintf(stderr, "rcll-bench: %d snapshots in %s\n", n, snaps->out_dir().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rcll-bench: warning: snapshots: %s\n", e.what());
  }
}

// After a game that played: report.json (report, audit, expectations) from the game log, the
// run's exit code from them, and the final snapshot.
void finish_run(const RunOptions& opts, const PreparedRun& p, const bus::MasterResult& mr, RunResult& res) {
  const domain::Scenario& rs = p.rs;
  res.exit_code = mr.exit_code;
  if (mr.exit_code != kExitOk) res.message = mr.stop_reason;
  for (const auto& [n, why] : mr.deaths)
    std::fprintf(stderr, "rcll-bench: %s died: %s\n", domain::node_name(n).c_str(), why.c_str());
  // The report and the audit from one pass over the game log (never changes the log), then the
  // scenario's expectations.
  ReportAndAudit ra = report_and_audit(rs, p.log_path, res, mr.ticks, mr.stop_reason, opts.inproc ? "inproc" : "multi-process");
  const Audit& audit = ra.audit;
  std::vector<std::string> unmet = check_expectations(rs.expectations, ra.report);
  ra.report.expectations = ExpectationsRecord{rs.expectations.any(), unmet};
  {
    const std::string path = (fs::path(res.out_dir) / "report.json").string();
    std::ofstream f(path);
    f << domain::dump_report(to_json(ra.report), 2) << "\n";  // never lose a report to a bad byte
    f.flush();
    if (!f) {
      res = failed(res, kExitBadInput, "cannot write " + path);
      return;
    }
  }
  if (res.exit_code != kExitOk) {
    // the game itself failed: that code stands
  } else if (!audit.ok()) {
    res = failed(res, kExitFailure, "game audit failed: " + audit.summary());
  } else if (!unmet.empty()) {
    res = failed(res, kExitFailure, "expectation unmet: " + unmet.front() +
                                        (unmet.size() > 1 ? " (and " + std::to_string(unmet.size() - 1) + " more)" : ""));
  }
  // A snapshot of the final moment, drawn from the log alone.
  if (opts.frames) try {
    render::render_log(p.log_path, rs.setup.layout, {static_cast<double>(mr.ticks - 1) * rs.tick_ms / 1000.0}, res.out_dir, {});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rcll-bench: warning: no final snapshot: %s\n", e.what());
  }
}
}  // namespace

RunResult run_game(const RunOptions& opts) {
  RunResult res;
  SignalScope signals;
  PreparedRun p;
  p.t0 = std::chrono::steady_clock::now();
  if (!prepare_run(opts, res, p)) return res;
  if (!opts.quiet)
    std::fprintf(stderr, "rcll-bench: %s, seed %llu, %s, %zu nodes -> %s\n", p.rs.name.c_str(),
                 static_cast<unsigned long long>(p.rs.seed), opts.inproc ? "in-process" : "multi-process",
                 p.mo.nodes.size(), res.out_dir.c_str());
  bus::MasterResult mr;
  std::unique_ptr<render::LiveSnapshots> snaps;
  if (!play(opts, p, snaps, mr, res)) return res;
  if (g_signal && res.exit_code != kExitInterrupted) return interrupted(res);
  finish_snapshots(opts, snaps.get());
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - p.t0).count();
  if (res.exit_code != kExitOk) return res;
  finish_run(opts, p, mr, res);
  if (g_signal) return interrupted(res);
  return res;
}

}  // namespace rcll::bench

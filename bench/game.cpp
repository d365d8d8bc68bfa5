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
#include <iostream>
#include <map>

#include "agent/agent_node.h"
#include "bench/netns.h"
#include "bench/report.h"
#include "bench/supervisor.h"
#include "bus/exit_codes.h"
#include "bus/faults.h"
#include "bus/inproc.h"
#include "bus/master.h"
#include "bus/participant.h"
#include "domain/error.h"
#include "domain/layout_rules.h"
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

std::vector<int> game_nodes(const domain::Scenario& s) {
  std::vector<int> nodes = {domain::kNodeSim, domain::kNodeRefbox};
  for (int r = 1; r <= s.cyan.robots; ++r) nodes.push_back(domain::agent_node_id(domain::Team::Cyan, r));
  for (int r = 1; r <= s.magenta.robots; ++r) nodes.push_back(domain::agent_node_id(domain::Team::Magenta, r));
  return nodes;
}

bus::MasterOptions master_options(const domain::Scenario& s, const std::string& log_path, bool realtime) {
  bus::MasterOptions o;
  o.nodes = game_nodes(s);
  o.critical = {domain::kNodeSim, domain::kNodeRefbox};
  o.tick_us = s.tick_ms * 1000;
  // The refbox ends the game; this is only a safety net (every phase plus overtime plus 10 s).
  o.max_ticks = static_cast<int64_t>(std::ceil((s.max_game_seconds() + 10.0) * 1000.0 / s.tick_ms));
  o.dead_timeout_s = s.dead_timeout_s;
  o.realtime = realtime;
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

domain::Scenario load_and_validate(const std::string& file, long long seed) {
  domain::Scenario s = domain::load_scenario(file);
  if (seed >= 0) s.seed = static_cast<uint64_t>(seed);
  if (s.layout_generate) {
    s.setup.layout = domain::generate_layout(s.seed);
    s.layout_generate = false;  // the resolved scenario names the machines
  }
  sim::validate_config(s);
  refbox::validate_config(s);
  agent::validate_config(s);
  bus::parse_faults(s);
  render::read_snapshot_config(s);
  return s;
}

RunResult run_game(const RunOptions& opts) {
  RunResult res;
  auto t0 = std::chrono::steady_clock::now();
  domain::Scenario s;
  try {
    s = load_and_validate(opts.scenario_file, opts.seed);
  } catch (const domain::InputError& e) {
    res.exit_code = kExitBadInput;
    res.message = e.what();
    return res;
  }
  res.out_dir = opts.out_dir.empty() ? "runs/" + s.name + "-seed" + std::to_string(s.seed) : opts.out_dir;
  std::error_code ec;
  fs::create_directories(res.out_dir, ec);
  if (ec) {
    res.exit_code = kExitBadInput;
    res.message = "cannot create the run directory " + res.out_dir + ": " + ec.message();
    return res;
  }
  for (const char* stale : {"game.lcmlog", "report.json"}) fs::remove(fs::path(res.out_dir) / stale, ec);
  for (int n : game_nodes(s)) fs::remove(fs::path(res.out_dir) / (domain::node_name(n) + ".log"), ec);
  std::string scen_path = (fs::path(res.out_dir) / "scenario.yaml").string();
  std::string resolved = s.resolved_yaml();
  { std::ofstream(scen_path) << resolved; }
  // Every process reads the resolved scenario, so they all see the same game.
  domain::Scenario rs = domain::load_scenario(scen_path);
  std::string log_path = (fs::path(res.out_dir) / "game.lcmlog").string();
  bus::MasterOptions mo = master_options(rs, log_path, opts.realtime);
  const double total_s = rs.setup_s + rs.exploration_s + rs.production_s;
  if (!opts.quiet)
    std::fprintf(stderr, "rcll-bench: %s, seed %llu, %s, %zu nodes -> %s\n", rs.name.c_str(),
                 static_cast<unsigned long long>(rs.seed), opts.inproc ? "in-process" : "multi-process",
                 mo.nodes.size(), res.out_dir.c_str());
  bus::MasterResult mr;
  std::string mode = opts.inproc ? "inproc" : "multi-process";
  struct sigaction sa {}, old_int {}, old_term {};
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);
  g_signal = 0;
  // Snapshots while the game is played (scenario `render:` section), drawn from the growing log.
  std::unique_ptr<render::LiveSnapshots> snaps;
  const render::SnapshotConfig snap_cfg = render::read_snapshot_config(rs);
  auto start_snapshots = [&] {
    if (snap_cfg.enabled())
      snaps = std::make_unique<render::LiveSnapshots>(log_path, rs.setup.layout, snap_cfg,
                                                      (fs::path(res.out_dir) / "snapshots").string());
  };
  try {
    if (opts.inproc) {
      start_snapshots();
      std::vector<bus::InprocNode> nodes;
      for (int id : mo.nodes) nodes.push_back({id, domain::node_name(id), [&rs, id] { return make_component(rs, id); }});
      mr = bus::run_inproc(mo, nodes, bus::parse_faults(rs), [&](bus::Master& m) {
        m.on_progress = [&](int64_t tick, int64_t us) {
          if (g_signal) throw Interrupted{g_signal};
          progress_line(opts.quiet, tick, us, total_s, t0);
        };
      });
      struct rusage ru {};
      getrusage(RUSAGE_SELF, &ru);
      ProcessRecord pr;
      pr.name = "rcll-bench (in-process)";
      pr.exit_status = "exit 0";
      pr.max_rss_kb = ru.ru_maxrss;
      res.processes.push_back(pr);
    } else {
      pid_t game = fork();
      if (game < 0) throw bus::BusError(kExitInternal, "fork failed");
      if (game > 0) start_snapshots();  // in the parent only: no thread crosses the fork
      if (game == 0) {
        // The game supervisor: alone in a private network namespace with its children.
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        int code = kExitInternal;
        try {
          enter_private_netns();
          Supervisor sup(opts.bin_dir.empty() ? self_dir() : opts.bin_dir, res.out_dir, scen_path);
          lcm::LCM tx(kUdpmUrl);
          lcm::LCM rx(bus::master_url(kUdpmUrl));
          if (!tx.good() || !rx.good()) throw bus::BusError(kExitBusError, "cannot open the bus " + std::string(kUdpmUrl));
          bus::Master master(rx, tx, mo);
          master.on_kill = [&](int n) { sup.kill_node(n); };
          master.on_restart = [&](int n) { sup.start(n); };
          master.on_progress = [&](int64_t tick, int64_t us) {
            if (g_signal) throw Interrupted{g_signal};
            progress_line(opts.quiet, tick, us, total_s, t0);
          };
          master.process_gone = [&](int n) {
            if (g_signal) throw Interrupted{g_signal};
            return sup.gone(n);
          };
          for (int n : mo.nodes) sup.start(n);
          bus::MasterResult r = master.run();
          sup.wait_all(5.0);
          // Hand the result to the parent through a small file in the run directory.
          nlohmann::json j;
          j["exit_code"] = r.exit_code;
          j["ticks"] = r.ticks;
          j["stop_reason"] = r.stop_reason;
          j["processes"] = nlohmann::json::array();
          for (const auto& p : sup.records())
            j["processes"].push_back({{"name", p.name}, {"exit_status", p.exit_status}, {"exit_code", p.exit_code},
                                      {"max_rss_kb", p.max_rss_kb}, {"starts", p.starts}});
          std::map<std::string, std::string> deaths;
          for (const auto& [n, why] : r.deaths) deaths[domain::node_name(n)] = why;
          j["deaths"] = deaths;
          struct rusage ru {};
          getrusage(RUSAGE_SELF, &ru);
          j["supervisor_max_rss_kb"] = ru.ru_maxrss;
          std::ofstream(fs::path(res.out_dir) / ".supervisor.json") << j.dump();
          code = r.exit_code;
        } catch (const Interrupted& i) {
          std::fprintf(stderr, "rcll-bench: interrupted by %s; stopping every component\n", signal_name(i.sig).c_str());
          code = kExitInterrupted;
        } catch (const bus::BusError& e) {
          std::fprintf(stderr, "rcll-bench: %s\n", e.what());
          code = e.code();
        } catch (const std::exception& e) {
          std::fprintf(stderr, "rcll-bench: internal error: %s\n", e.what());
        }
        std::fflush(stderr);
        _exit(code);
      }
      int st = 0;
      while (waitpid(game, &st, 0) < 0 && errno == EINTR) {
        if (g_signal) ::kill(game, SIGTERM);
      }
      int code = WIFEXITED(st) ? WEXITSTATUS(st) : kExitInternal;
      std::ifstream sj(fs::path(res.out_dir) / ".supervisor.json");
      if (!sj) {
        res.exit_code = code == kExitOk ? kExitInternal : code;
        res.message = code == kExitInterrupted ? "interrupted" : "the game supervisor failed (" + describe_status(st) + ")";
        sigaction(SIGINT, &old_int, nullptr);
        sigaction(SIGTERM, &old_term, nullptr);
        return res;
      }
      nlohmann::json j = nlohmann::json::parse(sj);
      fs::remove(fs::path(res.out_dir) / ".supervisor.json", ec);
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
  } catch (const Interrupted& i) {
    res.exit_code = kExitInterrupted;
    res.message = "interrupted by " + signal_name(i.sig);
  } catch (const bus::BusError& e) {
    res.exit_code = e.code();
    res.message = e.what();
  } catch (const domain::InputError& e) {
    res.exit_code = kExitBadInput;
    res.message = e.what();
  }
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  if (snaps) {
    try {
      const int n = snaps->finish();
      if (!opts.quiet) std::fprintf(stderr, "rcll-bench: %d snapshots in %s\n", n, snaps->out_dir().c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rcll-bench: warning: snapshots: %s\n", e.what());
    }
  }
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (res.exit_code != kExitOk) return res;
  res.exit_code = mr.exit_code;
  if (mr.exit_code != kExitOk) res.message = mr.stop_reason;
  for (const auto& [n, why] : mr.deaths)
    std::fprintf(stderr, "rcll-bench: %s died: %s\n", domain::node_name(n).c_str(), why.c_str());
  nlohmann::json report = build_report(rs, log_path, res, mr.ticks, mr.stop_reason, mode);
  std::ofstream(fs::path(res.out_dir) / "report.json") << report.dump(2) << "\n";
  // A snapshot of the final moment, drawn from the log alone.
  try {
    render::render_log(log_path, rs.setup.layout, {static_cast<double>(mr.ticks - 1) * rs.tick_ms / 1000.0}, res.out_dir, {});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rcll-bench: warning: no final snapshot: %s\n", e.what());
  }
  return res;
}

}  // namespace rcll::bench

#include "bus/node_main.h"

#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>

#include "bus/exit_codes.h"
#include "bus/faults.h"
#include "bus/participant.h"
#include "domain/error.h"
#include "domain/scenario.h"

namespace rcll::bus {

namespace {
// A node program's command line.
struct NodeArgs {
  std::string scenario_file, url = kDefaultBusUrl, team, seed_text;
  long long seed = -1;
  int node = 0, robot = 0;
  double loss_timeout = 5, master_timeout = 30;
  bool host_network = false;
};

// Parses and checks the command line: nothing to go on, else the exit code (bad input said why).
std::optional<int> parse_node_args(int argc, char** argv, const NodeProgram& program, NodeArgs& a) {
  CLI::App app{program.description, program.name};
  a.node = program.default_node;
  app.add_option("--scenario", a.scenario_file, "resolved scenario YAML (rcll-bench writes it to the run directory)")
      ->required();
  app.add_option("--seed", a.seed_text, "override the scenario seed (0 .. 2^63-1)");
  app.add_option("--bus", a.url, "LCM URL of the bus (udpm://... only inside rcll-bench's private network namespace)");
  app.add_option("--node", a.node, "bus node id (0 sim, 1 refbox, 2-4 cyan agents, 5-7 magenta agents, 8 gateway)");
  app.add_option("--team", a.team, "agents: cyan or magenta (with --robot, instead of --node)");
  app.add_option("--robot", a.robot, "agents: robot number 1..3");
  auto wall_seconds = CLI::Validator(
      [](std::string& s) -> std::string {
        double v = 0;
        auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || ec != std::errc() || p != s.data() + s.size() || !(v > 0 && v <= 86400))
          return "expected wall seconds > 0 and <= 86400, got '" + s + "'";
        return "";
      },
      "0<S<=86400");
  app.add_option("--loss-timeout", a.loss_timeout, "wall seconds to wait for a missing bus packet before failing")
      ->check(wall_seconds);
  app.add_option("--master-timeout", a.master_timeout, "wall seconds without a tick before giving up")->check(wall_seconds);
  app.add_flag("--host-network", a.host_network,
               "allow udpm:// outside a private network namespace (never on a machine with a real network)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  }
  if (!a.seed_text.empty()) {
    if (std::string why = domain::seed_text_problem(a.seed_text, a.seed); !why.empty()) {
      std::cerr << program.name << ": --seed " << a.seed_text << ": " << why << "\n";
      return kExitBadInput;
    }
  }
  if (!a.team.empty() || a.robot != 0) {
    auto t = domain::team_from_string(a.team);
    if (!t || a.robot < 1 || a.robot > 3) {
      std::cerr << program.name << ": --team must be cyan or magenta and --robot 1..3\n";
      return kExitBadInput;
    }
    a.node = domain::agent_node_id(*t, a.robot);
  }
  if (a.node < 0 || a.node > domain::kNodeGateway) {
    std::cerr << program.name << ": give --node 0..8 (or --team and --robot)\n";
    return kExitBadInput;
  }
  if (a.url.rfind("udpm://", 0) == 0 && !a.host_network && !std::getenv("RCLL_BENCH_NETNS")) {
    std::cerr << program.name << ": refusing udpm:// outside rcll-bench's private network namespace "
              << "(run the game with rcll-bench run, or pass --host-network if you know this host is isolated)\n";
    return kExitBadInput;
  }
  return std::nullopt;
}

// Peak RSS of this program (VmHWM), read by rcll-bench from the log: wait4() would also
// count the pages of the forked parent before exec.
long peak_rss_kb() {
  long hwm = 0;
  if (FILE* f = std::fopen("/proc/self/status", "r")) {
    char line[256];
    while (std::fgets(line, sizeof line, f))
      if (std::sscanf(line, "VmHWM: %ld kB", &hwm) == 1) break;
    std::fclose(f);
  }
  return hwm;
}
}  // namespace

int run_node_main(int argc, char** argv, const NodeProgram& program) {
  NodeArgs a;
  if (std::optional<int> rc = parse_node_args(argc, argv, program, a)) return *rc;
  std::unique_ptr<Node> n;
  domain::Scenario scenario;
  try {
    scenario = domain::load_scenario(a.scenario_file);
    if (a.seed >= 0) scenario.seed = static_cast<uint64_t>(a.seed);
    n = program.factory(scenario, a.node);
  } catch (const domain::InputError& e) {
    std::cerr << program.name << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  try {
    lcm::LCM rx(a.url);
    lcm::LCM tx(master_url(a.url));
    if (!rx.good() || !tx.good()) {
      std::cerr << program.name << ": cannot open the bus at " << a.url << "\n";
      return kExitBusError;
    }
    ParticipantOptions po;
    po.node_id = a.node;
    po.name = domain::node_name(a.node);
    po.tick_us = scenario.tick_ms * 1000;
    po.faults = parse_faults(scenario);
    po.loss_timeout_s = a.loss_timeout;
    po.master_timeout_s = a.master_timeout;
    Participant p(rx, tx, *n, po);
    int rc = p.run();
    std::cerr << po.name << ": finished after tick " << p.last_stepped_tick() << " (exit " << rc
              << ", peak_rss_kb=" << peak_rss_kb() << ")\n";
    return rc;
  } catch (const BusError& e) {
    std::cerr << program.name << ": " << e.what() << "\n";
    return e.code();
  } catch (const domain::InputError& e) {
    std::cerr << program.name << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << program.name << ": internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace rcll::bus

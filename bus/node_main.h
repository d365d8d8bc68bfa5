#pragma once
// The shared main() of the component executables (rcll-sim, rcll-refbox, rcll-agent):
// parses the common flags, loads the scenario, builds the node and runs it on the bus
// until the master ends the game. Exit codes: bench/exit_codes.h (ExitCode).
//
//   rcll-sim --scenario FILE [--seed N] [--bus URL] [--node ID] [--dead-timeout S]
#include <functional>
#include <memory>
#include <string>

#include "bus/node.h"
#include "domain/scenario.h"

namespace rcll::bus {

/// Builds the node for `node_id` from the (resolved) scenario; throws domain::InputError on
/// a bad component section.
using NodeFactory = std::function<std::unique_ptr<Node>(const domain::Scenario&, int node_id)>;

struct NodeProgram {
  std::string name;         // "rcll-sim"
  std::string description;  // one line for --help
  int default_node = -1;    // node id if --node is not given (-1: required)
  NodeFactory factory;
};

int run_node_main(int argc, char** argv, const NodeProgram& program);

}  // namespace rcll::bus

/// The whole main() of a component executable: `RCLL_NODE_MAIN("rcll-sim", "one line for --help",
/// default node id or -1, rcll::sim::make_node)`.
#define RCLL_NODE_MAIN(NAME, DESCRIPTION, DEFAULT_NODE, FACTORY)                             \
  int main(int argc, char** argv) {                                                          \
    return rcll::bus::run_node_main(argc, argv, {NAME, DESCRIPTION, DEFAULT_NODE, FACTORY}); \
  }

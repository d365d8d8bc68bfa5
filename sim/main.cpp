#include "bus/node_main.h"
#include "sim/sim_node.h"

int main(int argc, char** argv) {
  rcll::bus::NodeProgram p;
  p.name = "rcll-sim";
  p.description = "RCLL bench sim node: runs on the lockstep bus until the game ends";
  p.default_node = 0;
  p.factory = [](const rcll::domain::Scenario& s, int id) { return rcll::sim::make_node(s, id); };
  return rcll::bus::run_node_main(argc, argv, p);
}

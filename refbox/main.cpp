#include "bus/node_main.h"
#include "refbox/refbox_node.h"

int main(int argc, char** argv) {
  rcll::bus::NodeProgram p;
  p.name = "rcll-refbox";
  p.description = "RCLL bench refbox node: runs on the lockstep bus until the game ends";
  p.default_node = 1;
  p.factory = [](const rcll::domain::Scenario& s, int id) { return rcll::refbox::make_node(s, id); };
  return rcll::bus::run_node_main(argc, argv, p);
}

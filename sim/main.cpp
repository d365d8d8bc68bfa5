#include "bus/node_main.h"
#include "sim/sim_node.h"

RCLL_NODE_MAIN("rcll-sim", "RCLL bench sim node: runs on the lockstep bus until the game ends", 0, rcll::sim::make_node)

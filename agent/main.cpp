#include "agent/agent_node.h"
#include "bus/node_main.h"

RCLL_NODE_MAIN("rcll-agent", "RCLL bench agent node: runs on the lockstep bus until the game ends", -1,
               rcll::agent::make_node)

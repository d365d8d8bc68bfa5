#include "bus/node_main.h"
#include "refbox/refbox_node.h"

RCLL_NODE_MAIN("rcll-refbox", "RCLL bench refbox node: runs on the lockstep bus until the game ends", 1,
               rcll::refbox::make_node)

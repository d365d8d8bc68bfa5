#include "bus/node_main.h"

namespace rcll::bus {
int run_node_main(int, char**, const NodeProgram&) { return 70; }
}

#include "bench/cli.h"

namespace rcll::bench {
int main_cli(int, char**) { return 70; }
}

#include "bench/cli.h"

int main(int argc, char** argv) { return rcll::bench::main_cli(argc, argv); }

#pragma once
// rcll-bench command line: run, layout, report, bench (see --help).
#include <exception>

namespace rcll::bench {
int main_cli(int argc, char** argv);
/// Prints "rcll-bench: WHAT" on stderr and returns kExitBadInput (2): how a command ends on bad
/// input (a scenario, a layout, a report, a log).
int bad_input(const std::exception& e);
}  // namespace rcll::bench

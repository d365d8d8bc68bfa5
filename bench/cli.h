#pragma once
// rcll-bench command line: run, layout, report, bench (see --help).
namespace rcll::bench {
int main_cli(int argc, char** argv);
}

#pragma once
// Registers the batch workflows on the rcll-bench command line: batch, merge, compare,
// regress, sweep. `selected` is set to the chosen command's handler during parsing.
#include <CLI/CLI.hpp>
#include <functional>

namespace rcll::bench {
void add_workflow_commands(CLI::App& app, std::function<int()>& selected);
}

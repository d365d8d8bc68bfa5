#pragma once
// `rcll-bench proto`: our own client of the 2019 refbox protocol (observe, send controller
// messages, act as a minimal external team), for users and the gateway's end-to-end tests.
#include <CLI/CLI.hpp>

namespace rcll::bench {

/// Adds the `proto` subcommand to app; returns it (check `*sub` after parsing).
CLI::App* add_proto_command(CLI::App& app);
/// Runs the parsed `proto` subcommand; an exit code (bus/exit_codes.h).
int run_proto_command();

}  // namespace rcll::bench

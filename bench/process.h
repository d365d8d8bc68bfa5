#pragma once
// Child processes without a shell: fork/exec with an argument vector, so that no file name,
// scenario path or option value is ever interpreted as shell syntax.
#include <string>
#include <vector>

namespace rcll::bench {

/// Runs argv[0] (a path, not searched in PATH) with argv; stdout to /dev/null when
/// quiet_stdout. Waits and returns the wait status (as from waitpid), or -1 if it could not
/// start; an EINTR during the wait is retried.
int run_process(const std::vector<std::string>& argv, bool quiet_stdout);

}  // namespace rcll::bench

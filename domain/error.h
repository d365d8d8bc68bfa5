#pragma once
// Bad user input (scenario, layout, PDDL, CLI): an exception whose message names the
// file, line and key path, and what was expected. Components throw it; mains print it
// and exit with ExitCode::BadInput.
#include <stdexcept>
#include <string>

namespace rcll::domain {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "file:line:col: key 'a.b': message" (line and col are 1-based; 0 = unknown, omitted).
std::string format_location(const std::string& file, int line, int col, const std::string& key_path,
                            const std::string& message);

}  // namespace rcll::domain

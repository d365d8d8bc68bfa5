#pragma once
// `--json FILE` of the commands that print a result and also write it for tools (diff, report
// --against): one way to write the file and to say why it could not be written.
#include <nlohmann/json.hpp>
#include <string>

namespace rcll::bench {

/// Writes j (indented by one) to `path`; "" writes nothing. false, with "WHO: --json PATH: cannot
/// write (the OS's reason)" on stderr, if the file cannot be opened or written.
bool write_json_file(const std::string& path, const nlohmann::json& j, const std::string& who);

}  // namespace rcll::bench

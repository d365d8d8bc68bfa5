#pragma once
// `--json FILE` of the commands that print a result and also write it for tools (diff, report
// --against): one way to write the file and to say why it could not be written.
#include <nlohmann/json.hpp>
#include <string>

namespace rcll::bench {

/// Writes j (indented by one) to `path`; "" writes nothing. false, with "WHO: --json PATH: cannot
/// write (the OS's reason)" on stderr, if the file cannot be opened or written.
bool write_json_file(const std::string& path, const nlohmann::json& j, const std::string& who);

/// Whether a file could be written at `path`, checked without creating it, so that a command
/// can refuse before its long work rather than after it: its folder exists and may be written,
/// and the path is no folder (nor a file that may not be written). false with the reason in `why`.
bool output_file_writable(const std::string& path, std::string& why);

}  // namespace rcll::bench

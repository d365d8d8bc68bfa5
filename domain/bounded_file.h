#pragma once
// Reading input files with bounds: regular files only (no /dev/zero, FIFOs or directories),
// at most max_bytes. Every reader of scenarios, layouts, refbox reports and PDDL goes through
// here, so no input file can make a process grow without bound or hang.
#include <cstddef>
#include <string>

namespace rcll::domain {

/// Largest input text file accepted (scenario, layout, refbox report, PDDL domain): 4 MiB.
/// The shipped files are all below 40 KB.
constexpr std::size_t kMaxInputFileBytes = std::size_t{4} << 20;

/// The whole file, or InputError "file: <what>: ..." if it is not a regular file, cannot be
/// opened, or is larger than max_bytes.
std::string read_bounded_file(const std::string& path, const std::string& what,
                              std::size_t max_bytes = kMaxInputFileBytes);

}  // namespace rcll::domain

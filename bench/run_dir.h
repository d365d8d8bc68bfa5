#pragma once
// Run directories: created by the bench and marked as its own, so that it reuses (and clears
// the files of) a directory only when an earlier run made it, and never touches anything else.
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

namespace rcll::bench {

/// The marker file every run directory carries.
constexpr const char* kRunMarker = ".rcll-bench-run";

/// Makes dir a run directory ready for a new game: creates it (with parents) or adopts an
/// empty existing one, writes the marker, checks it can be written, and removes only the files
/// an earlier game of the bench leaves (game.lcmlog, report.json, scenario.yaml, the process
/// logs *.log, frame_*.png, .supervisor.json) when the marker is there.
/// Returns "" on success, else why not (a non-empty directory without the marker, not a
/// directory, not writable).
std::string prepare_run_dir(const std::string& dir);

/// Every folder below `root`, at any depth, that holds one of `files` (a batch keeps its runs at
/// OUT/<scenario>[/<layout>]/seedNNNN), without looking inside those; sorted by path.
std::vector<std::filesystem::path> find_dirs_with(const std::filesystem::path& root,
                                                  std::initializer_list<const char*> files);
/// The games' reports: root itself when it holds a report.json, else find_dirs_with(root,
/// {"report.json"}). Empty when there is none.
std::vector<std::filesystem::path> find_report_dirs(const std::filesystem::path& root);

}  // namespace rcll::bench

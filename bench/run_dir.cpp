#include "bench/run_dir.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <vector>

namespace rcll::bench {
namespace fs = std::filesystem;

namespace {
bool is_game_output(const std::string& name) {
  auto ends = [&](const std::string& s) { return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0; };
  if (name == "game.lcmlog" || name == "report.json" || name == "scenario.yaml" || name == ".supervisor.json") return true;
  if (name == "bench.log") return false;  // a batch's record of the game, written before the game starts
  if (ends(".log") && name.find('/') == std::string::npos) return true;  // sim.log, refbox.log, agent-cyan-2.log
  return name.rfind("frame_", 0) == 0 && ends(".png");
}
}  // namespace

std::string prepare_run_dir(const std::string& dir) {
  std::error_code ec;
  const fs::path d(dir);
  const fs::path marker = d / kRunMarker;
  auto st = fs::symlink_status(d, ec);
  if (ec && ec != std::errc::no_such_file_or_directory) return "cannot create the run directory " + dir + ": " + ec.message();
  if (fs::exists(st)) {
    if (!fs::is_directory(fs::status(d, ec))) return dir + " exists and is not a directory";
    const bool ours = fs::is_regular_file(fs::symlink_status(marker, ec));
    if (!ours) {
      if (!fs::is_empty(d, ec) || ec)
        return dir + " exists, is not empty and is not a run directory of rcll-bench (no " + kRunMarker +
               "): choose another --out or remove it yourself";
    }
    if (access(dir.c_str(), W_OK | X_OK) != 0) return "cannot write the run directory " + dir + ": permission denied";
    if (ours) {
      std::vector<fs::path> stale;
      for (const auto& e : fs::directory_iterator(d, ec))
        if (is_game_output(e.path().filename().string()) && fs::is_regular_file(e.symlink_status())) stale.push_back(e.path());
      for (const auto& p : stale) fs::remove(p, ec);
    }
  } else {
    fs::create_directories(d, ec);
    if (ec) return "cannot create the run directory " + dir + ": " + ec.message();
  }
  std::ofstream m(marker, std::ios::trunc);
  m << "run directory of rcll-bench: its files are replaced by the next run into it\n";
  m.flush();
  if (!m) return "cannot write the run directory " + dir + ": cannot create " + marker.string();
  return "";
}

std::vector<fs::path> find_dirs_with(const fs::path& root, std::initializer_list<const char*> files) {
  std::vector<fs::path> found;
  std::error_code ec;
  if (!fs::is_directory(root, ec)) return found;
  auto holds = [&files](const fs::path& d) {
    std::error_code e;
    for (const char* f : files)
      if (fs::exists(d / f, e)) return true;
    return false;
  };
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    if (it->is_directory(ec) && holds(it->path())) {
      found.push_back(it->path());
      it.disable_recursion_pending();  // a run's own folders (frames/, snapshots/) hold no runs
    }
  std::sort(found.begin(), found.end());
  return found;
}

std::vector<fs::path> find_report_dirs(const fs::path& root) {
  std::error_code ec;
  if (fs::exists(root / "report.json", ec)) return {root};
  return find_dirs_with(root, {"report.json"});
}

}  // namespace rcll::bench

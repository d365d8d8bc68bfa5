#include "bench/layout_split.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "bus/exit_codes.h"
#include "domain/error.h"
#include "domain/game_setup.h"

namespace fs = std::filesystem;

namespace rcll::bench {
namespace {
// A report name as part of a file name: letters, digits, '.', '-' and '_', at most 64 of them.
std::string file_part(const std::string& name) {
  std::string s;
  for (char c : name) {
    if (s.size() == 64) break;
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                      c == '-' || c == '_';
    s += keep ? c : '_';
  }
  return s;
}
}  // namespace

int cmd_layout_split(const std::string& reports, const std::string& out_dir) {
  std::vector<domain::ReportDocument> docs;
  try {
    docs = domain::split_refbox_reports(reports);  // every document read as a setup before any file is written
  } catch (const domain::InputError& e) {
    std::fprintf(stderr, "rcll-bench: %s\n", e.what());
    return kExitBadInput;
  }
  std::error_code ec;
  if (fs::exists(out_dir, ec) && !(fs::is_directory(out_dir, ec) && fs::is_empty(out_dir, ec))) {
    std::fprintf(stderr, "rcll-bench: %s: exists and is not an empty directory: refusing to write into it\n", out_dir.c_str());
    return kExitBadInput;
  }
  fs::create_directories(out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "rcll-bench: %s: cannot create the directory: %s\n", out_dir.c_str(), ec.message().c_str());
    return kExitBadInput;
  }
  const int width = std::max(3, static_cast<int>(std::to_string(docs.size()).size()));
  for (std::size_t k = 0; k < docs.size(); ++k) {
    std::string n = std::to_string(k + 1);
    n.insert(0, static_cast<std::size_t>(width) - n.size(), '0');
    const std::string part = file_part(docs[k].name);
    const fs::path f = fs::path(out_dir) / (n + (part.empty() ? "" : "-" + part) + ".json");
    std::ofstream o(f);
    o << docs[k].json << "\n";
    if (!o.flush()) {
      std::fprintf(stderr, "rcll-bench: %s: cannot write\n", f.string().c_str());
      return kExitBadInput;
    }
    std::printf("%s: %s, %d machines, %d orders\n", f.string().c_str(), docs[k].where.c_str(), docs[k].machines,
                docs[k].orders);
  }
  std::printf("split: %zu game report(s) of %s into %s (their placement: rcll-bench layout check %s/*.json; "
              "to play them: scripts/fidelity-check --layouts %s, or rcll-bench batch --layouts %s)\n",
              docs.size(), reports.c_str(), out_dir.c_str(), out_dir.c_str(), out_dir.c_str(), out_dir.c_str());
  return kExitOk;
}

}  // namespace rcll::bench

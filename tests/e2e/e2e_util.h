#pragma once
// Helpers of the end-to-end tests: run rcll-bench, read a run directory.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/common/scratch.h"

namespace e2e {

struct Result {
  int code = -1;
  std::string output;  // stdout and stderr
};

/// Runs `exe args` from the source folder, stdout and stderr together.
inline Result program(const std::string& exe, const std::string& args) {
  std::string cmd = std::string("cd ") + RCLL_SOURCE_DIR + " && " + exe + " " + args + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) r.output.append(buf, n);
  int st = pclose(p);
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

inline Result bench(const std::string& args) { return program(RCLL_BENCH_EXE, args); }

/// A path for a run directory in the test's scratch folder (tests/common/scratch.h); not created.
inline std::string temp_dir(const std::string& name) {
  auto d = rcll_test::scratch("e2e-" + name);
  std::filesystem::remove_all(d);
  return d.string();
}

inline nlohmann::json report(const std::string& dir) {
  std::ifstream in(std::filesystem::path(dir) / "report.json");
  return nlohmann::json::parse(in);
}

inline std::string write_temp(const std::string& name, const std::string& text) {
  auto p = rcll_test::scratch(name);
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace e2e

#include "bench/json_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace rcll::bench {

bool write_json_file(const std::string& path, const nlohmann::json& j, const std::string& who) {
  if (path.empty()) return true;
  errno = 0;
  std::ofstream f(path);
  if (f) f << j.dump(1) << "\n";
  if (f) f.flush();
  if (f) return true;
  const int err = errno;
  std::fprintf(stderr, "%s: --json %s: cannot write%s%s%s\n", who.c_str(), path.c_str(), err ? " (" : "",
               err ? std::strerror(err) : "", err ? ")" : "");
  return false;
}

}  // namespace rcll::bench

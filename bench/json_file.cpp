#include "bench/json_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <unistd.h>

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

bool output_file_writable(const std::string& path, std::string& why) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path p(path);
  if (path.empty()) {
    why = "no file name";
    return false;
  }
  if (fs::is_directory(p, ec)) {
    why = "a directory";
    return false;
  }
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) {
    why = "no directory " + dir.string();
    return false;
  }
  const bool exists = fs::exists(p, ec);
  if (::access((exists ? p : dir).c_str(), W_OK) != 0) {
    why = std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace rcll::bench

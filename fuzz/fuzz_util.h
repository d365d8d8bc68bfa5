#pragma once
// Shared by the fuzz targets: the input as a file (for readers that take a path).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace rcll::fuzz {

// One file per fuzzing process in /dev/shm (or /tmp), rewritten for every input.
inline std::string input_file(const uint8_t* data, size_t size, const char* suffix) {
  static const std::string base = [] {
    const char* dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    return std::string(dir) + "/rcll-fuzz-" + std::to_string(getpid());
  }();
  std::string p = base + suffix;
  FILE* f = std::fopen(p.c_str(), "wb");
  if (!f) __builtin_trap();
  if (size) std::fwrite(data, 1, size, f);
  std::fclose(f);
  return p;
}

}  // namespace rcll::fuzz

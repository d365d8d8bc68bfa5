#pragma once
// The test processes' scratch space: every file and folder a test writes lives in one folder per
// test process, $TMPDIR/rcll-test-XXXXXX/ (std::filesystem::temp_directory_path()). When the
// process ends with all its tests passed the folder is removed, so a test run leaves nothing
// behind; when a test failed it is kept, and named on stderr, for the post-mortem. Set
// RCLL_KEEP_TEST_FILES=1 to keep it in any case.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <filesystem>
#include <string>
#include <system_error>

namespace rcll_test {

class ScratchRoot {
 public:
  ScratchRoot() : owner_(getpid()) {
    std::string t = (std::filesystem::temp_directory_path() / "rcll-test-XXXXXX").string();
    if (!mkdtemp(t.data())) throw std::runtime_error("cannot make a scratch folder " + t);
    root_ = t;  // a fresh name: a folder kept from an earlier failed test is never reused
  }
  ~ScratchRoot() {
    if (getpid() != owner_) return;  // a forked child never removes its parent's files
    const auto* unit = ::testing::UnitTest::GetInstance();
    const char* keep = std::getenv("RCLL_KEEP_TEST_FILES");
    if (unit->Passed() && !(keep && *keep && std::string(keep) != "0")) {
      std::error_code ec;
      std::filesystem::remove_all(root_, ec);
    } else {
      std::fprintf(stderr, "test files kept in %s\n", root_.c_str());
    }
  }
  ScratchRoot(const ScratchRoot&) = delete;
  ScratchRoot& operator=(const ScratchRoot&) = delete;
  const std::filesystem::path& path() const { return root_; }

 private:
  pid_t owner_;
  std::filesystem::path root_;
};

/// This process's scratch folder (made on first use).
inline const std::filesystem::path& scratch_root() {
  static ScratchRoot root;
  return root.path();
}

/// A path inside the scratch folder; nothing is created at it.
inline std::filesystem::path scratch(const std::string& name) { return scratch_root() / name; }

/// An empty folder inside the scratch folder (emptied if it exists).
inline std::filesystem::path scratch_dir(const std::string& name) {
  auto d = scratch(name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace rcll_test

// Tests that run directories are created and reused safely: only the bench's own, marked
// directories are reused, and only the files a game leaves are removed from them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "bench/run_dir.h"
#include "tests/common/scratch.h"

namespace fs = std::filesystem;
using rcll::bench::kRunMarker;
using rcll::bench::prepare_run_dir;

namespace {
fs::path tmp(const std::string& name) {
  fs::path p = rcll_test::scratch("rundir-" + name);
  fs::remove_all(p);
  return p;
}
}  // namespace

// Tests that a new directory is created with the marker and an empty one is adopted.
TEST(RunDir, CreatesAndAdopts) {
  fs::path d = tmp("new") / "a" / "b";
  EXPECT_EQ(prepare_run_dir(d.string()), "");
  EXPECT_TRUE(fs::exists(d / kRunMarker));
  fs::path e = tmp("empty");
  fs::create_directories(e);
  EXPECT_EQ(prepare_run_dir(e.string()), "");
  EXPECT_TRUE(fs::exists(e / kRunMarker));
  fs::remove_all(d.parent_path().parent_path());
  fs::remove_all(e);
}

// Tests that a non-empty directory without the marker is refused and left untouched.
TEST(RunDir, ForeignDirectoryIsRefusedUntouched) {
  fs::path d = tmp("foreign");
  fs::create_directories(d);
  std::ofstream(d / "report.json") << "mine";
  std::ofstream(d / "notes.txt") << "mine";
  std::string why = prepare_run_dir(d.string());
  EXPECT_NE(why.find("not a run directory of rcll-bench"), std::string::npos) << why;
  EXPECT_TRUE(fs::exists(d / "report.json"));
  EXPECT_FALSE(fs::exists(d / kRunMarker));
  EXPECT_NE(prepare_run_dir((d / "notes.txt").string()).find("not a directory"), std::string::npos);
  fs::remove_all(d);
}

// Tests that reusing a marked directory removes the game's own files and nothing else.
TEST(RunDir, ReuseRemovesOnlyGameFiles) {
  fs::path d = tmp("reuse");
  ASSERT_EQ(prepare_run_dir(d.string()), "");
  for (const char* f : {"game.lcmlog", "report.json", "sim.log", "frame_0001.0.png", "scenario.yaml"}) std::ofstream(d / f) << "x";
  std::ofstream(d / "keep.txt") << "user";
  fs::create_directories(d / "frames");
  ASSERT_EQ(prepare_run_dir(d.string()), "");
  for (const char* f : {"game.lcmlog", "report.json", "sim.log", "frame_0001.0.png", "scenario.yaml"})
    EXPECT_FALSE(fs::exists(d / f)) << f;
  EXPECT_TRUE(fs::exists(d / "keep.txt"));
  EXPECT_TRUE(fs::exists(d / "frames"));
  fs::remove_all(d);
}

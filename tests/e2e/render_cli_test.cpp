// End-to-end: a short logged game replayed as a user does (render, video, figures, snapshots,
// damaged logs).
#include <gtest/gtest.h>

#include <cstdio>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "e2e_util.h"

namespace fs = std::filesystem;

namespace {

// A 40 s production game with snapshots every 10 s and at deliveries, played once.
const std::string& short_run() {
  static const std::string dir = [] {
    const std::string scen = e2e::write_temp("render-short.yaml",
                                             "name: render-short\nseed: 3\nbus: {tick_ms: 200}\n"
                                             "game: {setup_s: 0, exploration_s: 0, production_s: 40, overtime_s: 0}\n"
                                             "teams: {cyan: {name: Carologistics, robots: 3}}\n"
                                             "field: {layout: field-layouts/default.yaml}\n"
                                             "render: {every_s: 10, on: [delivery, broken]}\n");
    const std::string d = e2e::temp_dir("render-short");
    auto r = e2e::bench("run " + scen + " --inproc --quiet --out " + d);
    EXPECT_EQ(r.code, 0) << r.output;
    return d;
  }();
  return dir;
}

int count_png(const fs::path& d, const std::string& prefix) {
  int n = 0;
  if (!fs::exists(d)) return 0;
  for (const auto& e : fs::directory_iterator(d))
    if (e.path().filename().string().rfind(prefix, 0) == 0 && e.path().extension() == ".png") ++n;
  return n;
}

}  // namespace

// Tests that the game wrote its periodic snapshots while it was played.
TEST(RenderCli, SnapshotsDuringTheGame) {
  const fs::path s = fs::path(short_run()) / "snapshots";
  for (const char* f : {"snap_0000.0_every.png", "snap_0010.0_every.png", "snap_0020.0_every.png",
                        "snap_0030.0_every.png", "snap_0040.0_every.png"})
    EXPECT_TRUE(fs::exists(s / f)) << f;
}

// Tests a replay window from the run directory and from the bare log, frames that change as
// the robots move, and the video (or the clear message without ffmpeg).
TEST(RenderCli, ReplayWindowBareLogAndVideo) {
  const std::string d = short_run();
  const std::string out = e2e::temp_dir("render-frames");
  auto r = e2e::bench("render " + d + " --every 1 --from 5 --to 15 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(count_png(out, "replay_"), 11);
  auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_NE(bytes(fs::path(out) / "replay_00000.png"), bytes(fs::path(out) / "replay_00010.png"));
  const std::string bare = e2e::temp_dir("render-bare");
  fs::create_directories(bare);
  fs::copy_file(fs::path(d) / "game.lcmlog", fs::path(bare) / "game.lcmlog");
  r = e2e::bench("render " + bare + "/game.lcmlog --every 10");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(count_png(fs::path(bare) / "frames", "replay_"), 5);  // 0, 10, 20, 30, 40
  const std::string vid = e2e::temp_dir("render-video");
  r = e2e::bench("render " + d + " --to 4 --out " + vid + " --video " + vid + "/replay.mp4");
  if (r.output.find("ffmpeg, which is not on PATH") != std::string::npos) {
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_EQ(count_png(vid, "replay_"), 5);
  } else {
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_GT(fs::file_size(fs::path(vid) / "replay.mp4"), 1000u);
  }
}

// Tests that a truncated log is refused with file and byte offset after the frames before it.
TEST(RenderCli, TruncatedLogNamesOffset) {
  const std::string d = e2e::temp_dir("render-cut");
  fs::create_directories(d);
  const fs::path log = fs::path(d) / "game.lcmlog";
  fs::copy_file(fs::path(short_run()) / "game.lcmlog", log);
  fs::resize_file(log, fs::file_size(log) / 2 + 7);
  auto r = e2e::bench("render " + log.string() + " --every 5");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(log.string() + ": byte "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;
  EXPECT_GT(count_png(fs::path(d) / "frames", "replay_"), 0) << "frames before the damage";
}

// Tests that figures are drawn from the run directory.
TEST(RenderCli, FiguresFromRun) {
  const std::string out = e2e::temp_dir("render-figures");
  auto r = e2e::bench("figures " + short_run() + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"figure5_production_times.png", "figure6_goal_stats.png", "figure7_goal_schedule.png",
                        "figure8_action_times.png"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  r = e2e::bench("figures " + out);
  EXPECT_EQ(r.code, 2) << "a folder without report.json: " << r.output;
}

// Tests `report --against paper --json FILE` as a tool reads it: the file holds the pooled
// comparison and, with two run_dirs, each on its own, with the same targets met as the printed
// tables; --json without --against, or without a file name, and a FILE that cannot be written
// are exit 2, the last after the tables, naming the file and the OS's reason; a run's own numbers
// printed as a reference (--print-reference with a run directory) are met by the run.
TEST(ReportCli, AgainstWritesJson) {
  const std::string out = e2e::temp_dir("report-json");
  fs::create_directories(out);
  const std::string f = out + "/cmp.json";
  auto r = e2e::bench("report " + short_run() + " " + short_run() + " --against paper --json " + f);
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(f);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["reference"], "paper");
  EXPECT_EQ(j["pooled"]["runs"], 2);
  ASSERT_EQ(j["sets"].size(), 2u);
  EXPECT_EQ(j["sets"][0]["name"], short_run());
  const int met = j["pooled"]["targets"]["met"], of = j["pooled"]["targets"]["of"];
  EXPECT_NE(r.output.find("targets met: " + std::to_string(met) + " of " + std::to_string(of)), std::string::npos)
      << r.output;
  const int sum = j["sets_targets"]["met"];
  EXPECT_EQ(sum, 2 * j["sets"][0]["targets"]["met"].get<int>());
  EXPECT_NE(r.output.find(std::to_string(sum) + " of " + std::to_string(2 * of)), std::string::npos) << r.output;
  r = e2e::bench("report " + short_run() + " --json " + f);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("give --against too"), std::string::npos) << r.output;
  r = e2e::bench("report " + short_run() + " --against paper --json ''");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("give it a file name"), std::string::npos) << r.output;
  r = e2e::bench("report " + short_run() + " --against paper --json " + out + "/no/such/dir/cmp.json");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--json " + out + "/no/such/dir/cmp.json: cannot write (No such file or directory)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("targets met:"), std::string::npos) << "the tables stand: " << r.output;
  // a run's own numbers as a reference: printed, and the run held against them meets them all
  r = e2e::bench("report " + short_run() + " --print-reference");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string own = out + "/own.yaml";
  std::ofstream(own) << r.output;
  r = e2e::bench("report " + short_run() + " --against " + own);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto at = r.output.find("targets met: ");
  ASSERT_NE(at, std::string::npos) << r.output;
  int m = -1, n = -2;
  ASSERT_EQ(std::sscanf(r.output.c_str() + at, "targets met: %d of %d", &m, &n), 2) << r.output;
  EXPECT_EQ(m, n) << r.output;
  r = e2e::bench("report " + short_run() + " --against paper --print-reference");
  EXPECT_EQ(r.code, 2) << "runs or --against, not both: " << r.output;
  fs::remove_all(out);
}

// Tests that figures (and report --against, report --causes) find the runs of a batch directory at their depth (OUT/<scenario>/<layout>/
// seedNNNN: it looked one level down only and refused every batch directory) and names each
// Figure 7 by its path, as seeds repeat across layouts.
TEST(RenderCli, FiguresFromBatchDirectory) {
  const fs::path batch = e2e::temp_dir("render-figures-batch");
  for (const char* lay : {"benchmark_001", "benchmark_002"}) {
    fs::create_directories(batch / "render-short" / lay);
    fs::copy(short_run(), batch / "render-short" / lay / "seed0003", fs::copy_options::recursive);
  }
  const std::string out = e2e::temp_dir("render-figures-batch-out");
  auto r = e2e::bench("figures " + batch.string() + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("from 2 runs"), std::string::npos) << r.output;
  for (const char* f : {"figure5_production_times.png", "figure6_goal_stats.png",
                        "figure7_goal_schedule_render-short_benchmark_001_seed0003.png",
                        "figure7_goal_schedule_render-short_benchmark_002_seed0003.png"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f << " in " << r.output;
  // report --against reads the same runs (it too looked one level down only)
  r = e2e::bench("report " + batch.string() + " --against paper");
  EXPECT_EQ(r.code == 0 || r.code == 1, true) << r.output;  // 1: a class off target
  EXPECT_NE(r.output.find("bench: 2 run(s), 2 team-games"), std::string::npos) << r.output;
  // and so does report --causes, alone (pooled, no comparison) and after the comparison
  r = e2e::bench("report " + batch.string() + " --causes");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("why goals failed, 2 run(s) pooled"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("bench: 2 run(s)"), std::string::npos) << r.output;
  r = e2e::bench("report " + batch.string() + " --against paper --causes");
  EXPECT_LT(r.output.find("bench: 2 run(s)"), r.output.find("why goals failed, 2 run(s) pooled")) << r.output;
  r = e2e::bench("report " + short_run() + " --causes");  // one run: its report, then the causes
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_LT(r.output.find("goal class"), r.output.find("why goals failed, 1 run(s) pooled")) << r.output;
  r = e2e::bench("report " + batch.string());  // a folder of runs alone: how to read it
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("holds 2 run directories, not one run"), std::string::npos) << r.output;
  for (const char* none : {"report --causes", "report --against paper"}) {  // no run at all
    r = e2e::bench(none);
    EXPECT_EQ(r.code, 2) << none << ": " << r.output;
    EXPECT_NE(r.output.find("expected a run directory"), std::string::npos) << none << ": " << r.output;
  }
  r = e2e::bench("report " + short_run() + " " + short_run());  // several need --against or --causes
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--causes"), std::string::npos) << r.output;
  fs::remove_all(batch);
  fs::remove_all(out);
}

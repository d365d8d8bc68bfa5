// End-to-end: a crashing component stops the game with a clear message, and no process
// outlives rcll-bench, even when rcll-bench itself is killed.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <thread>

#include "e2e_util.h"

namespace fs = std::filesystem;

namespace {
// Component processes whose command line names the run directory's scenario (unique per
// test). The bracket keeps the pattern from matching the shell that runs pgrep.
int count_procs(const std::string& marker) {
  std::string cmd = "pgrep -f -c '[-]-scenario " + marker + "'";
  FILE* p = popen(cmd.c_str(), "r");
  int n = 0;
  if (p) {
    if (fscanf(p, "%d", &n) != 1) n = 0;
    pclose(p);
  }
  return n;
}

std::string realtime_scenario() {
  return e2e::write_temp("rt.yaml", "name: rt\nseed: 2\ngame: {setup_s: 0, exploration_s: 0, production_s: 60, overtime_s: 0}\n"
                                    "teams: {cyan: {name: Carologistics, robots: 3}}\n"
                                    "field: {layout: " RCLL_SOURCE_DIR "/field-layouts/default.yaml}\n");
}
}  // namespace

// Tests that when the sim crashes the others are stopped, the exit code is 3 and the message
// says which component died and how.
TEST(Crash, SimCrashStopsGame) {
  std::string scen = realtime_scenario();
  std::string out = e2e::temp_dir("crash");
  std::string marker = out + "/scenario.yaml --node 0";
  std::thread killer([&] {
    for (int i = 0; i < 200 && count_procs(marker) == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    std::system(("pkill -SEGV -f '[-]-scenario " + marker + "'").c_str());
  });
  auto r = e2e::bench("run " + scen + " --realtime --quiet --out " + out);
  killer.join();
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("sim died"), std::string::npos) << r.output;
#if defined(__SANITIZE_ADDRESS__)
  // Under AddressSanitizer the sim's SEGV handler is ASan's: it reports the signal and exits 1
  // instead of dying by it (scripts/check-sanitizers), so the bench names that exit.
  EXPECT_NE(r.output.find("rcll-sim exit 1"), std::string::npos) << r.output;
#else
  EXPECT_NE(r.output.find("SIGSEGV"), std::string::npos) << r.output;
#endif
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(count_procs(out + "/scenario.yaml"), 0) << "no component may be left behind";
  fs::remove_all(out);
  fs::remove(scen);
}

// Tests that killing rcll-bench (SIGKILL) takes every component process with it.
TEST(Crash, KilledBenchLeavesNoProcess) {
  std::string scen = realtime_scenario();
  std::string out = e2e::temp_dir("killed");
  std::string cmd = std::string("cd ") + RCLL_SOURCE_DIR + " && exec " + RCLL_BENCH_EXE + " run " + scen +
                    " --realtime --quiet --out " + out + " >/dev/null 2>&1 & echo $!";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_TRUE(p);
  int pid = 0;
  ASSERT_EQ(fscanf(p, "%d", &pid), 1);
  pclose(p);
  std::string marker = out + "/scenario.yaml";
  for (int i = 0; i < 200 && count_procs(marker) < 5; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(count_procs(marker), 5) << "sim, refbox and three agents run";
  ::kill(pid, SIGKILL);
  for (int i = 0; i < 100 && count_procs(marker) > 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(count_procs(marker), 0);
  fs::remove_all(out);
  fs::remove(scen);
}

// Tests that SIGINT stops the game cleanly with exit code 6 and no process left.
TEST(Crash, InterruptStopsEverything) {
  std::string scen = realtime_scenario();
  std::string out = e2e::temp_dir("sigint");
  std::string marker = out + "/scenario.yaml";
  std::string cmd = std::string("cd ") + RCLL_SOURCE_DIR + " && " + RCLL_BENCH_EXE + " run " + scen +
                    " --realtime --quiet --out " + out + " >/dev/null 2>&1 & pid=$!; "
                    "for i in $(seq 100); do [ $(pgrep -f -c '[-]-scenario " + marker + "') -ge 5 ] && break; sleep 0.05; done; "
                    "sleep 0.5; kill -INT $pid; wait $pid; echo $?";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_TRUE(p);
  int code = -1;
  ASSERT_EQ(fscanf(p, "%d", &code), 1);
  pclose(p);
  EXPECT_EQ(code, 6);
  EXPECT_EQ(count_procs(marker), 0);
  fs::remove_all(out);
  fs::remove(scen);
}

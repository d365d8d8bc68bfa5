// End-to-end, as a hostile user: broken input to every subcommand ends in exit 2 and a message
// (never a crash), paths with shell syntax are harmless, run directories are safe, replays
// verify their log, signals give exit 6, and every report carries a passing game audit.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>
#include <vector>

#include "e2e_util.h"

namespace fs = std::filesystem;

namespace {
const std::string kSrc = RCLL_SOURCE_DIR;
const std::string kTeams = "teams: {cyan: {name: Carologistics, robots: 3}}\n";
const std::string kField = "field: {layout: " RCLL_SOURCE_DIR "/field-layouts/default.yaml}\n";

// Runs rcll-bench with an argument vector (no shell), output captured; returns exit code or
// -signal.
struct Proc {
  pid_t pid = -1;
  int out_fd = -1;
};
Proc spawn(const std::vector<std::string>& args) {
  int p[2];
  if (pipe(p) != 0) return {};
  pid_t pid = fork();
  if (pid == 0) {
    dup2(p[1], 1);
    dup2(p[1], 2);
    close(p[0]);
    close(p[1]);
    if (chdir(RCLL_SOURCE_DIR) != 0) _exit(127);
    std::vector<std::string> a = args;
    a.insert(a.begin(), RCLL_BENCH_EXE);
    std::vector<char*> argv;
    for (auto& s : a) argv.push_back(s.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(p[1]);
  return {pid, p[0]};
}
e2e::Result finish(Proc pr) {
  e2e::Result r;
  char buf[4096];
  ssize_t n;
  while ((n = read(pr.out_fd, buf, sizeof buf)) > 0) r.output.append(buf, static_cast<std::size_t>(n));
  close(pr.out_fd);
  int st = 0;
  waitpid(pr.pid, &st, 0);
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -WTERMSIG(st);
  return r;
}
e2e::Result run(const std::vector<std::string>& args) { return finish(spawn(args)); }

void expect_bad_input(const e2e::Result& r, const std::string& needle, const std::string& what) {
  EXPECT_EQ(r.code, 2) << what << ": " << r.output;
  EXPECT_NE(r.output.find(needle), std::string::npos) << what << ": wanted '" << needle << "' in: " << r.output;
  EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << what;
}

// One default in-process game shared by the replay tests.
const std::string& default_run() {
  static std::string dir = [] {
    std::string d = e2e::temp_dir("hostile-default");
    auto r = run({"run", "scenarios/default.yaml", "--inproc", "--quiet", "--out", d});
    EXPECT_EQ(r.code, 0) << r.output;
    return d;
  }();
  return dir;
}

std::string copy_run(const std::string& name) {
  std::string d = e2e::temp_dir(name);
  fs::copy(default_run(), d, fs::copy_options::recursive);
  return d;
}
}  // namespace

// Tests that broken input to each reader, through check and run, is exit 2 naming the problem.
TEST(Hostile, BrokenScenarioInputs) {
  expect_bad_input(run({"check", "/dev/zero"}), "/dev/zero: cannot read scenario file: not a regular file", "check /dev/zero");
  std::string s = e2e::write_temp("lz.yaml", kTeams + "field: {layout: /dev/zero}\n");
  expect_bad_input(run({"check", s}), "/dev/zero: cannot read YAML file: not a regular file", "layout /dev/zero");
  s = e2e::write_temp("dz.yaml", kTeams + kField + "agent: {domain: /dev/zero}\n");
  expect_bad_input(run({"check", s}), "not a regular file", "domain /dev/zero");
  std::string deep = "(define (domain d) (:predicates (p)) (:action a :parameters () :precondition ";
  for (int i = 0; i < 50000; ++i) deep += "(and ";
  std::string dp = e2e::write_temp("deep.pddl", deep);
  s = e2e::write_temp("deep.yaml", kTeams + kField + "agent: {domain: " + dp + "}\n");
  expect_bad_input(run({"check", s}), "nested deeper than 100 levels", "deep PDDL");
  expect_bad_input(run({"run", s, "--inproc", "--quiet", "--out", e2e::temp_dir("deep")}), "nested deeper", "run deep PDDL");
  s = e2e::write_temp("nan.yaml", kTeams + kField + "game: {production_s: .nan}\n");
  expect_bad_input(run({"check", s}), "key 'game.production_s': expected a finite number", "NaN");
  s = e2e::write_temp("dup.yaml", kTeams + kField + "seed: 1\nseed: 2\n");
  expect_bad_input(run({"check", s}), "key 'seed': key given twice", "duplicate key");
  s = e2e::write_temp("rs.yaml", kTeams + kField + "restarts: [{node: agent-magenta-1, kill_at_s: 10}]\n");
  expect_bad_input(run({"check", s}), "agent 'agent-magenta-1' is not in the game", "restart absent agent");
  expect_bad_input(run({"run", s, "--inproc", "--quiet"}), "not in the game", "run restart absent agent");
  std::string l = e2e::write_temp("few.yaml", "machines:\n  C-BS: {zone: C_Z44, rotation: 90}\n  M-BS: {zone: M_Z44, rotation: 90}\n");
  s = e2e::write_temp("few-s.yaml", kTeams + "field: {layout: " + l + "}\n");
  expect_bad_input(run({"check", s}), "the layout lacks machines of a team that plays: C-CS1", "missing machines");
  s = e2e::write_temp("name.yaml", "name: ../../../x\n" + kTeams + kField);
  expect_bad_input(run({"run", s, "--inproc", "--quiet"}), "key 'name': expected a name without '..'", "name traversal");
  expect_bad_input(run({"run", "scenarios/default.yaml", "--seed", "18446744073709551616"}), "out of range", "seed 2^64");
  expect_bad_input(run({"run", "scenarios/default.yaml", "--seed", "9223372036854775808"}), "out of range", "seed 2^63");
  expect_bad_input(run({"check", "scenarios/default.yaml", "--seed", "-3"}), "out of range", "negative seed");
  expect_bad_input(run({"run", "scenarios/default.yaml", "--bin-dir", "/nonexistent", "--quiet", "--out", e2e::temp_dir("bindir")}),
                   "--bin-dir /nonexistent: no executable rcll-sim", "bin-dir");
  expect_bad_input(run({"bench", "/dev/zero", "-n", "1", "--out", e2e::temp_dir("bench-bad")}), "not a regular file", "bench");
  expect_bad_input(run({"layout", "check", "/dev/zero"}), "not a regular file", "layout check /dev/zero");
  expect_bad_input(run({"layout", "generate", "--seed", "3", "--out", "/nonexistent/dir/l.yaml"}), "cannot write", "layout generate");
  expect_bad_input(run({"report", "/nonexistent"}), "report.json", "report of nothing");
  expect_bad_input(run({"render", "/nonexistent", "--at", "1"}), "no such run directory or log file", "render of nothing");
}

// Tests that refbox reports with wrongly typed keys are exit 2 naming the key, in check and layout check.
TEST(Hostile, WrongTypedRefboxReport) {
  const std::string orig = kSrc + "/field-layouts/refbox-2019/benchmark_003.json";
  std::ifstream in(orig);
  nlohmann::json j = nlohmann::json::parse(in);
  struct Case {
    const char* key;
    nlohmann::json value;
    const char* needle;
  } cases[] = {{"ring-specs", {{"a", 1}}, "key 'ring-specs': expected an array"},
               {"orders", 5, "key 'orders': expected an array"},
               {"machines", "x", "key 'machines': expected an array"}};
  for (const auto& c : cases) {
    nlohmann::json k = j;
    k[c.key] = c.value;
    std::string f = e2e::write_temp(std::string("bad-") + c.key + ".json", k.dump());
    expect_bad_input(run({"layout", "check", f}), c.needle, c.key);
    std::string s = e2e::write_temp(std::string("bad-") + c.key + ".yaml", kTeams + "field: {layout: " + f + "}\n");
    expect_bad_input(run({"check", s}), c.needle, c.key);
  }
  nlohmann::json k = j;
  k["orders"][0]["delivery-period"] = {"a", 3};
  std::string f = e2e::write_temp("bad-dp.json", k.dump());
  expect_bad_input(run({"layout", "check", f}), "delivery-period", "delivery period");
}

// Tests that report on malformed report.json files is exit 2 naming what is wrong.
TEST(Hostile, MalformedReportJson) {
  for (auto [text, needle] : std::vector<std::pair<std::string, std::string>>{
           {"{}", "key 'scenario': expected a string"},
           {"[]", "expected a JSON object"},
           {"{\"scenario\": 3}", "key 'scenario'"},
           {"nonsense", "not valid JSON"}}) {
    std::string d = e2e::temp_dir("badreport");
    fs::create_directories(d);
    std::ofstream(fs::path(d) / "report.json") << text;
    expect_bad_input(run({"report", d}), needle, text);
    fs::remove_all(d);
  }
  std::string d = copy_run("badreport-types");
  nlohmann::json rep = e2e::report(d);
  rep["score"]["cyan"] = "lots";
  std::ofstream(fs::path(d) / "report.json") << rep.dump();
  expect_bad_input(run({"report", d}), "key 'score.cyan': expected an integer", "score type");
  fs::remove_all(d);
}

// Tests that --out naming something that is not a usable directory is exit 2 before any game.
TEST(Hostile, UnusableOutDirectory) {
  expect_bad_input(run({"run", "scenarios/default.yaml", "--inproc", "--quiet", "--out", "/dev/null"}), "not a directory", "/dev/null");
  expect_bad_input(run({"run", "scenarios/default.yaml", "--inproc", "--quiet", "--out", "/proc/version/x"}),
                   "cannot create the run directory", "/proc/version/x");
  std::string d = e2e::temp_dir("foreign");
  fs::create_directories(d);
  std::ofstream(fs::path(d) / "game.lcmlog") << "precious";
  expect_bad_input(run({"run", "scenarios/default.yaml", "--inproc", "--quiet", "--out", d}), "is not a run directory", "foreign");
  std::ifstream keep(fs::path(d) / "game.lcmlog");
  std::string content((std::istreambuf_iterator<char>(keep)), {});
  EXPECT_EQ(content, "precious") << "the bench deleted a file it did not create";
  fs::remove_all(d);
}

// Tests that shell syntax in paths (quotes, spaces, $()) is never run: bench and run work on them.
TEST(Hostile, NoShellInPaths) {
  fs::path base = e2e::temp_dir("shell");
  fs::path weird = base / "it's a $(touch PWNED) `touch PWNED2` dir";
  fs::create_directories(weird);
  fs::copy_file(kSrc + "/scenarios/default.yaml", weird / "my 'scen' $(touch PWNED3).yaml");
  // the scenario names its layout relative to scenarios/: give the absolute one
  std::string text = "name: weird\n" + kTeams + kField + "game: {setup_s: 0, exploration_s: 0, production_s: 60, overtime_s: 0}\n";
  std::ofstream(weird / "my 'scen' $(touch PWNED3).yaml") << text;
  auto r = run({"bench", (weird / "my 'scen' $(touch PWNED3).yaml").string(), "-n", "1", "--out", (weird / "out \"q\" $(x)").string()});
  EXPECT_EQ(r.code, 0) << r.output;
  for (const char* p : {"PWNED", "PWNED2", "PWNED3"}) {
    EXPECT_FALSE(fs::exists(fs::path(RCLL_SOURCE_DIR) / p)) << p;
    EXPECT_FALSE(fs::exists(weird / p)) << p;
  }
  EXPECT_TRUE(fs::exists(weird / "out \"q\" $(x)" / "inproc-0" / "report.json"));
  fs::remove_all(base);
}

// Tests that render and report verify the log: a foreign or damaged log is refused, --force goes on
// and names the byte offset and the range that can be drawn; times beyond it are an error.
TEST(Hostile, ReplaysVerifyTheirLog) {
  std::string d = copy_run("replay");
  const fs::path log = fs::path(d) / "game.lcmlog";
  const auto size = fs::file_size(log);
  fs::resize_file(log, size / 2);
  auto r = run({"report", d});
  expect_bad_input(r, "does not match the report's log_sha256", "report truncated");
  r = run({"render", d, "--at", "10"});
  expect_bad_input(r, "does not match the report's log_sha256", "render truncated");
  r = run({"render", d, "--at", "10", "--at", "1000", "--force"});
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("truncated at byte"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("; the game can be drawn from 0.0 s to"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--at 1000: beyond the end of what the log shows"), std::string::npos) << r.output;
  r = run({"render", d, "--every", "10", "--from", "1000", "--force", "--out", d + "/f"});  // said "no frame drawn"
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("--from 1000: beyond the end of what the log shows (0.0 s .. "), std::string::npos) << r.output;
  r = run({"render", d, "--at", "10", "--force", "--out", d + "/f"});
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(fs::path(d) / "f" / "frame_0010.0.png")) << r.output;
  r = run({"report", d, "--force"});
  EXPECT_EQ(r.code, 0) << r.output;
  // a broken resolved scenario in the run directory
  std::ofstream(fs::path(d) / "scenario.yaml", std::ios::app) << "seed: 5\n";
  expect_bad_input(run({"render", d, "--at", "10", "--force"}), "key 'seed': key given twice", "render broken scenario");
  // ... names the way to draw the game from its log alone
  expect_bad_input(run({"render", d, "--at", "10", "--force"}),
                   "(the game log alone can be drawn: rcll-bench render " + (fs::path(d) / "game.lcmlog").string() + ")",
                   "render broken scenario: the hint");
  // random bytes instead of a log
  std::ofstream(log, std::ios::trunc) << std::string(4096, 'z');
  r = run({"render", d, "--at", "10", "--force"});
  expect_bad_input(r, "corrupt at byte 0: not an LCM game log", "random log");
  std::ofstream(log, std::ios::trunc).flush();
  r = run({"render", d, "--at", "10", "--force"});
  expect_bad_input(r, "nothing to draw: the log holds no WORLD_STATE", "empty log");
  fs::remove_all(d);
}

// Tests that every report carries the game audit and that it holds on the default game, and that
// an unmet expectation is exit 1 naming it.
TEST(Hostile, AuditAndExpectations) {
  nlohmann::json rep = e2e::report(default_run());
  ASSERT_TRUE(rep.contains("audit"));
  EXPECT_TRUE(rep["audit"]["ok"].get<bool>()) << rep["audit"].dump(1);
  EXPECT_GT(rep["audit"]["workpieces"]["made"].get<int>(), 0);
  EXPECT_GT(rep["audit"]["mutexes"]["grants"].get<int>(), 0);
  EXPECT_EQ(rep["audit"]["score"]["CYAN"]["final"], rep["score"]["cyan"]);
  std::string s = e2e::write_temp("expect.yaml", kTeams + kField +
                                                      "game: {setup_s: 0, exploration_s: 0, production_s: 60, overtime_s: 0}\n"
                                                      "expect: {min_score: {cyan: 100000}}\n");
  std::string d = e2e::temp_dir("expect");
  auto r = run({"run", s, "--inproc", "--quiet", "--out", d});
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("expectation unmet: expect.min_score.cyan:"), std::string::npos) << r.output;
  EXPECT_FALSE(e2e::report(d)["expectations"]["unmet"].empty());
  fs::remove_all(d);
}

// Tests that SIGTERM and SIGINT at many points of a multi-process game give exit 6 every time,
// naming the signal, and that kill -9 of the game supervisor gives exit 3.
TEST(Hostile, SignalsAtManyPointsGiveExit6) {
  // a full-length game (well over a second even on a quiet machine), so that every delay below
  // lands inside the run and not after its end
  std::string s = e2e::write_temp("sig.yaml", kTeams + kField +
                                                  "game: {setup_s: 0, exploration_s: 0, production_s: 1020, overtime_s: 0}\n");
  int n = 0;
  for (int delay_ms : {0, 2, 5, 10, 20, 40, 80, 150, 300, 600}) {
    for (int sig : {SIGTERM, SIGINT}) {
      std::string d = e2e::temp_dir("sig" + std::to_string(n++));
      Proc p = spawn({"run", s, "--quiet", "--out", d});
      // from the moment the run exists (its directory is made once the scenario is read and
      // the handlers are in place; a signal before main() cannot be handled by any program)
      for (int i = 0; i < 2000 && !fs::exists(fs::path(d) / ".rcll-bench-run"); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
      ::kill(p.pid, sig);
      auto r = finish(p);
      EXPECT_EQ(r.code, 6) << "signal " << sig << " after " << delay_ms << " ms: " << r.output;
      EXPECT_NE(r.output.find(sig == SIGTERM ? "SIGTERM" : "SIGINT"), std::string::npos) << delay_ms << ": " << r.output;
      EXPECT_EQ(r.output.find(sig == SIGTERM ? "SIGINT" : "SIGTERM"), std::string::npos) << delay_ms << ": " << r.output;
      fs::remove_all(d);
    }
  }
  // kill -9 of the supervisor (the child of rcll-bench)
  std::string d = e2e::temp_dir("sig-kill9");
  Proc p = spawn({"run", s, "--quiet", "--out", d});
  pid_t sup = -1;
  for (int i = 0; i < 200 && sup < 0; ++i) {
    std::ifstream c("/proc/" + std::to_string(p.pid) + "/task/" + std::to_string(p.pid) + "/children");
    int x = 0;
    if (c >> x) sup = x;
    else std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_GT(sup, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ::kill(sup, SIGKILL);
  auto r = finish(p);
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("the game supervisor died (killed by SIGKILL"), std::string::npos) << r.output;
  fs::remove_all(d);
}

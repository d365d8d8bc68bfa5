// End-to-end: bad input gets a clear message and a non-zero exit, and no game starts.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>

#include "e2e_util.h"

namespace fs = std::filesystem;

namespace {
const std::string kTeams = "teams: {cyan: {name: Carologistics, robots: 3}}\n";
const std::string kField = "field: {layout: " RCLL_SOURCE_DIR "/field-layouts/default.yaml}\n";
// A command line (or its arguments) and what its refusal must say.
struct Refusal {
  std::string args, expect;
};

// Expects a refused command line: exit 2 and `expect` in what it printed.
void expect_refused(const e2e::Result& r, const std::string& expect, const std::string& what) {
  EXPECT_EQ(r.code, 2) << what << ": " << r.output;
  EXPECT_NE(r.output.find(expect), std::string::npos) << what << ": " << r.output;
}
}  // namespace

// Tests that an unknown scenario key is named with its file, line and key path.
TEST(Cli, UnknownScenarioKey) {
  std::string f = e2e::write_temp("unknown.yaml", "name: x\n" + kTeams + kField + "game:\n  prodution_s: 10\n");
  std::string out = e2e::temp_dir("unknown");
  auto r = e2e::bench("run " + f + " --out " + out);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(f + ":5"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("game.prodution_s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("unknown key"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "no game may start on bad input";
  fs::remove(f);
}

// Tests that a missing scenario file and malformed YAML are reported with a non-zero exit.
TEST(Cli, MissingAndMalformedScenario) {
  auto r = e2e::bench("run /nonexistent/scenario.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/nonexistent/scenario.yaml: cannot open"), std::string::npos) << r.output;
  std::string f = e2e::write_temp("bad.yaml", "name: [unclosed\n");
  auto r2 = e2e::bench("run " + f);
  EXPECT_EQ(r2.code, 2);
  EXPECT_NE(r2.output.find(f + ":"), std::string::npos) << r2.output;
  EXPECT_NE(r2.output.find("YAML syntax"), std::string::npos) << r2.output;
  fs::remove(f);
}

// Tests that a wrongly typed value names the key and what was expected.
TEST(Cli, WrongType) {
  std::string f = e2e::write_temp("type.yaml", "name: x\nseed: abc\n" + kTeams + kField);
  auto r = e2e::bench("check " + f);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find(f + ":2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("key 'seed': expected an integer"), std::string::npos) << r.output;
  fs::remove(f);
}

// Tests that a layout naming an unknown machine or zone is refused naming the machine.
TEST(Cli, BadLayout) {
  std::string l = e2e::write_temp("layout.yaml", "machines:\n  C-BS: {zone: C_Z44, rotation: 90}\n  C-XS: {zone: C_Z45, rotation: 0}\n");
  auto r = e2e::bench("layout check " + l);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find(l + ":3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("machines.C-XS"), std::string::npos) << r.output;
  std::string z = e2e::write_temp("zone.yaml", "machines:\n  C-BS: {zone: C_Z94, rotation: 90}\n");
  auto r2 = e2e::bench("layout check " + z);
  EXPECT_EQ(r2.code, 2);
  EXPECT_NE(r2.output.find("unknown zone 'C_Z94'"), std::string::npos) << r2.output;
  std::string s = e2e::write_temp("scen.yaml", "name: x\n" + kTeams + "field: {layout: " + z + "}\n");
  auto r3 = e2e::bench("run " + s);
  EXPECT_EQ(r3.code, 2);
  EXPECT_NE(r3.output.find("C_Z94"), std::string::npos) << r3.output;
  for (const auto& p : {l, z, s}) fs::remove(p);
}

// Tests that bad command-line arguments exit 2 with a usage message, and --help exits 0.
TEST(Cli, BadArguments) {
  auto r = e2e::bench("run scenarios/default.yaml --seed -3");
  EXPECT_EQ(r.code, 2) << r.output;
  auto r2 = e2e::bench("frobnicate");
  EXPECT_EQ(r2.code, 2) << r2.output;
  // a path the system refuses (a name over NAME_MAX) is the user's to fix: exit 2 naming it
  const std::string too_long = "/tmp/" + std::string(300, 'y');
  for (const std::string cmd : {"figures ", "render --at 1 ", "report ", "diff /dev/null "}) {
    auto rl = e2e::bench(cmd + too_long);
    EXPECT_EQ(rl.code, 2) << cmd << rl.output;
    EXPECT_NE(rl.output.find("File name too long"), std::string::npos) << cmd << rl.output;
    EXPECT_EQ(rl.output.find("internal error"), std::string::npos) << cmd << rl.output;
  }
  auto r3 = e2e::bench("--help");
  EXPECT_EQ(r3.code, 0);
  EXPECT_NE(r3.output.find("Exit codes"), std::string::npos);
  EXPECT_NE(r3.output.find("run"), std::string::npos);
}

// Tests that a numeric option out of its range or not a number is refused with exit 2 naming the
// option, what it expects and what it got (CLI11's own checks printed "not in range 0.000000 to
// 1.79769e+308", and layout generate clamped a seed over 2^63-1 and read hex), before anything runs.
TEST(Cli, NumericOptionsSayWhatTheyExpect) {
  const std::string scen = RCLL_SOURCE_DIR "/scenarios/default.yaml";
  const std::string out = e2e::temp_dir("numeric");
  for (const Refusal& c : {Refusal{"batch " + scen + " -j 0 --out " + out, "--jobs: out of range: expected a whole number >= 1, got '0'"},
                        Refusal{"batch " + scen + " -j 1.5 --out " + out, "--jobs: expected a whole number >= 1, got '1.5'"},
                        Refusal{"bench -n -3", "--runs: out of range: expected a whole number >= 1, got '-3'"},
                        Refusal{"render " + out + " --every 0", "--every: out of range: expected a number > 0, got '0'"},
                        Refusal{"render " + out + " --at nan", "--at: expected a number >= 0, got 'nan'"},
                        Refusal{"render " + out + " --width 10", "--width: out of range: expected a whole number 320..7680, got '10'"},
                        Refusal{"compare " + out + " " + out + " --alpha 2", "--alpha: out of range: expected a number 1e-09..0.5"},
                        Refusal{"proto observe --port 70000", "--port: out of range: expected a whole number 1..65535"},
                        Refusal{"proto observe --duration -1", "--duration: out of range: expected a number > 0"},
                        Refusal{"layout generate --seed 99999999999999999999", "--seed 99999999999999999999: out of range"},
                        Refusal{"layout generate --seed 0x10", "--seed 0x10: expected an integer"},
                        Refusal{"diff " + out + " " + out + " --context -1", "--context: out of range: expected a whole number 0..1000"},
                        Refusal{"diff " + out, "logs: At least 2 required"}}) {
    auto r = e2e::bench(c.args);
    expect_refused(r, c.expect, c.args);
    EXPECT_EQ(r.output.find("179769"), std::string::npos) << c.args << ": " << r.output;
  }
  EXPECT_FALSE(fs::exists(out + "/batch.json")) << "no batch may start on bad input";
  auto ok = e2e::bench("layout generate --seed 16");
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_NE(ok.output.find("--seed 16"), std::string::npos) << ok.output;
}

// Tests that the node programs (started by rcll-bench, or by hand) refuse a seed that is no seed
// (a negative one was taken as "none", one over 2^63-1 clamped) and a timeout that is not a
// positive number of seconds, with exit 2 before they touch the bus.
TEST(Cli, NodeProgramsRefuseBadNumbers) {
  const std::string sim = (fs::path(RCLL_BENCH_EXE).parent_path() / "rcll-sim").string();
  const std::string base = "--scenario scenarios/default.yaml --bus memq:// ";
  for (const Refusal& c : {Refusal{"--seed -1", "--seed -1: out of range (expected 0..9223372036854775807)"},
                        Refusal{"--seed 99999999999999999999", "--seed 99999999999999999999: out of range"},
                        Refusal{"--seed 1x", "--seed 1x: expected an integer"},
                        Refusal{"--loss-timeout -1", "--loss-timeout: expected wall seconds > 0"},
                        Refusal{"--master-timeout nan", "--master-timeout: expected wall seconds > 0"}}) {
    expect_refused(e2e::program(sim, base + c.args), c.expect, c.args);
  }
}

// Tests that proto send reads every command before it connects (and proto team its entries): a
// bad one is refused with exit 2 naming it, and nothing is sent (it used to connect first and send the commands before it;
// 'confirm 1 maybe' was sent as "no", 'maintenance ... xyz' as "off", 'raw ZZ' died in stoul).
TEST(Cli, ProtoClientsReadTheirArgumentsFirst) {
  for (const Refusal& c : {Refusal{"phase FOO", "-c 'phase FOO': unknown phase 'FOO'"},
                        Refusal{"confirm 1 maybe", "confirm: expected yes or no, got 'maybe'"},
                        Refusal{"maintenance cyan 2 xyz", "maintenance: expected on or off, got 'xyz'"},
                        Refusal{"raw ZZ", "raw: expected an even number of hex digits, got 'ZZ'"},
                        Refusal{"raw 0", "raw: expected an even number of hex digits"}}) {
    // port 1: nothing listens there, so reaching the connect would say "cannot connect"
    auto r = e2e::bench("proto send --port 1 -c 'state RUNNING' -c '" + c.args + "'");
    expect_refused(r, c.expect, c.args);
    EXPECT_EQ(r.output.find("cannot connect"), std::string::npos) << c.args << ": " << r.output;
  }
  // proto team's --report and --prepare entries are read before it plays (they were read when
  // their phase came, and a bad one ended the team mid-game, or never)
  for (const Refusal& c : {Refusal{"--report 'C-BS C_Z99 90'", "--report 'C-BS C_Z99 90': unknown zone 'C_Z99'"},
                        Refusal{"--prepare 'C-BS INPUT BASE_PINK'", "--prepare 'C-BS INPUT BASE_PINK': unknown base colour"}}) {
    expect_refused(e2e::bench("proto team " + c.args + " --duration 30 --public-ports 1 2 --team-ports 3 4"), c.expect, c.args);
  }
}

// Tests that every real refbox layout passes the layout checker.
TEST(Cli, RealLayoutsPass) {
  std::string dir = std::string(RCLL_SOURCE_DIR) + "/field-layouts/refbox-2019";
  ASSERT_TRUE(fs::exists(dir)) << dir;
  std::string files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".json") files += " " + e.path().string();
  auto r = e2e::bench("layout check" + files);
  EXPECT_EQ(r.code, 0) << r.output;
}

// Tests agent.domain: a PDDL domain with an error is reported with its file, line and column,
// one lacking an operator the plan library needs is refused, a missing file is named with the
// scenario's line; no game starts.
TEST(Cli, BadPddlDomain) {
  std::ifstream in(RCLL_SOURCE_DIR "/agent/pddl/rcll-domain.pddl");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string good = ss.str();
  std::string typo = good;
  typo.replace(typo.find("(:action wait"), 0, "(:action broken\n    :parameters (?x - nosuchtype)\n    :effect (and))\n  ");
  std::string lacking = good;
  lacking.replace(lacking.find("(:action wp-discard"), 19, "(:action wp-drop");
  const std::string bad_pddl = e2e::write_temp("typo.pddl", typo), lacking_pddl = e2e::write_temp("lacking.pddl", lacking);
  struct Case {
    std::string domain, expect;
  };
  for (const Case& c : {Case{bad_pddl, bad_pddl + ":"}, Case{bad_pddl, "unknown type 'nosuchtype'"},
                        Case{lacking_pddl, "no operator 'wp-discard'"}, Case{"/nonexistent/x.pddl", ":6:"}}) {
    std::string f = e2e::write_temp("dom.yaml", "name: x\n" + kTeams + kField + "agent:\n  enable_bot: true\n  domain: " + c.domain + "\n");
    std::string out = e2e::temp_dir("dom");
    auto r = e2e::bench("run " + f + " --out " + out);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.expect << " in: " << r.output;
    EXPECT_FALSE(fs::exists(out)) << "no game may start on bad input";
    fs::remove(f);
  }
  auto ok = e2e::bench("check " + e2e::write_temp("ok.yaml", "name: x\n" + kTeams + kField + "agent:\n  domain: " RCLL_SOURCE_DIR "/agent/pddl/rcll-domain.pddl\n"));
  EXPECT_EQ(ok.code, 0) << ok.output;
  fs::remove(bad_pddl);
  fs::remove(lacking_pddl);
}

// Tests `layout split`: a mongoexport with one game report per line becomes one file per game,
// named by its order and report-name, each a setup `layout check` and a scenario accept; an
// output directory that is not empty and an export with a bad document are refused (exit 2, the
// document's line named) before anything is written.
TEST(Cli, LayoutSplit) {
  auto slurp = [](const std::string& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string dir = RCLL_SOURCE_DIR "/field-layouts/refbox-2019/";
  std::string a = slurp(dir + "benchmark_001.json"), b = slurp(dir + "benchmark_002.json");
  for (std::string* s : {&a, &b}) s->erase(std::remove(s->begin(), s->end(), '\n'), s->end());  // one line each
  const std::string exp = e2e::write_temp("export.json", a + "\n" + b + "\n");
  const std::string out = e2e::temp_dir("split");
  auto r = e2e::bench("layout split " + exp + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string f1 = out + "/001-benchmark_1.json", f2 = out + "/002-benchmark_2.json";
  ASSERT_TRUE(fs::exists(f1) && fs::exists(f2)) << r.output;
  EXPECT_NE(r.output.find(exp + ":2, 14 machines, 9 orders"), std::string::npos) << r.output;
  auto c = e2e::bench("layout check " + f1 + " " + f2);
  EXPECT_EQ(c.code, 0) << c.output;
  auto s = e2e::bench("check " RCLL_SOURCE_DIR "/scenarios/robocup-2019.yaml --set field.layout=" + f2);
  EXPECT_EQ(s.code, 0) << s.output;
  expect_refused(e2e::bench("layout split " + exp + " --out " + out), "not an empty directory", "split into a full dir");
  const std::string bad = e2e::write_temp("export-bad.json", a + "\n{\"machines\": 3}\n");
  const std::string out2 = e2e::temp_dir("split-bad");
  expect_refused(e2e::bench("layout split " + bad + " --out " + out2), bad + ":2: key 'machines': expected an array",
                 "a bad document");
  EXPECT_FALSE(fs::exists(out2)) << "nothing written on bad input";
  fs::remove_all(out);
  for (const auto& p : {exp, bad}) fs::remove(p);
}

// Tests of the input bounds every reader shares: file kinds and sizes, YAML nesting, duplicate
// keys, finite numbers with sane bounds, run names, restarts and expectations.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "domain/bounded_file.h"
#include "domain/error.h"
#include "domain/scenario.h"
#include "domain/yaml_reader.h"
#include "tests/common/refusal.h"
#include "tests/common/scratch.h"

using namespace rcll::domain;

namespace {
const std::string kBase =
    "teams: {cyan: {name: A, robots: 3}}\nfield: {machines: {C-BS: {zone: C_Z44, rotation: 90}}}\n";

std::string error_of(const std::string& text) {
  return rcll_test::refusal_of([&] { load_scenario_string(text, "s.yaml", ""); });
}

std::string tmp(const std::string& name) {
  return rcll_test::scratch("limits-" + name).string();
}
}  // namespace

// Tests that /dev/zero, a FIFO and a directory are refused as input files instead of read forever.
TEST(BoundedFile, RefusesWhatIsNotARegularFile) {
  for (const std::string p : {"/dev/zero", "/tmp"}) {
    try {
      read_bounded_file(p, "scenario file");
      FAIL() << p;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
  }
  const std::string fifo = tmp("fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROW(read_bounded_file(fifo, "layout"), InputError);  // no writer: must not block
  std::filesystem::remove(fifo);
  EXPECT_THROW(load_scenario("/dev/zero"), InputError);
  EXPECT_THROW(YamlMap::load_file("/dev/zero"), InputError);
}

// Tests that a file above the size limit is refused with the limit in the message.
TEST(BoundedFile, RefusesOversizedFiles) {
  const std::string p = tmp("big.yaml");
  { std::ofstream(p) << std::string(5000, '#'); }
  EXPECT_EQ(read_bounded_file(p, "x").size(), 5000u);
  try {
    read_bounded_file(p, "scenario file", 4096);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than the limit of 4096 bytes"), std::string::npos) << e.what();
  }
  std::filesystem::remove(p);
}

// Tests that YAML nested far deeper than any scenario is refused before yaml-cpp recurses into it.
TEST(YamlLimits, DeepNestingIsRefused) {
  EXPECT_NE(error_of("x: " + std::string(50000, '[')).find("nested deeper"), std::string::npos);
  EXPECT_NE(error_of("x: " + std::string(50000, '{')).find("nested deeper"), std::string::npos);
  std::string seqs = "x:\n";
  for (int i = 0; i < 400; ++i) seqs += "- ";
  EXPECT_NE(error_of(seqs + "1\n").find("nested deeper"), std::string::npos);
  // ordinary nesting still reads
  EXPECT_EQ(error_of(kBase + "sim: {}\n"), "");
}

// Tests that aliases cannot blow a small file up into a huge tree.
TEST(YamlLimits, AliasBombIsRefused) {
  std::string t = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i)
    t += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [*a" + std::to_string(i - 1) + ", *a" +
         std::to_string(i - 1) + ", *a" + std::to_string(i - 1) + ", *a" + std::to_string(i - 1) + ", *a" +
         std::to_string(i - 1) + ", *a" + std::to_string(i - 1) + "]\n";
  EXPECT_NE(error_of(t).find("too large"), std::string::npos) << error_of(t);
}

// Tests that a key given twice is refused with its line and path, at any level.
TEST(YamlLimits, DuplicateKeysAreRefused) {
  EXPECT_NE(error_of(kBase + "seed: 1\nseed: 2\n").find("s.yaml:4:1: key 'seed': key given twice"), std::string::npos)
      << error_of(kBase + "seed: 1\nseed: 2\n");
  EXPECT_NE(error_of(kBase + "game: {production_s: 10, production_s: 20}\n").find("key 'game.production_s': key given twice"),
            std::string::npos);
  EXPECT_NE(error_of(kBase + "sim: {a: {b: 1, b: 2}}\n").find("key 'sim.a.b': key given twice"), std::string::npos);
}

// Tests that NaN, infinities and absurd durations are refused for every number, with the key named.
TEST(YamlLimits, NonFiniteAndAbsurdNumbersAreRefused) {
  for (const char* v : {".nan", ".inf", "-.inf", ".NaN"}) {
    std::string e = error_of(kBase + "game: {production_s: " + v + "}\n");
    EXPECT_NE(e.find("key 'game.production_s': expected a finite number"), std::string::npos) << v << ": " << e;
  }
  EXPECT_NE(error_of(kBase + "game: {production_s: 1e12}\n").find("game.production_s"), std::string::npos);
  EXPECT_NE(error_of(kBase + "game: {production_s: 86000, overtime_s: 1000}\n").find("at most 86400"), std::string::npos);
  EXPECT_NE(error_of(kBase + "bus: {dead_timeout_s: 1e6}\n").find("bus.dead_timeout_s"), std::string::npos);
  EXPECT_EQ(yaml_number_problem("loss", 0.5), "");
  EXPECT_NE(yaml_number_problem("loss", 1.5), "");
  EXPECT_NE(yaml_number_problem("delay_rate", -0.1), "");
  EXPECT_NE(yaml_number_problem("p", 2), "");
  EXPECT_NE(yaml_number_problem("stuck_p", std::nan("")), "");
  EXPECT_NE(yaml_number_problem("at_s", 1e7), "");
  EXPECT_EQ(yaml_number_problem("x", 1e8), "");
  EXPECT_NE(yaml_number_problem("x", 1e10), "");
}

// Tests that a scenario name that could leave runs/ is refused.
TEST(Scenario, RunNameIsValidated) {
  for (const char* n : {"../../../x", "a/b", "..", "x..y"}) {
    std::string e = error_of(kBase + "name: '" + n + "'\n");
    EXPECT_NE(e.find("key 'name'"), std::string::npos) << n << ": " << e;
  }
  EXPECT_EQ(run_name_problem("default"), "");
  EXPECT_EQ(run_name_problem("it's a game $(x)"), "");  // odd but harmless: no separator, no ..
  EXPECT_NE(run_name_problem(std::string("a\nb")), "");
}

// Tests the one reader of a seed given as text (rcll-bench's and the node programs' --seed):
// 0 .. 2^63-1 in decimal, never clamped, never read as hex or with a sign.
TEST(Scenario, SeedTextIsReadWhole) {
  long long s = -1;
  EXPECT_EQ(seed_text_problem("0", s), "");
  EXPECT_EQ(s, 0);
  EXPECT_EQ(seed_text_problem("9223372036854775807", s), "");
  EXPECT_EQ(s, 9223372036854775807LL);
  for (const char* bad : {"", "1x", "0x10", "+5", " 5", "5 ", "1e3", "abc"})
    EXPECT_EQ(seed_text_problem(bad, s), "expected an integer 0..9223372036854775807") << "'" << bad << "'";
  for (const char* far : {"-1", "9223372036854775808", "99999999999999999999"})
    EXPECT_EQ(seed_text_problem(far, s), "out of range (expected 0..9223372036854775807)") << far;
}

// Tests that restarts must name an agent of the game, at a time inside the game.
TEST(Scenario, RestartsAreValidatedAgainstTheTeams) {
  std::string e = error_of(kBase + "restarts: [{node: agent-magenta-1, kill_at_s: 10}]\n");
  EXPECT_NE(e.find("key 'restarts[0].node': agent 'agent-magenta-1' is not in the game (team magenta has 0 robots)"),
            std::string::npos) << e;
  std::string two = "teams: {cyan: {name: A, robots: 2}}\nfield: {machines: {C-BS: {zone: C_Z44, rotation: 90}}}\n";
  EXPECT_NE(error_of(two + "restarts: [{node: agent-cyan-3, kill_at_s: 10}]\n").find("not in the game"), std::string::npos);
  EXPECT_EQ(error_of(two + "restarts: [{node: agent-cyan-2, kill_at_s: 10}]\n"), "");
  EXPECT_NE(error_of(kBase + "restarts: [{node: agent-cyan-1, kill_at_s: 99999}]\n").find("inside the game"),
            std::string::npos);
}

// Tests that expect: is read strictly: known checks are kept, anything else is refused.
TEST(Scenario, ExpectSectionIsReadStrictly) {
  Scenario s = load_scenario_string(kBase + "expect: {min_score: {cyan: 50}, min_deliveries: {cyan: 1}}\n", "s.yaml", "");
  EXPECT_EQ(s.expectations.min_score[0], 50);
  EXPECT_EQ(s.expectations.min_deliveries[0], 1);
  EXPECT_EQ(s.expectations.max_score[0], -1);
  EXPECT_TRUE(s.expectations.any());
  EXPECT_NE(error_of(kBase + "expect: {score: 10}\n").find("key 'expect.score': unknown key"), std::string::npos);
  EXPECT_NE(error_of(kBase + "expect: {min_score: {magenta: 1}}\n").find("does not play"), std::string::npos);
  EXPECT_NE(error_of(kBase + "expect: {min_score: {cyan: 9}, max_score: {cyan: 5}}\n").find("max_score >= min_score"),
            std::string::npos);
  EXPECT_NE(error_of(kBase + "expect: {audit_ok: false}\n").find("expect.audit_ok"), std::string::npos);
  EXPECT_NE(error_of(kBase + "expect: [1]\n").find("expected a mapping"), std::string::npos);
}

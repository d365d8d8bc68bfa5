// Tests that the PDDL reader is bounded: nesting depth and file size/kind.
#include <gtest/gtest.h>

#include <string>

#include "agent/pddl/pddl_domain.h"
#include "domain/error.h"
#include "tests/common/refusal.h"

using namespace rcll::agent::pddl;

namespace {
std::string error_of(const std::string& text) {
  return rcll_test::refusal_of([&] { parse_domain(text, "deep.pddl"); });
}
}  // namespace

// Tests that 50,000 nested (and is an error naming the place, not a stack overflow.
TEST(PddlLimits, DeepNestingIsAnError) {
  std::string t = "(define (domain d) (:predicates (p)) (:action a :parameters () :precondition ";
  for (int i = 0; i < 50000; ++i) t += "(and ";
  std::string e = error_of(t);
  EXPECT_NE(e.find("deep.pddl:1:"), std::string::npos) << e.substr(0, 200);
  EXPECT_NE(e.find("nested deeper than 100 levels"), std::string::npos) << e.substr(0, 200);
  // a long flat list is fine (only depth is bounded)
  std::string flat = "(define (domain d) (:predicates (p)) (:action a :parameters () :precondition (and";
  for (int i = 0; i < 20000; ++i) flat += " (p)";
  EXPECT_EQ(error_of(flat + ") :effect (p)))"), "");
}

// Tests that /dev/zero as a domain file is refused at once.
TEST(PddlLimits, DevZeroIsRefused) {
  try {
    load_domain("/dev/zero");
    FAIL();
  } catch (const rcll::domain::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero: cannot read PDDL domain file: not a regular file"), std::string::npos)
        << e.what();
  }
}

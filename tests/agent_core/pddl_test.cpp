#include <gtest/gtest.h>

#include <string>

#include "agent/pddl/action_model.h"
#include "agent/pddl/pddl_domain.h"
#include "domain/error.h"

using namespace rcll::agent::pddl;
using rcll::domain::InputError;

namespace {

const char* kMini = R"((define (domain mini)
  (:requirements :strips :typing)
  (:types robot location - object mps - location)
  (:constants INPUT OUTPUT - object BS - mps)
  (:predicates (at ?r - robot ?l - location) (free ?l - location) (broken ?m - mps))
  (:action go
    :parameters (?r - robot ?from ?to - location)
    :precondition (and (at ?r ?from) (free ?to) (not (= ?from ?to)) (or (not (broken ?to)) (= ?to BS)))
    :effect (and (not (at ?r ?from)) (at ?r ?to) (not (free ?to)) (free ?from)
                 (when (broken ?to) (not (free ?from))))))
)";

// Returns the message of the InputError thrown by parsing `text`, or "" if none.
std::string parse_error(const std::string& text) {
  try {
    parse_domain(text, "t.pddl");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

State mini_state() {
  State s;
  s.add_object("R1", "robot");
  s.add_object("A", "location");
  s.add_object("M", "mps");
  s.add("at(R1,A)");
  s.add("free(M)");
  return s;
}

}  // namespace

// Tests that the shipped RCLL domain parses and has the operators of the digest.
TEST(PddlDomain, ParsesShippedRcllDomain) {
  Domain d = load_domain(rcll_domain_path());
  EXPECT_EQ(d.name, "rcll-production");
  for (const char* a : {"move", "enter-field", "go-wait", "wait", "wp-get", "wp-get-shelf", "wp-put", "wp-put-slide-cc",
                        "wp-discard", "prepare-bs", "prepare-rs", "prepare-cs", "prepare-ds", "prepare-ss", "bs-dispense",
                        "cs-mount-cap", "cs-retrieve-cap", "rs-mount-ring1", "rs-mount-ring2", "rs-mount-ring3",
                        "fulfill-order-c0", "fulfill-order-c1", "fulfill-order-c2", "fulfill-order-c3", "lock", "unlock",
                        "location-lock", "location-unlock", "reset-mps", "spawn-wp", "refill-shelf", "ss-store-wp",
                        "ss-retrieve-c0", "request-cs-mount-cap", "request-cs-retrieve-cap", "request-rs-mount-ring",
                        "expire-locks"})
    EXPECT_NE(d.action(a), nullptr) << a;
  EXPECT_TRUE(d.is_subtype("cap-carrier", "workpiece"));
  EXPECT_TRUE(d.is_subtype("mps", "location"));
  EXPECT_FALSE(d.is_subtype("location", "mps"));
  EXPECT_EQ(d.constants.at("INPUT"), "mps-side");
}

// Tests that a small domain's sections are read as written.
TEST(PddlDomain, ParsesSections) {
  Domain d = parse_domain(kMini, "mini.pddl");
  EXPECT_EQ(d.name, "mini");
  EXPECT_EQ(d.requirements, (std::vector<std::string>{":strips", ":typing"}));
  EXPECT_EQ(d.type_parent.at("mps"), "location");
  EXPECT_EQ(d.constants.at("BS"), "mps");
  ASSERT_EQ(d.predicates.at("at").params.size(), 2u);
  const ActionDecl* go = d.action("go");
  ASSERT_NE(go, nullptr);
  EXPECT_EQ(go->params.size(), 3u);
  EXPECT_EQ(go->params[1].type, "location");
  EXPECT_EQ(go->precondition.children.size(), 4u);
  EXPECT_EQ(go->effects.size(), 5u);
  EXPECT_TRUE(go->effects[4].conditional);
}

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "agent/pddl/action_model.h"
#include "agent/pddl/pddl_domain.h"
#include "domain/error.h"
#include "tests/common/refusal.h"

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
  return rcll_test::refusal_of([&] { parse_domain(text, "t.pddl"); });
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

// Tests that comments (even with parentheses) are skipped and keywords are case-insensitive.
TEST(PddlDomain, SkipsCommentsAndIgnoresKeywordCase) {
  Domain d = parse_domain("; header (with parens\n(DEFINE (Domain x) ; trailing )\n (:PREDICATES (p)) ; more\n)\n", "c.pddl");
  EXPECT_EQ(d.name, "x");
  EXPECT_EQ(d.predicates.count("p"), 1u);
}

// Tests that an unclosed list reports the end of file and where the list opened.
TEST(PddlErrors, UnclosedParenthesis) {
  EXPECT_EQ(parse_error("(define (domain x)\n  (:types a)\n"),
            "t.pddl:3:1: expected ')' to close the '(' at line 1, column 1, found end of file");
}

// Tests that a stray closing parenthesis is reported at its position.
TEST(PddlErrors, StrayClosingParenthesis) {
  EXPECT_EQ(parse_error(")"), "t.pddl:1:1: unexpected ')'");
  EXPECT_EQ(parse_error("(define (domain x))\n  )"), "t.pddl:2:3: expected end of file after the domain definition");
}

// Tests that an empty file and a non-define document are rejected.
TEST(PddlErrors, NotADefine) {
  EXPECT_EQ(parse_error("  ; nothing\n"), "t.pddl:2:1: expected '(define (domain ...) ...)', found end of file");
  EXPECT_EQ(parse_error("\n(domain x)"), "t.pddl:2:1: expected '(define (domain NAME) ...)'");
  EXPECT_EQ(parse_error("(define (problem x))"), "t.pddl:1:9: expected '(domain NAME)'");
}

// Tests that an unknown section keyword is reported with its name.
TEST(PddlErrors, UnknownSection) {
  EXPECT_EQ(parse_error("(define (domain x)\n  (:objects a))"),
            "t.pddl:2:4: expected one of :requirements, :types, :constants, :predicates, :action; found ':objects'");
  EXPECT_EQ(parse_error("(define (domain x)\n  (:requirements typing))"),
            "t.pddl:2:18: expected a requirement like ':typing'");
}

// Tests that an undeclared parent type (the original's `side`) is reported at the type name.
TEST(PddlErrors, UnknownType) {
  EXPECT_EQ(parse_error("(define (domain x)\n (:types a - side))"),
            "t.pddl:2:14: expected a declared type, found unknown type 'side'");
  EXPECT_EQ(parse_error("(define (domain x)\n (:types mps)\n (:action location-lock\n  :parameters (?m - mps ?s - side)))"),
            "t.pddl:4:30: expected a declared type, found unknown type 'side'");
  EXPECT_EQ(parse_error("(define (domain x)\n (:types a b - a a))"), "t.pddl:2:18: expected each type once, 'a' repeats");
  EXPECT_EQ(parse_error("(define (domain x)\n (:types a -))"), "t.pddl:2:12: expected a type name after '-'");
}

// Tests that predicates used in formulas must be declared with the right arity.
TEST(PddlErrors, UnknownPredicateAndArity) {
  const std::string head =
      "(define (domain x)\n (:types mps st)\n (:constants BROKEN - st)\n (:predicates (mps-state ?m - mps ?s - st))\n";
  EXPECT_EQ(parse_error(head + " (:action a :parameters (?m - mps)\n  :precondition (and (mps-stat ?m BROKEN))))"),
            "t.pddl:6:23: expected a declared predicate, found unknown predicate 'mps-stat'");
  // the malformed precondition of the original wp-put-slide-cc
  EXPECT_EQ(parse_error(head + " (:action a :parameters (?m - mps)\n  :precondition (not (mps-state BROKEN))))"),
            "t.pddl:6:22: expected 2 argument(s) for predicate 'mps-state', found 1");
  EXPECT_EQ(parse_error(head + " (:action a :parameters (?m - mps)\n  :precondition (not (mps-state ?m BROKEN) (and))))"),
            "t.pddl:6:17: expected exactly one formula in '(not ...)'");
}

// Tests that names in formulas must be constants or bound parameters (the original's `wp`, `?r`).
TEST(PddlErrors, UnknownConstantAndUnboundVariable) {
  const std::string head =
      "(define (domain x)\n (:types wp robot)\n (:predicates (spawned ?w - wp ?r - robot))\n";
  EXPECT_EQ(parse_error(head + " (:action spawn :parameters (?w - wp ?r - robot)\n  :effect (spawned wp ?r)))"),
            "t.pddl:5:20: expected a declared constant or a variable, found unknown name 'wp'");
  EXPECT_EQ(parse_error(head + " (:action get :parameters (?w - wp)\n  :precondition (spawned ?w ?r)))"),
            "t.pddl:5:29: expected a parameter of action 'get', found unbound variable '?r'");
}

// Tests that argument types are checked against the predicate declaration.
TEST(PddlErrors, ArgumentTypeMismatch) {
  EXPECT_EQ(parse_error("(define (domain x)\n (:types robot mps)\n (:predicates (at ?r - robot))\n"
                        " (:action a :parameters (?m - mps)\n  :precondition (at ?m)))"),
            "t.pddl:5:21: expected argument 1 of 'at' to be a robot, found '?m' of type mps");
}

// Tests the structural errors of actions: duplicates, keys, parameters, effects.
TEST(PddlErrors, ActionStructure) {
  const std::string head = "(define (domain x)\n (:types robot)\n (:predicates (p ?r - robot) (q))\n";
  EXPECT_EQ(parse_error(head + " (:action a :parameters ())\n (:action a :parameters ()))"),
            "t.pddl:5:11: expected each action once, 'a' repeats");
  EXPECT_EQ(parse_error(head + " (:action a :pre (q)))"),
            "t.pddl:4:13: expected :parameters, :precondition or :effect, found ':pre'");
  EXPECT_EQ(parse_error(head + " (:action a :parameters (r - robot)))"),
            "t.pddl:4:26: expected a variable '?name', found 'r'");
  EXPECT_EQ(parse_error(head + " (:action a :parameters (?r ?r - robot)))"),
            "t.pddl:4:29: expected distinct parameter names, '?r' repeats");
  EXPECT_EQ(parse_error(head + " (:action a :parameters ()\n  :effect (or (q))))"),
            "t.pddl:5:12: expected an atom in an effect, found 'or'");
  EXPECT_EQ(parse_error(head + " (:action a :parameters ()\n  :effect (not (not (q)))))"),
            "t.pddl:5:17: expected an atom inside '(not ...)' in an effect, found 'not'");
  EXPECT_EQ(parse_error(head + " (:action a :parameters ()\n  :precondition (forall (?r - robot) (p ?r))))"),
            "t.pddl:5:18: expected and/or/not/imply/= or a predicate; 'forall' is not supported in formulas");
  EXPECT_EQ(parse_error(head + " (:action a :parameters ()\n  :effect))"), "t.pddl:5:3: expected a value after :effect");
}

// Tests that an unreadable file is an InputError naming the path.
TEST(PddlErrors, MissingFile) {
  try {
    load_domain("/nonexistent/x.pddl");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/x.pddl: cannot open PDDL domain file: No such file or directory");
  }
}

// Tests that atom keys round-trip and the PDDL syntax is accepted.
TEST(PddlState, AtomKeys) {
  Atom a{"wp-at", {"WP1", "C-CS1", "OUTPUT"}};
  EXPECT_EQ(a.key(), "wp-at(WP1,C-CS1,OUTPUT)");
  EXPECT_EQ(*Atom::parse("wp-at(WP1, C-CS1,OUTPUT)"), a);
  EXPECT_EQ(*Atom::parse("(wp-at WP1 C-CS1 OUTPUT)"), a);
  EXPECT_EQ(Atom::parse("self")->key(), "self");
  EXPECT_FALSE(Atom::parse("wp-at(WP1,"));
  EXPECT_FALSE(Atom::parse("wp-at(,X)"));
  EXPECT_FALSE(Atom::parse(""));
}

// Tests that an action is executable when its precondition holds and typing fits.
TEST(PddlModel, ExecutableWhenPreconditionHolds) {
  ActionModel m(parse_domain(kMini));
  State s = mini_state();
  Check c = m.check(m.ground("go", {"R1", "A", "M"}), s);
  EXPECT_TRUE(c.ok);
  EXPECT_TRUE(c.unmet.empty());
}

// Tests that positive, negative, disjunctive and equality preconditions are reported when unmet.
TEST(PddlModel, UnmetPreconditionsAreListed) {
  ActionModel m(parse_domain(kMini));
  State s = mini_state();
  s.add("broken(M)");
  s.remove("free(M)");
  Check c = m.check(m.ground("go", {"R1", "A", "M"}), s);
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(c.unmet, (std::vector<std::string>{"free(M)", "(or !broken(M) (= M BS))"}));
  // equality: going to where one is
  s.add("free(A)");
  c = m.check(m.ground("go", {"R1", "A", "A"}), s);
  EXPECT_EQ(c.unmet, (std::vector<std::string>{"(not (= A A))"}));
  // the disjunct with the constant: BS may be broken
  s.add("free(BS)");
  s.add("broken(BS)");
  EXPECT_TRUE(m.executable(m.ground("go", {"R1", "A", "BS"}), s));
}

// Tests that arguments are type-checked against parameters (subtypes allowed, unknowns per config).
TEST(PddlModel, Typing) {
  ActionModel strict(parse_domain(kMini));
  State s = mini_state();
  Check c = strict.check(strict.ground("go", {"A", "A", "M"}), s);
  EXPECT_EQ(c.unmet, (std::vector<std::string>{"argument 1 'A' of go is a location, expected robot", "at(A,A)"}));
  // M is an mps, a subtype of location: fine as ?from or ?to
  EXPECT_EQ(strict.type_of("M", s), "mps");
  EXPECT_EQ(strict.type_of("BS", s), "mps");  // a constant
  s.add("at(R2,A)");
  c = strict.check(strict.ground("go", {"R2", "A", "M"}), s);
  EXPECT_EQ(c.unmet, (std::vector<std::string>{"argument 1 'R2' of go is an unknown object"}));
  ModelConfig lenient;
  lenient.strict_objects = false;
  ActionModel loose(parse_domain(kMini), lenient);
  EXPECT_TRUE(loose.executable(loose.ground("go", {"R2", "A", "M"}), s));
}

// Tests that grounding rejects unknown actions and wrong arities.
TEST(PddlModel, GroundingErrors) {
  ActionModel m(parse_domain(kMini));
  EXPECT_THROW(m.ground("fly", {}), std::invalid_argument);
  EXPECT_THROW(m.ground("go", {"R1"}), std::invalid_argument);
  EXPECT_EQ(m.ground("go", {"R1", "A", "M"}).str(), "go(R1,A,M)");
}

// Tests that effects delete before they add, and conditional effects follow the pre-state.
TEST(PddlModel, EffectsAndConditionalEffects) {
  ActionModel m(parse_domain(kMini));
  State s = mini_state();
  GroundAction g = m.ground("go", {"R1", "A", "M"});
  Effects e = m.effects(g, s);
  EXPECT_EQ(e.add, (std::vector<Atom>{*Atom::parse("at(R1,M)"), *Atom::parse("free(A)")}));
  EXPECT_EQ(e.del, (std::vector<Atom>{*Atom::parse("at(R1,A)"), *Atom::parse("free(M)")}));
  EXPECT_TRUE(m.execute(g, s));
  EXPECT_TRUE(s.holds("at(R1,M)"));
  EXPECT_FALSE(s.holds("at(R1,A)"));
  EXPECT_TRUE(s.holds("free(A)"));
  EXPECT_FALSE(s.holds("free(M)"));
  // not executable: state unchanged
  State before = s;
  EXPECT_FALSE(m.execute(m.ground("go", {"R1", "A", "M"}), s));
  EXPECT_EQ(s.atoms, before.atoms);
  // conditional effect fires on a broken BS: it deletes free(A) but the plain effect adds it
  State t = mini_state();
  t.add("free(BS)");
  t.add("broken(BS)");
  Effects f = m.effects(m.ground("go", {"R1", "A", "BS"}), t);
  EXPECT_NE(std::find(f.del.begin(), f.del.end(), *Atom::parse("free(A)")), f.del.end());
  m.apply(f, t);
  EXPECT_TRUE(t.holds("free(A)"));  // add wins
}

namespace {

ActionModel rcll_model() { return ActionModel(load_domain(rcll_domain_path()), rcll_model_config()); }

State rcll_state() {
  State s;
  for (auto [n, t] : std::vector<std::pair<const char*, const char*>>{
           {"R-1", "robot"}, {"C-BS", "mps"}, {"C-CS1", "mps"}, {"C-RS1", "mps"}, {"C-DS", "mps"},
           {"WP1", "workpiece"}, {"CC1", "cap-carrier"}, {"O1", "order"}, {"WAIT-C-BS-OUTPUT", "waitpoint"}})
    s.add_object(n, t);
  for (const char* k : {"self(R-1)", "can-hold(R-1)", "mps-type(C-BS,BS)", "mps-type(C-CS1,CS)", "mps-type(C-RS1,RS)",
                        "mps-type(C-DS,DS)", "mps-state(C-BS,IDLE)", "mps-state(C-RS1,IDLE)", "mps-side-free(C-BS,INPUT)",
                        "mps-side-free(C-BS,OUTPUT)", "rs-filled-with(C-RS1,ZERO)", "rs-inc(ZERO,ONE)",
                        "rs-sub(ONE,ZERO,ONE)", "rs-sub(ONE,ONE,ZERO)"})
    s.add(k);
  return s;
}

}  // namespace

// Tests that effects on sensed predicates (mps-state) are held, not applied.
TEST(PddlRcll, PrepareBsHoldsSensedMachineState) {
  ActionModel m = rcll_model();
  State s = rcll_state();
  GroundAction p = m.ground("prepare-bs", {"R-1", "C-BS", "OUTPUT", "BASE_RED"});
  EXPECT_EQ(m.check(p, s).unmet, (std::vector<std::string>{"locked(C-BS)"}));
  ASSERT_TRUE(m.execute(m.ground("lock", {"C-BS"}), s));
  ASSERT_TRUE(m.executable(p, s));
  Effects e = m.effects(p, s);
  EXPECT_EQ(e.add, (std::vector<Atom>{*Atom::parse("bs-prepared-color(C-BS,BASE_RED)"),
                                      *Atom::parse("bs-prepared-side(C-BS,OUTPUT)")}));
  ASSERT_EQ(e.sensed.size(), 2u);
  EXPECT_EQ(e.sensed[0].str(), "!mps-state(C-BS,IDLE)");
  EXPECT_EQ(e.sensed[1].str(), "mps-state(C-BS,READY-AT-OUTPUT)");
  State held = s;
  m.apply(e, held);
  EXPECT_TRUE(held.holds("mps-state(C-BS,IDLE)"));
  m.apply(e, s, /*include_sensed=*/true);
  EXPECT_TRUE(s.holds("mps-state(C-BS,READY-AT-OUTPUT)"));
  EXPECT_FALSE(s.holds("mps-state(C-BS,IDLE)"));
  EXPECT_FALSE(m.waits_for_sensed("prepare-bs"));
  EXPECT_TRUE(m.waits_for_sensed("location-lock"));
  EXPECT_TRUE(m.is_exogenous("bs-dispense"));
  EXPECT_TRUE(m.is_sensed("location-locked"));
}

// Tests the get-base sequence of the digest: dispense (exogenous), get with the when-effect.
TEST(PddlRcll, GetBaseSequence) {
  ActionModel m = rcll_model();
  State s = rcll_state();
  for (const char* k : {"locked(C-BS)", "mps-state(C-BS,READY-AT-OUTPUT)", "bs-prepared-color(C-BS,BASE_RED)",
                        "bs-prepared-side(C-BS,OUTPUT)", "wp-base-color(WP1,BASE_NONE)", "wp-unused(WP1)",
                        "wp-spawned-for(WP1,R-1)", "at(R-1,C-BS,OUTPUT)"})
    s.add(k);
  s.remove("mps-state(C-BS,IDLE)");
  ASSERT_TRUE(m.execute(m.ground("bs-dispense", {"R-1", "C-BS", "OUTPUT", "WP1", "BASE_RED"}), s));
  EXPECT_TRUE(s.holds("wp-at(WP1,C-BS,OUTPUT)"));
  EXPECT_TRUE(s.holds("wp-base-color(WP1,BASE_RED)"));
  EXPECT_FALSE(s.holds("wp-spawned-for(WP1,R-1)"));
  EXPECT_FALSE(s.holds("mps-side-free(C-BS,OUTPUT)"));
  GroundAction get = m.ground("wp-get", {"R-1", "WP1", "C-BS", "OUTPUT"});
  Effects e = m.effects(get, s);
  ASSERT_EQ(e.sensed.size(), 2u);  // READY-AT-OUTPUT -> IDLE
  EXPECT_EQ(e.sensed[0].str(), "mps-state(C-BS,IDLE)");  // sorted by atom
  EXPECT_EQ(e.sensed[1].str(), "!mps-state(C-BS,READY-AT-OUTPUT)");
  ASSERT_TRUE(m.execute(get, s));
  EXPECT_TRUE(s.holds("holding(R-1,WP1)"));
  EXPECT_FALSE(s.holds("can-hold(R-1)"));
  EXPECT_TRUE(s.holds("mps-side-free(C-BS,OUTPUT)"));
  // a second get is not executable: not holding-capable, wp gone
  EXPECT_EQ(m.check(get, s).unmet, (std::vector<std::string>{"can-hold(R-1)", "wp-at(WP1,C-BS,OUTPUT)"}));
  // nothing is taken from a machine that is not READY-AT-OUTPUT (the fixed precondition)
  State t = rcll_state();
  t.add("at(R-1,C-BS,INPUT)");
  t.add("wp-at(WP1,C-BS,INPUT)");
  t.add("wp-usable(WP1)");
  EXPECT_EQ(m.check(m.ground("wp-get", {"R-1", "WP1", "C-BS", "INPUT"}), t).unmet,
            (std::vector<std::string>{"mps-state(C-BS,READY-AT-OUTPUT)"}));
}

// Tests the fixed wp-put-slide-cc: a broken RS refuses bases; the count goes up by one.
TEST(PddlRcll, SlideRefusesBrokenRingStation) {
  ActionModel m = rcll_model();
  State s = rcll_state();
  s.add("at(R-1,C-RS1,INPUT)");
  s.add("holding(R-1,CC1)");
  s.add("wp-usable(CC1)");
  s.remove("can-hold(R-1)");
  GroundAction g = m.ground("wp-put-slide-cc", {"R-1", "CC1", "C-RS1", "ZERO", "ONE"});
  s.add("mps-state(C-RS1,BROKEN)");
  EXPECT_EQ(m.check(g, s).unmet, (std::vector<std::string>{"!mps-state(C-RS1,BROKEN)"}));
  s.remove("mps-state(C-RS1,BROKEN)");
  ASSERT_TRUE(m.execute(g, s));
  EXPECT_TRUE(s.holds("rs-filled-with(C-RS1,ONE)"));
  EXPECT_FALSE(s.holds("rs-filled-with(C-RS1,ZERO)"));
  EXPECT_FALSE(s.holds("wp-usable(CC1)"));
  EXPECT_TRUE(s.holds("can-hold(R-1)"));
  // the wrong count is rejected
  EXPECT_FALSE(m.executable(m.ground("wp-put-slide-cc", {"R-1", "CC1", "C-RS1", "ONE", "TWO"}), s));
}

// Tests a ring mount that costs nothing: filled-with stays (delete and add of the same atom).
TEST(PddlRcll, FreeRingKeepsBaseCount) {
  ActionModel m = rcll_model();
  State s = rcll_state();
  for (const char* k : {"locked(C-RS1)", "mps-state(C-RS1,PROCESSING)", "wp-at(WP1,C-RS1,INPUT)",
                        "mps-side-free(C-RS1,OUTPUT)", "wp-ring1-color(WP1,RING_NONE)", "wp-cap-color(WP1,CAP_NONE)",
                        "rs-prepared-color(C-RS1,RING_BLUE)", "rs-ring-spec(C-RS1,RING_BLUE,ZERO)",
                        "rs-filled-with(C-RS1,ONE)"})
    s.add(k);
  s.remove("rs-filled-with(C-RS1,ZERO)");
  s.remove("mps-state(C-RS1,IDLE)");
  GroundAction g = m.ground("rs-mount-ring1", {"C-RS1", "WP1", "RING_BLUE", "ONE", "ONE", "ZERO"});
  ASSERT_TRUE(m.execute(g, s));
  EXPECT_TRUE(s.holds("rs-filled-with(C-RS1,ONE)"));
  EXPECT_TRUE(s.holds("wp-ring1-color(WP1,RING_BLUE)"));
  EXPECT_TRUE(s.holds("wp-at(WP1,C-RS1,OUTPUT)"));
  EXPECT_TRUE(s.holds("mps-side-free(C-RS1,INPUT)"));
}

// Tests that location-lock's effect is sensed and the fixed mps-side typing applies.
TEST(PddlRcll, LocationLockIsSensed) {
  ActionModel m = rcll_model();
  State s = rcll_state();
  GroundAction g = m.ground("location-lock", {"C-BS", "INPUT"});
  Effects e = m.effects(g, s);
  EXPECT_TRUE(e.add.empty());
  ASSERT_EQ(e.sensed.size(), 1u);
  EXPECT_EQ(e.sensed[0].str(), "location-locked(C-BS,INPUT)");
  EXPECT_EQ(m.check(m.ground("location-lock", {"C-BS", "R-1"}), s).unmet,
            (std::vector<std::string>{"argument 2 'R-1' of location-lock is a robot, expected mps-side"}));
}

// Tests that sensed effects count as confirmed only once the state shows them.
TEST(PddlRcll, SensedEffectsConfirmedByObservation) {
  ActionModel m = rcll_model();
  State s = rcll_state();
  s.add("locked(C-BS)");
  Effects e = m.effects(m.ground("prepare-bs", {"R-1", "C-BS", "INPUT", "BASE_BLACK"}), s);
  m.apply(e, s);
  EXPECT_EQ(m.unconfirmed(e, s).size(), 2u);
  s.add("mps-state(C-BS,READY-AT-OUTPUT)");  // the refbox reports the new state ...
  ASSERT_EQ(m.unconfirmed(e, s).size(), 1u);
  EXPECT_EQ(m.unconfirmed(e, s)[0].str(), "!mps-state(C-BS,IDLE)");
  s.remove("mps-state(C-BS,IDLE)");  // ... which replaces the old one
  EXPECT_TRUE(m.unconfirmed(e, s).empty());
}

// Tests imply in preconditions and nested conditional effects.
TEST(PddlModel, ImplyAndNestedWhen) {
  ActionModel m(parse_domain(R"P((define (domain d)
    (:predicates (a) (b) (c) (d))
    (:action x :parameters ()
      :precondition (imply (a) (b))
      :effect (when (c) (and (d) (when (a) (not (c)))))))
)P"));
  State s;
  EXPECT_TRUE(m.executable(m.ground("x", {}), s));
  s.add("a");
  EXPECT_EQ(m.check(m.ground("x", {}), s).unmet, (std::vector<std::string>{"(imply a b)"}));
  s.add("b");
  s.add("c");
  ASSERT_TRUE(m.execute(m.ground("x", {}), s));
  EXPECT_TRUE(s.holds("d"));
  EXPECT_FALSE(s.holds("c"));
}

// Tests grounding by parameter names, and its errors.
TEST(PddlModel, GroundByName) {
  ActionModel m = rcll_model();
  GroundAction g = m.ground_named("wp-put", {{"r", "R-1"}, {"wp", "WP1"}, {"m", "C-CS1"}});
  EXPECT_EQ(g.str(), "wp-put(R-1,WP1,C-CS1)");
  try {
    m.ground_named("wp-put", {{"r", "R-1"}, {"m", "C-CS1"}, {"side", "INPUT"}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "action 'wp-put': missing parameter(s) wp; unknown parameter(s) side");
  }
}

// Tests that the shared facts are the PDDL domain's atoms (agent/fact_pddl.h) and that the
// projection is a selection of them plus the closed world (agent/pddl_bridge.h).
#include <gtest/gtest.h>

#include <algorithm>

#include "agent/action.h"
#include "agent/executive.h"
#include "agent/fact_pddl.h"
#include "agent/pddl_bridge.h"
#include "fact_helper.h"
#include "fake_world.h"

namespace rcll::agent {
namespace {

using test::F;
using Keys = std::vector<std::string>;

// Tests that each shared fact of the domain is its atom, with the same text, and that the
// atom parses back into the same fact; the executive's bookkeeping has no atom.
TEST(FactPddl, SharedFactsAreTheDomainsAtoms) {
  for (const char* k : {"wp-usable(WP-1)", "wp-base-color(WP-1,BASE_SILVER)", "wp-ring2-color(WP-1,RING_BLUE)",
                        "wp-cap-color(WP-1,CAP_GREY)", "wp-at(WP-1,C-RS1,INPUT)", "holding(R-2,WP-1)",
                        "wp-spawned-for(WP-9,R-1)", "cs-buffered(C-CS1,CAP_BLACK)", "rs-filled-with(C-RS2,TWO)",
                        "spot-free(C-CS2,RIGHT)"}) {
    const Fact f = F(k);
    EXPECT_TRUE(in_domain(f.pred)) << k;
    const auto a = domain_atom(f);
    ASSERT_TRUE(a) << k;
    EXPECT_EQ(a->key(), k);
    EXPECT_EQ(fact_of_atom(*a), std::optional<Fact>(f)) << k;
  }
  for (const char* k : {"wp-order(WP-1,3)", "mps-handling(C-RS1,RING,2,WP-3,1,0)", "reset-mps(C-CS1)", "keep-free(C-RS1)",
                        "delivered(3,1)", "explored(C-BS,23,90)"}) {
    EXPECT_FALSE(domain_atom(F(k))) << k;
    EXPECT_FALSE(in_domain(F(k).pred)) << k;
  }
  // atoms that are not shared facts: the robot's own, sensed, closed world, a goal's private
  for (const char* k : {"can-hold(R-1)", "mps-state(C-BS,IDLE)", "wp-unused(WP-1)", "bs-prepared-color(C-BS,BASE_RED)"})
    EXPECT_FALSE(fact_of_atom(*pddl::Atom::parse(k))) << k;
  EXPECT_FALSE(fact_of_atom(pddl::Atom{"wp-at", {"W", "C-BS", "WAIT"}}));  // no machine side
  EXPECT_FALSE(fact_of_atom(pddl::Atom{"rs-filled-with", {"C-RS1", "NA"}}));
}

// Tests that every shared predicate of the domain group is a predicate of the shipped domain,
// with its arity and, for the typed arguments, the domain's constants of that type.
TEST(FactPddl, SharedPredicatesAreTheShippedDomains) {
  Executive ex{test::single_robot_config()};
  const auto& dom = ex.action_model().domain();
  int shared = 0;
  for (int i = 0; i < kPredCount; ++i) {
    const Pred p = static_cast<Pred>(i);
    if (!in_domain(p)) continue;
    ++shared;
    auto it = dom.predicates.find(to_string(p));
    ASSERT_NE(it, dom.predicates.end()) << to_string(p);
    ASSERT_EQ(static_cast<int>(it->second.params.size()), arity(p)) << to_string(p);
    for (int j = 0; j < arity(p); ++j) {
      const ArgKind k = arg_kind(p, j);
      if (k == ArgKind::Object || k == ArgKind::Int) continue;
      for (int v = 0; v < 5; ++v) {
        std::string name;
        try {
          name = constant_name(k, v);
        } catch (const std::invalid_argument&) {
          continue;  // no value (a Side has no 0) or past the last
        }
        auto c = dom.constants.find(name);
        ASSERT_NE(c, dom.constants.end()) << name;
        EXPECT_EQ(c->second, it->second.params[static_cast<std::size_t>(j)].type) << to_string(p) << " " << name;
      }
    }
  }
  EXPECT_EQ(shared, 12);
}

// Tests that a state's atoms read back as the facts about one object, the last counting.
TEST(FactPddl, StateFactsAboutAnObject) {
  pddl::State s;
  for (const char* k : {"wp-at(WP-1,C-RS1,INPUT)", "wp-at(WP-2,C-BS,OUTPUT)", "holding(R-1,WP-2)", "spot-free(C-CS2,LEFT)",
                        "spot-free(C-CS2,RIGHT)", "spot-free(C-CS1,MIDDLE)", "can-hold(R-2)"})
    s.atoms.insert(*pddl::Atom::parse(k));
  EXPECT_EQ(last_state_fact(s, Pred::WpAt, "WP-1"), std::optional<Fact>(F("wp-at(WP-1,C-RS1,INPUT)")));
  EXPECT_EQ(last_state_fact(s, Pred::Holding, "WP-2"), std::optional<Fact>(F("holding(R-1,WP-2)")));  // about the piece
  EXPECT_FALSE(last_state_fact(s, Pred::Holding, "R-1"));
  EXPECT_FALSE(last_state_fact(s, Pred::WpAt, "WP-3"));
  EXPECT_EQ(state_facts(s, Pred::SpotFree, "C-CS2"), (std::vector<Fact>{F("spot-free(C-CS2,LEFT)"), F("spot-free(C-CS2,RIGHT)")}));
  EXPECT_TRUE(state_facts(s, Pred::SpotFree, "C-CS3").empty());
}

// Tests that the typed values and the domain's constants map both ways.
TEST(FactPddl, ConstantsBothWays) {
  for (int c = 0; c <= 4; ++c) {
    EXPECT_EQ(constant_value(ArgKind::Base, pddl_base(c)), c);
    EXPECT_EQ(constant_value(ArgKind::Ring, pddl_ring(c)), c);
  }
  for (int c = 0; c <= 2; ++c) EXPECT_EQ(constant_value(ArgKind::Cap, pddl_cap(c)), c);
  for (int n = 0; n <= 3; ++n) EXPECT_EQ(constant_value(ArgKind::Count, pddl_num(n)), n);
  EXPECT_EQ(pddl_name(domain::CapColor::Grey), "CAP_GREY");
  EXPECT_EQ(pddl_spot(1), "MIDDLE");
  EXPECT_EQ(constant_value(ArgKind::Side, "OUTPUT"), static_cast<int>(domain::Side::Output));
  EXPECT_FALSE(constant_value(ArgKind::Side, "WAIT"));
  EXPECT_FALSE(constant_value(ArgKind::Base, "RED"));
  EXPECT_FALSE(constant_value(ArgKind::Count, "NA"));
  EXPECT_THROW(pddl_base(5), std::invalid_argument);
  EXPECT_THROW(pddl_cap(-1), std::invalid_argument);
  EXPECT_THROW(pddl_spot(3), std::invalid_argument);
}

// Tests that the projection is a selection: the atoms of a workpiece and a machine in the
// projected state are the readings of their facts, and facts about objects the action does not
// name (another workpiece, another machine) and the bookkeeping are left out.
TEST(FactPddl, ProjectionSelectsTheReadingsOfTheActionsObjects) {
  test::FakeWorld w;
  Executive ex{test::single_robot_config()};
  w.run(ex, 0.5);
  FactStore& wm = ex.mutable_state().wm;
  const Keys mine{"wp-usable(WP-1)", "wp-base-color(WP-1,BASE_BLACK)", "wp-ring1-color(WP-1,RING_BLUE)",
                  "wp-at(WP-1,C-CS1,INPUT)", "cs-buffered(C-CS1,CAP_GREY)"};
  for (const auto& k : mine) wm.assert_fact(F(k));
  for (const char* k : {"wp-usable(WP-2)", "wp-base-color(WP-2,BASE_RED)", "wp-at(WP-2,C-RS1,OUTPUT)",
                        "cs-buffered(C-CS2,CAP_BLACK)", "wp-order(WP-1,1)", "reset-mps(C-CS1)"})
    wm.assert_fact(F(k));
  Action a;
  a.name = "request-cs-mount-cap";
  a.params = {{"m", "C-CS1"}, {"wp", "WP-1"}, {"color", "2"}};
  const Ctx c = ex.ctx(w.now);
  const PddlView v = pddl_view(ex.action_model(), a, c, ex.locks(), {});
  for (const auto& k : mine) EXPECT_TRUE(v.state.holds(*domain_atom(F(k)))) << k;
  // the closed world: the colours WP-1 has no atom of
  for (const char* k : {"wp-ring2-color(WP-1,RING_NONE)", "wp-ring3-color(WP-1,RING_NONE)", "wp-cap-color(WP-1,CAP_NONE)"})
    EXPECT_TRUE(v.state.holds(k)) << k;
  for (const auto& atom : v.state.atoms) {
    EXPECT_EQ(std::find(atom.args.begin(), atom.args.end(), "WP-2"), atom.args.end()) << atom.key();
    EXPECT_EQ(std::find(atom.args.begin(), atom.args.end(), "C-CS2"), atom.args.end()) << atom.key();
  }
  EXPECT_FALSE(v.state.holds("mps-side-free(C-CS1,INPUT)"));  // the closed world's reading of wp-at
  EXPECT_TRUE(v.state.holds("cs-can-perform(C-CS1,MOUNT_CAP)"));
}

}  // namespace
}  // namespace rcll::agent

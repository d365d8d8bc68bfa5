// Tests of the shared facts' reading in the PDDL domain (agent/fact_pddl.h) and of the
// projection as a selection of those readings (agent/pddl_bridge.h).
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

Keys keys(const std::vector<pddl::Atom>& atoms) {
  Keys k;
  for (const auto& a : atoms) k.push_back(a.key());
  return k;
}

// Tests the table row by row: each shared fact of the domain reads as these atoms.
TEST(FactPddl, DomainReadingOfEachPredicate) {
  EXPECT_EQ(keys(domain_atoms(F("wp(WP-1)"))), (Keys{"wp-usable(WP-1)"}));
  EXPECT_EQ(keys(domain_atoms(F("wp-col(WP-1,3,21,2)"))),
            (Keys{"wp-base-color(WP-1,BASE_SILVER)", "wp-ring1-color(WP-1,RING_GREEN)", "wp-ring2-color(WP-1,RING_BLUE)",
                  "wp-ring3-color(WP-1,RING_NONE)", "wp-cap-color(WP-1,CAP_GREY)"}));
  EXPECT_EQ(keys(domain_atoms(F("wp-at(WP-1,C-RS1,INPUT)"))), (Keys{"wp-at(WP-1,C-RS1,INPUT)"}));
  EXPECT_EQ(keys(domain_atoms(F("wp-held(WP-1,R-2)"))), (Keys{"holding(R-2,WP-1)"}));
  EXPECT_EQ(keys(domain_atoms(F("spawned-for(WP-9,R-1)"))),
            (Keys{"wp-spawned-for(WP-9,R-1)", "wp-unused(WP-9)", "wp-base-color(WP-9,BASE_NONE)", "wp-ring1-color(WP-9,RING_NONE)",
                  "wp-ring2-color(WP-9,RING_NONE)", "wp-ring3-color(WP-9,RING_NONE)", "wp-cap-color(WP-9,CAP_NONE)"}));
  EXPECT_EQ(keys(domain_atoms(F("cs-buffered(C-CS1,1)"))), (Keys{"cs-buffered(C-CS1,CAP_BLACK)"}));
  EXPECT_TRUE(domain_atoms(F("cs-buffered(C-CS1,0)")).empty());
  EXPECT_EQ(keys(domain_atoms(F("rs-filled(C-RS2,2)"))), (Keys{"rs-filled-with(C-RS2,TWO)"}));
  EXPECT_EQ(keys(domain_atoms(F("rs-filled(C-RS2,5)"))), (Keys{"rs-filled-with(C-RS2,THREE)"}));
  EXPECT_THROW(domain_atoms(F("rs-filled(C-RS2,-1)")), std::invalid_argument);
  EXPECT_EQ(keys(domain_atoms(F("shelf-taken(C-CS2,2)"))), (Keys{"spot-free(C-CS2,RIGHT)"}));
  EXPECT_TRUE(domain_atoms(F("shelf-taken(C-CS2,3)")).empty());
  // the executive's own bookkeeping has no reading
  for (const char* k : {"wp-order(WP-1,3)", "mps-handling(C-RS1,RING,2,WP-3,1,0)", "reset-mps(C-CS1)", "keep-free(C-RS1)",
                        "delivered(3,1)", "explored(C-BS,23,90)"}) {
    EXPECT_TRUE(domain_atoms(F(k)).empty()) << k;
    EXPECT_FALSE(in_domain(F(k).pred)) << k;
  }
}

// Tests that every atom the table writes is a predicate of the shipped domain, with its arity.
TEST(FactPddl, ReadingsSpeakTheShippedDomain) {
  Executive ex{test::single_robot_config()};
  const auto& preds = ex.action_model().domain().predicates;
  for (const char* k : {"wp(W)", "wp-col(W,4,123,1)", "wp-at(W,C-BS,OUTPUT)", "wp-held(W,R-1)", "spawned-for(W,R-1)",
                        "cs-buffered(C-CS1,2)", "rs-filled(C-RS1,1)", "shelf-taken(C-CS1,0)"}) {
    const Fact f = F(k);
    EXPECT_TRUE(in_domain(f.pred)) << k;
    for (const auto& a : domain_atoms(f)) {
      auto it = preds.find(a.predicate);
      ASSERT_NE(it, preds.end()) << a.key();
      EXPECT_EQ(it->second.params.size(), a.args.size()) << a.key();
    }
  }
}

// Tests that the table reads back the way it reads out: every shared fact of the domain, put
// into a state as its atoms, is the fact domain_fact()/domain_shelf() read from that state.
TEST(FactPddl, DomainReadingRoundTrips) {
  for (const char* k : {"wp(WP-1)", "wp-col(WP-1,3,21,2)", "wp-col(WP-1,1,0,0)", "wp-col(WP-1,4,123,1)", "wp-at(WP-1,C-RS1,INPUT)",
                        "wp-at(WP-1,M-CS2,OUTPUT)", "wp-held(WP-1,R-2)", "spawned-for(WP-1,R-1)", "cs-buffered(C-CS1,1)",
                        "rs-filled(C-RS2,2)"}) {
    const Fact f = F(k);
    pddl::State s;
    for (auto& a : domain_atoms(f)) s.atoms.insert(a);
    EXPECT_EQ(domain_fact(s, f.pred, f.name(0)), std::optional<Fact>(f)) << k;
    EXPECT_FALSE(domain_fact(s, f.pred, "WP-OTHER") && f.pred != Pred::WpCol) << k;  // about another object: none
  }
  // what reads as no atom reads back as no fact; wp-col reads none for colours without atoms
  pddl::State empty;
  EXPECT_FALSE(domain_fact(empty, Pred::RsFilled, "C-RS1"));
  EXPECT_FALSE(domain_fact(empty, Pred::CsBuffered, "C-CS1"));
  EXPECT_EQ(domain_fact(empty, Pred::WpCol, "W"), std::optional<Fact>(F("wp-col(W,0,0,0)")));
  EXPECT_FALSE(domain_fact(empty, Pred::WpOrder, "W"));  // bookkeeping: never from the domain
  pddl::State zero;
  zero.atoms.insert(pddl::Atom{"rs-filled-with", {"C-RS1", "ZERO"}});
  EXPECT_FALSE(domain_fact(zero, Pred::RsFilled, "C-RS1"));
  pddl::State shelf;
  for (const char* k : {"shelf-taken(C-CS2,0)", "shelf-taken(C-CS2,2)"})
    for (auto& a : domain_atoms(F(k))) shelf.atoms.insert(a);
  EXPECT_EQ(domain_shelf(shelf, "C-CS2"), (std::vector<Fact>{F("shelf-taken(C-CS2,0)"), F("shelf-taken(C-CS2,2)")}));
  EXPECT_TRUE(domain_shelf(shelf, "C-CS1").empty());
  pddl::State waiting;
  waiting.atoms.insert(pddl::Atom{"wp-at", {"W", "C-BS", "WAIT"}});
  EXPECT_THROW(domain_fact(waiting, Pred::WpAt, "W"), std::logic_error);
}

// Tests that the typed values and the domain's constants map both ways.
TEST(FactPddl, ConstantsBothWays) {
  for (int c = 0; c <= 4; ++c) {
    EXPECT_EQ(base_of_pddl(pddl_base(c)), static_cast<domain::BaseColor>(c));
    EXPECT_EQ(ring_of_pddl(pddl_ring(c)), static_cast<domain::RingColor>(c));
  }
  for (int c = 0; c <= 2; ++c) EXPECT_EQ(cap_of_pddl(pddl_cap(c)), static_cast<domain::CapColor>(c));
  for (int n = 0; n <= 3; ++n) EXPECT_EQ(num_of_pddl(pddl_num(n)), n);
  EXPECT_EQ(pddl_name(domain::CapColor::Grey), "CAP_GREY");
  EXPECT_EQ(pddl_spot(1), "MIDDLE");
  EXPECT_EQ(side_of_pddl("OUTPUT"), domain::Side::Output);
  EXPECT_FALSE(side_of_pddl("WAIT"));
  EXPECT_FALSE(base_of_pddl("RED"));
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
  const Keys mine{"wp(WP-1)", "wp-col(WP-1,2,1,0)", "wp-at(WP-1,C-CS1,INPUT)", "cs-buffered(C-CS1,2)"};
  for (const auto& k : mine) wm.assert_fact(F(k));
  for (const char* k : {"wp(WP-2)", "wp-col(WP-2,1,0,0)", "wp-at(WP-2,C-RS1,OUTPUT)", "cs-buffered(C-CS2,1)",
                        "wp-order(WP-1,1)", "reset-mps(C-CS1)"})
    wm.assert_fact(F(k));
  Action a;
  a.name = "request-cs-mount-cap";
  a.params = {{"m", "C-CS1"}, {"wp", "WP-1"}, {"color", "2"}};
  const Ctx c = ex.ctx(w.now);
  const PddlView v = pddl_view(ex.action_model(), a, c, ex.locks(), {});
  for (const auto& k : mine)
    for (const auto& atom : domain_atoms(F(k))) EXPECT_TRUE(v.state.holds(atom)) << atom.key();
  for (const auto& atom : v.state.atoms) {
    EXPECT_EQ(std::find(atom.args.begin(), atom.args.end(), "WP-2"), atom.args.end()) << atom.key();
    EXPECT_EQ(std::find(atom.args.begin(), atom.args.end(), "C-CS2"), atom.args.end()) << atom.key();
  }
  EXPECT_FALSE(v.state.holds("mps-side-free(C-CS1,INPUT)"));  // the closed world's reading of wp-at
  EXPECT_TRUE(v.state.holds("cs-can-perform(C-CS1,MOUNT_CAP)"));
}

}  // namespace
}  // namespace rcll::agent

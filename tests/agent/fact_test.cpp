// The typed shared facts: interned objects, wire keys parsed once into typed values (arity and
// kinds checked), the store's order and updates.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <stdexcept>

#include "agent/fact.h"
#include "agent/world_model.h"
#include "domain/machine_state.h"

namespace rcll::agent {
namespace {

using domain::BaseColor;
using domain::CapColor;
using domain::RingColor;
using domain::Side;

// Tests that interning gives one id per name, names back from ids, and orders by name.
TEST(Obj, InternedOncePerName) {
  const Obj a("C-BS"), b(std::string("C-BS")), c("C-CS1");
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.id(), b.id());
  EXPECT_NE(a, c);
  EXPECT_EQ(a.name(), "C-BS");
  EXPECT_EQ(Obj::from_id(c.id()).name(), "C-CS1");
  EXPECT_TRUE(Obj{}.empty());
  EXPECT_EQ(Obj("").id(), 0u);
  const std::size_t n = Obj::table_size();
  Obj again("C-BS");
  EXPECT_EQ(Obj::table_size(), n);  // no new entry for a known name
  EXPECT_EQ(Obj::lookup("never-interned-name"), 0u);
  EXPECT_EQ(Obj::table_size(), n);  // lookup does not intern
}

// Tests that Obj orders by name, not by id, so maps keyed by objects keep the names' order.
TEST(Obj, OrdersByNameNotById) {
  const Obj early("ZZZ-interned-before");
  const Obj first("AAA-first-" + std::to_string(Obj::table_size()));  // a higher id than `early`
  EXPECT_GT(first.id(), early.id());
  EXPECT_TRUE(first < early);
  EXPECT_FALSE(early < first);
  EXPECT_FALSE(first < first);
  std::map<Obj, int> m{{early, 1}, {first, 2}};
  EXPECT_EQ(m.begin()->first, first);
}

// Tests that a typed fact writes the same wire key it is parsed from, argument by argument.
TEST(Fact, KeyRoundTrip) {
  const Fact f{Pred::WpAt, {"WP-1", "C-BS", Side::Output}};
  EXPECT_EQ(f.key(), "wp-at(WP-1,C-BS,OUTPUT)");
  auto p = Fact::parse(f.key());
  ASSERT_TRUE(p);
  EXPECT_EQ(*p, f);
  EXPECT_EQ(p->obj(1), Obj("C-BS"));
  EXPECT_EQ(p->side(2), Side::Output);
  for (const char* key : {"mps-handling(C-RS1,RING,2,WP-3,1,0)", "wp-base-color(WP-2,BASE_RED)", "wp-ring3-color(WP-2,RING_YELLOW)",
                          "delivered(3,2)", "explored(C-RS2,-15,270)", "spot-free(C-CS1,LEFT)", "cs-buffered(C-CS2,CAP_BLACK)",
                          "rs-filled-with(C-RS1,THREE)", "holding(R-1,WP-2)"}) {
    auto k = Fact::parse(key);
    ASSERT_TRUE(k) << key;
    EXPECT_EQ(k->key(), key);
  }
  EXPECT_EQ(Fact::parse("mps-handling(C-RS1,RING,2,WP-3,1,0)")->pred, Pred::MpsHandling);
}

// Tests that colours, counts, spots and numbers are typed values of domain/, written as the
// domain's constants, and that a workpiece's colours are one atom per colour, none for *_NONE.
TEST(Fact, TypedValues) {
  const auto col = colour_facts("WP-7", BaseColor::Silver, Rings{RingColor::Blue, RingColor::Yellow}, CapColor::Grey);
  std::vector<std::string> keys;
  for (const auto& f : col) keys.push_back(f.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"wp-base-color(WP-7,BASE_SILVER)", "wp-ring1-color(WP-7,RING_BLUE)",
                                            "wp-ring2-color(WP-7,RING_YELLOW)", "wp-cap-color(WP-7,CAP_GREY)"}));
  EXPECT_EQ(col[0].base(1), BaseColor::Silver);
  EXPECT_EQ(col[2].ring(1), RingColor::Yellow);
  EXPECT_EQ(col[3].cap(1), CapColor::Grey);
  EXPECT_TRUE(colour_facts("WP-8", BaseColor::None, Rings{}, CapColor::None).empty());
  EXPECT_FALSE((Fact{Pred::WpCapColor, {"WP-8", CapColor::None}}.kept()));
  EXPECT_FALSE((Fact{Pred::RsFilledWith, {"C-RS1", Val::count(0)}}.kept()));
  EXPECT_TRUE((Fact{Pred::RsFilledWith, {"C-RS1", Val::count(1)}}.kept()));
  EXPECT_EQ((Fact{Pred::SpotFree, {"C-CS1", Val::spot(2)}}.key()), "spot-free(C-CS1,RIGHT)");
  EXPECT_THROW(Val::count(4), std::logic_error);
  EXPECT_THROW(Val::spot(-1), std::logic_error);
  EXPECT_EQ(Fact::parse("holding(R-2,WP-7)")->subject(), Obj("WP-7"));  // a holding is about the piece
  EXPECT_TRUE(functional(Pred::Holding));
  EXPECT_FALSE(functional(Pred::SpotFree));
  const Fact d{Pred::Delivered, {4, 2}};
  EXPECT_EQ(d.num(0), 4);
  EXPECT_TRUE(d.is(1, 2));
  EXPECT_FALSE(d.is(1, 3));
  EXPECT_EQ(Val::number("12").v, 12);
  EXPECT_THROW(Val::number(""), std::logic_error);
  EXPECT_THROW(Val::number("07"), std::logic_error);
  EXPECT_THROW(Val::number("1a"), std::logic_error);
  EXPECT_THROW(colour_facts("W", BaseColor::Red, Rings{RingColor::Blue, RingColor::None}, CapColor::None), std::logic_error);
  EXPECT_THROW(colour_facts("W", BaseColor::Red, Rings(4, RingColor::Blue), CapColor::None), std::logic_error);
}

// Tests that a fact of the wrong arity or with an argument of the wrong kind cannot be built.
TEST(Fact, BuildChecksArityAndKinds) {
  EXPECT_THROW((Fact{Pred::WpAt, {"WP-2"}}), std::logic_error);
  EXPECT_THROW((Fact{Pred::WpAt, {"WP-2", "C-BS", "OUTPUT"}}), std::logic_error);  // a side, not a name
  EXPECT_THROW((Fact{Pred::Delivered, {"3", 2}}), std::logic_error);             // a number, not a name
  EXPECT_THROW((Fact{Pred::CsBuffered, {"C-CS1", 1}}), std::logic_error);        // a cap colour, not a number
  EXPECT_THROW((Fact{Pred::RsFilledWith, {"C-RS1", 1}}), std::logic_error);      // a count, not a number
  EXPECT_THROW((Fact{Pred::Delivered, {3, 2}}.obj(0)), std::logic_error);
}

// Tests that keys with an unknown predicate, a wrong arity or an out-of-kind value are rejected.
TEST(Fact, RejectsUnknownPredicateAndWrongArity) {
  EXPECT_FALSE(Fact::parse("wp-unused(WP-1)"));          // a PDDL atom we do not share
  EXPECT_FALSE(Fact::parse("wp-col(WP-1,1,0,0)"));        // the old wire form: no predicate of ours
  EXPECT_FALSE(Fact::parse("wp-at(WP-1,C-BS)"));          // wp-at has three arguments
  EXPECT_FALSE(Fact::parse("wp-at(WP-1,C-BS,INPUT"));     // no closing parenthesis
  EXPECT_FALSE(Fact::parse("reset-mps()"));
  EXPECT_FALSE(Fact::parse("wp-at(WP-1,C-BS,WAIT)"));     // no machine side
  EXPECT_FALSE(Fact::parse("wp-base-color(WP-1,1)"));     // a colour is the domain's constant
  EXPECT_FALSE(Fact::parse("wp-ring1-color(WP-1,RED)"));  // no ring colour
  EXPECT_FALSE(Fact::parse("wp-ring4-color(WP-1,RING_BLUE)"));  // three rings at most
  EXPECT_FALSE(Fact::parse("cs-buffered(C-CS1,BASE_RED)"));  // a base colour is no cap colour
  EXPECT_FALSE(Fact::parse("rs-filled-with(C-RS1,FOUR)"));  // counts are ZERO..THREE
  EXPECT_FALSE(Fact::parse("spot-free(C-CS1,3)"));
  EXPECT_FALSE(Fact::parse("delivered(x,1)"));
  EXPECT_FALSE(Fact::parse("delivered(01,1)"));           // not the canonical form: the key would change
  const std::size_t n = Obj::table_size();
  EXPECT_FALSE(Fact::parse("wp-order(NEVER-SEEN-WP-42,x)"));
  EXPECT_EQ(Obj::table_size(), n);  // a rejected key interns nothing
  for (int i = 0; i < kPredCount; ++i) {
    const Pred p = static_cast<Pred>(i);
    EXPECT_EQ(pred_from_string(to_string(p)), p);
    EXPECT_GE(arity(p), 1);
    EXPECT_LE(arity(p), kMaxArity);
  }
}

// Tests that the store answers in the replica's key order and that set_only leaves one fact.
TEST(FactStore, QueryInKeyOrderAndSetOnly) {
  FactStore wm;
  wm.assert_fact({Pred::WpAt, {"WP-10", "C-CS1", Side::Input}});
  wm.assert_fact({Pred::WpAt, {"WP-1", "C-BS", Side::Output}});
  wm.assert_fact({Pred::WpUsable, {"WP-1"}});
  wm.assert_fact({Pred::Holding, {"R-2", "WP-1"}});
  wm.assert_fact({Pred::Holding, {"R-1", "WP-10"}});
  auto at = wm.query(Pred::WpAt);
  ASSERT_EQ(at.size(), 2u);
  EXPECT_EQ(at[0].name(0), "WP-1");  // the replica's key order
  EXPECT_EQ(wm.find(Pred::WpAt, 1, "C-CS1")->name(0), "WP-10");
  EXPECT_FALSE(wm.find(Pred::WpAt, 1, "C-DS"));
  EXPECT_TRUE(wm.find(Pred::WpAt, 2, Side::Output));
  wm.set_only(Pred::WpAt, "WP-1", Fact{Pred::WpAt, {"WP-1", "C-DS", Side::Input}});
  EXPECT_FALSE(wm.has({Pred::WpAt, {"WP-1", "C-BS", Side::Output}}));
  EXPECT_TRUE(wm.has({Pred::WpAt, {"WP-1", "C-DS", Side::Input}}));
  wm.set_only(Pred::Holding, "WP-1", Fact{Pred::Holding, {"R-3", "WP-1"}});  // about the piece, not the robot
  EXPECT_TRUE(wm.has({Pred::Holding, {"R-1", "WP-10"}}));
  EXPECT_FALSE(wm.has({Pred::Holding, {"R-2", "WP-1"}}));
  set_colours(wm, "WP-1", BaseColor::Red, Rings{RingColor::Green}, CapColor::None);
  set_colours(wm, "WP-1", BaseColor::Red, Rings{RingColor::Green, RingColor::Blue}, CapColor::Black);
  forget_workpiece(wm, "WP-10");
  EXPECT_EQ(wm.keys(), (std::set<std::string>{"holding(R-3,WP-1)", "wp-at(WP-1,C-DS,INPUT)", "wp-base-color(WP-1,BASE_RED)",
                                              "wp-cap-color(WP-1,CAP_BLACK)", "wp-ring1-color(WP-1,RING_GREEN)",
                                              "wp-ring2-color(WP-1,RING_BLUE)", "wp-usable(WP-1)"}));
  forget_workpiece(wm, "WP-1");
  EXPECT_TRUE(wm.keys().empty());
}

TEST(FactStore, PeerKeysParsedAtIngest) {
  FactStore a, b;
  a.configure(0, 1, 0.1, false);
  b.configure(0, 2, 0.1, false);
  a.assert_fact({Pred::ResetMps, {"C-CS2"}});
  auto msgs = a.sync_step(1.0, {});
  ASSERT_FALSE(msgs.empty());
  b.sync_step(1.0, msgs);
  EXPECT_TRUE(b.has({Pred::ResetMps, {"C-CS2"}}));
  EXPECT_EQ(b.query(Pred::ResetMps).size(), 1u);
  EXPECT_EQ(b.rejected(), 0u);
}

TEST(MachineState, WireStringsParsedOnce) {
  using domain::MachineState;
  for (auto s : {MachineState::Idle, MachineState::Prepared, MachineState::Processing, MachineState::Processed,
                 MachineState::ReadyAtOutput, MachineState::WaitIdle, MachineState::Broken, MachineState::Down})
    EXPECT_EQ(domain::machine_state_from_string(domain::to_string(s)), s);
  EXPECT_EQ(std::string(domain::to_string(MachineState::ReadyAtOutput)), "READY-AT-OUTPUT");
  EXPECT_FALSE(domain::machine_state_from_string(""));
  EXPECT_FALSE(domain::machine_state_from_string("idle"));
}

}  // namespace
}  // namespace rcll::agent

// The typed shared facts: wire keys parsed once, arity checked, the store's order and updates.
#include <gtest/gtest.h>

#include "agent/fact.h"
#include "agent/world_model.h"
#include "domain/machine_state.h"

namespace rcll::agent {
namespace {

TEST(Fact, KeyRoundTrip) {
  const Fact f{Pred::WpAt, {"WP-1", "C-BS", "OUTPUT"}};
  EXPECT_EQ(f.key(), "wp-at(WP-1,C-BS,OUTPUT)");
  auto p = Fact::parse(f.key());
  ASSERT_TRUE(p);
  EXPECT_EQ(*p, f);
  EXPECT_EQ(Fact::parse("mps-handling(C-RS1,RING,2,WP-3,1,0)")->pred, Pred::MpsHandling);
}

TEST(Fact, RejectsUnknownPredicateAndWrongArity) {
  EXPECT_FALSE(Fact::parse("wp-usable(WP-1)"));          // a PDDL atom we do not share
  EXPECT_FALSE(Fact::parse("wp-at(WP-1,C-BS)"));          // wp-at has three arguments
  EXPECT_FALSE(Fact::parse("wp-at(WP-1,C-BS,INPUT"));     // no closing parenthesis
  EXPECT_FALSE(Fact::parse("reset-mps()"));
  for (int i = 0; i < kPredCount; ++i) {
    const Pred p = static_cast<Pred>(i);
    EXPECT_EQ(pred_from_string(to_string(p)), p);
    EXPECT_GE(arity(p), 1);
  }
}

TEST(FactStore, QueryInKeyOrderAndSetOnly) {
  FactStore wm;
  wm.assert_fact({Pred::WpAt, {"WP-10", "C-CS1", "INPUT"}});
  wm.assert_fact({Pred::WpAt, {"WP-1", "C-BS", "OUTPUT"}});
  wm.assert_fact({Pred::Wp, {"WP-1"}});
  auto at = wm.query(Pred::WpAt);
  ASSERT_EQ(at.size(), 2u);
  EXPECT_EQ(at[0][0], "WP-1");  // the replica's key order
  EXPECT_EQ(wm.find(Pred::WpAt, 1, "C-CS1")->args[0], "WP-10");
  EXPECT_FALSE(wm.find(Pred::WpAt, 1, "C-DS"));
  wm.set_only(Pred::WpAt, "WP-1", Fact{Pred::WpAt, {"WP-1", "C-DS", "INPUT"}});
  EXPECT_FALSE(wm.has({Pred::WpAt, {"WP-1", "C-BS", "OUTPUT"}}));
  EXPECT_TRUE(wm.has({Pred::WpAt, {"WP-1", "C-DS", "INPUT"}}));
  forget_workpiece(wm, "WP-1");
  EXPECT_EQ(wm.keys(), (std::set<std::string>{"wp-at(WP-10,C-CS1,INPUT)"}));
  EXPECT_THROW(wm.assert_fact({Pred::WpAt, {"WP-2"}}), std::logic_error);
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

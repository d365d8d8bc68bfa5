// Tests that the plan library speaks the shipped PDDL domain (agent/pddl/rcll-domain.pddl).
#include <gtest/gtest.h>

#include "agent/executive.h"
#include "agent/pddl/action_model.h"
#include "agent/plan_library.h"

namespace rcll::agent {
namespace {

// Tests that every registered action is an operator of the domain and the exogenous ones agree.
TEST(PddlMapping, ActionsAreDomainOperators) {
  ExecConfig c;
  Executive ex(c);
  const pddl::ActionModel* m = &ex.action_model();
  for (const auto& [name, t] : action_types()) {
    for (const char* pos : {"1", "2", "3"}) {
      const std::string op = pddl_operator(name, {{"ring-pos", pos}, {"complexity", pos}});
      EXPECT_TRUE(m->has_action(op)) << name << " -> " << op;
      EXPECT_EQ(m->is_exogenous(op), t.kind == ActionKind::Exogenous) << op;
    }
  }
  EXPECT_EQ(pddl_operator("fulfill-order", {{"complexity", "0"}}), "fulfill-order-c0");
  EXPECT_EQ(pddl_operator("rs-mount-ring", {{"ring-pos", "2"}}), "rs-mount-ring2");
}

}  // namespace
}  // namespace rcll::agent

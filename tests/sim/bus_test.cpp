#include <gtest/gtest.h>

#include <rcll/skill_command_t.hpp>
#include <rcll/skill_status_t.hpp>
#include <rcll/world_state_t.hpp>

#include "bus/inproc.h"
#include "sim/sim_node.h"
#include "sim_test_util.h"

namespace rcll::sim {
namespace {

// A stand-in agent: enters the field, then drives to the C-BS output; records what it hears.
struct Script {
  int8_t last_status = -1;
  int last_id = 0;
  int phase = 0;
  int64_t world_states = 0;
  double final_x = 0, final_y = 0;
};

class ScriptNode : public bus::Node {
 public:
  explicit ScriptNode(Script* s) : s_(s) {}
  bool wants(const std::string& ch) const override { return ch == "CYAN/SKILL_STATUS" || ch == "WORLD_STATE"; }
  void step(const bus::StepContext& ctx, const std::vector<bus::Message>& inbox, bus::Outbox& out) override {
    for (const auto& m : inbox) {
      if (m.channel == "WORLD_STATE") {
        ++s_->world_states;
        continue;
      }
      rcll::skill_status_t st;
      if (!m.decode(st) || st.robot != 1) continue;
      s_->last_status = st.status;
      s_->last_id = st.id;
      s_->final_x = st.x;
      s_->final_y = st.y;
    }
    rcll::skill_command_t c{};
    c.team = 0;
    c.robot = 1;
    if (s_->phase == 0) {
      c.id = 1;
      c.skill = skill::kEnterField;
    } else if (s_->phase == 1 && s_->last_id == 1 && s_->last_status == skill::kSucceeded) {
      c.id = 2;
      c.skill = skill::kMoveToMachine;
      c.machine = "C-BS";
      c.side = 2;
    } else if (s_->phase == 2 && s_->last_id == 2 && s_->last_status == skill::kSucceeded) {
      out.request_stop();
      return;
    } else {
      return;
    }
    ++s_->phase;
    out.publish("CYAN/SKILL_COMMAND", c);
  }

 private:
  Script* s_;
};

// Tests that the sim node drives a scripted agent's robot to its machine on the in-process bus.
TEST(Bus, InprocGameWithScriptedAgent) {
  auto scen = test::make_scenario("", 1);
  Script script;
  bus::MasterOptions mo;
  mo.nodes = {0, 2};
  mo.critical = {0};
  mo.max_ticks = 600;
  std::vector<bus::InprocNode> nodes;
  nodes.push_back(bus::InprocNode{0, "sim", [&] { return make_node(scen, 0); }});
  nodes.push_back(bus::InprocNode{2, "agent-cyan-1", [&] { return std::unique_ptr<bus::Node>(new ScriptNode(&script)); }});
  bus::MasterResult r = bus::run_inproc(mo, nodes, bus::FaultConfig{});
  EXPECT_EQ(script.phase, 2);
  EXPECT_EQ(script.last_id, 2);
  EXPECT_EQ(script.last_status, skill::kSucceeded);
  EXPECT_LT(r.ticks, 600);
  EXPECT_GT(script.world_states, 10);
  test::Harness h(scen);  // (a reference into a temporary Harness read freed memory: found by ASan)
  const auto sp = h.world.machine("C-BS")->side_pose[1];
  EXPECT_NEAR(script.final_x, sp.x, 0.03);
  EXPECT_NEAR(script.final_y, sp.y, 0.03);
}

}  // namespace
}  // namespace rcll::sim

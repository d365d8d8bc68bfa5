#include <gtest/gtest.h>

#include <rcll/mps_command_t.hpp>
#include <rcll/mps_sensor_t.hpp>
#include <rcll/report_event_t.hpp>
#include <rcll/skill_command_t.hpp>
#include <rcll/skill_status_t.hpp>
#include <rcll/world_state_t.hpp>

#include "sim/sim_node.h"
#include "sim_test_util.h"

namespace rcll::sim {
namespace {
using namespace test;

template <class T>
bus::Message msg(const std::string& ch, const T& v) {
  bus::Message m;
  m.channel = ch;
  m.data.resize(static_cast<std::size_t>(v.getEncodedSize()));
  v.encode(m.data.data(), 0, static_cast<int>(m.data.size()));
  return m;
}
template <class T>
std::vector<T> decode_all(bus::Outbox& out, const std::string& ch) {
  std::vector<T> r;
  for (auto& [c, d] : out.items())
    if (c == ch) {
      T v;
      EXPECT_EQ(v.decode(d.data(), 0, static_cast<int>(d.size())), static_cast<int>(d.size()));
      r.push_back(v);
    }
  return r;
}

// Tests that the node publishes a status per robot, WORLD_STATE and all MPS sensors every tick
// and drives a robot from a SKILL_COMMAND to success.
TEST(SimNode, CommandToStatus) {
  auto scen = make_scenario("", 2);
  auto node = make_node(scen, 0);
  EXPECT_TRUE(node->wants("CYAN/SKILL_COMMAND"));
  EXPECT_TRUE(node->wants("MPS_COMMAND"));
  EXPECT_FALSE(node->wants("GAME_STATE"));
  bus::StepContext ctx;
  bus::Outbox out;
  rcll::skill_command_t c{};
  c.team = 0;
  c.robot = 2;
  c.id = 11;
  c.skill = skill::kMoveToPoint;
  c.x = 6.5;
  c.y = 2.0;
  c.ori = 1.0;
  node->step(ctx, {msg("CYAN/SKILL_COMMAND", c)}, out);
  auto st = decode_all<rcll::skill_status_t>(out, "CYAN/SKILL_STATUS");
  ASSERT_EQ(st.size(), 2u);
  EXPECT_EQ(st[1].robot, 2);
  EXPECT_EQ(st[1].id, 11);
  EXPECT_EQ(st[1].status, skill::kRunning);
  auto ws = decode_all<rcll::world_state_t>(out, "WORLD_STATE");
  ASSERT_EQ(ws.size(), 1u);
  EXPECT_EQ(ws[0].time_us, 100000);
  EXPECT_EQ(ws[0].nrobots, 2);
  EXPECT_EQ(ws[0].nmachines, 14);
  EXPECT_EQ(ws[0].nworkpieces, 4 * 3 + 2);  // shelves + the two SS pieces
  EXPECT_EQ(decode_all<rcll::mps_sensor_t>(out, "MPS_SENSOR").size(), 14u);
  int8_t last = 0;
  for (int k = 1; k < 200 && last != skill::kSucceeded; ++k) {
    out.clear();
    ctx.tick = k;
    ctx.time_us = k * 100000;
    node->step(ctx, {}, out);
    auto s = decode_all<rcll::skill_status_t>(out, "CYAN/SKILL_STATUS");
    ASSERT_EQ(s.size(), 2u);
    last = s[1].status;
    // unchanged machines are not re-sent between refreshes
    if (k % 10 != 0) {
      EXPECT_EQ(decode_all<rcll::mps_sensor_t>(out, "MPS_SENSOR").size(), 0u) << k;
    }
  }
  EXPECT_EQ(last, skill::kSucceeded);
}

// Tests that a command for a robot that is not in the game is answered with FAILED, not a crash.
TEST(SimNode, UnknownRobotFails) {
  auto node = make_node(make_scenario("", 1), 0);
  bus::StepContext ctx;
  bus::Outbox out;
  rcll::skill_command_t c{};
  c.team = 0;
  c.robot = 3;
  c.id = 5;
  c.skill = skill::kEnterField;
  bus::Message garbage;
  garbage.channel = "MPS_COMMAND";
  garbage.data = {1, 2, 3};
  node->step(ctx, {msg("CYAN/SKILL_COMMAND", c), garbage}, out);
  auto st = decode_all<rcll::skill_status_t>(out, "CYAN/SKILL_STATUS");
  ASSERT_EQ(st.size(), 2u);
  EXPECT_EQ(st[0].robot, 3);
  EXPECT_EQ(st[0].status, skill::kFailed);
  EXPECT_NE(st[0].reason.find("unknown robot"), std::string::npos);
}

}  // namespace
}  // namespace rcll::sim

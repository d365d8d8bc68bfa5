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
}  // namespace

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

namespace {
// Tests that the node answers a SKILL_COMMAND with statuses, world states and sensors until success.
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

namespace rcll::sim {
namespace {

// Tests that a command whose team field does not match its channel is refused with a reason.
TEST(SimNode, WrongChannelRefused) {
  auto node = make_node(test::make_scenario("", 1, 1), 0);
  bus::StepContext ctx;
  bus::Outbox out;
  rcll::skill_command_t c{};
  c.team = 1;
  c.robot = 1;
  c.id = 9;
  c.skill = skill::kEnterField;
  node->step(ctx, {msg("CYAN/SKILL_COMMAND", c)}, out);
  auto st = decode_all<rcll::skill_status_t>(out, "CYAN/SKILL_STATUS");
  ASSERT_EQ(st.size(), 2u);
  EXPECT_EQ(st[0].id, 9);
  EXPECT_EQ(st[0].status, skill::kFailed);
  EXPECT_NE(st[0].reason.find("channel"), std::string::npos);
  // the magenta robot did not start anything
  auto ms = decode_all<rcll::skill_status_t>(out, "MAGENTA/SKILL_STATUS");
  ASSERT_EQ(ms.size(), 1u);
  EXPECT_EQ(ms[0].status, skill::kIdle);
}

// Tests that a fault is published on REPORT with section "faults" and a sorted JSON object.
TEST(SimNode, FaultsOnReport) {
  auto node = make_node(test::make_scenario("  outages: [{robot: C-R1, at_s: 0.15, for_s: 1}]\n", 1), 0);
  bus::Outbox out;
  std::vector<rcll::report_event_t> evs;
  for (int k = 0; k < 20; ++k) {
    bus::StepContext ctx;
    ctx.tick = k;
    ctx.time_us = k * 100000;
    out.clear();
    node->step(ctx, {}, out);
    for (auto& e : decode_all<rcll::report_event_t>(out, "REPORT")) evs.push_back(e);
  }
  ASSERT_EQ(evs.size(), 2u);
  EXPECT_EQ(evs[0].section, "faults");
  EXPECT_NEAR(evs[0].t, 0.15, 1e-9);  // at the first 25 ms sub-step boundary at or after at_s
  EXPECT_EQ(evs[0].json.substr(0, 10), "{\"effect\":");
  EXPECT_NE(evs[0].json.find("\"t\":0.15}"), std::string::npos) << evs[0].json;
  EXPECT_NE(evs[0].json.find("\"kind\":\"outage\""), std::string::npos);
  EXPECT_NE(evs[0].json.find("\"robot\":\"C-R1\""), std::string::npos);
  EXPECT_NE(evs[1].json.find("outage_end"), std::string::npos);
}

}  // namespace
}  // namespace rcll::sim

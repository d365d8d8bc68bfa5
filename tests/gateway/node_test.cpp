// rcll-gateway's node stepped by hand with real loopback sockets: what outside software sees
// and what becomes a refbox input, on the right channels only; bad input is dropped and counted.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <thread>

#include "BeaconSignal.pb.h"
#include "GameInfo.pb.h"
#include "GameState.pb.h"
#include "MachineInfo.pb.h"
#include "MachineInstructions.pb.h"
#include "SimTimeSync.pb.h"
#include "VersionInfo.pb.h"
#include "WorkpieceInfo.pb.h"
#include "gateway/client.h"
#include "gateway/gateway_node.h"
#include "rcll/beacon_t.hpp"
#include "rcll/game_state_t.hpp"
#include "rcll/machine_info_t.hpp"
#include "rcll/prepare_machine_t.hpp"
#include "rcll/referee_command_t.hpp"
#include "rcll/report_event_t.hpp"

namespace rcll::gateway {
namespace {

struct Ports {
  int base;
  Ports() : base(20000 + static_cast<int>(getpid() % 2000) * 20) {}
  int tcp() const { return base; }
  int pub_send() const { return base + 1; }  // the tools bind it
  int pub_recv() const { return base + 2; }  // the gateway binds it
  int cyan_send() const { return base + 3; }
  int cyan_recv() const { return base + 4; }
  int mag_send() const { return base + 5; }
  int mag_recv() const { return base + 6; }
};

struct Harness {
  Ports p;
  std::unique_ptr<bus::Node> node;
  bus::StepContext ctx;
  std::vector<bus::Message> inbox;
  bus::Outbox out;
  std::vector<std::pair<std::string, std::vector<uint8_t>>> all;  // everything published

  explicit Harness(const std::string& extra = "") {
    std::string y = "name: t\nteams:\n  cyan: {name: Carologistics, robots: 3}\nfield: {layout: field-layouts/default.yaml}\n"
                    "gateway:\n  realtime: false\n  server_port: " + std::to_string(p.tcp()) +
                    "\n  public_peer: {send_port: " + std::to_string(p.pub_send()) + ", recv_port: " + std::to_string(p.pub_recv()) +
                    "}\n  cyan_peer: {send_port: " + std::to_string(p.cyan_send()) + ", recv_port: " + std::to_string(p.cyan_recv()) +
                    "}\n  magenta_peer: {send_port: " + std::to_string(p.mag_send()) + ", recv_port: " + std::to_string(p.mag_recv()) +
                    "}\n  crypto_keys: {Carologistics: randomkey}\n" + extra;
    node = make_node(domain::load_scenario_string(y, "t.yaml", std::string(RCLL_SOURCE_DIR) + "/scenarios"));
    ctx.tick_us = 200000;
  }
  template <class T>
  void deliver(const std::string& ch, const T& m) {
    bus::Message msg;
    msg.sender = 1;
    msg.channel = ch;
    msg.data.resize(static_cast<std::size_t>(m.getEncodedSize()));
    m.encode(msg.data.data(), 0, static_cast<int>(msg.data.size()));
    inbox.push_back(msg);
  }
  void step(int n = 1) {
    for (int i = 0; i < n; ++i) {
      std::vector<bus::Message> in;
      for (auto& m : inbox)
        if (node->wants(m.channel)) in.push_back(m);
      inbox.clear();
      node->step(ctx, in, out);
      for (auto& it : out.items()) all.push_back(it);
      out.clear();
      ++ctx.tick;
      ctx.time_us += ctx.tick_us;
    }
  }
  // Steps until pred() holds (sockets are asynchronous), at most ~2 s.
  template <class F>
  bool step_until(F pred) {
    for (int i = 0; i < 200; ++i) {
      step();
      if (pred()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }
  template <class T>
  std::vector<T> published(const std::string& ch) const {
    std::vector<T> r;
    for (const auto& [c, d] : all)
      if (c == ch) {
        T m;
        if (m.decode(d.data(), 0, static_cast<int>(d.size())) == static_cast<int>(d.size())) r.push_back(m);
      }
    return r;
  }
  std::vector<nlohmann::json> reports(const std::string& section) const {
    std::vector<nlohmann::json> r;
    for (const auto& e : published<rcll::report_event_t>("REPORT"))
      if (e.section == section) r.push_back(nlohmann::json::parse(e.json));
    return r;
  }
  long rejected(const std::string& kind) const {
    long n = 0;
    for (const auto& j : reports("gateway_stats"))
      if (j["rejected"].contains(kind)) n = j["rejected"][kind].get<long>();
    return n;
  }
  void game_state(int8_t phase, int8_t state, const std::string& cyan = "Carologistics") {
    rcll::game_state_t g{};
    g.phase = phase;
    g.state = state;
    g.team_cyan = cyan;
    deliver("GAME_STATE", g);
  }
};

std::vector<std::string> names(const std::vector<Received>& rs) {
  std::vector<std::string> n;
  for (const auto& r : rs) n.push_back(r.msg ? r.msg->GetDescriptor()->name() : "?" + r.error);
  return n;
}

// Tests that a TCP client gets VersionInfo, GameInfo and GameState on connect, then the
// refbox's GameState and the 14 machines with the controllers' fields.
TEST(GatewayNode, TcpConnectAndStreams) {
  Harness h;
  h.step();
  TcpClient c("127.0.0.1", h.p.tcp());
  std::vector<Received> rs;
  ASSERT_TRUE(h.step_until([&] {
    c.poll(0, rs);
    return rs.size() >= 3;
  }));
  auto n = names(rs);
  EXPECT_EQ(n[0], "VersionInfo");
  EXPECT_EQ(n[1], "GameInfo");
  EXPECT_EQ(n[2], "GameState");
  auto* v = dynamic_cast<llsf_msgs::VersionInfo*>(rs[0].msg.get());
  EXPECT_EQ(v->version_major(), 2019u);
  auto* gi = dynamic_cast<llsf_msgs::GameInfo*>(rs[1].msg.get());
  ASSERT_EQ(gi->known_teams_size(), 1);
  EXPECT_EQ(gi->known_teams(0), "Carologistics");
  rs.clear();
  rcll::machine_info_t all{};
  all.team = -1;
  for (const char* m : {"C-BS", "C-DS", "M-BS"}) {
    rcll::machine_t x{};
    x.name = m;
    x.type = "BS";
    x.state = "IDLE";
    x.zone = 11;
    x.light_green = 1;
    all.machines.push_back(x);
  }
  all.nmachines = 3;
  h.deliver("MACHINE_INFO_ALL", all);
  h.game_state(rcll::game_state_t::PHASE_PRODUCTION, rcll::game_state_t::STATE_RUNNING);
  llsf_msgs::MachineInfo mi;
  bool gs = false;
  ASSERT_TRUE(h.step_until([&] {
    c.poll(0, rs);
    for (auto& r : rs) {
      if (auto* m = dynamic_cast<llsf_msgs::MachineInfo*>(r.msg.get())) mi = *m;
      if (dynamic_cast<llsf_msgs::GameState*>(r.msg.get())) gs = true;
    }
    return gs && mi.machines_size() == 3;
  }));
  EXPECT_EQ(mi.machines(0).lights_size(), 3) << "controllers see the lights";
  EXPECT_EQ(mi.machines(0).state(), "IDLE");
  EXPECT_EQ(mi.machines(0).zone(), llsf_msgs::C_Z11);
}

// Tests that controller messages over TCP become REFEREE commands (and are logged), while the
// same message on a peer is refused and counted.
TEST(GatewayNode, ControllerMessagesOnlyOverTcp) {
  Harness h;
  h.step();
  TcpClient c("127.0.0.1", h.p.tcp());
  llsf_msgs::SetGamePhase sp;
  sp.set_phase(llsf_msgs::GameState::PRODUCTION);
  c.send(sp);
  llsf_msgs::SetTeamName tn;
  tn.set_team_color(llsf_msgs::MAGENTA);
  tn.set_team_name("Magenta Team");
  c.send(tn);
  ASSERT_TRUE(h.step_until([&] { return h.published<rcll::referee_command_t>("REFEREE").size() >= 2; }));
  auto cmds = h.published<rcll::referee_command_t>("REFEREE");
  EXPECT_EQ(cmds[0].command, rcll::referee_command_t::SET_GAME_PHASE);
  EXPECT_EQ(cmds[0].value, 30);
  EXPECT_EQ(cmds[1].command, rcll::referee_command_t::SET_TEAM_NAME);
  EXPECT_EQ(cmds[1].team, 1);
  EXPECT_EQ(cmds[1].name, "Magenta Team");
  bool logged = false;
  for (const auto& j : h.reports("gateway"))
    if (j.value("type", "") == "SetGamePhase" && j["result"] == "accepted") logged = true;
  EXPECT_TRUE(logged);
  PeerClient pub("127.0.0.1", h.p.pub_send(), h.p.pub_recv());
  pub.send(sp);
  ASSERT_TRUE(h.step_until([&] { return h.rejected("wrong channel") == 1; }));
  EXPECT_EQ(h.published<rcll::referee_command_t>("REFEREE").size(), 2u);
}

// Tests the public peer: the refbox beacon and VersionInfo go out, a robot's beacon becomes a
// bus beacon of its team, and the public GameState is mirrored.
TEST(GatewayNode, PublicPeer) {
  Harness h;
  PeerClient pub("127.0.0.1", h.p.pub_send(), h.p.pub_recv());
  h.game_state(rcll::game_state_t::PHASE_PRE_GAME, rcll::game_state_t::STATE_WAIT_START);
  std::vector<Received> rs;
  std::set<std::string> seen;
  ASSERT_TRUE(h.step_until([&] {
    pub.poll(0, rs);
    for (auto& r : rs)
      if (r.msg) seen.insert(r.msg->GetDescriptor()->name());
    return seen.count("BeaconSignal") && seen.count("VersionInfo") && seen.count("GameState");
  }));
  for (auto& r : rs)
    if (auto* b = dynamic_cast<llsf_msgs::BeaconSignal*>(r.msg.get())) {
      EXPECT_EQ(b->team_name(), "LLSF");
      EXPECT_EQ(b->peer_name(), "RefBox");
      EXPECT_EQ(b->number(), 0u);
    }
  llsf_msgs::BeaconSignal b;
  b.mutable_time()->set_sec(1);
  b.mutable_time()->set_nsec(0);
  b.set_seq(1);
  b.set_number(2);
  b.set_team_name("Carologistics");
  b.set_peer_name("R-2");
  b.set_team_color(llsf_msgs::CYAN);
  pub.send(b);
  ASSERT_TRUE(h.step_until([&] { return !h.published<rcll::beacon_t>("CYAN/BEACON").empty(); }));
  auto bb = h.published<rcll::beacon_t>("CYAN/BEACON")[0];
  EXPECT_EQ(bb.number, 2);
  EXPECT_EQ(bb.peer_name, "R-2");
  EXPECT_EQ(bb.team, 0);
}

// Tests the encrypted team peer: once the team with a key plays cyan, an encrypted prepare is
// a refbox input, a plain one or one with the wrong key is refused, and MachineInfo comes out
// encrypted, split into datagrams of at most 1024 bytes.
TEST(GatewayNode, EncryptedTeamPeer) {
  Harness h;
  h.game_state(rcll::game_state_t::PHASE_PRODUCTION, rcll::game_state_t::STATE_RUNNING);
  h.step();
  PeerClient team("127.0.0.1", h.p.cyan_send(), h.p.cyan_recv());
  llsf_msgs::PrepareMachine p;
  p.set_team_color(llsf_msgs::CYAN);
  p.set_machine("C-BS");
  p.mutable_instruction_bs()->set_side(llsf_msgs::OUTPUT);
  p.mutable_instruction_bs()->set_color(llsf_msgs::BASE_RED);
  team.send(p);  // plain on an encrypted peer
  ASSERT_TRUE(h.step_until([&] { return h.rejected("wrong cipher") == 1; }));
  team.set_crypto(Cipher::Aes128Cbc, "wrongkey");
  team.send(p);
  ASSERT_TRUE(h.step_until([&] { return h.rejected("decryption failed (wrong key?)") + h.rejected("bad protobuf") +
                                              h.rejected("unknown message type") == 1; }));
  team.set_crypto(Cipher::Aes128Cbc, "randomkey");
  team.send(p);
  ASSERT_TRUE(h.step_until([&] { return !h.published<rcll::prepare_machine_t>("CYAN/PREPARE_MACHINE").empty(); }));
  auto pm = h.published<rcll::prepare_machine_t>("CYAN/PREPARE_MACHINE")[0];
  EXPECT_EQ(pm.machine, "C-BS");
  EXPECT_EQ(pm.bs_side, 2);
  EXPECT_EQ(pm.bs_color, 1);
  // a prepare on the public peer is refused
  PeerClient pub("127.0.0.1", h.p.pub_send(), h.p.pub_recv());
  pub.send(p);
  ASSERT_TRUE(h.step_until([&] { return h.rejected("wrong channel") == 1; }));
  EXPECT_EQ(h.published<rcll::prepare_machine_t>("CYAN/PREPARE_MACHINE").size(), 1u);
  // 40 machines with long names do not fit one datagram
  rcll::machine_info_t mi{};
  mi.team = 0;
  for (int i = 0; i < 40; ++i) {
    rcll::machine_t x{};
    x.name = "C-MACHINE-WITH-A-LONG-NAME-" + std::to_string(i);
    x.type = "RS";
    x.state = "IDLE";
    x.zone = 11 + i % 7;
    x.nrings = 2;
    x.ring_colors = {1, 2};
    mi.machines.push_back(x);
  }
  mi.nmachines = 40;
  h.deliver("CYAN/MACHINE_INFO", mi);
  std::vector<Received> rs;
  int machines = 0, datagrams = 0;
  ASSERT_TRUE(h.step_until([&] {
    team.poll(0, rs);
    for (auto& r : rs) {
      auto* m = dynamic_cast<llsf_msgs::MachineInfo*>(r.msg.get());
      if (!m) continue;
      ++datagrams;
      machines += m->machines_size();
      EXPECT_LE(frame_bytes(r.frame.protobuf.size(), Cipher::Aes128Cbc), kMaxDatagramBytes);
      EXPECT_EQ(r.frame.cipher, 2);
      EXPECT_EQ(m->team_color(), llsf_msgs::CYAN);
      EXPECT_EQ(m->machines(0).lights_size(), 0) << "team peers do not see the lights";
    }
    rs.clear();
    return machines >= 40;
  }));
  EXPECT_EQ(machines, 40);
  EXPECT_GT(datagrams, 1);
}

// Tests that garbage from outside is dropped and counted without stopping the node: truncated
// and oversize TCP frames, unknown types, bad protobuf, oversize datagrams, floods of
// connections and datagrams; afterwards a valid message is still accepted.
TEST(GatewayNode, RobustToBadInput) {
  Harness h("  limits: {max_connections: 2, max_datagrams_per_s: 20}\n");
  h.step();
  {
    TcpClient c("127.0.0.1", h.p.tcp());
    c.send_raw(encode_frame(2000, 999, "x"));          // unknown type
    c.send_raw(encode_frame(2000, 22, "\x08"));        // SetGamePhase with a cut field
    c.send_raw(encode_frame(2000, 22, ""));            // missing required phase
    c.send_raw({2, 0, 0, 0, 0x10, 0, 0, 0});            // 256 MB payload announced
    ASSERT_TRUE(h.step_until([&] { return h.rejected("oversize") == 1; }));
    std::vector<Received> rs;
    bool open = true;
    for (int i = 0; i < 50 && open; ++i) {
      h.step();
      open = c.poll(0.01, rs);
    }
    EXPECT_FALSE(open) << "the stream cannot be resynchronised: closed";
  }
  EXPECT_EQ(h.rejected("unknown message type"), 1);
  EXPECT_EQ(h.rejected("bad protobuf"), 2);
  {
    TcpClient trunc("127.0.0.1", h.p.tcp());
    auto f = encode_frame(2000, 22, "\x08\x1e");
    f.resize(f.size() - 1);
    trunc.send_raw(f);  // a truncated frame, then the client goes away
    ASSERT_TRUE(h.step_until([&] { return true; }));
  }
  ASSERT_TRUE(h.step_until([&] { return h.rejected("truncated frame") == 1; }));
  // a flood of connections: two are served, the rest closed at once
  std::vector<std::unique_ptr<TcpClient>> many;
  for (int i = 0; i < 6; ++i) many.push_back(std::make_unique<TcpClient>("127.0.0.1", h.p.tcp()));
  ASSERT_TRUE(h.step_until([&] { return h.rejected("too many connections") >= 4; }));
  many.clear();
  // datagrams: oversize, garbage, flood
  PeerClient pub("127.0.0.1", h.p.pub_send(), h.p.pub_recv());
  pub.send_raw(std::vector<uint8_t>(1500, 2));
  pub.send_raw({1, 2, 3});
  ASSERT_TRUE(h.step_until([&] { return h.rejected("oversize") == 2 && h.rejected("truncated frame") == 2; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // a fresh rate window
  for (int i = 0; i < 60; ++i) pub.send_raw({1, 2, 3});
  ASSERT_TRUE(h.step_until([&] { return h.rejected("flood") >= 30; }));
  EXPECT_TRUE(h.published<rcll::beacon_t>("CYAN/BEACON").empty());
  // rejections are logged rate-limited: far fewer log lines than rejections
  long lines = 0;
  for (const auto& j : h.reports("gateway"))
    if (j.value("result", "") == "rejected") ++lines;
  EXPECT_LT(lines, 20);
  // still alive: a valid controller message goes through
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  TcpClient c("127.0.0.1", h.p.tcp());
  llsf_msgs::SetGameState st;
  st.set_state(llsf_msgs::GameState::PAUSED);
  c.send(st);
  ASSERT_TRUE(h.step_until([&] { return !h.published<rcll::referee_command_t>("REFEREE").empty(); }));
  // nothing but REFEREE and REPORT was published on the bus
  for (const auto& [ch, d] : h.all) EXPECT_TRUE(ch == "REFEREE" || ch == "REPORT") << ch;
}

// Tests the 2019 messages the bench does not take although the refbox would: a barcode scan
// (Workpiece, WorkpieceAddRing, as the refbox's own workpiece tool or a simulator sends them) and a
// simulator's clock (SimTimeSync) decode and are refused as "not taken by the bench", naming the
// type, on any channel; WorkpieceInfo, which only the refbox sends, is a wrong channel. Nothing
// reaches the bus but the report lines.
TEST(GatewayNode, ScansAndSimClockNotTaken) {
  Harness h;
  h.step();
  TcpClient c("127.0.0.1", h.p.tcp());
  llsf_msgs::Workpiece wp;
  wp.set_id(1001);
  wp.set_at_machine("C-CS1");
  wp.set_visible(true);
  wp.set_base_color(llsf_msgs::BASE_RED);
  c.send(wp);
  llsf_msgs::WorkpieceAddRing ring;
  ring.set_id(1001);
  ring.set_ring_color(llsf_msgs::RING_BLUE);
  c.send(ring);
  llsf_msgs::SimTimeSync sync;
  sync.mutable_sim_time()->set_sec(10);
  sync.mutable_sim_time()->set_nsec(0);
  sync.set_real_time_factor(1.0F);
  sync.set_paused(false);
  c.send(sync);
  llsf_msgs::WorkpieceInfo info;
  *info.add_workpieces() = wp;
  c.send(info);
  ASSERT_TRUE(h.step_until([&] { return h.rejected("not taken by the bench") == 3 && h.rejected("wrong channel") == 1; }));
  PeerClient pub("127.0.0.1", h.p.pub_send(), h.p.pub_recv());
  pub.send(wp);
  ASSERT_TRUE(h.step_until([&] { return h.rejected("not taken by the bench") == 4; }));
  EXPECT_EQ(h.rejected("unknown message type"), 0);
  bool named = false;
  for (const auto& j : h.reports("gateway"))
    if (j.value("reason", "") == "not taken by the bench" && j.value("detail", "").rfind("Workpiece: the bench's machines", 0) == 0)
      named = true;
  EXPECT_TRUE(named);
  for (const auto& [ch, d] : h.all) EXPECT_EQ(ch, "REPORT");
}

}  // namespace
}  // namespace rcll::gateway

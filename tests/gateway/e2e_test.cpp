// End-to-end: rcll-bench plays games with rcll-gateway while this test is the outside world (a
// referee over TCP, an external team on the public and encrypted team peers), and the bad input
// a gateway section can have is refused before the game starts.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "BeaconSignal.pb.h"
#include "GameInfo.pb.h"
#include "GameState.pb.h"
#include "MachineInfo.pb.h"
#include "MachineInstructions.pb.h"
#include "OrderInfo.pb.h"
#include "RobotInfo.pb.h"
#include "gateway/client.h"
#include "gateway/translate.h"
#include "tests/e2e/e2e_util.h"

namespace {
namespace fs = std::filesystem;
using namespace rcll::gateway;

using e2e::bench;
using e2e::Result;

// Below the ephemeral ports (32768-60999), where a client socket of another test could hold one;
// 10000-19999 (tests/gateway/interop_test.py uses 20000-29999).
int base_port(int salt) { return 10000 + static_cast<int>((getpid() * 7 + salt * 131) % 1000) * 10; }

std::string scenario(const std::string& name, int base, const std::string& teams, const std::string& extra) {
  std::string y = "name: " + name + "\nseed: 3\nbus: {tick_ms: 100}\ngame: {setup_s: 0, exploration_s: 0, production_s: " +
                  "PROD, overtime_s: 0}\nteams:\n" + teams + "field: {layout: " + RCLL_SOURCE_DIR +
                  "/field-layouts/default.yaml}\ngateway:\n  referee: external\n  server_port: " + std::to_string(base) +
                  "\n  public_peer: {send_port: " + std::to_string(base + 1) + ", recv_port: " + std::to_string(base + 2) +
                  "}\n  cyan_peer: {send_port: " + std::to_string(base + 3) + ", recv_port: " + std::to_string(base + 4) +
                  "}\n  magenta_peer: {send_port: " + std::to_string(base + 5) + ", recv_port: " + std::to_string(base + 6) +
                  "}\n  crypto_keys: {Carologistics: randomkey}\n" + extra;
  auto p = rcll_test::scratch(name + ".yaml");
  std::ofstream(p) << y;
  return p.string();
}

std::string set_prod(const std::string& file, int prod) {
  std::ifstream in(file);
  std::string s((std::istreambuf_iterator<char>(in)), {});
  s.replace(s.find("PROD"), 4, std::to_string(prod));
  std::ofstream(file) << s;
  return file;
}

nlohmann::json report(const std::string& dir) {
  std::ifstream in(fs::path(dir) / "report.json");
  return nlohmann::json::parse(in);
}

void referee_start(TcpClient& ref) {
  llsf_msgs::SetTeamName tn;
  tn.set_team_color(llsf_msgs::CYAN);
  tn.set_team_name("Carologistics");
  ref.send(tn);
  llsf_msgs::SetGamePhase ph;
  ph.set_phase(llsf_msgs::GameState::PRODUCTION);
  ref.send(ph);
  llsf_msgs::SetGameState st;
  st.set_state(llsf_msgs::GameState::RUNNING);
  ref.send(st);
}

// Tests both directions in a realtime game with an external team: the referee (TCP) starts the
// game; the team's beacons (encrypted team peer) make its robots known; its prepare of the BS
// runs the machine in the sim (MachineInfo on the team peer leaves IDLE); the public peer
// carries GameState, OrderInfo and RobotInfo; the game log records what came in.
TEST(GatewayE2E, ExternalTeamRealtime) {
  int base = base_port(1);
  std::string dir = rcll_test::scratch("gw-e2e-rt").string();
  std::string file = set_prod(scenario("gw-rt", base, "  cyan: {name: Carologistics, external: true}\n", "  realtime: true\n"), 10);
  auto game = std::async(std::launch::async, [&] { return bench("run " + file + " --inproc --quiet --out " + dir); });
  std::unique_ptr<TcpClient> ref;
  ASSERT_NO_THROW(ref = std::make_unique<TcpClient>("127.0.0.1", base, 20));
  PeerClient pub("127.0.0.1", base + 1, base + 2);
  PeerClient team("127.0.0.1", base + 3, base + 4);
  referee_start(*ref);
  std::set<std::string> pub_types;
  std::string bs_state;
  std::set<std::string> bs_states;
  bool crypto = false, prepared = false, robots_seen = false;
  auto t0 = std::chrono::steady_clock::now();
  double next_beacon = 0;
  uint64_t seq = 0;
  std::vector<Received> rs, trs, srs;
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 14 &&
         game.wait_for(std::chrono::milliseconds(0)) != std::future_status::ready) {
    double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (t >= next_beacon) {
      next_beacon = t + 1;
      for (int r = 1; r <= 3; ++r) {
        llsf_msgs::BeaconSignal b;
        set_time(b.mutable_time(), 0);
        b.set_seq(seq++);
        b.set_number(static_cast<uint32_t>(r));
        b.set_team_name("Carologistics");
        b.set_peer_name("ext-" + std::to_string(r));
        b.set_team_color(llsf_msgs::CYAN);
        team.send(b);
      }
    }
    pub.poll(0.02, rs);
    for (auto& r : rs) {
      if (!r.msg) continue;
      pub_types.insert(r.msg->GetDescriptor()->name());
      if (auto* g = dynamic_cast<llsf_msgs::GameState*>(r.msg.get()))
        if (g->team_cyan() == "Carologistics" && !crypto) {
          crypto = true;
          team.set_crypto(Cipher::Aes128Cbc, "randomkey");
        }
      if (auto* ri = dynamic_cast<llsf_msgs::RobotInfo*>(r.msg.get()))
        if (ri->robots_size() == 3) robots_seen = true;
    }
    rs.clear();
    team.poll(0.02, trs);
    for (auto& r : trs)
      if (auto* mi = dynamic_cast<llsf_msgs::MachineInfo*>(r.msg.get()))
        for (const auto& m : mi->machines())
          if (m.name() == "C-BS") {
            bs_state = m.state();
            bs_states.insert(bs_state);
          }
    trs.clear();
    if (crypto && !prepared && bs_state == "IDLE") {
      llsf_msgs::PrepareMachine p;
      p.set_team_color(llsf_msgs::CYAN);
      p.set_machine("C-BS");
      p.mutable_instruction_bs()->set_side(llsf_msgs::OUTPUT);
      p.mutable_instruction_bs()->set_color(llsf_msgs::BASE_BLACK);
      team.send(p);
      prepared = true;
    }
    ref->poll(0, srs);
    srs.clear();
  }
  Result r = game.get();
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(crypto);
  EXPECT_TRUE(prepared);
  EXPECT_TRUE(robots_seen);
  EXPECT_TRUE(pub_types.count("GameState"));
  EXPECT_TRUE(pub_types.count("OrderInfo"));
  EXPECT_TRUE(pub_types.count("BeaconSignal"));
  EXPECT_TRUE(bs_states.count("PREPARED") || bs_states.count("PROCESSING") || bs_states.count("PROCESSED") ||
              bs_states.count("READY-AT-OUTPUT"))
      << "the prepare ran the BS";
  auto rep = report(dir);
  std::set<std::string> accepted;
  for (const auto& e : rep["gateway"])
    if (e.value("result", "") == "accepted") accepted.insert(e["type"].get<std::string>());
  for (const char* t : {"SetTeamName", "SetGamePhase", "SetGameState", "BeaconSignal", "PrepareMachine"})
    EXPECT_TRUE(accepted.count(t)) << t;
  std::set<int> registered;  // (a SetTeamName in PRE_GAME forgets the robots seen before it)
  for (const auto& e : rep["robots"])
    if (e["event"] == "registered" && e["team"] == "CYAN") registered.insert(e["number"].get<int>());
  EXPECT_EQ(registered, (std::set<int>{1, 2, 3}));
  fs::remove_all(dir);
}

// Tests a lockstep multi-process game with bind: host-loopback: rcll-bench opens the sockets on
// the host's loopback and hands them to rcll-gateway inside the game's namespace; the game waits
// in PRE_GAME until the referee starts it, then plays to its end.
TEST(GatewayE2E, LockstepHostLoopbackReferee) {
  int base = base_port(2);
  std::string dir = rcll_test::scratch("gw-e2e-ls").string();
  std::string file = set_prod(scenario("gw-ls", base, "  cyan: {name: Carologistics, robots: 1}\n",
                                       "  realtime: false\n  bind: host-loopback\n"), 60);
  auto game = std::async(std::launch::async, [&] { return bench("run " + file + " --quiet --out " + dir); });
  std::unique_ptr<TcpClient> ref;
  ASSERT_NO_THROW(ref = std::make_unique<TcpClient>("127.0.0.1", base, 30));
  std::vector<Received> rs;
  // The greeting comes once rcll-gateway runs (the connect itself is accepted by the socket
  // rcll-bench opened before starting it): up to 20 s on a loaded machine.
  for (int i = 0; i < 100 && rs.size() < 3; ++i) ref->poll(0.2, rs);
  ASSERT_GE(rs.size(), 3u);
  auto* gs = dynamic_cast<llsf_msgs::GameState*>(rs[2].msg.get());
  ASSERT_TRUE(gs);
  EXPECT_EQ(gs->phase(), llsf_msgs::GameState::PRE_GAME);
  EXPECT_EQ(game.wait_for(std::chrono::milliseconds(500)), std::future_status::timeout) << "waits for the referee";
  referee_start(*ref);
  bool orders = false;
  while (game.wait_for(std::chrono::milliseconds(0)) != std::future_status::ready) {
    rs.clear();
    if (!ref->poll(0.05, rs)) break;
    for (auto& r : rs)
      if (r.msg && r.msg->GetDescriptor()->name() == "OrderInfo") orders = true;
  }
  Result r = game.get();
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(orders) << "an observer over TCP got OrderInfo";
  auto rep = report(dir);
  int accepted = 0;
  for (const auto& e : rep["referee"])
    if (e["accepted"] == true) ++accepted;
  EXPECT_EQ(accepted, 3);
  EXPECT_GT(rep["sim_seconds"].get<double>(), 60.0);
  fs::remove_all(dir);
}

// Tests that a batch of gateway games whose sockets live on the host's loopback (in-process,
// several at a time) plays them one after the other, beside games without a gateway: every game
// ends ok. Each used to fail but the first, "TCP port ... cannot be bound (Address already in use)".
TEST(GatewayE2E, BatchPlaysHostLoopbackGamesOneAtATime) {
  int base = base_port(3);
  std::string file = set_prod(scenario("gw-batch", base, "  cyan: {name: Carologistics, robots: 1}\n",
                                       "  referee: internal\n  realtime: false\n  post_game_s: 0\n"), 30);
  {  // the helper writes an external referee; this batch plays the scenario's own phases
    std::ifstream in(file);
    std::string s((std::istreambuf_iterator<char>(in)), {});
    s.replace(s.find("  referee: external\n"), 20, "");
    std::ofstream(file) << s;
  }
  std::string other = rcll_test::scratch("no-gw.yaml").string();
  std::ofstream(other) << "name: no-gw\nbus: {tick_ms: 100}\ngame: {setup_s: 0, exploration_s: 0, production_s: 30}\n"
                          "teams: {cyan: {name: Carologistics, robots: 1}}\nfield: {layout: " RCLL_SOURCE_DIR
                          "/field-layouts/default.yaml}\n";
  std::string dir = rcll_test::scratch("gw-batch-out").string();
  Result r = bench("batch " + file + " " + other + " --seeds 1-3 -j 2 --no-logs --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("3 games with a gateway on the host's loopback ports: one at a time"), std::string::npos)
      << r.output;
  std::ifstream csv(dir + "/results.csv");
  std::string line;
  int ok = 0, rows = 0;
  std::getline(csv, line);  // header
  while (std::getline(csv, line)) {
    ++rows;
    if (line.find(",0,ok,") != std::string::npos) ++ok;
  }
  EXPECT_EQ(rows, 6);
  EXPECT_EQ(ok, 6) << r.output;
  fs::remove_all(dir);
  // a GNU parallel plan cannot keep them apart: it says so
  Result e = bench("batch " + file + " " + other + " --seeds 1-3 --emit parallel --out " + dir);
  ASSERT_EQ(e.code, 0) << e.output;
  EXPECT_NE(e.output.find("note: 3 games open a gateway on the host's loopback ports"), std::string::npos) << e.output;
  fs::remove_all(dir);
}

// Tests that bad gateway sections are refused before the game starts (exit 2) with the key path
// and what was expected: a non-loopback address, a missing key, a port in use.
TEST(GatewayE2E, BadInputRefusedBeforeStart) {
  int base = base_port(3);
  std::string f1 = set_prod(scenario("gw-bad1", base, "  cyan: {name: Carologistics, robots: 1}\n", "  address: 0.0.0.0\n"), 60);
  const std::string out = rcll_test::scratch("gw-bad").string();
  Result r1 = bench("run " + f1 + " --inproc --quiet --out " + out);
  EXPECT_EQ(r1.code, 2) << r1.output;
  EXPECT_NE(r1.output.find("gateway.address"), std::string::npos) << r1.output;
  std::string f2 = set_prod(scenario("gw-bad2", base, "  cyan: {name: Other, external: true}\n", ""), 60);
  Result r2 = bench("check " + f2);
  EXPECT_EQ(r2.code, 2) << r2.output;
  EXPECT_NE(r2.output.find("gateway.crypto_keys"), std::string::npos) << r2.output;
  int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(static_cast<uint16_t>(base));
  inet_pton(AF_INET, "127.0.0.1", &sa.sin_addr);
  ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa), 0);
  listen(fd, 1);
  std::string f3 = set_prod(scenario("gw-bad3", base, "  cyan: {name: Carologistics, robots: 1}\n", "  bind: host-loopback\n"), 60);
  auto t0 = std::chrono::steady_clock::now();
  Result r3 = bench("run " + f3 + " --quiet --out " + out);
  close(fd);
  EXPECT_EQ(r3.code, 2) << r3.output;
  EXPECT_NE(r3.output.find("gateway.server_port"), std::string::npos) << r3.output;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0) << "refused before any process starts";
}

}  // namespace

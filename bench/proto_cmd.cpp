#include "bench/proto_cmd.h"

#include <chrono>
#include <charconv>
#include <cstdio>
#include <map>
#include <sstream>

#include "BeaconSignal.pb.h"
#include "GameInfo.pb.h"
#include "GameState.pb.h"
#include "MachineCommands.pb.h"
#include "MachineInfo.pb.h"
#include "MachineInstructions.pb.h"
#include "MachineReport.pb.h"
#include "OrderInfo.pb.h"
#include "RobotCommands.pb.h"
#include "bench/cli_checks.h"
#include "bus/exit_codes.h"
#include "gateway/client.h"
#include "gateway/translate.h"

namespace rcll::bench {
namespace {
using namespace rcll::gateway;
namespace pb = google::protobuf;

struct ProtoOptions {
  std::string host = "127.0.0.1";
  int port = 4444;
  // observe
  std::string via = "tcp";            // tcp | public | cyan | magenta
  std::string key;                    // team key (encrypted team peer)
  double duration = 5;
  int count = 0;
  std::vector<std::string> types;
  bool summary = false;
  std::vector<int> public_ports{4444, 4445};   // bind, send (the tools' side)
  std::vector<int> team_ports;                 // default by colour
  // send
  std::vector<std::string> commands;
  double wait = 0.3;
  // team
  std::string team = "cyan", name = "Carologistics";
  int robots = 1;
  std::vector<std::string> prepares, reports;
  bool plain = false;
};
ProtoOptions g_opt;
CLI::App *g_observe = nullptr, *g_send = nullptr, *g_team = nullptr;

double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
double epoch_s() { return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count(); }

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}

struct BadArg : std::runtime_error {
  using std::runtime_error::runtime_error;
};

template <class E>
E enum_arg(const std::string& v, bool (*parse)(const std::string&, E*), const std::string& what) {
  E e{};
  if (!parse(v, &e)) throw BadArg("unknown " + what + " '" + v + "'");
  return e;
}

// A decimal number 0..2^32-1 (std::stoul would take "12x", wrap "-1" and throw its own error).
uint32_t number_arg(const std::string& v, const char* what) {
  uint32_t n = 0;
  auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
  if (v.empty() || ec != std::errc() || p != v.data() + v.size())
    throw BadArg(std::string("expected a number 0..4294967295 for ") + what + ", got '" + v + "'");
  return n;
}

llsf_msgs::Team team_arg(const std::string& v) {
  if (v == "cyan" || v == "CYAN") return llsf_msgs::CYAN;
  if (v == "magenta" || v == "MAGENTA") return llsf_msgs::MAGENTA;
  throw BadArg("expected cyan or magenta, got '" + v + "'");
}

// `yes` (or "true") -> true, `no` (or "false") -> false, anything else refused
bool flag_arg(const std::string& v, const char* yes, const char* no, const char* what) {
  if (v == yes || v == "true") return true;
  if (v == no || v == "false") return false;
  throw BadArg(std::string(what) + ": expected " + yes + " or " + no + ", got '" + v + "'");
}

std::vector<uint8_t> hex_bytes(const std::string& h) {
  // an even number of hex digits (an odd last digit was dropped, a non-hex one threw stoul's "stoul")
  if (h.empty() || h.size() % 2 != 0 || h.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
    throw BadArg("raw: expected an even number of hex digits, got '" + h + "'");
  std::vector<uint8_t> b;
  for (std::size_t i = 0; i + 1 < h.size(); i += 2) b.push_back(static_cast<uint8_t>(std::stoul(h.substr(i, 2), nullptr, 16)));
  return b;
}

// "phase PRODUCTION" -> the controller message (or raw bytes for "raw HEX").
std::unique_ptr<pb::Message> controller_message(const std::vector<std::string>& w, std::vector<uint8_t>& raw) {
  auto need = [&](std::size_t n, const char* usage) {
    if (w.size() != n) throw BadArg(std::string("usage: ") + usage);
  };
  const std::string& c = w.at(0);
  if (c == "team-name") {
    if (w.size() < 2 || w.size() > 3) throw BadArg("usage: team-name cyan|magenta [NAME]");
    auto m = std::make_unique<llsf_msgs::SetTeamName>();
    m->set_team_color(team_arg(w[1]));
    m->set_team_name(w.size() == 3 ? w[2] : "");
    return m;
  }
  if (c == "phase") {
    need(2, "phase PRE_GAME|SETUP|EXPLORATION|PRODUCTION|POST_GAME");
    auto m = std::make_unique<llsf_msgs::SetGamePhase>();
    m->set_phase(enum_arg<llsf_msgs::GameState_Phase>(w[1], llsf_msgs::GameState_Phase_Parse, "phase"));
    return m;
  }
  if (c == "state") {
    need(2, "state INIT|WAIT_START|RUNNING|PAUSED");
    auto m = std::make_unique<llsf_msgs::SetGameState>();
    m->set_state(enum_arg<llsf_msgs::GameState_State>(w[1], llsf_msgs::GameState_State_Parse, "state"));
    return m;
  }
  if (c == "randomize") return std::make_unique<llsf_msgs::RandomizeField>();
  if (c == "machine-state") {
    need(3, "machine-state MACHINE IDLE|RESET|...");
    auto m = std::make_unique<llsf_msgs::SetMachineState>();
    m->set_machine_name(w[1]);
    m->set_state(enum_arg<llsf_msgs::MachineState>(w[2], llsf_msgs::MachineState_Parse, "machine state"));
    return m;
  }
  if (c == "add-base") {
    need(2, "add-base MACHINE");
    auto m = std::make_unique<llsf_msgs::MachineAddBase>();
    m->set_machine_name(w[1]);
    return m;
  }
  if (c == "lights") {
    need(5, "lights MACHINE RED YELLOW GREEN (each OFF|ON|BLINK)");
    auto m = std::make_unique<llsf_msgs::SetMachineLights>();
    m->set_machine_name(w[1]);
    for (int i = 0; i < 3; ++i) {
      auto* l = m->add_lights();
      l->set_color(static_cast<llsf_msgs::LightColor>(i));
      l->set_state(enum_arg<llsf_msgs::LightState>(w[2 + i], llsf_msgs::LightState_Parse, "light state"));
    }
    return m;
  }
  if (c == "delivered") {
    need(3, "delivered cyan|magenta ORDER_ID");
    auto m = std::make_unique<llsf_msgs::SetOrderDelivered>();
    m->set_order_id(number_arg(w[2], "ORDER_ID"));
    m->set_team_color(team_arg(w[1]));
    return m;
  }
  if (c == "confirm") {
    need(3, "confirm DELIVERY_ID yes|no");
    auto m = std::make_unique<llsf_msgs::ConfirmDelivery>();
    m->set_delivery_id(number_arg(w[1], "DELIVERY_ID"));
    m->set_correct(flag_arg(w[2], "yes", "no", "confirm"));
    return m;
  }
  if (c == "maintenance") {
    need(4, "maintenance cyan|magenta NUMBER on|off");
    auto m = std::make_unique<llsf_msgs::SetRobotMaintenance>();
    m->set_team_color(team_arg(w[1]));
    m->set_robot_number(number_arg(w[2], "NUMBER"));
    m->set_maintenance(flag_arg(w[3], "on", "off", "maintenance"));
    return m;
  }
  if (c == "raw") {
    need(2, "raw HEXBYTES");
    raw = hex_bytes(w[1]);
    return nullptr;
  }
  throw BadArg("unknown command '" + c +
               "' (team-name, phase, state, randomize, machine-state, add-base, lights, delivered, confirm, maintenance, raw)");
}

void print(const std::string& via, const Received& r, double t0) {
  if (!r.msg) {
    std::printf("%8.3f %-8s undecodable: %s\n", now_s() - t0, via.c_str(), r.error.c_str());
  } else {
    std::printf("%8.3f %-8s %s %s\n", now_s() - t0, via.c_str(), r.msg->GetDescriptor()->name().c_str(),
                r.msg->ShortDebugString().c_str());
  }
  std::fflush(stdout);
}

bool wanted(const Received& r) {
  if (g_opt.types.empty()) return true;
  std::string n = r.msg ? r.msg->GetDescriptor()->name() : "undecodable";
  for (const auto& t : g_opt.types)
    if (t == n) return true;
  return false;
}

std::vector<int> team_ports(const std::string& team) {
  if (!g_opt.team_ports.empty()) return g_opt.team_ports;
  return team == "magenta" ? std::vector<int>{4442, 4447} : std::vector<int>{4441, 4446};
}

int cmd_observe() {
  double t0 = now_s();
  std::map<std::string, int> seen;
  int n = 0;
  auto handle = [&](const std::string& via, std::vector<Received>& rs) {
    for (auto& r : rs) {
      if (!wanted(r)) continue;
      if (g_opt.count > 0 && n >= g_opt.count) break;
      ++n;
      ++seen[r.msg ? r.msg->GetDescriptor()->name() : "undecodable"];
      if (!g_opt.summary) print(via, r, t0);
    }
    rs.clear();
  };
  std::vector<Received> rs;
  if (g_opt.via == "tcp") {
    TcpClient c(g_opt.host, g_opt.port, 5);
    while (now_s() - t0 < g_opt.duration && (g_opt.count == 0 || n < g_opt.count)) {
      if (!c.poll(0.1, rs)) {
        handle("tcp", rs);
        std::fprintf(stderr, "proto observe: the server closed the connection\n");
        break;
      }
      handle("tcp", rs);
    }
  } else {
    bool team = g_opt.via == "cyan" || g_opt.via == "magenta";
    if (!team && g_opt.via != "public") throw BadArg("--via expects tcp, public, cyan or magenta");
    std::vector<int> p = team ? team_ports(g_opt.via) : g_opt.public_ports;
    PeerClient c(g_opt.host, p.at(0), p.at(1));
    if (team && !g_opt.key.empty()) c.set_crypto(Cipher::Aes128Cbc, g_opt.key);
    while (now_s() - t0 < g_opt.duration && (g_opt.count == 0 || n < g_opt.count)) {
      c.poll(0.1, rs);
      handle(g_opt.via, rs);
    }
  }
  for (const auto& [k, v] : seen) std::printf("%-20s %d\n", k.c_str(), v);
  if (g_opt.summary) std::printf("total %d messages in %.1f s\n", n, now_s() - t0);
  return n > 0 ? kExitOk : kExitFailure;
}

int cmd_send() {
  // every command is read before anything is sent: a bad one sends none of them
  struct Out {
    std::unique_ptr<google::protobuf::Message> msg;
    std::vector<uint8_t> raw;
  };
  std::vector<Out> outs;
  for (const auto& cmd : g_opt.commands) {
    auto w = words(cmd);
    if (w.empty()) continue;
    Out o;
    try {
      o.msg = controller_message(w, o.raw);
    } catch (const BadArg& e) {
      throw BadArg("-c '" + cmd + "': " + e.what());
    }
    outs.push_back(std::move(o));
  }
  TcpClient c(g_opt.host, g_opt.port, 5);
  for (const auto& o : outs) {
    if (o.msg) {
      c.send(*o.msg);
      std::printf("sent %s %s\n", o.msg->GetDescriptor()->name().c_str(), o.msg->ShortDebugString().c_str());
    } else {
      c.send_raw(o.raw);
      std::printf("sent %zu raw bytes\n", o.raw.size());
    }
  }
  std::vector<Received> rs;
  double t0 = now_s();
  while (now_s() - t0 < g_opt.wait) {
    if (!c.poll(0.05, rs)) break;
  }
  for (auto& r : rs)
    if (r.msg && (r.msg->GetDescriptor()->name() == "AttentionMessage" || r.msg->GetDescriptor()->name() == "GameState"))
      print("tcp", r, t0);
  return kExitOk;
}

// A minimal external team (refbox-protocol-2019.md section e): its state between two polls.
struct TeamPlay {
  llsf_msgs::Team color = llsf_msgs::CYAN;
  double t0 = 0, next_beacon = 0, next_report = 0;
  uint64_t seq = 0;
  bool crypto = false;
  llsf_msgs::GameState gs;
  std::map<std::string, std::string> mstate;  // machine -> state from MachineInfo
  std::vector<bool> prepared;
  std::map<std::string, int> seen;
};

void send_beacons(TeamPlay& tp, PeerClient& team) {
  for (int r = 1; r <= g_opt.robots; ++r) {
    llsf_msgs::BeaconSignal b;
    set_time(b.mutable_time(), epoch_s());
    b.set_seq(tp.seq++);
    b.set_number(static_cast<uint32_t>(r));
    b.set_team_name(g_opt.name);
    b.set_peer_name("R-" + std::to_string(r));
    b.set_team_color(tp.color);
    auto* p = b.mutable_pose();
    set_time(p->mutable_timestamp(), epoch_s());
    p->set_x(static_cast<float>(-1.0 * r));
    p->set_y(0.5f);
    p->set_ori(0);
    team.send(b);
  }
}

// The --report entries as one MachineReport (read at the start: a bad entry is refused before the game).
llsf_msgs::MachineReport report_message(llsf_msgs::Team color) {
  llsf_msgs::MachineReport rep;
  rep.set_team_color(color);
  for (const auto& spec : g_opt.reports) {
    auto w = words(spec);
    if (w.empty()) continue;
    if (w.size() > 3) throw BadArg("--report '" + spec + "': expected 'MACHINE [ZONE [ROTATION]]', e.g. 'C-BS C_Z11 90'");
    auto* e = rep.add_machines();
    e->set_name(w[0]);
    try {
      if (w.size() > 1) e->set_zone(enum_arg<llsf_msgs::Zone>(w[1], llsf_msgs::Zone_Parse, "zone"));
      if (w.size() > 2) e->set_rotation(number_arg(w[2], "rotation"));
    } catch (const BadArg& x) {
      throw BadArg("--report '" + spec + "': " + x.what());
    }
  }
  return rep;
}

void send_report(const llsf_msgs::MachineReport& rep, PeerClient& team, double t) {
  team.send(rep);
  std::printf("%8.3f sent MachineReport %s\n", t, rep.ShortDebugString().c_str());
}

// "C-BS INPUT BASE_RED", "C-DS 3", "C-CS1 RETRIEVE_CAP", "C-RS1 RING_BLUE", "C-SS RETRIEVE"
llsf_msgs::PrepareMachine prepare_message(const std::string& spec, const std::vector<std::string>& w,
                                          llsf_msgs::Team color) {
  llsf_msgs::PrepareMachine p;
  p.set_team_color(color);
  p.set_machine(w[0]);
  const std::string type = w[0].size() > 3 ? w[0].substr(2, 2) : "";
  if (type == "BS" && w.size() == 3) {
    p.mutable_instruction_bs()->set_side(enum_arg<llsf_msgs::MachineSide>(w[1], llsf_msgs::MachineSide_Parse, "side"));
    p.mutable_instruction_bs()->set_color(enum_arg<llsf_msgs::BaseColor>(w[2], llsf_msgs::BaseColor_Parse, "base colour"));
  } else if (type == "DS" && w.size() == 2) {
    p.mutable_instruction_ds()->set_order_id(number_arg(w[1], "ORDER_ID"));
  } else if (type == "CS" && w.size() == 2) {
    p.mutable_instruction_cs()->set_operation(enum_arg<llsf_msgs::CSOp>(w[1], llsf_msgs::CSOp_Parse, "cap operation"));
  } else if (type == "RS" && w.size() == 2) {
    p.mutable_instruction_rs()->set_ring_color(enum_arg<llsf_msgs::RingColor>(w[1], llsf_msgs::RingColor_Parse, "ring colour"));
  } else if (type == "SS" && w.size() == 2) {
    p.mutable_instruction_ss()->set_operation(enum_arg<llsf_msgs::SSOp>(w[1], llsf_msgs::SSOp_Parse, "SS operation"));
  } else {
    throw BadArg("--prepare '" + spec + "': expected 'C-BS INPUT BASE_RED', 'C-RS1 RING_BLUE', "
                 "'C-CS1 RETRIEVE_CAP', 'C-DS 3' or 'C-SS RETRIEVE'");
  }
  return p;
}

// The --prepare entries (read at the start: a bad entry is refused before the game).
std::vector<llsf_msgs::PrepareMachine> prepare_messages(llsf_msgs::Team color) {
  std::vector<llsf_msgs::PrepareMachine> v;
  for (const auto& spec : g_opt.prepares) {
    auto w = words(spec);
    if (w.empty()) throw BadArg("--prepare '': expected 'C-BS INPUT BASE_RED', 'C-RS1 RING_BLUE', ...");
    try {
      v.push_back(prepare_message(spec, w, color));
    } catch (const BadArg& x) {
      const std::string m = x.what();
      throw BadArg(m.rfind("--prepare", 0) == 0 ? m : "--prepare '" + spec + "': " + m);
    }
  }
  return v;
}

// Each --prepare once, when its machine is IDLE in PRODUCTION/RUNNING.
void send_prepares(TeamPlay& tp, const std::vector<llsf_msgs::PrepareMachine>& preps, PeerClient& team, double t) {
  for (std::size_t i = 0; i < preps.size(); ++i) {
    if (tp.prepared[i]) continue;
    auto st = tp.mstate.find(preps[i].machine());
    if (st == tp.mstate.end() || st->second != "IDLE") continue;
    const llsf_msgs::PrepareMachine& p = preps[i];
    team.send(p);
    tp.prepared[i] = true;
    std::printf("%8.3f sent PrepareMachine %s\n", t, p.ShortDebugString().c_str());
  }
}

void on_team_received(TeamPlay& tp, PeerClient& team, const Received& r) {
  if (!r.msg) {
    ++tp.seen["undecodable"];
    return;
  }
  const std::string n = r.msg->GetDescriptor()->name();
  ++tp.seen[n];
  if (auto* g = dynamic_cast<llsf_msgs::GameState*>(r.msg.get())) {
    if (g->phase() != tp.gs.phase() || g->state() != tp.gs.state())
      std::printf("%8.3f GameState %s\n", now_s() - tp.t0, g->ShortDebugString().c_str());
    tp.gs = *g;
    const bool ours = (tp.color == llsf_msgs::CYAN ? tp.gs.team_cyan() : tp.gs.team_magenta()) == g_opt.name;
    const bool want = ours && !g_opt.plain && !g_opt.key.empty();
    if (want != tp.crypto) {
      tp.crypto = want;
      team.set_crypto(want ? Cipher::Aes128Cbc : Cipher::None, g_opt.key);
      std::printf("%8.3f team peer %s\n", now_s() - tp.t0, want ? "encrypted (aes-128-cbc)" : "plain");
    }
  } else if (auto* mi = dynamic_cast<llsf_msgs::MachineInfo*>(r.msg.get())) {
    for (const auto& m : mi->machines()) tp.mstate[m.name()] = m.state();
  } else if (n == "MachineReportInfo" || n == "RingInfo" || n == "OrderInfo") {
    if (tp.seen[n] == 1) std::printf("%8.3f %s %s\n", now_s() - tp.t0, n.c_str(), r.msg->ShortDebugString().c_str());
  }
}

int cmd_team() {
  TeamPlay tp;
  tp.color = team_arg(g_opt.team);
  const llsf_msgs::MachineReport report = report_message(tp.color);
  const std::vector<llsf_msgs::PrepareMachine> preps = prepare_messages(tp.color);
  tp.prepared.assign(preps.size(), false);
  std::vector<int> ports = team_ports(g_opt.team);
  PeerClient pub(g_opt.host, g_opt.public_ports.at(0), g_opt.public_ports.at(1));
  PeerClient team(g_opt.host, ports.at(0), ports.at(1));
  tp.t0 = now_s();
  std::vector<Received> rs;
  while (now_s() - tp.t0 < g_opt.duration) {
    const double t = now_s() - tp.t0;
    if (t >= tp.next_beacon) {
      tp.next_beacon = t + 1.0;
      send_beacons(tp, team);
    }
    if (tp.gs.phase() == llsf_msgs::GameState::EXPLORATION && !g_opt.reports.empty() && t >= tp.next_report) {
      tp.next_report = t + 2.0;
      send_report(report, team, t);
    }
    if (tp.gs.phase() == llsf_msgs::GameState::PRODUCTION && tp.gs.state() == llsf_msgs::GameState::RUNNING)
      send_prepares(tp, preps, team, t);
    pub.poll(0.02, rs);
    team.poll(0.02, rs);
    for (auto& r : rs) on_team_received(tp, team, r);
    rs.clear();
    std::fflush(stdout);
  }
  for (const auto& [k, v] : tp.seen) std::printf("%-20s %d\n", k.c_str(), v);
  return tp.seen.count("GameState") ? kExitOk : kExitFailure;
}

}  // namespace

CLI::App* add_proto_command(CLI::App& app) {
  auto* p = app.add_subcommand("proto", "a client of the 2019 refbox protocol (protobuf over TCP/UDP): observe, "
                                        "send controller messages, play a minimal external team");
  p->require_subcommand(1);
  p->add_option("--host", g_opt.host, "refbox / gateway address (default 127.0.0.1)");
  g_observe = p->add_subcommand("observe", "print decoded messages (GameState, OrderInfo, MachineInfo, ...)");
  g_observe->add_option("--via", g_opt.via, "tcp (default), public, cyan or magenta");
  g_observe->add_option("--port", g_opt.port, "TCP port (default 4444)")->check(whole_within(1, 65535));
  g_observe->add_option("--key", g_opt.key, "team key for an encrypted team peer (aes-128-cbc)");
  g_observe->add_option("--duration", g_opt.duration, "seconds to listen (default 5)")->check(positive_number());
  g_observe->add_option("--count", g_opt.count, "stop after N messages")->check(whole_at_least(1));
  g_observe->add_option("--type", g_opt.types, "only these message types (e.g. GameState); repeatable");
  g_observe->add_flag("--summary", g_opt.summary, "only count messages per type");
  g_observe->add_option("--public-ports", g_opt.public_ports, "public peer: bind and send port (default 4444 4445)")->expected(2)->check(whole_within(1, 65535));
  g_observe->add_option("--team-ports", g_opt.team_ports, "team peer: bind and send port (default 4441 4446 / 4442 4447)")->expected(2)->check(whole_within(1, 65535));
  g_send = p->add_subcommand("send", "send controller messages over TCP (the referee's tools)");
  g_send->add_option("--port", g_opt.port, "TCP port (default 4444)")->check(whole_within(1, 65535));
  g_send->add_option("-c,--command", g_opt.commands,
                     "'team-name cyan NAME', 'phase PRODUCTION', 'state RUNNING', 'machine-state C-BS RESET', "
                     "'add-base C-RS1', 'lights C-BS ON OFF BLINK', 'delivered cyan 3', 'confirm 1 yes', "
                     "'maintenance cyan 2 on', 'randomize', 'raw HEX'; repeatable, sent in order")
      ->required();
  g_send->add_option("--wait", g_opt.wait, "seconds to print answers (AttentionMessage, GameState) after sending (default 0.3)")->check(nonnegative_number());
  g_team = p->add_subcommand("team", "a minimal external team: beacons, reports in EXPLORATION, prepares in PRODUCTION");
  g_team->add_option("--team", g_opt.team, "cyan (default) or magenta");
  g_team->add_option("--name", g_opt.name, "team name (default Carologistics)");
  g_team->add_option("--key", g_opt.key, "team key (aes-128-cbc once the public GameState names the team)");
  g_team->add_flag("--plain", g_opt.plain, "never encrypt the team peer");
  g_team->add_option("--robots", g_opt.robots, "robots sending beacons, 1..3 (default 1)")->check(whole_within(1, 3));
  g_team->add_option("--duration", g_opt.duration, "seconds to play (default 5)")->check(positive_number());
  g_team->add_option("--prepare", g_opt.prepares, "prepare once the machine is IDLE in PRODUCTION: 'C-BS INPUT BASE_RED'; repeatable");
  g_team->add_option("--report", g_opt.reports, "exploration report entry 'C-BS C_Z11 90'; repeatable");
  g_team->add_option("--public-ports", g_opt.public_ports, "public peer: bind and send port (default 4444 4445)")->expected(2)->check(whole_within(1, 65535));
  g_team->add_option("--team-ports", g_opt.team_ports, "team peer: bind and send port (default 4441 4446 / 4442 4447)")->expected(2)->check(whole_within(1, 65535));
  return p;
}

int run_proto_command() {
  try {
    if (*g_observe) return cmd_observe();
    if (*g_send) return cmd_send();
    if (*g_team) return cmd_team();
  } catch (const BadArg& e) {
    std::fprintf(stderr, "rcll-bench proto: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rcll-bench proto: %s\n", e.what());
    return kExitFailure;
  }
  return kExitInternal;
}

}  // namespace rcll::bench

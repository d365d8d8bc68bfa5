// Referee / controller commands (REFEREE, from an outside controller through rcll-gateway): the
// 2019 refbox's SetTeamName, SetGamePhase, SetGameState, SetMachineState, MachineAddBase,
// SetMachineLights, SetOrderDelivered, ConfirmDelivery, SetRobotMaintenance and RandomizeField,
// each checked against the phase and state the 2019 rules accept it in
// (refbox-protocol-2019.md section c). A refusal is an ATTENTION message and a `referee` report line.
#include <algorithm>

#include "bus/channels.h"
#include "refbox/game.h"

namespace rcll::refbox {
using domain::Phase;
using nlohmann::json;
using R = rcll::referee_command_t;
using C = rcll::mps_command_t;

namespace {
const char* command_name(int c) {
  switch (c) {
    case R::SET_TEAM_NAME: return "SetTeamName";
    case R::SET_GAME_PHASE: return "SetGamePhase";
    case R::SET_GAME_STATE: return "SetGameState";
    case R::SET_MACHINE_STATE: return "SetMachineState";
    case R::MACHINE_ADD_BASE: return "MachineAddBase";
    case R::SET_MACHINE_LIGHTS: return "SetMachineLights";
    case R::SET_ORDER_DELIVERED: return "SetOrderDelivered";
    case R::CONFIRM_DELIVERY: return "ConfirmDelivery";
    case R::SET_ROBOT_MAINTENANCE: return "SetRobotMaintenance";
    case R::RANDOMIZE_FIELD: return "RandomizeField";
  }
  return "unknown command";
}
bool machine_command(int c) { return c == R::SET_MACHINE_STATE || c == R::MACHINE_ADD_BASE || c == R::SET_MACHINE_LIGHTS; }
bool valid_phase(int p) { return p == 0 || p == 10 || p == 20 || p == 30 || p == 40; }
const char* state_name(int s) {
  static const char* n[] = {"INIT", "WAIT_START", "RUNNING", "PAUSED"};
  return s >= 0 && s <= 3 ? n[s] : "?";
}
}  // namespace

void Game::enter_phase_exact(Phase p) {
  start_phase(p);
  if (p == Phase::PostGame) st_.state = rcll::game_state_t::STATE_PAUSED;
}

void Game::referee_answer(const rcll::referee_command_t& c, bool accepted, json j) {
  j["t"] = st_.game_time;
  j["command"] = command_name(c.command);
  if (machine_command(c.command)) j["machine"] = c.name;
  j["source"] = c.source;
  j["accepted"] = accepted;
  report("referee", j);
}

void Game::referee_refuse(const rcll::referee_command_t& c, const std::string& why) {
  int team = c.team == 0 || c.team == 1 ? c.team : -1;
  if (machine_command(c.command)) {
    auto it = st_.machines.find(c.name);
    team = it != st_.machines.end() ? static_cast<int>(it->second.team) : -1;
  }
  attention(team, std::string(command_name(c.command)) + " refused: " + why);
  referee_answer(c, false, json{{"reason", why}});
}

void Game::on_referee(const rcll::referee_command_t& c) {
  auto refuse = [&](const std::string& why) { referee_refuse(c, why); };
  auto ok = [&](json extra) { referee_answer(c, true, std::move(extra)); };
  const bool team_ok = c.team == 0 || c.team == 1;
  switch (c.command) {
    case R::SET_TEAM_NAME: {
      if (!team_ok) return refuse("team colour must be CYAN or MAGENTA");
      if (st_.phase == Phase::PostGame) return refuse("the game is over");
      (c.team == 0 ? st_.team_cyan : st_.team_magenta) = c.name;
      if (st_.phase == Phase::PreGame)  // a new team: the robots known so far are forgotten
        for (auto it = st_.robots.begin(); it != st_.robots.end();)
          it = it->first.first == c.team ? st_.robots.erase(it) : std::next(it);
      return ok(json{{"team", domain::to_string(static_cast<Team>(c.team))}, {"name", c.name}});
    }
    case R::SET_GAME_PHASE: {
      if (!valid_phase(c.value)) return refuse("unknown phase " + std::to_string(c.value));
      Phase p = static_cast<Phase>(c.value);
      if (st_.phase == Phase::PostGame) return refuse("the game is over");
      if (p == st_.phase) return ok(json{{"phase", domain::to_string(p)}, {"unchanged", true}});
      enter_phase_exact(p);
      return ok(json{{"phase", domain::to_string(p)}});
    }
    case R::SET_GAME_STATE: {
      if (c.value < 0 || c.value > 3) return refuse("unknown state " + std::to_string(c.value));
      if (st_.phase == Phase::PostGame) return refuse("the game is over");
      st_.state = static_cast<int8_t>(c.value);
      return ok(json{{"state", state_name(c.value)}});
    }
    case R::RANDOMIZE_FIELD:
      if (st_.phase != Phase::PreGame && st_.phase != Phase::Setup) return refuse("only in PRE_GAME or SETUP");
      return refuse("the field is fixed by the scenario (field.layout or field.generate) and built in the simulator");
    case R::SET_ORDER_DELIVERED:
      return referee_delivered(c);
    case R::CONFIRM_DELIVERY: {
      auto it = std::find_if(st_.deliveries.begin(), st_.deliveries.end(), [&](const Delivery& d) { return d.id == c.value; });
      if (it == st_.deliveries.end()) return refuse("unknown delivery " + std::to_string(c.value));
      if (it->confirmed) return refuse("delivery " + std::to_string(c.value) + " is already confirmed");
      it->confirmed = true;
      if (c.flag) score_delivery(*it);
      else it->scored = true;  // rejected by the referee: no points
      return ok(json{{"delivery", c.value}, {"correct", c.flag}});
    }
    case R::SET_ROBOT_MAINTENANCE:
      return referee_maintenance(c);
    case R::SET_MACHINE_STATE:
    case R::MACHINE_ADD_BASE:
    case R::SET_MACHINE_LIGHTS:
      return referee_machine(c);
  }
  refuse("unknown command code " + std::to_string(c.command));
}

void Game::referee_delivered(const rcll::referee_command_t& c) {
  auto refuse = [&](const std::string& why) { referee_refuse(c, why); };
  auto ok = [&](json extra) { referee_answer(c, true, std::move(extra)); };
  const bool team_ok = c.team == 0 || c.team == 1;
  if (!team_ok) return refuse("team colour must be CYAN or MAGENTA");
  if (st_.phase != Phase::Production) return refuse("only in PRODUCTION");
  if (!find_order(c.value)) return refuse("unknown order " + std::to_string(c.value));
  Delivery d;
  d.id = st_.next_delivery++;
  d.team = static_cast<Team>(c.team);
  d.order = c.value;
  d.t = st_.game_time;
  d.confirmed = true;
  st_.deliveries.push_back(d);
  report("deliveries", delivery_record(d, json{{"by_referee", true}}));
  score_delivery(st_.deliveries.back());
  return ok(json{{"team", domain::to_string(d.team)}, {"order", c.value}, {"delivery", d.id}});
}

void Game::referee_maintenance(const rcll::referee_command_t& c) {
  auto refuse = [&](const std::string& why) { referee_refuse(c, why); };
  auto ok = [&](json extra) { referee_answer(c, true, std::move(extra)); };
  const bool team_ok = c.team == 0 || c.team == 1;
  if (!team_ok) return refuse("team colour must be CYAN or MAGENTA");
  auto it = st_.robots.find({c.team, c.value});
  if (it == st_.robots.end()) return refuse("no robot " + std::to_string(c.value) + " of that team is known (beacons)");
  Robot& r = it->second;
  if (r.state == rcll::robot_t::DISQUALIFIED) return refuse("robot " + r.name + " is disqualified");
  if (!c.flag) {
    if (r.state != rcll::robot_t::MAINTENANCE) return refuse("robot " + r.name + " is not in maintenance");
    r.state = rcll::robot_t::ACTIVE;
    return ok(json{{"robot", r.number}, {"maintenance", false}});
  }
  if (r.state == rcll::robot_t::MAINTENANCE) return refuse("robot " + r.name + " is already in maintenance");
  if (!start_maintenance(r)) return ok(json{{"robot", r.number}, {"maintenance", true}, {"disqualified", true}});
  return ok(json{{"robot", r.number}, {"maintenance", true}, {"cycle", r.maint_cycles}});
}

void Game::referee_machine(const rcll::referee_command_t& c) {
  auto it = st_.machines.find(c.name);
  auto refuse = [&](const std::string& why) { referee_refuse(c, why); };
  auto ok = [&](json extra) { referee_answer(c, true, std::move(extra)); };
  if (it == st_.machines.end()) return refuse("unknown machine '" + c.name + "'");
  Machine& m = it->second;
  if (c.command == R::SET_MACHINE_LIGHTS) {
    std::array<int8_t, 3> l{};
    for (int i = 0; i < 3; ++i) {
      if (c.lights[i] < 0 || c.lights[i] > 2) return refuse("light states are OFF, ON or BLINK");
      l[static_cast<std::size_t>(i)] = c.lights[i];
    }
    m.lights = l;
    m.lights_sent = true;
    m.lights_override = true;
    m.override_state = m.state;
    m.override_phase = st_.phase;
    send(m.name, C::SET_LIGHTS, l[0], l[1], l[2]);
    return ok(json{{"lights", {l[0], l[1], l[2]}}});
  }
  if (st_.phase != Phase::Production || st_.state != rcll::game_state_t::STATE_RUNNING)
    return refuse("only in PRODUCTION while RUNNING");
  if (c.command == R::MACHINE_ADD_BASE) {
    if (m.type != domain::MachineType::RS) return refuse("only ring stations take additional bases");
    if (m.state == MState::Broken || m.state == MState::Down) return refuse("the machine is " + std::string(to_string(m.state)));
    m.slide_seen += 1;
    award(m.team, cfg_.scoring.additional_base, "additional-base", json{{"machine", m.name}, {"by_referee", true}});
    if (unused_slide(m) > cfg_.machine.rs_slide_max)
      break_machine(m, "more than " + std::to_string(cfg_.machine.rs_slide_max) + " unused bases on the slide");
    return ok(json{{"slide", unused_slide(m)}});
  }
  switch (c.value) {
    case R::MS_RESET:
      if (m.state == MState::Down) return refuse("the machine is DOWN");
      break_machine(m, "set BROKEN by the controller");
      return ok(json{{"state", "RESET"}});
    case R::MS_IDLE:
      if (m.state == MState::Down) return refuse("the machine is DOWN");
      m.task = Task::None;
      m.wait_cmd = 0;
      m.wp = 0;
      m.reset_cmd = send(m.name, C::RESET);
      set_state(m, MState::Idle);
      return ok(json{{"state", "IDLE"}});
    default:
      return refuse("machine state " + std::to_string(c.value) +
                    " (AVAILABLE, PROCESSED, DELIVERED, RETRIEVED) belongs to the 2014 machines, not the 2019 MPS");
  }
}

rcll::machine_info_t Game::machine_info_all() const {
  rcll::machine_info_t all{};
  all.team = -1;
  for (Team t : {Team::Cyan, Team::Magenta}) {
    rcll::machine_info_t mi = machine_info_msg(t);
    for (auto& m : mi.machines) {
      m.state = to_string(st_.machines.at(m.name).state);
      all.machines.push_back(m);
    }
  }
  all.nmachines = static_cast<int32_t>(all.machines.size());
  return all;
}

// All 14 machines with the controllers' fields (state in every phase, lights, loaded_with) on
// MACHINE_INFO_ALL, for rcll-gateway's TCP MachineInfo: looked at every 0.25 s (the rate the
// gateway sends it at, net.clp), published when it changed and at least every 2 s.
void Game::publish_machines_all() {
  if (st_.now < st_.next_machines_check) return;
  st_.next_machines_check = st_.now + 0.25;
  rcll::machine_info_t all = machine_info_all();
  std::vector<uint8_t> buf(static_cast<std::size_t>(all.getEncodedSize()));
  all.encode(buf.data(), 0, static_cast<int>(buf.size()));
  if (buf == st_.last_machines_all && st_.now < st_.next_machines_all) return;
  st_.last_machines_all = std::move(buf);
  st_.next_machines_all = st_.now + 2.0;
  out_->pubs.push_back({bus::channel::kMachineInfoAll.name, all});
}

}  // namespace rcll::refbox

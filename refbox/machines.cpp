// Machine state machines: prepare validation, flows commanding the sim's PLCs, timeouts,
// BROKEN and DOWN, lights (rcll-rules-2019.md section 3).
#include <algorithm>
#include <cmath>

#include "domain/field.h"
#include "refbox/game.h"

namespace rcll::refbox {
using domain::MachineType;
using domain::Phase;
using nlohmann::json;
using C = rcll::mps_command_t;
using P = rcll::prepare_machine_t;

void Game::init_machines() {
  for (const auto& name : domain::all_machine_names()) {
    Machine m;
    m.name = name;
    m.team = domain::machine_team(name);
    m.type = domain::machine_type(name);
    if (const auto* p = cfg_.layout.find(name)) {
      m.zone = p->zone.code();
      m.rotation = p->rotation;
    }
    auto it = rings_.rs_rings.find(name);
    if (m.type == MachineType::RS && it != rings_.rs_rings.end()) m.rings = it->second;
    st_.machines[name] = m;
  }
  if (!cfg_.down_times) return;
  domain::Rng rng(cfg_.seed, "refbox/down");
  int prod = static_cast<int>(std::lround(cfg_.production_s));
  for (const char* type : {"RS", "CS"}) {
    int idx = static_cast<int>(rng.uniform_int(1, 2));
    int dur = static_cast<int>(rng.uniform_int(static_cast<int64_t>(cfg_.machine.down_min_s), static_cast<int64_t>(cfg_.machine.down_max_s)));
    if (prod - dur < 1) continue;
    int start = static_cast<int>(rng.uniform_int(1, prod - dur));
    for (const char* p : {"C-", "M-"}) {
      Machine& m = st_.machines[std::string(p) + type + std::to_string(idx)];
      m.down_start = start;
      m.down_end = start + dur;
    }
  }
}

int Game::unused_slide(const Machine& m) const { return std::max(0, m.slide_seen - m.slide_used); }

int Game::unused_slide_of(const std::string& name) const {
  auto it = st_.machines.find(name);
  return it == st_.machines.end() ? 0 : unused_slide(it->second);
}

int Game::ring_cost(domain::RingColor c) const {
  auto it = rings_.cost.find(c);
  return it == rings_.cost.end() ? 0 : it->second;
}

bool Game::cmd_done(const Machine& m) const { return m.sensor_done >= m.wait_cmd && !m.sensor.busy; }

void Game::set_state(Machine& m, MState s) {
  if (m.state == s) return;
  report("machines", json{{"t", st_.game_time}, {"machine", m.name}, {"from", to_string(m.state)}, {"to", to_string(s)}});
  m.state = s;
  m.state_t = st_.game_time;
}

void Game::break_machine(Machine& m, const std::string& why) {
  if (m.state == MState::Broken) return;
  attention(static_cast<int>(m.team), m.name + " broken: " + why);
  report("machines", json{{"t", st_.game_time}, {"machine", m.name}, {"event", "broken"}, {"reason", why}});
  if (m.type == MachineType::RS && unused_slide(m) > 0) {
    int n = unused_slide(m);
    award(m.team, -cfg_.scoring.additional_base * n, "refund",
          json{{"machine", m.name}, {"refunds", "unused-slide-bases"}, {"count", n}});
  }
  if (m.type == MachineType::CS && m.cap_buffered) {
    award(m.team, -cfg_.scoring.cap_retrieved, "refund", json{{"machine", m.name}, {"refunds", "buffered-cap"}, {"count", 1}});
  }
  forget_location(m.wp);
  set_state(m, MState::Broken);
  m.task = Task::None;
  m.wait_cmd = 0;
  m.wp = 0;
  m.reset_cmd = send(m.name, C::RESET);
}

Machine* Game::preparable(const Inputs::FromTeam<rcll::prepare_machine_t>& in) {
  const auto& p = in.msg;
  int ch = static_cast<int>(in.channel_team);
  auto refuse = [&](const std::string& why) -> Machine* {
    attention(ch, "Prepare of " + why);
    return nullptr;
  };
  if (st_.phase != Phase::Production || st_.state != rcll::game_state_t::STATE_RUNNING)
    return refuse(p.machine + " outside production ignored");
  if (p.team != static_cast<int8_t>(in.channel_team))
    return refuse(p.machine + " for team " + std::to_string(p.team) + " on the " + domain::to_string(in.channel_team) +
                  " channel refused");
  auto it = st_.machines.find(p.machine);
  if (it == st_.machines.end()) return refuse("unknown machine '" + p.machine + "' refused");
  Machine& m = it->second;
  if (m.team != in.channel_team) return refuse(m.name + ": the machine belongs to the other team, refused");
  if (m.state == MState::Down) return refuse(m.name + " ignored: machine is down");
  if (m.state == MState::ReadyAtOutput) {
    break_machine(m, "prepared while a workpiece waits at the output");
    return nullptr;
  }
  if (m.state != MState::Idle) return refuse(m.name + " ignored: machine is " + to_string(m.state));
  return &m;
}

std::string Game::accept_prepare(Machine& m, const rcll::prepare_machine_t& p) {
  switch (m.type) {
    case MachineType::BS:
      if ((p.bs_side != P::SIDE_INPUT && p.bs_side != P::SIDE_OUTPUT) || p.bs_color < 1 || p.bs_color > 3)
        return "BS needs side INPUT/OUTPUT and base colour 1..3 (got side " + std::to_string(p.bs_side) + ", colour " +
               std::to_string(p.bs_color) + ")";
      m.bs_side = p.bs_side;
      m.bs_color = static_cast<domain::BaseColor>(p.bs_color);
      return "";
    case MachineType::DS:
      if (!find_order(p.ds_order_id)) return "unknown order " + std::to_string(p.ds_order_id);
      m.ds_order = p.ds_order_id;
      return "";
    case MachineType::SS:
      if (p.ss_operation != P::SS_RETRIEVE) return "SS operation " + std::to_string(p.ss_operation) + " is not RETRIEVE";
      if (!m.ss_full) return "SS RETRIEVE but the storage is empty";
      return "";
    case MachineType::RS: {
      auto c = static_cast<domain::RingColor>(p.rs_ring_color);
      if (std::find(m.rings.begin(), m.rings.end(), c) == m.rings.end() || p.rs_ring_color == 0)
        return "ring colour " + std::to_string(p.rs_ring_color) + " is not mounted by " + m.name;
      const int cost = ring_cost(c);
      if (unused_slide(m) < cost)
        return "ring colour needs " + std::to_string(cost) + " bases, slide holds " + std::to_string(unused_slide(m));
      m.rs_color = c;
      return "";
    }
    case MachineType::CS:
      if (p.cs_operation == P::CS_RETRIEVE_CAP) {
        if (m.cap_buffered) return "RETRIEVE_CAP while a cap is buffered";
      } else if (p.cs_operation == P::CS_MOUNT_CAP) {
        if (!m.cap_buffered) return "MOUNT_CAP without a buffered cap";
      } else {
        return "CS operation " + std::to_string(p.cs_operation) + " unknown";
      }
      m.cs_op = p.cs_operation;
      return "";
  }
  return "unknown machine type";
}

void Game::on_prepare(const Inputs::FromTeam<rcll::prepare_machine_t>& in) {
  Machine* mp = preparable(in);
  if (!mp) return;
  Machine& m = *mp;
  if (std::string why = accept_prepare(m, in.msg); !why.empty()) return break_machine(m, "bad prepare: " + why);
  m.prepared_t = st_.game_time;
  m.wp = 0;
  m.step_untracked = false;
  set_state(m, MState::Prepared);
  report("machines", json{{"t", st_.game_time}, {"machine", m.name}, {"event", "prepared"}});
  const Flow& f = flow_of(m.type);
  m.task = f.steps.front().task;
  for (Op op : f.start) apply(m, op);
}

void Game::on_reset(const Inputs::FromTeam<rcll::reset_machine_t>& in) {
  int ch = static_cast<int>(in.channel_team);
  const auto& r = in.msg;
  if (st_.phase != Phase::Production) {
    attention(ch, "Reset of " + r.machine + " outside production ignored");
    return;
  }
  if (r.team != static_cast<int8_t>(in.channel_team)) {
    attention(ch, "Reset of " + r.machine + " on the wrong team channel refused");
    return;
  }
  auto it = st_.machines.find(r.machine);
  if (it == st_.machines.end()) {
    attention(ch, "Reset of unknown machine '" + r.machine + "' refused");
    return;
  }
  if (it->second.team != in.channel_team) {
    attention(ch, "Reset of " + r.machine + ": the machine belongs to the other team, refused");
    return;
  }
  break_machine(it->second, "reset by the team");
}

void Game::on_sensor(const rcll::mps_sensor_t& s) {
  auto it = st_.machines.find(s.state.name);
  if (it == st_.machines.end()) return;
  Machine& m = it->second;
  m.sensor = s.state;
  m.sensor_done = std::max(m.sensor_done, s.last_command_id);
  m.sensor_seen = true;
  if (m.type != MachineType::RS) return;
  int c = s.state.slide_count;
  if (c < m.slide_seen_raw) {  // the sim reset its counter
    m.slide_seen_raw = c;
    return;
  }
  int added = c - m.slide_seen_raw;
  m.slide_seen_raw = c;
  for (int i = 0; i < added; ++i) {
    m.slide_seen += 1;
    if (st_.phase == Phase::Production && m.state != MState::Broken) {
      award(m.team, cfg_.scoring.additional_base, "additional-base", json{{"machine", m.name}});
      if (unused_slide(m) > cfg_.machine.rs_slide_max) break_machine(m, "more than " + std::to_string(cfg_.machine.rs_slide_max) + " unused bases on the slide");
    }
  }
}

void Game::update_machines() {
  for (std::size_t i = 0; i < cfg_.breaks.size(); ++i) {
    const auto& b = cfg_.breaks[i];
    if (st_.breaks_done.count(i) || st_.game_time < b.at_s) continue;
    st_.breaks_done.insert(i);
    auto it = st_.machines.find(b.machine);
    if (it != st_.machines.end() && it->second.state != MState::Down) break_machine(it->second, "set BROKEN by the controller");
  }
  for (auto& [n, m] : st_.machines) update_machine(m);
}

void Game::update_machine(Machine& m) {
  if (update_down(m) || update_resting(m)) return;
  run_flow(m);  // PREPARED / PROCESSING / PROCESSED
}

bool Game::update_down(Machine& m) {
  if (m.down_start < 0 || m.down_done) return false;
  const double pt = st_.game_time;
  const double len = m.down_end - m.down_start;
  if (m.state != MState::Down && pt >= m.down_start && pt < m.down_end) {
    m.down_prev = m.state;
    if (m.state == MState::Processing || m.state == MState::Processed) m.proc_t += len;
    double keep = m.state_t;
    set_state(m, MState::Down);
    m.down_state_t = keep;
    attention(static_cast<int>(m.team), m.name + " is down for " + std::to_string(static_cast<int>(len)) + " s");
    return true;
  }
  if (m.state != MState::Down) return false;
  if (pt < m.down_end) return true;
  m.down_done = true;
  MState back = m.down_prev;
  set_state(m, back);
  m.state_t = m.down_state_t;
  if (back == MState::Broken || back == MState::WaitIdle) m.state_t += len;
  if (!cfg_.machine.prepare_timeout_during_down) m.prepared_t += len;
  return false;
}

bool Game::update_resting(Machine& m) {
  const double pt = st_.game_time;
  const auto& mt = cfg_.machine;
  switch (m.state) {
    case MState::Idle:
    case MState::Down:
      return true;
    case MState::Broken:
      if (pt - m.state_t > mt.broken_s) {
        m.slide_seen = 0;
        m.slide_used = 0;
        m.cap_buffered = false;
        m.reset_cmd = send(m.name, C::RESET, 1);  // full reset: slide and cap buffer emptied
        set_state(m, MState::Idle);
      }
      return true;
    case MState::WaitIdle:
      if (pt - m.state_t > mt.wait_idle_s) {
        m.reset_cmd = send(m.name, C::RESET);
        set_state(m, MState::Idle);
      }
      return true;
    case MState::ReadyAtOutput:
      if (m.sensor.ready) return true;
      forget_location(m.wp);
      set_state(m, MState::WaitIdle);
      if (m.step_untracked && cfg_.fail_safe && st_.tracking) {
        st_.tracking = false;
        st_.wps.clear();
        attention(-1, "Workpiece tracking turned off (fail-safe): step at " + m.name + " had no workpiece", 5);
        report("tracking", json{{"t", pt}, {"event", "fail-safe"}, {"machine", m.name}});
      }
      m.wp = 0;
      return true;
    default:
      return false;
  }
}

void Game::run_flow(Machine& m) {
  const double pt = st_.game_time;
  const auto& mt = cfg_.machine;
  switch (guard_of(m.type, m.task)) {
    case Guard::Prepare:
      if (pt - m.prepared_t > mt.prepare_timeout_s)
        return break_machine(m, "no workpiece within " + std::to_string(static_cast<int>(mt.prepare_timeout_s)) +
                                    " s of the prepare");
      break;
    case Guard::Processing:
      if (pt - m.proc_t > mt.processing_timeout_s)
        return break_machine(m, "processing took more than " +
                                    std::to_string(static_cast<int>(mt.processing_timeout_s)) + " s");
      break;
    case Guard::None:
      break;
  }
  for (const FlowStep* s = find_step(m.type, m.task); s && step_ended(m, *s);) {
    m.task = next_task(m.type, m.task);
    for (Op op : s->then) apply(m, op);
    if (!s->at_once) return;
    s = find_step(m.type, m.task);
  }
}

bool Game::step_ended(const Machine& m, const FlowStep& s) const {
  switch (s.until) {
    case Until::Input: return m.sensor.wp_input != 0;
    case Until::Command: return cmd_done(m);
    case Until::Ready: return m.sensor.ready;
    case Until::Delay: return st_.game_time - m.prepared_t > cfg_.machine.ss_retrieve_delay_s;
  }
  return false;
}

void Game::apply(Machine& m, Op op) {
  const auto& s = m.sensor;
  switch (op) {
    case Op::TakeInput:
      m.wp = s.wp_input;
      m.proc_t = st_.game_time;
      return;
    case Op::TakeMiddle:
      if (s.wp_middle) m.wp = s.wp_middle;
      return;
    case Op::TakeOutput:
      if (s.wp_output) m.wp = s.wp_output;
      return;
    case Op::StartClock: m.proc_t = st_.game_time; return;
    case Op::SendDispense: m.wait_cmd = send(m.name, C::DISPENSE_BASE, static_cast<int>(m.bs_color), m.bs_side); return;
    case Op::SendToMiddle: m.wait_cmd = send(m.name, C::CONVEYOR_TO_MIDDLE); return;
    case Op::SendToOutput: m.wait_cmd = send(m.name, C::CONVEYOR_TO_OUTPUT); return;
    case Op::SendRing: {
      const int cost = ring_cost(m.rs_color);
      const int dispenser = m.rings.size() > 1 && m.rings[1] == m.rs_color ? 1 : 0;
      if (cost > 0) send(m.name, C::CONSUME_SLIDE, cost);
      m.slide_used += cost;
      m.wait_cmd = send(m.name, C::MOUNT_RING, dispenser, static_cast<int>(m.rs_color));
      return;
    }
    case Op::SendCap: m.wait_cmd = send(m.name, m.cs_op == P::CS_RETRIEVE_CAP ? C::RETRIEVE_CAP : C::MOUNT_CAP); return;
    case Op::SendDeliver: {
      const auto* o = find_order(m.ds_order);
      m.wait_cmd = send(m.name, C::DELIVER, o ? o->gate : 1);
      return;
    }
    case Op::SendSsRetrieve: m.wait_cmd = send(m.name, C::SS_RETRIEVE); return;
    case Op::TrackBase: return step_bs(m);
    case Op::TrackRing: return step_rs(m);
    case Op::TrackCap: return step_cs(m);
    case Op::TrackStored: return step_ss(m);
    case Op::PayRetrieve:
      award(m.team, cfg_.scoring.ss_retrieve, "ss-retrieve", json{{"machine", m.name}});
      m.ss_full = false;
      return;
    case Op::RecordDelivery: return record_delivery(m);
    case Op::ToProcessing: return set_state(m, MState::Processing);
    case Op::ToProcessed: return set_state(m, MState::Processed);
    case Op::ToReadyAtOutput: return set_state(m, MState::ReadyAtOutput);
    case Op::ToWaitIdle: return set_state(m, MState::WaitIdle);
  }
}

void Game::update_lights(Machine& m) {
  enum : int8_t { OFF = 0, ON = 1, BLINK = 2 };
  std::array<int8_t, 3> l{OFF, OFF, OFF};  // red, yellow, green
  const double gt = st_.game_time;
  switch (st_.phase) {
    case Phase::PreGame:
      break;
    case Phase::Setup: {
      double period = gt >= 270 ? 0.25 : gt >= 240 ? 0.5 : 1.0;
      int turn = static_cast<int>(std::floor(gt / period)) % 5;
      if (static_cast<int>(m.type) != turn) l = {ON, ON, ON};
      break;
    }
    case Phase::Exploration:
      l = {OFF, ON, OFF};
      break;
    case Phase::Production:
      switch (m.state) {
        case MState::Idle: l = {OFF, OFF, ON}; break;
        case MState::Prepared: l = {OFF, OFF, gt - m.prepared_t < cfg_.machine.prepared_blink_s ? BLINK : ON}; break;
        case MState::Processing:
        case MState::Processed: l = {OFF, ON, ON}; break;
        case MState::ReadyAtOutput: l = {OFF, ON, OFF}; break;
        case MState::WaitIdle: l = {OFF, BLINK, OFF}; break;
        case MState::Down: l = {ON, OFF, OFF}; break;
        case MState::Broken: l = {ON, BLINK, OFF}; break;
      }
      break;
    case Phase::PostGame:
      l = {BLINK, OFF, OFF};
      break;
  }
  if (m.lights_override) {
    if (m.state == m.override_state && st_.phase == m.override_phase) return;
    m.lights_override = false;
  }
  if (m.lights_sent && l == m.lights) return;
  m.lights = l;
  m.lights_sent = true;
  send(m.name, C::SET_LIGHTS, l[0], l[1], l[2]);
}

}  // namespace rcll::refbox

#include "gateway/translate.h"

#include <algorithm>
#include <cmath>

#include "domain/types.h"

namespace rcll::gateway {
using namespace llsf_msgs;

void set_time(llsf_msgs::Time* t, double s) {
  double sec = std::floor(s);
  t->set_sec(static_cast<int64_t>(sec));
  t->set_nsec(static_cast<int64_t>(std::llround((s - sec) * 1e9)) % 1000000000);
}
std::string clean_text(const std::string& s, std::size_t max) {
  std::string out;
  out.reserve(std::min(s.size(), max));
  const auto* u = reinterpret_cast<const unsigned char*>(s.data());
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = u[i];
    // the length of a valid sequence starting at i (1 for ASCII), 0 if none starts here
    std::size_t n = c < 0x80 ? 1 : c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3 : c >= 0xF0 && c <= 0xF4 ? 4 : 0;
    if (n > 1) {
      if (i + n > s.size()) n = 0;
      for (std::size_t k = 1; k < n; ++k)
        if ((u[i + k] & 0xC0) != 0x80) n = 0;
      if (n == 3 && ((c == 0xE0 && u[i + 1] < 0xA0) || (c == 0xED && u[i + 1] >= 0xA0))) n = 0;  // overlong, surrogate
      if (n == 4 && ((c == 0xF0 && u[i + 1] < 0x90) || (c == 0xF4 && u[i + 1] >= 0x90))) n = 0;  // overlong, > U+10FFFF
    }
    const bool bad = n == 0 || (n == 1 && (c < 0x20 || c == 0x7F));  // not UTF-8, or a control character
    const std::size_t len = bad ? 1 : n;
    if (out.size() + len > max) break;
    if (bad) out.push_back('?');
    else out.append(s, i, n);
    i += len;
  }
  return out;
}

double time_of(const llsf_msgs::Time& t) { return static_cast<double>(t.sec()) + static_cast<double>(t.nsec()) * 1e-9; }

llsf_msgs::GameState to_pb(const rcll::game_state_t& g) {
  llsf_msgs::GameState p;
  set_time(p.mutable_game_time(), g.game_time);
  if (GameState_State_IsValid(g.state)) p.set_state(static_cast<GameState_State>(g.state));
  if (GameState_Phase_IsValid(g.phase)) p.set_phase(static_cast<GameState_Phase>(g.phase));
  p.set_points_cyan(static_cast<uint32_t>(std::max(0, g.points_cyan)));
  p.set_points_magenta(static_cast<uint32_t>(std::max(0, g.points_magenta)));
  p.set_team_cyan(g.team_cyan);
  p.set_team_magenta(g.team_magenta);
  return p;
}

llsf_msgs::OrderInfo to_pb(const rcll::order_info_t& o) {
  OrderInfo p;
  for (const auto& x : o.orders) {
    Order* y = p.add_orders();
    y->set_id(static_cast<uint32_t>(x.id));
    y->set_complexity(static_cast<Order_Complexity>(std::clamp<int>(x.complexity, 0, 3)));
    if (BaseColor_IsValid(x.base_color)) y->set_base_color(static_cast<BaseColor>(x.base_color));
    for (auto r : x.ring_colors)
      if (RingColor_IsValid(r)) y->add_ring_colors(static_cast<RingColor>(r));
    if (CapColor_IsValid(x.cap_color)) y->set_cap_color(static_cast<CapColor>(x.cap_color));
    y->set_quantity_requested(static_cast<uint32_t>(x.quantity_requested));
    y->set_quantity_delivered_cyan(static_cast<uint32_t>(x.quantity_delivered_cyan));
    y->set_quantity_delivered_magenta(static_cast<uint32_t>(x.quantity_delivered_magenta));
    y->set_delivery_period_begin(static_cast<uint32_t>(std::max(0, x.delivery_period_begin)));
    y->set_delivery_period_end(static_cast<uint32_t>(std::max(0, x.delivery_period_end)));
    y->set_delivery_gate(static_cast<uint32_t>(std::max(0, x.delivery_gate)));
    y->set_competitive(x.competitive);
  }
  return p;
}

llsf_msgs::RingInfo to_pb(const rcll::ring_info_t& r) {
  RingInfo p;
  for (std::size_t i = 0; i < r.ring_colors.size() && i < r.raw_material.size(); ++i) {
    if (!RingColor_IsValid(r.ring_colors[i])) continue;
    Ring* x = p.add_rings();
    x->set_ring_color(static_cast<RingColor>(r.ring_colors[i]));
    x->set_raw_material(static_cast<uint32_t>(std::max<int>(0, r.raw_material[i])));
  }
  return p;
}

llsf_msgs::MachineReportInfo to_pb(const rcll::machine_report_info_t& r) {
  MachineReportInfo p;
  for (const auto& n : r.reported_machines) p.add_reported_machines(n);
  p.set_team_color(r.team == 1 ? MAGENTA : CYAN);
  return p;
}

llsf_msgs::AttentionMessage to_pb(const rcll::attention_t& a) {
  AttentionMessage p;
  p.set_message(a.message);
  p.set_time_to_show(static_cast<float>(a.time_to_show));
  if (a.team == 0 || a.team == 1) p.set_team_color(a.team == 1 ? MAGENTA : CYAN);
  return p;
}

llsf_msgs::MachineInfo to_pb(const rcll::machine_info_t& m, bool restricted, int phase) {
  MachineInfo p;
  if (!restricted && (m.team == 0 || m.team == 1)) p.set_team_color(m.team == 1 ? MAGENTA : CYAN);
  for (const auto& x : m.machines) {
    Machine* y = p.add_machines();
    y->set_name(x.name);
    y->set_type(x.type);
    y->set_state(restricted || phase == rcll::game_state_t::PHASE_PRODUCTION ? x.state : "");
    y->set_team_color(x.team == 1 ? MAGENTA : CYAN);
    if (Zone_IsValid(x.zone)) y->set_zone(static_cast<Zone>(x.zone));
    y->set_rotation(static_cast<uint32_t>(std::max(0, x.rotation)));
    for (auto r : x.ring_colors)
      if (RingColor_IsValid(r)) y->add_ring_colors(static_cast<RingColor>(r));
    if (restricted) {
      const int8_t l[3] = {x.light_red, x.light_yellow, x.light_green};
      for (int i = 0; i < 3; ++i) {
        LightSpec* s = y->add_lights();
        s->set_color(static_cast<LightColor>(i));
        s->set_state(LightState_IsValid(l[i]) ? static_cast<LightState>(l[i]) : OFF);
      }
      y->set_loaded_with(static_cast<uint32_t>(std::max(0, x.loaded_with)));
    }
  }
  return p;
}

llsf_msgs::RobotInfo to_pb(const rcll::robot_info_t& r, bool with_pose, const rcll::game_state_t& gs,
                           const std::function<double(double)>& wall_of) {
  RobotInfo p;
  for (const auto& x : r.robots) {
    Robot* y = p.add_robots();
    y->set_name(x.name);
    y->set_team(x.team == 1 ? gs.team_magenta : gs.team_cyan);
    y->set_team_color(x.team == 1 ? MAGENTA : CYAN);
    y->set_number(static_cast<uint32_t>(std::max(0, x.number)));
    y->set_host("127.0.0.1");
    set_time(y->mutable_last_seen(), wall_of(x.last_seen));
    if (with_pose) {
      Pose2D* ps = y->mutable_pose();
      set_time(ps->mutable_timestamp(), wall_of(x.last_seen));
      ps->set_x(static_cast<float>(x.x));
      ps->set_y(static_cast<float>(x.y));
      ps->set_ori(static_cast<float>(x.ori));
    }
    // robot_t: ACTIVE 0, MAINTENANCE 1, DISQUALIFIED 2; RobotState: 1, 2, 3
    y->set_state(static_cast<RobotState>(std::clamp<int>(x.state, 0, 2) + 1));
    y->set_maintenance_time_remaining(static_cast<float>(x.maintenance_time_remaining));
    y->set_maintenance_cycles(static_cast<uint32_t>(std::max(0, x.maintenance_cycles)));
  }
  return p;
}

bool from_pb(const llsf_msgs::BeaconSignal& b, int team, double sim_s, rcll::beacon_t& out, std::string& err) {
  out = rcll::beacon_t{};
  out.team = static_cast<int8_t>(team);
  out.number = static_cast<int32_t>(std::min<uint32_t>(b.number(), 1000000));
  out.team_name = clean_text(b.team_name(), 64);
  out.peer_name = clean_text(b.peer_name(), 64);
  out.seq = static_cast<int64_t>(b.seq() & 0x7fffffffffffffffULL);
  out.time = sim_s;
  if (b.has_pose() && std::isfinite(b.pose().x()) && std::isfinite(b.pose().y()) && std::isfinite(b.pose().ori())) {
    out.x = b.pose().x();
    out.y = b.pose().y();
    out.ori = b.pose().ori();
  }
  out.task = "external";
  return true;
}

bool from_pb(const llsf_msgs::PrepareMachine& p, rcll::prepare_machine_t& out, std::string& err) {
  out = rcll::prepare_machine_t{};
  out.team = static_cast<int8_t>(p.team_color());
  out.machine = clean_text(p.machine(), 32);
  if (p.has_instruction_bs()) {
    out.bs_side = static_cast<int8_t>(p.instruction_bs().side());
    out.bs_color = static_cast<int8_t>(p.instruction_bs().color());
  }
  if (p.has_instruction_ds()) out.ds_order_id = static_cast<int32_t>(std::min<uint32_t>(p.instruction_ds().order_id(), 1000000));
  if (p.has_instruction_rs()) out.rs_ring_color = static_cast<int8_t>(p.instruction_rs().ring_color());
  if (p.has_instruction_cs()) out.cs_operation = static_cast<int8_t>(p.instruction_cs().operation());
  if (p.has_instruction_ss()) out.ss_operation = static_cast<int8_t>(p.instruction_ss().operation());
  return true;
}

bool from_pb(const llsf_msgs::ResetMachine& r, rcll::reset_machine_t& out, std::string& err) {
  out = rcll::reset_machine_t{};
  out.team = static_cast<int8_t>(r.team_color());
  out.machine = clean_text(r.machine(), 32);
  return true;
}

bool from_pb(const llsf_msgs::MachineReport& r, rcll::machine_report_t& out, std::string& err) {
  out = rcll::machine_report_t{};
  out.team = static_cast<int8_t>(r.team_color());
  if (r.machines_size() > 32) {
    err = "more than 32 machine report entries";
    return false;
  }
  for (const auto& e : r.machines()) {
    out.machine.push_back(clean_text(e.name(), 32));
    out.zone.push_back(e.has_zone() ? static_cast<int32_t>(e.zone()) : 0);
    out.rotation.push_back(e.has_rotation() ? static_cast<int32_t>(std::min<uint32_t>(e.rotation(), 100000)) : -1);
  }
  out.nentries = static_cast<int32_t>(out.machine.size());
  return true;
}

bool controller_command(const google::protobuf::Message& m, rcll::referee_command_t& c, std::string& err) {
  c = rcll::referee_command_t{};
  c.team = -1;
  const std::string n = m.GetDescriptor()->full_name();
  if (const auto* x = dynamic_cast<const SetTeamName*>(&m)) {
    c.command = c.SET_TEAM_NAME;
    c.team = static_cast<int8_t>(x->team_color());
    c.name = clean_text(x->team_name(), 64);
  } else if (const auto* x = dynamic_cast<const SetGamePhase*>(&m)) {
    c.command = c.SET_GAME_PHASE;
    c.value = x->phase();
  } else if (const auto* x = dynamic_cast<const SetGameState*>(&m)) {
    c.command = c.SET_GAME_STATE;
    c.value = x->state();
  } else if (dynamic_cast<const RandomizeField*>(&m)) {
    c.command = c.RANDOMIZE_FIELD;
  } else if (const auto* x = dynamic_cast<const SetMachineState*>(&m)) {
    c.command = c.SET_MACHINE_STATE;
    c.name = clean_text(x->machine_name(), 32);
    c.value = x->state();
  } else if (const auto* x = dynamic_cast<const MachineAddBase*>(&m)) {
    c.command = c.MACHINE_ADD_BASE;
    c.name = clean_text(x->machine_name(), 32);
  } else if (const auto* x = dynamic_cast<const SetMachineLights*>(&m)) {
    c.command = c.SET_MACHINE_LIGHTS;
    c.name = clean_text(x->machine_name(), 32);
    for (const auto& l : x->lights()) c.lights[static_cast<int>(l.color())] = static_cast<int8_t>(l.state());
  } else if (const auto* x = dynamic_cast<const SetOrderDelivered*>(&m)) {
    c.command = c.SET_ORDER_DELIVERED;
    c.team = static_cast<int8_t>(x->team_color());
    c.value = static_cast<int32_t>(std::min<uint32_t>(x->order_id(), 1000000));
  } else if (const auto* x = dynamic_cast<const ConfirmDelivery*>(&m)) {
    c.command = c.CONFIRM_DELIVERY;
    c.value = static_cast<int32_t>(std::min<uint32_t>(x->delivery_id(), 1000000));
    c.flag = x->correct();
  } else if (const auto* x = dynamic_cast<const SetRobotMaintenance*>(&m)) {
    c.command = c.SET_ROBOT_MAINTENANCE;
    c.team = static_cast<int8_t>(x->team_color());
    c.value = static_cast<int32_t>(std::min<uint32_t>(x->robot_number(), 1000));
    c.flag = x->maintenance();
  } else {
    err = n + " is not a controller message";
    return false;
  }
  return true;
}

}  // namespace rcll::gateway

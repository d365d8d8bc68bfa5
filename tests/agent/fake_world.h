#pragma once
// A tiny stand-in for the refbox and the sim for executive tests: answers skill commands
// (success after a fixed time, or scripted failures), runs machines through their refbox
// states on prepare messages, counts deliveries. Everything in simulated seconds.
#include <cmath>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "agent/executive.h"
#include "domain/field.h"

namespace rcll::agent::test {

struct FakeMachine {
  std::string name, type, state = "IDLE";
  int zone = 0, rotation = 0;
  std::vector<int> rings;
  double t_state = 0;
  bool wp_in = false;     // a workpiece on the input conveyor
  bool wp_out = false;    // a workpiece at the output
  bool prepared = false;
  std::string op;
  int order = 0;
};

class FakeWorld {
 public:
  double now = 0;
  double skill_time = 1.0;        // seconds a skill takes
  double process_time = 2.0;      // seconds a machine processes
  std::map<int8_t, int> fail_next;   // skill constant -> how many of the next commands fail
  std::map<int8_t, int8_t> fail_error;  // skill constant -> the ERR_* of those failures (default ERR_HANDLING_FAILED)
  std::map<std::string, FakeMachine> machines;
  std::map<int, order_t> orders;
  std::vector<skill_command_t> skill_log;
  std::vector<prepare_machine_t> prepare_log;
  std::vector<double> prepare_times;  // when each prepare arrived
  std::vector<reset_machine_t> reset_log;
  std::vector<report_event_t> reports;
  std::vector<beacon_t> beacons;
  std::vector<machine_report_t> machine_reports;
  std::set<std::string> reported;  // as the refbox's MACHINE_REPORT_INFO has them (sent in EXPLORATION)
  int8_t phase = game_state_t::PHASE_PRODUCTION;
  double explore_range = 2.0;     // EXPLORE sees machines whose zone centre is this close
  bool ignore_prepares = false;
  bool ignore_resets = false;     // reset messages are logged but do not break the machine
  int8_t game_state = game_state_t::STATE_RUNNING;

  FakeWorld() {
    // the default field (field-layouts/default.yaml), cyan machines
    add("C-BS", "BS", "C_Z44", 90);
    add("C-CS1", "CS", "M_Z67", 180);
    add("C-CS2", "CS", "C_Z26", 225);
    add("C-DS", "DS", "C_Z58", 180);
    add("C-RS1", "RS", "C_Z63", 90, {1, 2});
    add("C-RS2", "RS", "M_Z24", 0, {3, 4});
  }
  void add(const std::string& n, const std::string& type, const std::string& zone, int rot, std::vector<int> rings = {}) {
    FakeMachine m;
    m.name = n;
    m.type = type;
    m.zone = domain::zone_from_name(zone)->code();
    m.rotation = rot;
    m.rings = rings;
    machines[n] = m;
  }
  order_t& add_order(int id, int complexity, int base, int cap, std::vector<int> rings = {}) {
    order_t o{};
    o.id = id;
    o.complexity = static_cast<int8_t>(complexity);
    o.base_color = static_cast<int8_t>(base);
    o.cap_color = static_cast<int8_t>(cap);
    o.nrings = static_cast<int8_t>(rings.size());
    for (int r : rings) o.ring_colors.push_back(static_cast<int8_t>(r));
    o.quantity_requested = 1;
    o.delivery_period_begin = 0;
    o.delivery_period_end = 1020;
    o.delivery_gate = 1;
    orders[id] = o;
    return orders[id];
  }

  /// The inputs of one executive step at `now`.
  Inputs inputs() {
    Inputs in;
    game_state_t g{};
    g.state = game_state;
    g.phase = phase;
    g.game_time = now;
    in.game_states.push_back(g);
    order_info_t oi{};
    for (auto& [id, o] : orders) oi.orders.push_back(o);
    oi.norders = static_cast<int32_t>(oi.orders.size());
    in.order_infos.push_back(oi);
    machine_info_t mi{};
    mi.team = 0;
    for (auto& [n, m] : machines) {
      machine_t x{};
      x.name = n;
      x.type = m.type;
      x.state = m.state;
      x.team = 0;
      x.zone = m.zone;
      x.rotation = m.rotation;
      for (int r : m.rings) x.ring_colors.push_back(static_cast<int8_t>(r));
      x.nrings = static_cast<int8_t>(x.ring_colors.size());
      mi.machines.push_back(x);
    }
    mi.nmachines = static_cast<int32_t>(mi.machines.size());
    in.machine_infos.push_back(mi);
    ring_info_t ri{};
    for (int c = 1; c <= 4; ++c) {
      ri.ring_colors.push_back(static_cast<int8_t>(c));
      ri.raw_material.push_back(static_cast<int8_t>(c == 1 ? 1 : 0));
    }
    ri.nrings = 4;
    in.ring_infos.push_back(ri);
    for (auto& s : status_) in.skill_status.push_back(s.second);
    if (phase == game_state_t::PHASE_EXPLORATION) {
      machine_report_info_t ri{};
      ri.reported_machines.assign(reported.begin(), reported.end());
      ri.nreported = static_cast<int32_t>(ri.reported_machines.size());
      in.report_infos.push_back(ri);
    }
    return in;
  }

  /// Takes the executive's outputs and advances the world to `next`.
  void apply(const Outputs& o, double next) {
    for (const auto& c : o.skills) {
      skill_log.push_back(c);
      skill_status_t s{};
      s.team = c.team;
      s.robot = c.robot;
      s.id = c.id;
      s.skill = c.skill;
      s.status = skill_status_t::RUNNING;
      s.holding = status_[c.robot].holding;
      s.active = !active_.count(c.robot) || active_[c.robot];
      s.x = status_[c.robot].x;  // where the robot stands (moved by MOVE_TO_POINT only)
      s.y = status_[c.robot].y;
      status_[c.robot] = s;
      running_[c.robot] = {c, now + skill_time};
    }
    for (const auto& p : o.prepares) prepare(p);
    for (const auto& r : o.resets) {
      reset_log.push_back(r);
      if (!ignore_resets) set(machines[r.machine], "BROKEN");
    }
    for (const auto& r : o.reports) reports.push_back(r);
    for (const auto& r : o.machine_reports) {
      machine_reports.push_back(r);
      reported.insert(r.machine.begin(), r.machine.end());
    }
    for (const auto& b : o.beacons) beacons.push_back(b);
    now = next;
    for (auto& [robot, run] : running_) {
      if (run.second < 0 || now + 1e-9 < run.second) continue;
      finish_skill(robot, run.first);
      run.second = -1;
    }
    for (auto& [n, m] : machines) advance(m);
  }

  /// Runs the executive until `until` in ticks of 0.1 s.
  void run(Executive& ex, double until) {
    while (now < until - 1e-9) {
      Outputs o = ex.step(inputs(), now);
      apply(o, now + 0.1);
    }
  }

  int delivered(int order) { return orders[order].quantity_delivered_cyan; }
  /// Puts a piece into (or takes it out of) the gripper of a robot that has reported once.
  void set_holding(int robot, bool h) { status_[robot].holding = h; }
  /// An outage: the robot reports active = false (the fake still answers its skills).
  void set_active(int robot, bool a) {
    active_[robot] = a;
    status_[robot].active = a;
  }
  int count_skill(int8_t skill) const {
    int n = 0;
    for (auto& c : skill_log) n += c.skill == skill;
    return n;
  }

 private:
  void set(FakeMachine& m, const std::string& s) {
    m.state = s;
    m.t_state = now;
  }
  void prepare(const prepare_machine_t& p) {
    prepare_log.push_back(p);
    prepare_times.push_back(now);
    if (ignore_prepares) return;
    FakeMachine& m = machines[p.machine];
    if (m.state == "READY-AT-OUTPUT") {
      set(m, "BROKEN");
      return;
    }
    if (m.state != "IDLE") return;
    m.prepared = true;
    m.order = p.ds_order_id;
    set(m, "PREPARED");
    if (m.type == "BS") set(m, "PROCESSING");
  }
  void advance(FakeMachine& m) {
    const double dt = now - m.t_state;
    if (m.state == "PREPARED" && m.wp_in) set(m, "PROCESSING");
    else if (m.state == "PROCESSING" && dt >= process_time) {
      m.wp_in = false;
      if (m.type == "DS") {
        orders[m.order].quantity_delivered_cyan++;
        set(m, "WAIT-IDLE");
      } else {
        m.wp_out = true;
        set(m, "READY-AT-OUTPUT");
      }
    } else if (m.state == "WAIT-IDLE" && dt >= 1.0) {
      m.prepared = false;
      set(m, "IDLE");
    } else if (m.state == "BROKEN" && dt >= 5.0) {
      m.wp_in = m.wp_out = false;
      set(m, "IDLE");
    }
  }
  void finish_skill(int robot, const skill_command_t& c) {
    skill_status_t& s = status_[robot];
    auto f = fail_next.find(c.skill);
    if (f != fail_next.end() && f->second > 0) {
      --f->second;
      s.status = skill_status_t::FAILED;
      s.reason = "injected";
      auto e = fail_error.find(c.skill);
      s.error = e == fail_error.end() ? skill_status_t::ERR_HANDLING_FAILED : e->second;
      return;
    }
    s.status = skill_status_t::SUCCEEDED;
    s.error = skill_status_t::ERR_NONE;
    if (c.skill == skill_command_t::MOVE_TO_POINT) {  // a go-wait arrives at its waiting point
      s.x = c.x;
      s.y = c.y;
    }
    s.seen_machine.clear();
    s.seen_zone.clear();
    s.seen_rotation.clear();
    if (c.skill == skill_command_t::EXPLORE)
      for (const auto& [n, m] : machines) {
        auto z = domain::zone_from_code(m.zone);
        if (!z || std::hypot(z->cx() - c.x, z->cy() - c.y) > explore_range) continue;
        s.seen_machine.push_back(n);
        s.seen_zone.push_back(m.zone);
        s.seen_rotation.push_back(m.rotation);
      }
    s.nseen = static_cast<int32_t>(s.seen_machine.size());
    auto it = machines.find(c.machine);
    if (c.skill == skill_command_t::GET_FROM_CONVEYOR && it != machines.end()) {
      it->second.wp_out = false;
      set(it->second, "WAIT-IDLE");
      s.holding = true;
    } else if (c.skill == skill_command_t::GET_FROM_SHELF) {
      s.holding = true;
    } else if (c.skill == skill_command_t::PUT_ON_CONVEYOR && it != machines.end()) {
      it->second.wp_in = true;
      s.holding = false;
    } else if (c.skill == skill_command_t::PUT_ON_SLIDE || c.skill == skill_command_t::DISCARD) {
      s.holding = false;
    }
  }
  std::map<int, skill_status_t> status_;
  std::map<int, bool> active_;
  std::map<int, std::pair<skill_command_t, double>> running_;
};

inline ExecConfig single_robot_config() {
  ExecConfig c;
  c.team_size = 1;
  c.robot = 1;
  return c;
}

}  // namespace rcll::agent::test

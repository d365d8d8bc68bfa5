#pragma once
// Builders of the LCM messages the tests write into hand-made logs and scenes (one copy for
// tests/render and tests/bench): a robot's state, a workpiece, a mutex message.
#include <rcll/mutex_t.hpp>
#include <rcll/robot_state_t.hpp>
#include <rcll/workpiece_t.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace rcll::test {

/// team 0 cyan / 1 magenta, robot 1..3, pose in metres and radians, the workpiece held (0: none).
inline rcll::robot_state_t robot(int team, int n, double x, double y, double ori, int holding = 0, bool active = true) {
  rcll::robot_state_t r{};
  r.team = int8_t(team);
  r.robot = n;
  r.x = x;
  r.y = y;
  r.ori = ori;
  r.holding = holding;
  r.active = active;
  return r;
}

/// The base colour is id / 1000 (the sim's numbering); at: workpiece_t::AT_*.
inline rcll::workpiece_t piece(int id, int8_t at, double x, double y, int cap = 0, std::vector<int8_t> rings = {},
                               std::string holder = "") {
  rcll::workpiece_t w{};
  w.id = id;
  w.base_color = int8_t(id / 1000);
  w.nrings = int8_t(rings.size());
  w.ring_colors = rings;
  w.cap_color = int8_t(cap);
  w.at = at;
  w.holder = holder;
  w.x = x;
  w.y = y;
  return w;
}

/// A mutex message of `sender` about `name` (kind: mutex_t::REQUEST, GRANT, ...).
inline rcll::mutex_t mutex(int sender, int8_t kind, int owner, int64_t request_id, const std::string& name = "C-BS",
                           int team = 0) {
  rcll::mutex_t m{};
  m.team = int8_t(team);
  m.sender = sender;
  m.kind = kind;
  m.name = name;
  m.owner = owner;
  m.request_id = request_id;
  return m;
}

}  // namespace rcll::test

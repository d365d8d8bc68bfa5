// MPS mechanics as commanded by the refbox: a FIFO of PLC commands per machine, each taking
// its configured duration. The refbox decides game logic; this file only moves workpieces.
#include <cmath>

#include "sim/world.h"

namespace rcll::sim {

namespace {
bool needs_input(const MachineState& m, int8_t cmd) {
  if (cmd == mps::kConveyorToMiddle || cmd == mps::kDeliver) return m.wp[kSlotInput] == 0;
  if (cmd == mps::kConveyorToOutput) return m.wp[kSlotInput] == 0 && m.wp[kSlotMiddle] == 0 && m.wp[kSlotOutput] == 0;
  if (cmd == mps::kMountRing || cmd == mps::kRetrieveCap || cmd == mps::kMountCap)
    return m.wp[kSlotInput] == 0 && m.wp[kSlotMiddle] == 0;
  return false;
}
bool is_move(int8_t cmd) {
  return cmd == mps::kConveyorToMiddle || cmd == mps::kConveyorToOutput || cmd == mps::kDeliver ||
         cmd == mps::kDispenseBase || cmd == mps::kSsRetrieve;
}
}  // namespace

void World::lose(int id) {
  auto it = wps_.find(id);
  if (it == wps_.end()) return;
  it->second.at = at::kDiscarded;
}

void World::place_at_machine(MachineState& m, int id, int slot) {
  m.wp[slot] = id;
  auto& w = wps_[id];
  w.at = at::kMachine;
  w.holder = m.name;
  w.slot = slot;
}

void World::on_mps_command(const MpsCommand& c) {
  auto it = machines_.find(c.machine);
  if (it == machines_.end()) return;
  MachineState& m = it->second;
  switch (c.command) {
    case mps::kReset: {
      for (int k = 0; k < 3; ++k)
        if (m.wp[k]) {
          lose(m.wp[k]);
          m.wp[k] = 0;
        }
      if (m.askew) {  // the crew takes the askew piece away with the reset
        lose(m.askew);
        m.askew = 0;
      }
      if (c.arg1 == 1) {  // full reset: the slide and the cap buffer are emptied too
        for (int id : m.slide) lose(id);
        m.slide.clear();
        m.cap_buffered = false;
        m.buffered_cap = domain::CapColor::None;
      }
      m.queue.clear();
      m.op_active = m.op_waiting = m.op_jammed = false;
      m.jam_next = false;
      m.ready = false;
      m.barcode = 0;
      m.slide_count = 0;
      m.last_command_id = c.id;
      m.deferred_id = 0;
      return;
    }
    case mps::kSetLights:
      m.lights = {static_cast<int8_t>(std::clamp(c.arg1, 0, 2)), static_cast<int8_t>(std::clamp(c.arg2, 0, 2)),
                  static_cast<int8_t>(std::clamp(c.arg3, 0, 2))};
      if (!m.busy()) m.last_command_id = c.id;
      else m.deferred_id = std::max(m.deferred_id, c.id);
      return;
    case mps::kConsumeSlide: {
      int n = std::max(0, c.arg1);
      while (n-- > 0 && !m.slide.empty()) {
        lose(m.slide.front());
        m.slide.erase(m.slide.begin());
      }
      if (!m.busy()) m.last_command_id = c.id;
      else m.deferred_id = std::max(m.deferred_id, c.id);
      return;
    }
    default:
      m.queue.push_back(c);
  }
}

namespace {
bool applicable(const MachineState& m, int8_t cmd) {
  using domain::MachineType;
  switch (cmd) {
    case mps::kDispenseBase: return m.type == MachineType::BS;
    case mps::kMountRing: return m.type == MachineType::RS;
    case mps::kRetrieveCap:
    case mps::kMountCap: return m.type == MachineType::CS;
    case mps::kDeliver: return m.type == MachineType::DS;
    case mps::kSsRetrieve: return m.type == MachineType::SS;
    case mps::kConveyorToMiddle:
    case mps::kConveyorToOutput: return m.type != MachineType::DS;
  }
  return false;
}
}  // namespace

bool World::start_op(MachineState& m) {
  const MpsCommand& c = m.op;
  if (!applicable(m, c.command)) {  // a command the machine has no mechanics for: done at once
    m.op_waiting = false;
    m.op_end = now_;
    return true;
  }
  if (needs_input(m, c.command)) {
    m.op_waiting = true;
    return false;
  }
  m.op_waiting = false;
  const Durations& d = cfg_.dur;
  double dur = 0;
  switch (c.command) {
    case mps::kDispenseBase: dur = d.dispense + (c.arg2 == 1 ? d.in_to_mid : d.mid_to_out); break;
    case mps::kConveyorToMiddle: dur = d.in_to_mid; break;
    case mps::kConveyorToOutput:
      dur = m.wp[kSlotOutput] ? 0 : m.wp[kSlotMiddle] ? d.mid_to_out : d.in_to_mid + d.mid_to_out;
      break;
    // a station operation on a piece still at the input first moves it to the middle
    case mps::kMountRing: dur = d.ring + (m.wp[kSlotMiddle] ? 0 : d.in_to_mid); break;
    case mps::kRetrieveCap:
    case mps::kMountCap: dur = d.cap + (m.wp[kSlotMiddle] ? 0 : d.in_to_mid); break;
    case mps::kDeliver: dur = d.ds_gates[static_cast<std::size_t>(std::clamp(c.arg1, 1, 3) - 1)]; break;
    case mps::kSsRetrieve: dur = d.ss_retrieve; break;
    default: dur = 0;
  }
  m.op_end = now_ + dur;
  if (m.jam_next) {
    m.jam_next = false;
    m.op_jammed = true;
    int id = m.wp[kSlotInput] ? m.wp[kSlotInput] : m.wp[kSlotMiddle] ? m.wp[kSlotMiddle] : m.wp[kSlotOutput];
    fault("machine", m.name, "jam", "machine jammed by a misplaced workpiece", id);
    return true;
  }
  if (cfg_.profile.active() && profile_stuck(m, c.command)) return true;
  if (is_move(c.command)) {
    bool stuck = stuck_rng_.at(m.name).chance(cfg_.stuck_p);
    if (!m.stuck_at.empty() && m.stuck_at.front() <= now_) {
      m.stuck_at.erase(m.stuck_at.begin());
      stuck = true;
    }
    if (stuck) {
      m.op_jammed = true;
      int id = m.wp[kSlotInput] ? m.wp[kSlotInput] : m.wp[kSlotMiddle];
      fault("machine", m.name, "stuck", "workpiece stuck inside the machine", id);
    }
  }
  return true;
}

void World::finish_op(MachineState& m) {
  const MpsCommand c = m.op;
  m.op_active = false;
  bool station = c.command == mps::kMountRing || c.command == mps::kRetrieveCap || c.command == mps::kMountCap;
  if (station && applicable(m, c.command) && !m.wp[kSlotMiddle] && m.wp[kSlotInput]) {
    int id = m.wp[kSlotInput];
    m.wp[kSlotInput] = 0;
    place_at_machine(m, id, kSlotMiddle);
  }
  if (station) finish_station_op(m, c);
  else finish_transport_op(m, c);
  m.last_command_id = c.id;
  if (m.queue.empty() && m.deferred_id > c.id) m.last_command_id = m.deferred_id;  // ids stay in order
  if (m.queue.empty()) m.deferred_id = 0;
}

void World::finish_transport_op(MachineState& m, const MpsCommand& c) {
  switch (c.command) {
    case mps::kDispenseBase: {
      int slot = c.arg2 == 1 ? kSlotInput : kSlotOutput;
      if (m.type != domain::MachineType::BS || m.wp[slot]) break;
      int col = std::clamp(c.arg1, 1, 3);
      int id = new_workpiece(static_cast<domain::BaseColor>(col));
      place_at_machine(m, id, slot);
      m.barcode = id;
      m.ready = true;
      break;
    }
    case mps::kConveyorToMiddle:
      if (m.wp[kSlotInput] && !m.wp[kSlotMiddle]) {
        int id = m.wp[kSlotInput];
        m.wp[kSlotInput] = 0;
        place_at_machine(m, id, kSlotMiddle);
        m.barcode = id;
      }
      break;
    case mps::kConveyorToOutput: {
      int from = m.wp[kSlotOutput] ? -1 : m.wp[kSlotMiddle] ? kSlotMiddle : m.wp[kSlotInput] ? kSlotInput : -1;
      if (from >= 0) {
        int id = m.wp[from];
        m.wp[from] = 0;
        place_at_machine(m, id, kSlotOutput);
        m.barcode = id;
      }
      if (m.wp[kSlotOutput]) m.ready = true;
      break;
    }
    case mps::kDeliver: {
      int id = m.wp[kSlotInput];
      if (m.type == domain::MachineType::DS && id) {
        m.wp[kSlotInput] = 0;
        auto& w = wps_[id];
        w.at = at::kDelivered;
        w.holder = m.name;
        w.slot = std::clamp(c.arg1, 1, 3);
        w.x = m.pose.x;
        w.y = m.pose.y;
        m.barcode = id;
      }
      break;
    }
    case mps::kSsRetrieve:
      if (m.type == domain::MachineType::SS && m.store && !m.wp[kSlotOutput]) {
        int id = m.store;
        m.store = 0;
        place_at_machine(m, id, kSlotOutput);
        m.barcode = id;
        m.ready = true;
      }
      break;
    default: break;
  }
}

void World::finish_station_op(MachineState& m, const MpsCommand& c) {
  const int id = m.wp[kSlotMiddle];
  if (c.command == mps::kMountRing && m.type == domain::MachineType::RS) {
    if (id) {
      auto& w = wps_[id];
      if (w.rings.size() < 3 && w.cap == domain::CapColor::None)
        w.rings.push_back(static_cast<domain::RingColor>(std::clamp(c.arg2, 1, 4)));
      m.barcode = id;
    }
    int n = std::max(0, c.arg3);
    while (n-- > 0 && !m.slide.empty()) {
      lose(m.slide.front());
      m.slide.erase(m.slide.begin());
    }
  } else if (c.command == mps::kRetrieveCap && m.type == domain::MachineType::CS && id && !m.cap_buffered &&
             wps_[id].cap != domain::CapColor::None) {
    m.buffered_cap = wps_[id].cap;
    wps_[id].cap = domain::CapColor::None;
    m.cap_buffered = true;
    m.barcode = id;
  } else if (c.command == mps::kMountCap && m.type == domain::MachineType::CS && id && m.cap_buffered &&
             wps_[id].cap == domain::CapColor::None) {
    wps_[id].cap = m.buffered_cap;
    m.cap_buffered = false;
    m.buffered_cap = domain::CapColor::None;
    m.barcode = id;
  }
}

void World::update_machine(MachineState& m) {
  if (m.ready && !m.wp[kSlotOutput] && !(m.type == domain::MachineType::BS && m.wp[kSlotInput])) m.ready = false;
  for (int guard = 0; guard < 16; ++guard) {
    if (!m.op_active) {
      if (m.queue.empty()) return;
      m.op = m.queue.front();
      m.queue.pop_front();
      m.op_active = true;
      if (!start_op(m)) return;
    } else if (m.op_waiting) {
      if (!start_op(m)) return;
    }
    if (m.op_jammed || now_ < m.op_end) return;
    finish_op(m);
  }
}

}  // namespace rcll::sim

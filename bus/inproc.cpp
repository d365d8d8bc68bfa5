#include "bus/inproc.h"

#include <lcm/lcm-cpp.hpp>

#include <iostream>
#include <map>

#include "bus/exit_codes.h"
#include "bus/participant.h"

namespace rcll::bus {

namespace {
struct Live {
  std::unique_ptr<Node> node;
  std::unique_ptr<Participant> part;
};
}  // namespace

MasterResult run_inproc(const MasterOptions& mopts, const std::vector<InprocNode>& nodes, const FaultConfig& faults,
                        const std::function<void(Master&)>& configure) {
  lcm::LCM lcm("memq://");
  if (!lcm.good()) throw BusError(kExitBusError, "cannot create the memq:// LCM instance");
  Master master(lcm, lcm, mopts);
  std::map<int, Live> live;
  std::map<int, const InprocNode*> spec;
  std::vector<int> to_kill, to_start;

  auto start = [&](const InprocNode& n) {
    ParticipantOptions po;
    po.node_id = n.node_id;
    po.name = n.name;
    po.tick_us = mopts.tick_us;
    po.faults = faults;
    Live l;
    l.node = n.make();
    l.part = std::make_unique<Participant>(lcm, lcm, *l.node, po);
    l.part->send_join();
    live[n.node_id] = std::move(l);
  };
  for (const auto& n : nodes) {
    spec[n.node_id] = &n;
    start(n);
  }
  master.on_kill = [&](int id) { to_kill.push_back(id); };
  master.on_restart = [&](int id) { to_start.push_back(id); };
  if (configure) configure(master);

  int idle_rounds = 0;
  while (true) {
    bool progress = false;
    while (lcm.handleTimeout(0) > 0) progress = true;
    if (master.pump()) progress = true;
    for (auto& [id, l] : live) {
      if (!l.part || l.part->finished()) continue;
      try {
        while (l.part->try_step()) progress = true;
      } catch (const BusError&) {
        throw;
      } catch (const std::exception& e) {
        std::cerr << domain::node_name(id) << " crashed: " << e.what() << "\n";
        l.part.reset();
        master.declare_dead(id, std::string("crashed: ") + e.what());
        progress = true;
      }
    }
    for (int id : to_kill) live.erase(id);
    to_kill.clear();
    for (int id : to_start) start(*spec.at(id));
    if (!to_start.empty()) progress = true;
    to_start.clear();
    if (master.finished()) {
      bool all_done = true;
      for (auto& [id, l] : live)
        if (l.part && !l.part->finished() && l.part->admitted()) all_done = false;
      if (all_done || idle_rounds > 3) break;
    }
    if (!progress) {
      if (++idle_rounds > 1000)
        throw BusError(kExitBusError, "in-process bus made no progress (a node waits for a message that never came)");
    } else {
      idle_rounds = 0;
    }
  }
  return master.result();
}

}  // namespace rcll::bus

#pragma once
// Seeded network fault injection on the bus (architecture.md section 4). The fate of each
// message is decided by a hash of (seed, sender, receiver, sent tick, sequence), so every run
// and every transport takes the same decisions.
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "domain/scenario.h"

namespace rcll::bus {

struct Partition {
  double from_s = 0, to_s = 0;  // simulated seconds since the start of the run, [from, to)
  std::set<int> a, b;           // node ids: messages between a and b are lost in the window
};

struct FaultConfig {
  uint64_t seed = 0;
  double loss = 0;              // probability a message is lost, 0..1
  int delay_ticks = 0;          // extra ticks a delayed message takes
  double delay_rate = 0;        // probability a message is delayed (by 1..delay_ticks ticks)
  std::vector<Partition> partitions;
  std::set<int> nodes;          // faults apply only between these nodes (default: refbox and agents)

  bool active() const { return loss > 0 || (delay_ticks > 0 && delay_rate > 0) || !partitions.empty(); }
  /// -1: the message is lost; otherwise extra delay in ticks (0 = on time).
  int fate(int sender, int receiver, int64_t sent_tick, int32_t seq, double sent_time_s) const;
};

/// Reads the scenario's `network:` section:
///   network: {loss: 0.05, delay_ticks: 3, delay_rate: 0.1, nodes: [refbox, agent-cyan-1, ...],
///             partitions: [{from_s: 100, to_s: 160, a: [agent-cyan-1], b: [agent-cyan-2, agent-cyan-3]}]}
FaultConfig parse_faults(const domain::Scenario& scenario);

}  // namespace rcll::bus

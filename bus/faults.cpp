#include "bus/faults.h"

#include <algorithm>

#include "domain/random.h"

namespace rcll::bus {

int FaultConfig::fate(int sender, int receiver, int64_t sent_tick, int32_t seq, double t) const {
  if (!active() || !nodes.count(sender) || !nodes.count(receiver)) return 0;
  for (const auto& p : partitions)
    if (t >= p.from_s && t < p.to_s &&
        ((p.a.count(sender) && p.b.count(receiver)) || (p.b.count(sender) && p.a.count(receiver))))
      return -1;
  uint64_t h = domain::hash_mix(seed, static_cast<uint64_t>(sender), static_cast<uint64_t>(receiver),
                                static_cast<uint64_t>(sent_tick), static_cast<uint64_t>(static_cast<uint32_t>(seq)));
  if (loss > 0 && domain::unit_from_bits(h) < loss) return -1;
  if (delay_ticks > 0 && delay_rate > 0) {
    uint64_t h2 = domain::hash_mix(h, 0x5EED);
    if (domain::unit_from_bits(h2) < delay_rate) return 1 + static_cast<int>(h2 % static_cast<uint64_t>(delay_ticks));
  }
  return 0;
}

namespace {
std::set<int> read_nodes(const domain::Scenario& s, domain::YamlMap& m, const std::string& key) {
  const std::vector<int> in_game = domain::game_nodes(s);  // a node outside it would never be affected
  std::set<int> out;
  for (const auto& n : m.list<std::string>(key)) {
    int id = domain::node_id_from_name(n);
    if (id < 0) m.fail(key, "unknown node '" + n + "' (expected sim, refbox, agent-cyan-1..3, agent-magenta-1..3)");
    if (std::find(in_game.begin(), in_game.end(), id) == in_game.end()) m.fail(key, "node '" + n + "' is not in this game");
    out.insert(id);
  }
  return out;
}
}  // namespace

FaultConfig parse_faults(const domain::Scenario& s) {
  domain::YamlMap m = s.section(s.network, "network");
  FaultConfig f;
  f.seed = domain::stream_seed(s.seed, "bus/network");
  f.loss = m.get<double>("loss", 0.0);
  if (f.loss < 0 || f.loss > 1) m.fail("loss", "expected a probability 0..1");
  f.delay_ticks = m.get<int>("delay_ticks", 0);
  if (f.delay_ticks < 0 || f.delay_ticks > 100) m.fail("delay_ticks", "expected 0..100 ticks");
  f.delay_rate = m.get<double>("delay_rate", f.delay_ticks > 0 ? 1.0 : 0.0);
  if (f.delay_rate < 0 || f.delay_rate > 1) m.fail("delay_rate", "expected a probability 0..1");
  if (m.has("nodes")) {
    f.nodes = read_nodes(s, m, "nodes");
  } else {
    m.touch("nodes");
    for (int i = 1; i <= 7; ++i) f.nodes.insert(i);
  }
  for (auto& pm : m.maps("partitions")) {
    Partition p;
    p.from_s = pm.get<double>("from_s");
    p.to_s = pm.get<double>("to_s");
    if (p.to_s <= p.from_s) pm.fail("to_s", "expected to_s > from_s");
    p.a = read_nodes(s, pm, "a");
    p.b = read_nodes(s, pm, "b");
    if (p.a.empty() || p.b.empty()) pm.fail("a", "a partition needs nodes on both sides (a and b)");
    for (int id : p.a)
      if (p.b.count(id)) pm.fail("b", "node '" + domain::node_name(id) + "' is on both sides of the partition");
    pm.finish();
    f.partitions.push_back(p);
  }
  m.finish();
  return f;
}

}  // namespace rcll::bus

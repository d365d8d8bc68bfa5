#include "agent/world_model.h"

#include "agent/coord/wm_sync.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "domain/geometry2d.h"

namespace rcll::agent {

struct FactStore::Impl {
  std::unique_ptr<coord::WmSync> sync = std::make_unique<coord::WmSync>(coord::WmSyncConfig{});
};

FactStore::FactStore() : impl_(std::make_unique<Impl>()) {}
FactStore::~FactStore() = default;
FactStore::FactStore(FactStore&&) noexcept = default;
FactStore& FactStore::operator=(FactStore&&) noexcept = default;

void FactStore::configure(int team, int self, double tick_s, bool rejoining) {
  coord::WmSyncConfig c;
  c.team = team;
  c.self = self;
  c.tick_s = tick_s;
  c.rejoining = rejoining;
  impl_->sync = std::make_unique<coord::WmSync>(c);
  for (const auto& [k, f] : facts_) impl_->sync->assert_fact(k);
}

bool FactStore::has(const Fact& f) const { return facts_.count(f.key()) > 0; }

void FactStore::assert_fact(const Fact& f) {
  std::string key = f.key();
  if (facts_.emplace(key, f).second) impl_->sync->assert_fact(key);
}

void FactStore::retract(const Fact& f) {
  const std::string key = f.key();
  if (facts_.erase(key)) impl_->sync->retract_fact(key);
}

std::vector<Fact> FactStore::query(Pred p) const {
  std::vector<Fact> out;
  const std::string prefix = std::string(to_string(p)) + "(";
  for (auto it = facts_.lower_bound(prefix); it != facts_.end() && it->first.compare(0, prefix.size(), prefix) == 0; ++it)
    out.push_back(it->second);
  return out;
}

std::optional<Fact> FactStore::find(Pred p, int i, const Val& v) const {
  for (auto& f : query(p))
    if (f.is(i, v)) return f;
  return std::nullopt;
}

void FactStore::retract_all(Pred p, const Val& subject) {
  for (const auto& f : query(p))
    if (f.is(subject_arg(p), subject)) retract(f);
}

void FactStore::set_only(Pred p, const Val& subject, const std::optional<Fact>& want) {
  for (const auto& f : query(p))
    if (f.is(subject_arg(p), subject) && (!want || f != *want)) retract(f);
  if (want && !has(*want)) assert_fact(*want);
}

std::set<std::string> FactStore::keys() const {
  std::set<std::string> out;
  for (const auto& [k, f] : facts_) out.insert(k);
  return out;
}

std::vector<wm_update_t> FactStore::sync_step(double now, const std::vector<wm_update_t>& received) {
  auto out = impl_->sync->step(now, received);
  // local changes are mirrored in facts_ already; only the peers' changes are new here
  for (const auto& c : impl_->sync->changes()) {
    if (!impl_->sync->present(c.key)) {
      facts_.erase(c.key);
    } else if (auto f = Fact::parse(c.key)) {
      facts_.emplace(c.key, std::move(*f));
    } else {
      ++rejected_;
    }
  }
  return out;
}

void FactStore::clear() {
  impl_->sync->clear();
  facts_.clear();
}

void forget_workpiece(FactStore& wm, const Val& w) {
  for (Pred p : kColourPreds) wm.retract_all(p, w);
  for (Pred p : {Pred::WpUsable, Pred::WpAt, Pred::Holding, Pred::WpOrder}) wm.retract_all(p, w);
}

void set_colours(FactStore& wm, const Val& w, domain::BaseColor b, const Rings& rings, domain::CapColor c) {
  const auto want = colour_facts(w, b, rings, c);
  for (Pred p : kColourPreds) {
    std::optional<Fact> f;
    for (const auto& x : want)
      if (x.pred == p) f = x;
    wm.set_only(p, w, f);
  }
}

namespace {
namespace geom = domain::geom;
domain::Side side_of(const std::string& s) { return s == "OUTPUT" ? domain::Side::Output : domain::Side::Input; }
}  // namespace

void Geometry::update(const std::vector<domain::MachinePlacement>& machines, domain::Team team) {
  std::map<std::string, domain::MachinePlacement> next;
  for (const auto& m : machines) next[m.name] = m;
  bool same = next.size() == placements_.size();
  if (same)
    for (const auto& [n, m] : next) {
      auto it = placements_.find(n);
      if (it == placements_.end() || !(it->second.zone == m.zone) || it->second.rotation != m.rotation) same = false;
    }
  if (same) return;
  placements_ = std::move(next);
  places_.clear();
  zones_.clear();
  ++version_;
  // occupied zones: the machine zones and the zones in front of their sides
  std::set<domain::Zone> blocked;
  std::vector<domain::Pose2> centres;
  for (const auto& [n, m] : placements_) {
    blocked.insert(m.zone);
    centres.push_back(domain::machine_pose(m.zone, m.rotation));
    for (auto s : {domain::Side::Input, domain::Side::Output}) {
      domain::Pose2 p = domain::machine_side_pose(m.zone, m.rotation, s, 0.8);
      if (auto z = domain::zone_at(p.x, p.y)) blocked.insert(*z);
    }
  }
  std::vector<domain::Zone> free;
  for (auto half : {domain::Team::Cyan, domain::Team::Magenta})
    for (int x = 1; x <= 7; ++x)
      for (int y = 1; y <= 8; ++y) {
        domain::Zone z{half, x, y};
        if (!z.exists() || blocked.count(z)) continue;
        if (y <= 2 && x >= 5) continue;  // insertion area and the field entry lane
        free.push_back(z);
      }
  // per-side waiting points: nearest free zone, facing the side
  for (const auto& [n, m] : placements_) {
    for (const char* side : {"INPUT", "OUTPUT"}) {
      if (domain::machine_type(n) == domain::MachineType::DS && std::string(side) == "OUTPUT") continue;
      domain::Pose2 sp = domain::machine_side_pose(m.zone, m.rotation, side_of(side));
      places_[n + "-" + side] = Place{n + "-" + side, sp};
      std::vector<std::pair<double, domain::Zone>> near;
      for (const auto& z : free) near.emplace_back(geom::distance(geom::centre(z), geom::xy(sp)), z);
      std::sort(near.begin(), near.end(), [](const auto& a, const auto& b) {
        if (a.first != b.first) return a.first < b.first;
        return a.second < b.second;
      });
      const std::string wn = "WAIT-" + n + "-" + side;
      for (std::size_t k = 0; k < near.size() && k < 3; ++k) {
        Place pl{wn, geom::facing(geom::centre(near[k].second), geom::xy(sp))};
        if (k == 0) places_[wn] = pl;
        places_[wn + "#" + std::to_string(k + 1)] = pl;
      }
    }
  }
  // general waiting zones: the three free own-half zones farthest from all machines
  std::vector<std::pair<double, domain::Zone>> scored;
  for (const auto& z : free) {
    if (z.half != team) continue;
    double dmin = std::numeric_limits<double>::max();
    for (const auto& c : centres) dmin = std::min(dmin, geom::distance(geom::centre(z), geom::xy(c)));
    scored.emplace_back(-dmin, z);
  }
  std::sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first < b.first;
    return a.second < b.second;
  });
  for (std::size_t i = 0; i < scored.size() && zones_.size() < 3; ++i) {
    const domain::Zone& z = scored[i].second;
    std::string zn = z.name();  // "C_Z23"
    std::string wn = std::string("WAIT-") + (z.half == domain::Team::Cyan ? "C" : "M") + "-Z" + std::to_string(z.x) +
                     std::to_string(z.y);
    domain::Pose2 p{z.cx(), z.cy(), 0};
    Place pl{wn, p};
    zones_.push_back(pl);
    places_[wn] = pl;
  }
}

std::optional<domain::Pose2> Geometry::side_pose(const std::string& machine, const std::string& side) const {
  auto it = places_.find(machine + "-" + side);
  if (it == places_.end()) return std::nullopt;
  return it->second.pose;
}

std::optional<Place> Geometry::side_waitpoint(const std::string& machine, const std::string& side, int robot) const {
  return place("WAIT-" + machine + "-" + side, robot);
}

std::optional<Place> Geometry::place(const std::string& name, int robot) const {
  auto it = places_.find(name + "#" + std::to_string(robot));
  if (it == places_.end()) it = places_.find(name);
  if (it == places_.end()) return std::nullopt;
  return it->second;
}

}  // namespace rcll::agent

#include "domain/layout_rules.h"

#include <algorithm>
#include <map>
#include <set>

#include "domain/error.h"
#include "domain/random.h"

namespace rcll::domain {
namespace {

using XY = std::pair<int, int>;

bool in_half(int x, int y) { return x >= 1 && x <= 7 && y >= 1 && y <= 8; }
bool insertion(int x, int y) { return y == 1 && x >= 5; }  // Z51, Z61, Z71
// Grid step of a field direction in the magenta frame (grid +x = field -x).
XY dir_of(int rot) {
  static const int dx[8] = {-1, -1, 0, 1, 1, 1, 0, -1};  // field cos -> grid -cos
  static const int dy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
  int i = ((rot % 360 + 360) % 360) / 45;
  return {dx[i], dy[i]};
}
std::string zname(int x, int y) { return "Z" + std::to_string(x) + std::to_string(y); }
LayoutViolation viol(const std::string& m, const std::string& rule, const std::string& msg) { return {m, rule, msg}; }
bool one_of(int r, std::initializer_list<int> v) { return std::find(v.begin(), v.end(), r) != v.end(); }
const char* kTypeOrder[] = {"BS", "CS1", "CS2", "RS1", "RS2", "DS", "SS"};

}  // namespace

std::vector<XY> blocked_zones(MachineType type, int x, int y, int rot) {
  std::vector<XY> out;
  XY d = dir_of(rot);
  auto around = [&](int sx, int sy) {
    if (sx != 0 && sy != 0) {
      out.push_back({x + sx, y});
      out.push_back({x, y + sy});
      out.push_back({x + sx, y + sy});
    } else {
      out.push_back({x + sx, y + sy});
    }
  };
  around(d.first, d.second);
  if (type != MachineType::DS) around(-d.first, -d.second);
  return out;
}

int mirror_rotation(MachineType type, int x, int y, int rot) {
  if (type == MachineType::CS || type == MachineType::RS) {
    bool wall = x == 7 || y == 1 || y == 8 || (y == 2 && x >= 5);
    if (wall) {
      if (y == 8) return 180;
      if (y == 1 || y == 2) return 0;
      return 90;
    }
  }
  return ((180 - rot) % 360 + 360) % 360;
}

std::vector<LayoutViolation> check_single(const FramePlacement& p) {
  std::vector<LayoutViolation> v;
  const int x = p.x, y = p.y, r = p.rotation;
  const std::string& n = p.name;
  auto at = [&]() { return " at " + zname(x, y) + " rotation " + std::to_string(r); };
  if (!in_half(x, y) || insertion(x, y)) {
    v.push_back(viol(n, "zone", "zone " + zname(x, y) + " cannot hold a machine"));
    return v;
  }
  if (r < 0 || r >= 360 || r % 45 != 0) v.push_back(viol(n, "rotation", "rotation " + std::to_string(r) + " is not a multiple of 45"));
  if (x == 5 && y == 2) v.push_back(viol(n, "insertion", "Z52 (field entry) may hold no machine"));
  for (auto [bx, by] : blocked_zones(p.type, x, y, r)) {
    if (!in_half(bx, by)) v.push_back(viol(n, "blocked-outside", "a blocked zone lies outside the half" + at()));
    else if (insertion(bx, by)) v.push_back(viol(n, "insertion", "blocks insertion zone " + zname(bx, by) + at()));
  }
  switch (p.type) {
    case MachineType::BS:
      if ((y == 1 || y == 8) && !one_of(r, {0, 180})) v.push_back(viol(n, "edge-angle", "BS at y=1/8 must be 0 or 180" + at()));
      if ((x == 1 || x == 7) && !one_of(r, {90, 270})) v.push_back(viol(n, "edge-angle", "BS at x=1/7 must be 90 or 270" + at()));
      break;
    case MachineType::CS:
    case MachineType::RS:
      if (y == 1 && r != 0) v.push_back(viol(n, "edge-angle", "CS/RS at y=1 must be 0" + at()));
      if (y == 8 && r != 180) v.push_back(viol(n, "edge-angle", "CS/RS at y=8 must be 180" + at()));
      if (x == 1 && !one_of(r, {90, 270})) v.push_back(viol(n, "edge-angle", "CS/RS at x=1 must be 90 or 270" + at()));
      if (x == 7 && r != 270) v.push_back(viol(n, "edge-angle", "CS/RS at x=7 must be 270" + at()));
      break;
    case MachineType::SS:
    case MachineType::DS:
      if (y == 1 && one_of(r, {225, 270, 315})) v.push_back(viol(n, "edge-angle", "SS/DS at y=1 may not face the wall" + at()));
      if (x == 1 && one_of(r, {315, 0, 45})) v.push_back(viol(n, "edge-angle", "SS/DS at x=1 may not face the wall" + at()));
      if (x == 7 && one_of(r, {135, 180, 225})) v.push_back(viol(n, "edge-angle", "SS/DS at x=7 may not face the wall" + at()));
      break;
  }
  if ((p.type == MachineType::BS || p.type == MachineType::CS || p.type == MachineType::RS) && (x == 6 || x == 7) && y == 2 &&
      !one_of(r, {0, 180}))
    v.push_back(viol(n, "edge-angle", "BS/CS/RS at Z62/Z72 must be 0 or 180" + at()));
  static const std::map<XY, int> corner = {{{1, 1}, 135}, {{1, 8}, 315}, {{7, 8}, 135}, {{7, 2}, 45}, {{4, 1}, 45}};
  auto c = corner.find({x, y});
  if (c != corner.end() && r != c->second)
    v.push_back(viol(n, "corner", "a machine at " + zname(x, y) + " must have rotation " + std::to_string(c->second) + at()));
  return v;
}

std::vector<LayoutViolation> check_frame(const std::vector<FramePlacement>& ms) {
  std::vector<LayoutViolation> v;
  std::map<std::string, int> names;
  for (const auto& m : ms) names[m.name]++;
  for (const char* t : kTypeOrder)
    if (names[t] != 1) v.push_back(viol(t, "one-per-type", std::string("expected exactly one ") + t + ", found " + std::to_string(names[t])));
  std::map<XY, std::string> used;
  std::set<XY> occupied;
  for (const auto& m : ms) {
    auto s = check_single(m);
    v.insert(v.end(), s.begin(), s.end());
    occupied.insert({m.x, m.y});
  }
  for (const auto& m : ms) {
    std::vector<XY> zs = blocked_zones(m.type, m.x, m.y, m.rotation);
    zs.insert(zs.begin(), XY{m.x, m.y});
    for (auto z : zs) {
      if (!in_half(z.first, z.second)) continue;
      auto it = used.find(z);
      if (it != used.end())
        v.push_back(viol(m.name, "overlap", zname(z.first, z.second) + " is used by " + it->second + " and " + m.name));
      else
        used[z] = m.name;
    }
  }
  static const std::vector<std::pair<XY, XY>> pairs = {{{2, 1}, {1, 2}}, {{2, 8}, {1, 7}}, {{6, 8}, {7, 7}}, {{6, 2}, {7, 3}}};
  for (auto [a, b] : pairs)
    if (occupied.count(a) && occupied.count(b))
      v.push_back(viol("", "corner-pair", zname(a.first, a.second) + " and " + zname(b.first, b.second) + " are both occupied"));
  for (auto [x, y] : occupied)
    for (XY d : {XY{1, 0}, XY{0, 1}, XY{1, 1}, XY{1, -1}})
      if (occupied.count({x + d.first, y + d.second}) && occupied.count({x + 2 * d.first, y + 2 * d.second}))
        v.push_back(viol("", "three-in-a-row", "machines at " + zname(x, y) + ", " + zname(x + d.first, y + d.second) + ", " +
                                                   zname(x + 2 * d.first, y + 2 * d.second) + " stand in a row"));
  return v;
}

std::vector<LayoutViolation> check_layout_rules(const FieldLayout& layout) {
  std::vector<LayoutViolation> v;
  std::vector<FramePlacement> frame;
  int swapped_rs = 0, swapped_cs = 0;
  for (const char* suffix : kTypeOrder) {
    std::string cn = std::string("C-") + suffix, mn = std::string("M-") + suffix;
    const MachinePlacement* c = layout.find(cn);
    const MachinePlacement* m = layout.find(mn);
    if (!c || !m) {
      v.push_back(viol(!c ? cn : mn, "missing", "machine " + (!c ? cn : mn) + " is not placed"));
      continue;
    }
    MachineType type = machine_type(cn);
    if (c->zone.half == m->zone.half) {
      v.push_back(viol(cn, "mirror", cn + " and " + mn + " stand on the same half"));
      continue;
    }
    bool swapped = c->zone.half == Team::Magenta;
    const MachinePlacement* mag = swapped ? c : m;  // the one on the magenta half: the solver's placement
    const MachinePlacement* cy = swapped ? m : c;
    if (swapped) {
      if (type == MachineType::RS) ++swapped_rs;
      else if (type == MachineType::CS) ++swapped_cs;
      else v.push_back(viol(cn, "swap", cn + " stands on the magenta half: only one RS and one CS are swapped"));
    }
    FramePlacement p{type, suffix, mag->zone.x, mag->zone.y, mag->rotation};
    frame.push_back(p);
    if (cy->zone.x != mag->zone.x || cy->zone.y != mag->zone.y)
      v.push_back(viol(cy->name, "mirror", cy->name + " at " + cy->zone.name() + " is not the mirror of " + mag->name + " at " + mag->zone.name()));
    int want = mirror_rotation(type, mag->zone.x, mag->zone.y, mag->rotation);
    if (cy->rotation != want)
      v.push_back(viol(cy->name, "mirror-rotation", cy->name + " has rotation " + std::to_string(cy->rotation) + ", the mirror of " +
                                                        mag->name + " needs " + std::to_string(want)));
  }
  if (swapped_rs != 1) v.push_back(viol("", "swap", "exactly one RS pair must be swapped, found " + std::to_string(swapped_rs)));
  if (swapped_cs != 1) v.push_back(viol("", "swap", "exactly one CS pair must be swapped, found " + std::to_string(swapped_cs)));
  auto f = check_frame(frame);
  v.insert(v.end(), f.begin(), f.end());
  return v;
}

namespace {
// Seeded search in the solver's order: first the zones of all seven machines (random values,
// depth-first with forward checking), then their rotations (random values, depth-first within
// a budget; on failure new zones are drawn). Choosing zones first, as the refbox's Gecode model
// branches, gives the real layouts' statistics (few diagonal machines, many at the walls).
struct Search {
  Rng rng;
  std::vector<FramePlacement> ms;  // order fixed; x/y set in stage 1, rotation in stage 2
  std::set<XY> zones;              // machine zones placed so far
  std::set<XY> blocked;            // blocked zones of machines whose rotation is set
  long budget = 20000;

  explicit Search(uint64_t seed) : rng(seed, "domain/layout") {
    for (const char* n : kTypeOrder) ms.push_back({machine_type(std::string("C-") + n), n, 0, 0, 0});
  }

  static bool any_rotation(FramePlacement p) {
    for (int r = 0; r < 360; r += 45) {
      p.rotation = r;
      if (check_single(p).empty()) return true;
    }
    return false;
  }
  bool zone_fits(const FramePlacement& p) const {
    XY me{p.x, p.y};
    if (zones.count(me) || !any_rotation(p)) return false;
    static const std::vector<std::pair<XY, XY>> pairs = {{{2, 1}, {1, 2}}, {{2, 8}, {1, 7}}, {{6, 8}, {7, 7}}, {{6, 2}, {7, 3}}};
    for (auto [a, b] : pairs)
      if ((a == me && zones.count(b)) || (b == me && zones.count(a))) return false;
    auto occ = [&](int x, int y) { return zones.count({x, y}) > 0 || (x == p.x && y == p.y); };
    for (XY d : {XY{1, 0}, XY{0, 1}, XY{1, 1}, XY{1, -1}})
      for (int k = -2; k <= 0; ++k) {
        int x0 = p.x + k * d.first, y0 = p.y + k * d.second;
        if (occ(x0, y0) && occ(x0 + d.first, y0 + d.second) && occ(x0 + 2 * d.first, y0 + 2 * d.second)) return false;
      }
    return true;
  }
  // Forward check: every machine with a zone keeps a rotation whose blocked zones miss all zones.
  bool still_rotatable(std::size_t placed) const {
    for (std::size_t i = 0; i < placed; ++i) {
      FramePlacement q = ms[i];
      bool ok = false;
      for (int r = 0; r < 360 && !ok; r += 45) {
        q.rotation = r;
        if (!check_single(q).empty()) continue;
        ok = true;
        for (auto z : blocked_zones(q.type, q.x, q.y, r))
          if (zones.count(z)) ok = false;
      }
      if (!ok) return false;
    }
    return true;
  }
  bool rotation_fits(const FramePlacement& p) const {
    if (!check_single(p).empty()) return false;
    std::set<XY> mine;
    for (auto z : blocked_zones(p.type, p.x, p.y, p.rotation))
      if (zones.count(z) || blocked.count(z) || !mine.insert(z).second) return false;
    return true;
  }
  /// Zones first (depth-first with forward checking), then rotations with a small budget;
  /// when the rotations fail, new zones are drawn.
  bool solve() {
    for (int round = 0; round < 200; ++round) {
      zones.clear();
      blocked.clear();
      budget = 20000;
      if (!place(0, ms.size())) continue;
      budget = 3000;
      if (place(ms.size(), 2 * ms.size())) return true;
    }
    return false;
  }
  bool place(std::size_t level, std::size_t stop) {
    if (--budget < 0) return false;
    const std::size_t n = ms.size();
    if (level == stop) return true;
    FramePlacement& p = ms[level % n];
    if (level < n) {
      std::vector<XY> cand;
      for (int x = 1; x <= 7; ++x)
        for (int y = 1; y <= 8; ++y) cand.push_back({x, y});
      rng.shuffle(cand);
      for (auto [x, y] : cand) {
        p.x = x;
        p.y = y;
        if (!zone_fits(p)) continue;
        zones.insert({x, y});
        if (!still_rotatable(level + 1)) {
          zones.erase({x, y});
          continue;
        }
        if (place(level + 1, stop)) return true;
        zones.erase({x, y});
        if (budget < 0) return false;
      }
      return false;
    }
    std::vector<int> rots = {0, 45, 90, 135, 180, 225, 270, 315};
    rng.shuffle(rots);
    for (int r : rots) {
      p.rotation = r;
      if (!rotation_fits(p)) continue;
      auto bz = blocked_zones(p.type, p.x, p.y, r);
      for (auto z : bz) blocked.insert(z);
      if (place(level + 1, stop)) return true;
      for (auto z : bz) blocked.erase(z);
      if (budget < 0) return false;
    }
    return false;
  }
};
}  // namespace

FieldLayout generate_layout(uint64_t seed) {
  for (uint64_t attempt = 0; attempt < 8; ++attempt) {
    Search s(seed + attempt * 0x9E3779B97F4A7C15ULL);
    if (!s.solve()) continue;
    Rng swap_rng(seed, "domain/layout/swap");
    int rs_swap = static_cast<int>(swap_rng.uniform_int(1, 2));
    int cs_swap = static_cast<int>(swap_rng.uniform_int(1, 2));
    FieldLayout l;
    for (const auto& p : s.ms) {
      MachinePlacement m{"M-" + p.name, Zone{Team::Magenta, p.x, p.y}, p.rotation, 0};
      MachinePlacement c{"C-" + p.name, Zone{Team::Cyan, p.x, p.y}, mirror_rotation(p.type, p.x, p.y, p.rotation), 0};
      bool swap = p.name == "RS" + std::to_string(rs_swap) || p.name == "CS" + std::to_string(cs_swap);
      if (swap) std::swap(m.name, c.name);
      l.machines.push_back(m);
      l.machines.push_back(c);
    }
    std::sort(l.machines.begin(), l.machines.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
    return l;
  }
  throw InputError("field.generate: no layout found for seed " + std::to_string(seed));
}

FieldLayout game_layout(const Scenario& s) { return s.layout_generate ? generate_layout(s.seed) : s.setup.layout; }

}  // namespace rcll::domain

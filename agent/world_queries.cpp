// Ctx (goal_classes.h): the world-model queries formulation, plans and executors read, over the
// typed shared facts and the refbox view.
#include <algorithm>
#include <array>
#include <map>

#include "agent/executive.h"
#include "agent/goal_classes.h"
#include "domain/geometry2d.h"

namespace rcll::agent {

using MS = domain::MachineState;

std::string Ctx::robot() const { return ex.robot_name(); }

std::string Ctx::mname(const char* type, int index) const {
  std::string n = ex.team_prefix() + std::string("-") + type;
  if (index > 0) n += std::to_string(index);
  return n;
}

std::vector<std::string> Ctx::machines_of(domain::MachineType type) const {
  std::vector<std::string> out;
  for (const auto& [n, m] : st.refbox.machines)
    if (m.type == type) out.push_back(n);
  return out;
}

std::optional<MS> Ctx::mstate(const std::string& m) const { return st.refbox.state_of(m); }

bool Ctx::usable(const std::string& m) const {
  const auto s = mstate(m);
  return s && *s != MS::Broken && *s != MS::Down;
}

bool Ctx::side_free(const std::string& m, domain::Side side) const {
  const Obj mo(m);
  for (const auto& a : st.wm.query(Pred::WpAt))
    if (a.obj(1) == mo && a.side(2) == side) return false;
  return true;
}

bool Ctx::handling_pending(const std::string& m) const { return st.wm.find(Pred::MpsHandling, 0, m).has_value(); }

domain::CapColor Ctx::cs_buffered(const std::string& m) const {
  auto f = st.wm.find(Pred::CsBuffered, 0, m);
  return f ? f->cap(1) : domain::CapColor::None;
}

domain::CapColor Ctx::cs_color(const std::string& m) const {
  return domain::shelf_cap(cfg.shelves, m);  // the game setup's shelves
}

int Ctx::rs_filled(const std::string& m) const {
  auto f = st.wm.find(Pred::RsFilledWith, 0, m);
  return f ? f->num(1) : 0;
}

int Ctx::shelf_slot(const std::string& m) const {
  for (int s = 0; s < 3; ++s)
    if (!st.wm.has({Pred::SpotFree, {m, Val::spot(s)}})) return s;
  return -1;
}

int Ctx::ring_cost(int color) const {
  auto it = st.refbox.ring_cost.find(color);
  return it == st.refbox.ring_cost.end() ? 0 : it->second;
}

std::string Ctx::rs_for_ring(int color) const {
  for (const auto& [n, m] : st.refbox.machines)
    if (m.type == domain::MachineType::RS && std::find(m.ring_colors.begin(), m.ring_colors.end(), color) != m.ring_colors.end()) return n;
  return "";
}

std::vector<WorkpieceView> Ctx::workpieces() const {
  std::map<Obj, WorkpieceView> w;  // by name, as the facts are
  for (const auto& a : st.wm.query(Pred::WpUsable)) w[a.obj(0)].id = a.name(0);
  for (const auto& a : st.wm.query(Pred::WpBaseColor))
    if (auto it = w.find(a.obj(0)); it != w.end()) it->second.base = a.base(1);
  std::map<Obj, std::array<domain::RingColor, 3>> rings;  // a colour without its atom is none
  for (int i = 0; i < 3; ++i)
    for (const auto& a : st.wm.query(ring_pred(i))) rings[a.obj(0)][static_cast<std::size_t>(i)] = a.ring(1);
  for (const auto& [o, rs] : rings)
    if (auto it = w.find(o); it != w.end())
      for (auto r : rs)
        if (r != domain::RingColor::None) it->second.rings.push_back(r);
  for (const auto& a : st.wm.query(Pred::WpCapColor))
    if (auto it = w.find(a.obj(0)); it != w.end()) it->second.cap = a.cap(1);
  for (const auto& a : st.wm.query(Pred::WpAt))
    if (auto it = w.find(a.obj(0)); it != w.end()) {
      it->second.machine = a.name(1);
      it->second.side = a.side(2);
    }
  for (const auto& a : st.wm.query(Pred::Holding))
    if (auto it = w.find(a.obj(1)); it != w.end()) it->second.held_by = a.name(0);
  for (const auto& a : st.wm.query(Pred::WpOrder))
    if (auto it = w.find(a.obj(0)); it != w.end()) it->second.order = a.num(1);
  std::vector<WorkpieceView> out;
  for (auto& [k, v] : w) out.push_back(v);
  return out;
}

std::optional<WorkpieceView> Ctx::wp(const std::string& id) const {
  for (auto& v : workpieces())
    if (v.id == id) return v;
  return std::nullopt;
}

std::string Ctx::held() const { return ex.held_wp(); }

std::string Ctx::spawned() const {
  auto f = st.wm.find(Pred::WpSpawnedFor, 1, robot());
  return f ? f->name(0) : "";
}

bool Ctx::order_started(int order) const {
  for (const auto& a : st.wm.query(Pred::WpOrder))
    if (a.num(1) == order) return true;
  return false;
}

int Ctx::delivered(const order_t& o) const {
  int n = cfg.team == domain::Team::Cyan ? o.quantity_delivered_cyan : o.quantity_delivered_magenta;
  // our own record bridges the ORDER_INFO period (a finished delivery shows up there later)
  for (const auto& a : st.wm.query(Pred::Delivered))
    if (a.num(0) == o.id) n = std::max(n, a.num(1));
  return n;
}

bool Ctx::order_open(int order) const {
  auto it = st.refbox.orders.find(order);
  return it != st.refbox.orders.end() && delivered(it->second) < it->second.quantity_requested;
}

std::vector<std::pair<WorkpieceView, const order_t*>> Ctx::open_products() const {
  std::vector<std::pair<WorkpieceView, const order_t*>> out;
  for (auto& w : workpieces()) {
    if (!w.order || w.cap != domain::CapColor::None) continue;
    auto it = st.refbox.orders.find(w.order);
    if (it != st.refbox.orders.end() && order_open(it->second.id)) out.emplace_back(std::move(w), &it->second);
  }
  return out;
}

bool Ctx::order_allowed(const order_t& o) const {
  if (o.complexity == 1 && cfg.c1_after_cutoff && game_time < 540) return false;
  if (o.complexity == 1 && cfg.c1_after_cutoff && game_time >= 540) return true;
  if (!cfg.allowed_complexities.count(o.complexity)) return false;
  if ((o.complexity == 2 || o.complexity == 3) && cfg.c1_after_cutoff && game_time >= 540) return false;  // blocked
  return true;
}

bool Ctx::bs_usable() const { return usable(mname("BS")); }

bool Ctx::cap_available(domain::CapColor color) const {
  for (const auto& cs : machines_of(domain::MachineType::CS)) {
    if (cs_buffered(cs) == color) return true;
    if (cs_color(cs) == color && shelf_slot(cs) >= 0) return true;
  }
  for (const auto& w : workpieces())
    if (w.base == domain::BaseColor::Clear && w.cap == color) return true;  // a carrier on its way
  return false;
}

double Ctx::d(const std::string& place) const { return ex.dist_factor(place); }

bool Ctx::stands_at(const std::string& name) const {
  constexpr double kAtZoneM = 0.5;  // a go-wait ends within a few cm; contacts may push a little
  if (st.at_place.name() != name) return false;
  if (!st.pose_known) return true;
  const auto z = st.geometry.place(name, cfg.robot);
  return !z || domain::geom::distance(st.pose, z->pose) <= kAtZoneM;
}

}  // namespace rcll::agent

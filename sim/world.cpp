#include "sim/world.h"

#include "sim/geometry.h"

#include <box2d/box2d.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "domain/report_records.h"

namespace rcll::sim {

namespace {
uint64_t fnv(uint64_t h, const void* p, std::size_t n) {
  const auto* b = static_cast<const unsigned char*>(p);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= b[i];
    h *= 1099511628211ULL;
  }
  return h;
}
template <class T>
uint64_t fnv_v(uint64_t h, T v) {
  return fnv(h, &v, sizeof v);
}

b2Body* make_static_box(b2World& w, double cx, double cy, double hx, double hy, double ori, uintptr_t tag) {
  b2BodyDef bd;
  bd.type = b2_staticBody;
  bd.position.Set(static_cast<float>(cx), static_cast<float>(cy));
  bd.angle = static_cast<float>(ori);
  bd.userData.pointer = tag;
  b2Body* b = w.CreateBody(&bd);
  b2PolygonShape s;
  s.SetAsBox(static_cast<float>(hx), static_cast<float>(hy));
  b2FixtureDef fd;
  fd.shape = &s;
  fd.friction = 0.0f;
  b->CreateFixture(&fd);
  return b;
}
}  // namespace

World::World(const SimConfig& config, const domain::FieldLayout& layout) : cfg_(config) {
  b2_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  b2_->SetAllowSleeping(true);
  b2_->SetContinuousPhysics(true);

  // walls: 0.1 m thick boxes just outside the field
  const double W = domain::kFieldHalfWidth, H = domain::kFieldHeight, t = 0.05;
  make_static_box(*b2_, 0, -t, W + 2 * t, t, 0, 0);
  make_static_box(*b2_, 0, H + t, W + 2 * t, t, 0, 0);
  make_static_box(*b2_, -W - t, H / 2, t, H / 2 + 2 * t, 0, 0);
  make_static_box(*b2_, W + t, H / 2, t, H / 2 + 2 * t, 0, 0);

  for (const auto& mp : layout.machines) add_machine(mp);
  planner_ = std::make_unique<GridPlanner>(machine_boxes_, cfg_.nav.cell, cfg_.robot.radius + cfg_.nav.clearance);
  tight_planner_ =
      std::make_unique<GridPlanner>(machine_boxes_, cfg_.nav.cell, cfg_.robot.radius + cfg_.nav.tight_clearance);

  // shelves: clear bases carrying a cap; the SS store
  for (auto& [name, m] : machines_) {
    if (m.type == domain::MachineType::CS) fill_shelf(m);
    if (m.type == domain::MachineType::SS && cfg_.ss_piece.base != domain::BaseColor::None) {
      int id = new_workpiece(cfg_.ss_piece.base);
      auto& w = wps_[id];
      w.rings = cfg_.ss_piece.rings;
      w.cap = cfg_.ss_piece.cap;
      w.at = at::kMachine;
      w.holder = name;
      w.slot = kSlotStore;
      m.store = id;
    }
  }

  // robots in the insertion area (cyan x 4..7, y 0..1; magenta mirrored), facing the field
  for (domain::Team team : {domain::Team::Cyan, domain::Team::Magenta}) {
    int n = team == domain::Team::Cyan ? cfg_.cyan_robots : cfg_.magenta_robots;
    for (int r = 1; r <= n; ++r) add_robot(team, r);
  }
  outages_pending_ = cfg_.outages;
  if (cfg_.profile.active()) init_profile();
  update_piece_positions();
}

void World::add_machine(const domain::MachinePlacement& mp) {
  MachineState m;
  m.name = mp.name;
  m.type = domain::machine_type(mp.name);
  m.pose = domain::machine_pose(mp.zone, mp.rotation);
  m.side_pose[0] = domain::machine_side_pose(mp.zone, mp.rotation, domain::Side::Input);
  m.side_pose[1] = domain::machine_side_pose(mp.zone, mp.rotation, domain::Side::Output);
  m.zone_code = mp.zone.code();
  m.rotation = mp.rotation;
  Obb box{m.pose.x, m.pose.y, m.pose.ori, domain::kMachineDepth / 2, domain::kMachineWidth / 2};
  machine_boxes_.push_back(box);
  make_static_box(*b2_, box.cx, box.cy, box.hx, box.hy, box.ori, 1000 + machine_boxes_.size());
  for (const auto& f : cfg_.machine_faults)
    if (f.machine == m.name) m.stuck_at.push_back(f.at_s);
  std::sort(m.stuck_at.begin(), m.stuck_at.end());
  stuck_rng_.emplace(m.name, domain::Rng(cfg_.seed, "sim/stuck/" + m.name));
  machines_.emplace(m.name, std::move(m));
}

void World::add_robot(domain::Team team, int r) {
  RobotState rs;
  rs.team = team;
  rs.number = r;
  rs.name = robot_name(team, r);
  double sx = 4.5 + (r - 1);
  rs.start = domain::Pose2{team == domain::Team::Cyan ? sx : -sx, 0.5, M_PI / 2};
  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  bd.position.Set(static_cast<float>(rs.start.x), static_cast<float>(rs.start.y));
  bd.angle = static_cast<float>(rs.start.ori);
  bd.userData.pointer = static_cast<uintptr_t>(robots_.size() + 1);
  bd.linearDamping = 0.0f;
  bd.angularDamping = 0.0f;
  b2Body* b = b2_->CreateBody(&bd);
  b2CircleShape c;
  c.m_radius = static_cast<float>(cfg_.robot.radius);
  b2FixtureDef fd;
  fd.shape = &c;
  fd.density = static_cast<float>(20.0 / (M_PI * cfg_.robot.radius * cfg_.robot.radius));  // 20 kg
  fd.friction = 0.0f;
  fd.restitution = 0.0f;
  b->CreateFixture(&fd);
  bodies_.push_back(b);
  std::vector<domain::Rng> streams;
  for (int k = 0; k < kActionClasses; ++k)
    streams.emplace_back(cfg_.seed, std::string("sim/") + to_string(static_cast<ActionClass>(k)) + "/" +
                                        domain::to_lower(team) + "/" + std::to_string(r));
  rng_.push_back(std::move(streams));
  robots_.push_back(std::move(rs));
}

World::~World() = default;

void World::fill_shelf(MachineState& m) {
  auto it = cfg_.shelves.find(m.name);
  const domain::CapColor cap = it != cfg_.shelves.end() ? it->second : domain::CapColor::Grey;
  for (int k = 0; k < 3; ++k) {
    if (m.shelf[k]) continue;
    int id = new_workpiece(domain::BaseColor::Clear);
    auto& w = wps_[id];
    w.cap = cap;
    w.at = at::kShelf;
    w.holder = m.name;
    w.slot = k;
    m.shelf[k] = id;
  }
  m.shelf_empty_since = -1;
}

void World::refill_shelves() {
  if (cfg_.shelf_refill_s <= 0) return;
  for (auto& [name, m] : machines_) {
    if (m.type != domain::MachineType::CS) continue;
    const bool empty = !m.shelf[0] && !m.shelf[1] && !m.shelf[2];
    if (!empty) {
      m.shelf_empty_since = -1;
    } else if (m.shelf_empty_since < 0) {
      m.shelf_empty_since = now_;
    } else if (now_ - m.shelf_empty_since >= cfg_.shelf_refill_s - 1e-9) {
      fill_shelf(m);
    }
  }
}

int World::new_workpiece(domain::BaseColor base) {
  int b = static_cast<int>(base);
  auto it = next_barcode_.find(b);
  int id = it == next_barcode_.end() ? b * 1000 + 1 : it->second;
  next_barcode_[b] = id + 1;
  Workpiece w;
  w.id = id;
  w.base = base;
  wps_[id] = w;
  return id;
}

int World::robot_index(domain::Team team, int number) const {
  for (std::size_t i = 0; i < robots_.size(); ++i)
    if (robots_[i].team == team && robots_[i].number == number) return static_cast<int>(i);
  return -1;
}

const RobotState* World::robot(domain::Team team, int number) const {
  int i = robot_index(team, number);
  return i < 0 ? nullptr : &robots_[static_cast<std::size_t>(i)];
}

const MachineState* World::machine(const std::string& name) const {
  auto it = machines_.find(name);
  return it == machines_.end() ? nullptr : &it->second;
}

const Workpiece* World::workpiece(int id) const {
  auto it = wps_.find(id);
  return it == wps_.end() ? nullptr : &it->second;
}

domain::Pose2 World::robot_pose(std::size_t i) const {
  const b2Body* b = bodies_[i];
  return domain::Pose2{b->GetPosition().x, b->GetPosition().y, geom::normalize_angle(b->GetAngle())};
}

Vec2 World::robot_velocity(std::size_t i, double* omega) const {
  const b2Body* b = bodies_[i];
  if (omega) *omega = b->GetAngularVelocity();
  return Vec2{b->GetLinearVelocity().x, b->GetLinearVelocity().y};
}

SkillStatus World::status(std::size_t i) const {
  const RobotState& r = robots_[i];
  SkillStatus s;
  s.team = r.team;
  s.robot = r.number;
  s.id = r.cmd.id;
  s.skill = r.cmd.skill;
  s.status = r.status;
  s.reason = r.reason;
  s.error = r.error;
  s.holding = r.holding != 0;
  domain::Pose2 p = robot_pose(i);
  s.x = p.x;
  s.y = p.y;
  s.ori = p.ori;
  s.active = r.active;
  if (r.cmd.skill == skill::kExplore && r.status == skill::kSucceeded) s.seen = r.seen;
  return s;
}

void World::fault(const std::string& who_key, const std::string& who, const std::string& kind,
                  const std::string& effect, int workpiece, const std::string& detail) {
  domain::FaultRecord f;  // the REPORT record (domain/report_records.h)
  f.t = now_;
  f.kind = kind;
  f.effect = effect;
  if (workpiece) f.workpiece = workpiece;
  f.extra[who_key] = who;
  if (!detail.empty()) f.extra["detail"] = detail;
  if (out_) out_->faults.push_back(FaultEvent{now_, domain::to_json(f).dump()});
}

World::StepResult World::step(double dt, const std::vector<SkillCommand>& skills,
                              const std::vector<MpsCommand>& mcmds) {
  StepResult res;
  out_ = &res;
  now_ = time();
  update_outages();
  if (cfg_.profile.active()) profile_robot_health(dt);
  for (const auto& c : mcmds) on_mps_command(c);
  for (const auto& c : skills) on_skill_command(c);

  const int64_t dt_us = std::llround(dt * 1e6);
  int n = std::max(1, static_cast<int>(std::lround(dt * cfg_.physics_hz)));
  const double h = dt / n;
  for (int k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < robots_.size(); ++i) control_robot(i, h);
    b2_->Step(static_cast<float>(h), 6, 2);
    now_ = static_cast<double>(time_us_ + dt_us * (k + 1) / n) / 1e6;  // exact decimals in reports
    update_outages();
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      RobotState& r = robots_[i];
      if (r.phase == RobotState::Phase::Act && now_ >= r.act_end) end_act(i);
    }
    for (auto& [name, m] : machines_) update_machine(m);
  }
  time_us_ += dt_us;
  now_ = time();
  refill_shelves();
  update_piece_positions();
  out_ = nullptr;
  return res;
}

void World::update_outages() {
  for (auto it = outages_pending_.begin(); it != outages_pending_.end();) {
    if (it->at_s <= now_) {
      int i = robot_index(it->team, it->robot);
      if (i >= 0) {
        RobotState& r = robots_[static_cast<std::size_t>(i)];
        if (r.status == skill::kRunning) finish_skill(static_cast<std::size_t>(i), false, "robot out of order", skill_error::kOutOfOrder);
        r.active = false;
        r.back_at = it->for_s < 0 ? std::numeric_limits<double>::infinity() : now_ + it->for_s;
        fault("robot", r.name, "outage",
              it->for_s < 0 ? "stopped for good" : "stopped for " + nlohmann::json(it->for_s).dump() + " s");
      }
      it = outages_pending_.erase(it);
    } else {
      ++it;
    }
  }
  for (auto& r : robots_)
    if (!r.active && now_ >= r.back_at) {
      r.active = true;
      r.back_at = -1;
      fault("robot", r.name, "outage_end", "back in the game");
    }
}

void World::drop_to_floor(int id, double x, double y) {
  auto it = wps_.find(id);
  if (it == wps_.end()) return;
  it->second.at = at::kFloor;
  it->second.holder.clear();
  it->second.slot = 0;
  it->second.x = std::clamp(x, -domain::kFieldHalfWidth, domain::kFieldHalfWidth);
  it->second.y = std::clamp(y, 0.0, domain::kFieldHeight);
}

void World::update_piece_positions() {
  std::map<std::string, std::size_t> robot_of;
  for (std::size_t i = 0; i < robots_.size(); ++i) robot_of[robots_[i].name] = i;
  for (auto& [id, w] : wps_) {
    auto local = [&](const domain::Pose2& m, double lx, double ly) {
      const Eigen::Vector2d q = geom::to_field(m, lx, ly);
      w.x = q.x();
      w.y = q.y();
    };
    if (w.at == at::kGripper) {
      auto it = robot_of.find(w.holder);
      if (it != robot_of.end()) {
        domain::Pose2 p = robot_pose(it->second);
        local(p, cfg_.robot.radius + 0.03, 0);
      }
    } else if (w.at == at::kMachine || w.at == at::kShelf || w.at == at::kSlide) {
      auto it = machines_.find(w.holder);
      if (it == machines_.end()) continue;
      const domain::Pose2& m = it->second.pose;
      if (w.at == at::kMachine) {
        double lx = w.slot == kSlotInput ? 0.14 : w.slot == kSlotOutput ? -0.14 : 0.0;
        local(m, lx, 0);
      } else if (w.at == at::kShelf) {
        local(m, 0.12, 0.14 + 0.07 * w.slot);
      } else {
        local(m, 0.12, -0.25);
      }
    }
  }
}

uint64_t World::hash() const {
  uint64_t h = 1469598103934665603ULL;
  h = fnv_v(h, time_us_);
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const b2Body* b = bodies_[i];
    h = fnv_v(h, b->GetPosition().x);
    h = fnv_v(h, b->GetPosition().y);
    h = fnv_v(h, b->GetAngle());
    h = fnv_v(h, b->GetLinearVelocity().x);
    h = fnv_v(h, b->GetLinearVelocity().y);
    h = fnv_v(h, b->GetAngularVelocity());
    h = fnv_v(h, robots_[i].holding);
    h = fnv_v(h, robots_[i].status);
  }
  for (const auto& [id, w] : wps_) {
    h = fnv_v(h, id);
    h = fnv_v(h, w.at);
    h = fnv_v(h, w.slot);
    h = fnv_v(h, w.cap);
    h = fnv(h, w.holder.data(), w.holder.size());
    for (auto rc : w.rings) h = fnv_v(h, rc);
    h = fnv_v(h, w.x);
    h = fnv_v(h, w.y);
  }
  for (const auto& [name, m] : machines_) {
    for (int k = 0; k < 3; ++k) h = fnv_v(h, m.wp[k]);
    h = fnv_v(h, m.last_command_id);
    h = fnv_v(h, m.slide_count);
  }
  return h;
}

int World::spawn_workpiece(domain::BaseColor base, const std::string& machine, int slot) {
  auto it = machines_.find(machine);
  if (it == machines_.end() || slot < 0 || slot > 2 || it->second.wp[slot]) return 0;
  int id = new_workpiece(base);
  place_at_machine(it->second, id, slot);
  update_piece_positions();
  return id;
}

void World::give_workpiece(domain::Team team, int robot, domain::BaseColor base) {
  int i = robot_index(team, robot);
  if (i < 0) return;
  RobotState& r = robots_[static_cast<std::size_t>(i)];
  if (r.holding) return;
  int id = new_workpiece(base);
  r.holding = id;
  wps_[id].at = at::kGripper;
  wps_[id].holder = r.name;
  update_piece_positions();
}

void World::teleport(domain::Team team, int robot, domain::Pose2 pose) {
  int i = robot_index(team, robot);
  if (i < 0) return;
  b2Body* b = bodies_[static_cast<std::size_t>(i)];
  b->SetTransform(b2Vec2(static_cast<float>(pose.x), static_cast<float>(pose.y)), static_cast<float>(pose.ori));
  b->SetLinearVelocity(b2Vec2(0, 0));
  b->SetAngularVelocity(0);
  b->SetAwake(true);
  update_piece_positions();
}

}  // namespace rcll::sim

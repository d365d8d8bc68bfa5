#include "agent/coord_adapters.h"

#include "agent/coord/mutex_manager.h"

#include <set>

namespace rcll::agent {
namespace {

LockState convert(coord::MutexState s) {
  switch (s) {
    case coord::MutexState::FREE: return LockState::None;
    case coord::MutexState::PENDING: return LockState::Pending;
    case coord::MutexState::LOCKED: return LockState::Acquired;
    case coord::MutexState::REJECTED: return LockState::Rejected;
  }
  return LockState::None;
}

class CoordLocks : public LockService {
 public:
  explicit CoordLocks(coord::MutexConfig c) : cfg_(c) {}
  LockState request(const std::string& name, double now) override {
    ensure(now);
    const coord::MutexState s = m_->state(name);
    if (s == coord::MutexState::LOCKED || s == coord::MutexState::PENDING) return convert(s);
    m_->request(name);
    requested_.insert(name);
    return LockState::Pending;
  }
  LockState state(const std::string& name) const override {
    if (requested_.count(name)) return LockState::Pending;  // decided in the manager's next step
    return m_ ? convert(m_->state(name)) : LockState::None;
  }
  void release(const std::string& name, double now) override {
    ensure(now);
    requested_.erase(name);
    m_->release(name);
  }
  bool held_by_other(const std::string& name) const override {
    if (!m_) return false;
    const int h = m_->holder(name);
    return h != 0 && h != cfg_.self;
  }
  void expire(double, double) override {}  // the manager expires promises and leases itself
  void step(const std::vector<mutex_t>& in, double now, std::vector<mutex_t>& out) override {
    ensure(now);
    for (auto& m : m_->step(now, in)) out.push_back(std::move(m));
    requested_.clear();
  }
  void flush() override {
    if (m_) m_->release_all();
  }

 private:
  void ensure(double now) {
    if (m_) return;
    coord::MutexConfig c = cfg_;
    c.rejoining = now > 1.0;
    m_ = std::make_unique<coord::MutexManager>(c);
  }
  const coord::MutexConfig cfg_;
  std::unique_ptr<coord::MutexManager> m_;
  std::set<std::string> requested_;  // request()ed since the last step
};

}  // namespace

std::unique_ptr<LockService> make_coord_locks(const ExecConfig& cfg) {
  coord::MutexConfig c;
  c.team = static_cast<int>(cfg.team);
  c.self = cfg.robot;
  c.team_size = cfg.team_size;
  return std::make_unique<CoordLocks>(c);
}

}  // namespace rcll::agent

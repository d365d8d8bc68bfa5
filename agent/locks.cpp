#include "agent/locks.h"

#include "agent/coord/mutex_manager.h"

namespace rcll::agent {

const char* to_string(LockState s) {
  switch (s) {
    case LockState::None: return "NONE";
    case LockState::Pending: return "PENDING";
    case LockState::Acquired: return "ACQUIRED";
    case LockState::Rejected: return "REJECTED";
  }
  return "?";
}

mutex_t PeerLocks::msg(int8_t kind, const std::string& name, int owner, int64_t rid, double now) const {
  return coord::mutex_message(cfg_.team, cfg_.robot, kind, name, owner, rid, now);
}

LockState PeerLocks::request(const std::string& name, double now) {
  auto it = mine_.find(name);
  if (it != mine_.end() && (it->second.state == LockState::Pending || it->second.state == LockState::Acquired))
    return it->second.state;
  if (held_by_other(name)) {
    mine_[name] = Mine{LockState::Rejected, now, now, 0};
    return LockState::Rejected;
  }
  Mine m;
  m.since = now;
  m.renewed = now;
  m.request_id = next_request_++;
  if (!cfg_.has_peers) {
    m.state = LockState::Acquired;
  } else {
    m.state = LockState::Pending;
    outbox_.push_back(msg(mutex_t::REQUEST, name, cfg_.robot, m.request_id, now));
  }
  mine_[name] = m;
  return m.state;
}

LockState PeerLocks::state(const std::string& name) const {
  auto it = mine_.find(name);
  return it == mine_.end() ? LockState::None : it->second.state;
}

void PeerLocks::release(const std::string& name, double now) {
  auto it = mine_.find(name);
  if (it == mine_.end()) return;
  if (cfg_.has_peers && it->second.state != LockState::None)
    outbox_.push_back(msg(mutex_t::RELEASE, name, cfg_.robot, it->second.request_id, now));
  mine_.erase(it);
}

bool PeerLocks::held_by_other(const std::string& name) const {
  auto it = others_.find(name);
  return it != others_.end() && it->second.owner != cfg_.robot;
}

void PeerLocks::expire(double now, double max_age_s) {
  for (auto it = others_.begin(); it != others_.end();)
    it = now - it->second.heard > max_age_s ? others_.erase(it) : std::next(it);
}

void PeerLocks::step(const std::vector<mutex_t>& in, double now, std::vector<mutex_t>& out) {
  for (const auto& m : in) {
    if (m.team != cfg_.team || m.sender == cfg_.robot) continue;
    auto mit = mine_.find(m.name);
    switch (m.kind) {
      case mutex_t::REQUEST: {
        bool deny = false;
        if (mit != mine_.end()) {
          if (mit->second.state == LockState::Acquired) {
            deny = true;
          } else if (mit->second.state == LockState::Pending) {
            // earlier request wins; ties by robot number
            if (mit->second.since < m.time || (mit->second.since == m.time && cfg_.robot < m.sender)) {
              deny = true;
            } else {
              mit->second.state = LockState::Rejected;
              outbox_.push_back(msg(mutex_t::RELEASE, m.name, cfg_.robot, mit->second.request_id, now));
            }
          }
        }
        if (deny) {
          outbox_.push_back(msg(mutex_t::DENY, m.name, m.sender, m.request_id, now));
        } else {
          auto oit = others_.find(m.name);
          if (oit == others_.end() || oit->second.owner == m.sender || m.time < oit->second.req_time ||
              (m.time == oit->second.req_time && m.sender < oit->second.owner))
            others_[m.name] = Other{m.sender, now, m.time};
        }
        break;
      }
      case mutex_t::DENY:
        if (m.owner == cfg_.robot && mit != mine_.end() && mit->second.state == LockState::Pending &&
            mit->second.request_id == m.request_id) {
          mit->second.state = LockState::Rejected;
          outbox_.push_back(msg(mutex_t::RELEASE, m.name, cfg_.robot, m.request_id, now));
        }
        break;
      case mutex_t::RELEASE: {
        auto oit = others_.find(m.name);
        if (oit != others_.end() && oit->second.owner == m.sender) others_.erase(oit);
        break;
      }
      case mutex_t::RENEW:
      case mutex_t::GRANT: {
        if (mit != mine_.end() && mit->second.state == LockState::Acquired) {
          // two owners (e.g. after a partition): the lower robot number keeps it
          if (m.sender < cfg_.robot) mine_.erase(mit);
          else break;
        }
        others_[m.name] = Other{m.sender, now, m.time};
        break;
      }
      default:
        break;
    }
  }
  for (auto& [name, m] : mine_) {
    if (m.state == LockState::Pending && now - m.since >= cfg_.grace_s - 1e-9) {
      m.state = LockState::Acquired;
      m.renewed = now;
    }
    if (m.state == LockState::Acquired && cfg_.has_peers && now - m.renewed >= cfg_.renew_s - 1e-9) {
      m.renewed = now;
      outbox_.push_back(msg(mutex_t::RENEW, name, cfg_.robot, m.request_id, now));
    }
  }
  for (auto& o : outbox_) out.push_back(std::move(o));
  outbox_.clear();
}

}  // namespace rcll::agent

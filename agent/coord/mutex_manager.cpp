#include "agent/coord/mutex_manager.h"
#include "bus/channels.h"

#include <algorithm>
#include <cmath>

namespace rcll::agent::coord {

const char* to_string(MutexState s) {
  switch (s) {
    case MutexState::FREE: return "FREE";
    case MutexState::PENDING: return "PENDING";
    case MutexState::LOCKED: return "LOCKED";
    case MutexState::REJECTED: return "REJECTED";
  }
  return "?";
}

std::string mutex_channel(int team) { return bus::channel::kMutex.name(team); }

std::string location_mutex(const std::string& machine, const std::string& side) { return "loc:" + machine + "-" + side; }

rcll::mutex_t mutex_message(int team, int sender, int8_t kind, const std::string& name, int owner, int64_t request_id,
                            double time) {
  // mutex_t's fields in their declaration order (lcmtypes/mutex_t.lcm); braces refuse a narrowing
  return rcll::mutex_t{static_cast<int8_t>(team), sender, kind, name, owner, request_id, time};
}

MutexManager::MutexManager(MutexConfig config) : config_(config) {}

void MutexManager::request(const std::string& name) {
  Entry& e = s_.entries[name];
  if (e.state == MutexState::LOCKED || e.state == MutexState::PENDING) return;
  e.want = true;
  e.state = MutexState::PENDING;
}

void MutexManager::release(const std::string& name) {
  auto it = s_.entries.find(name);
  if (it == s_.entries.end()) return;
  Entry& e = it->second;
  bool active = e.session_id >= 0;
  if (active) e.release_pending = true;
  e.want = false;
  e.session_id = -1;
  e.sent.clear();
  e.lease_start.clear();
  e.denied.clear();
  if (e.vote_owner == config_.self) e.vote_owner = 0;
  e.state = MutexState::FREE;
}

void MutexManager::release_all() {
  for (auto& [name, e] : s_.entries)
    if (e.state == MutexState::LOCKED || e.state == MutexState::PENDING) release(name);
}

bool MutexManager::vote_free(const Entry& e, double now) const { return e.vote_owner == 0 || e.vote_expiry <= now; }

bool MutexManager::may_vote(double now) const {
  return !config_.rejoining || now >= s_.start_time + config_.max_age_s;
}

void MutexManager::emit(const std::string& name, int8_t kind, int owner, int64_t id) {
  s_.out.push_back(mutex_message(config_.team, config_.self, kind, name, owner, id, s_.now));
}

int64_t MutexManager::send_own(const std::string& name, Entry& e, int8_t kind) {
  int64_t id = s_.next_id++;
  emit(name, kind, config_.self, id);
  if (kind == rcll::mutex_t::REQUEST) s_.out.back().time = e.request_time;  // priority of the session
  e.sent[id] = s_.now;
  return id;
}

int MutexManager::valid_grants(const Entry& e, double now) const {
  int n = 0;
  for (const auto& [voter, start] : e.lease_start)
    if (voter >= 1 && voter <= config_.team_size && start + config_.max_age_s > now) ++n;
  return n;
}

void MutexManager::give_up(const std::string& name, Entry& e, MutexState to) {
  if (e.session_id >= 0) emit(name, rcll::mutex_t::RELEASE, config_.self, s_.next_id++);
  e.session_id = -1;
  e.sent.clear();
  e.lease_start.clear();
  e.denied.clear();
  e.want = false;
  if (e.vote_owner == config_.self) e.vote_owner = 0;
  e.state = to;
}

void MutexManager::handle(const rcll::mutex_t& m) {
  const double now = s_.now;
  Entry& e = s_.entries[m.name];
  const int x = m.sender;
  if (x < 1 || x > config_.team_size) return;
  auto grant = [&](int owner, int64_t id, double owner_time) {
    if (vote_free(e, now) || e.vote_owner != owner) {
      e.vote_owner = owner;
      e.vote_last_id = id;
      e.vote_owner_request_time = owner_time;
    } else {
      e.vote_last_id = std::max(e.vote_last_id, id);
    }
    e.vote_expiry = now + config_.max_age_s;
    emit(m.name, rcll::mutex_t::GRANT, owner, id);
  };
  switch (m.kind) {
    case rcll::mutex_t::REQUEST:
    case rcll::mutex_t::RENEW: {
      if (m.owner != x) return;
      auto rs = e.release_seen.find(x);
      if (rs != e.release_seen.end() && m.request_id < rs->second) return;  // stale, already released
      if (!may_vote(now)) {
        emit(m.name, rcll::mutex_t::DENY, x, m.request_id);
        return;
      }
      if (vote_free(e, now) || e.vote_owner == x) {
        grant(x, m.request_id, m.time);
        return;
      }
      // Our own pending request yields to an earlier one (then to the lower robot number).
      if (m.kind == rcll::mutex_t::REQUEST && e.vote_owner == config_.self && e.state == MutexState::PENDING &&
          e.session_id >= 0 && (m.time < e.request_time || (m.time == e.request_time && x < config_.self))) {
        give_up(m.name, e, MutexState::REJECTED);
        grant(x, m.request_id, m.time);
        return;
      }
      emit(m.name, rcll::mutex_t::DENY, x, m.request_id);
      return;
    }
    case rcll::mutex_t::RELEASE: {
      if (m.owner != x) return;
      int64_t& seen = e.release_seen[x];
      seen = std::max(seen, m.request_id);
      if (e.vote_owner == x && m.request_id > e.vote_last_id) e.vote_owner = 0;
      return;
    }
    case rcll::mutex_t::GRANT: {
      if (m.owner != config_.self) return;
      bool active = e.session_id >= 0 && (e.state == MutexState::PENDING || e.state == MutexState::LOCKED);
      if (!active) {
        // A vote for a request we gave up: hand it back.
        emit(m.name, rcll::mutex_t::RELEASE, config_.self, s_.next_id++);
        return;
      }
      auto it = e.sent.find(m.request_id);
      if (it == e.sent.end()) return;
      auto ls = e.lease_start.find(x);
      if (ls == e.lease_start.end() || ls->second < it->second) e.lease_start[x] = it->second;
      e.denied.erase(x);
      return;
    }
    case rcll::mutex_t::DENY: {
      if (m.owner != config_.self) return;
      if (e.session_id < 0 || !e.sent.count(m.request_id)) return;
      e.lease_start.erase(x);
      e.denied[x] = true;
      return;
    }
    default:
      return;
  }
}

void MutexManager::evaluate(const std::string& name, Entry& e) {
  const double now = s_.now;
  const int self = config_.self;
  if (e.vote_owner != 0 && e.vote_expiry <= now) e.vote_owner = 0;

  if (e.release_pending) {
    emit(name, rcll::mutex_t::RELEASE, self, s_.next_id++);
    e.release_pending = false;
  }

  if (e.want) {
    e.want = false;
    if (!vote_free(e, now) && e.vote_owner != self) {
      e.state = MutexState::REJECTED;  // fast reject: our vote is promised to another agent
    } else {
      e.state = MutexState::PENDING;
      e.request_time = now;
      e.last_resend = now;
      e.sent.clear();
      e.lease_start.clear();
      e.denied.clear();
      if (may_vote(now)) {
        e.vote_owner = self;
        e.vote_expiry = now + config_.max_age_s;
        e.vote_owner_request_time = now;
        e.lease_start[self] = now;
      }
      e.session_id = send_own(name, e, rcll::mutex_t::REQUEST);
      e.vote_last_id = e.session_id;
    }
  }

  if (e.session_id < 0) return;

  if (e.state == MutexState::PENDING) {
    int grants = valid_grants(e, now);
    if (grants >= majority()) {
      e.state = MutexState::LOCKED;
      e.locked_since = now;
      e.last_renew = e.request_time;
    } else {
      int silent = 0;
      for (int v = 1; v <= config_.team_size; ++v)
        if (!e.lease_start.count(v) && !e.denied.count(v) && v != self) ++silent;
      if (grants + silent < majority() || now - e.request_time >= config_.request_timeout_s) {
        give_up(name, e, MutexState::REJECTED);
        return;
      }
      if (now - e.last_resend >= config_.resend_interval_s) {
        send_own(name, e, rcll::mutex_t::REQUEST);
        e.last_resend = now;
      }
    }
  }

  if (e.state == MutexState::LOCKED) {
    if (valid_grants(e, now) < majority()) {
      give_up(name, e, MutexState::REJECTED);  // lost lock
      return;
    }
    if (now - e.last_renew >= config_.renew_interval_s) {
      send_own(name, e, rcll::mutex_t::RENEW);
      e.last_renew = now;
      if (e.vote_owner == self) {
        e.vote_expiry = now + config_.max_age_s;
        e.lease_start[self] = now;
      }
    }
  }

  for (auto it = e.sent.begin(); it != e.sent.end();)
    it = it->second + config_.max_age_s <= now ? e.sent.erase(it) : std::next(it);
}

std::vector<rcll::mutex_t> MutexManager::step(double now, const std::vector<rcll::mutex_t>& received) {
  if (!s_.started) {
    s_.started = true;
    s_.start_time = now;
    // ids of a restarted agent must exceed those of its earlier life (voters drop older ones)
    s_.next_id = std::max<int64_t>(s_.next_id, (static_cast<int64_t>(std::llround(now * 1000.0)) << 20) + 1);
  }
  s_.now = now;
  s_.out.clear();
  for (const auto& m : received)
    if (m.team == config_.team && m.sender != config_.self) handle(m);
  for (auto& [name, e] : s_.entries) evaluate(name, e);
  return std::move(s_.out);
}

MutexState MutexManager::state(const std::string& name) const {
  auto it = s_.entries.find(name);
  return it == s_.entries.end() ? MutexState::FREE : it->second.state;
}

int MutexManager::holder(const std::string& name) const {
  auto it = s_.entries.find(name);
  if (it == s_.entries.end()) return 0;
  const Entry& e = it->second;
  if (e.state == MutexState::LOCKED) return config_.self;
  if (e.vote_owner != 0 && e.vote_owner != config_.self && e.vote_expiry > s_.now) return e.vote_owner;
  return 0;
}

MutexInfo MutexManager::info(const std::string& name) const {
  MutexInfo i;
  auto it = s_.entries.find(name);
  if (it == s_.entries.end()) return i;
  const Entry& e = it->second;
  i.state = e.state;
  bool vote_active = e.vote_owner != 0 && e.vote_expiry > s_.now;
  i.vote_owner = vote_active ? e.vote_owner : 0;
  i.vote_expiry = vote_active ? e.vote_expiry : 0.0;
  i.grants = valid_grants(e, s_.now);
  i.locked_since = e.state == MutexState::LOCKED ? e.locked_since : 0.0;
  return i;
}

std::vector<std::string> MutexManager::held() const {
  std::vector<std::string> v;
  for (const auto& [name, e] : s_.entries)
    if (e.state == MutexState::LOCKED) v.push_back(name);
  return v;
}

std::vector<std::string> MutexManager::known() const {
  std::vector<std::string> v;
  for (const auto& [name, e] : s_.entries) v.push_back(name);
  return v;
}

}  // namespace rcll::agent::coord

#include "agent/coord/wm_sync.h"
#include "bus/channels.h"

#include <algorithm>
#include <cmath>

namespace rcll::agent::coord {

std::string wm_channel(int team) { return bus::channel::kWmUpdate.name(team); }

const std::set<std::string>& rcll_synced_predicates() {
  static const std::set<std::string> s = {
      "wp-unused",       "wp-usable",         "wp-at",           "wp-base-color",   "wp-ring1-color",
      "wp-ring2-color",  "wp-ring3-color",    "wp-cap-color",    "wp-on-shelf",     "wp-spawned-for",
      "spot-free",       "mps-side-free",     "bs-prepared-color", "bs-prepared-side", "cs-can-perform",
      "cs-prepared-for", "cs-buffered",       "rs-prepared-color", "rs-filled-with",  "ds-prepared-order",
      "ss-prepared-for", "ss-initialized",    "ss-stored-wp",    "quantity-delivered", "mps-handling",
      "wp-for-order",    "domain-object",     "exploration"};
  return s;
}

std::string key_predicate(const std::string& key) {
  auto p = key.find('(');
  return p == std::string::npos ? key : key.substr(0, p);
}

WmSync::WmSync(WmSyncConfig config) : config_(config) { s_.synced = !config_.rejoining; }

void WmSync::set(const std::string& key, bool present) {
  auto p = s_.pending.find(key);
  if (p == s_.pending.end()) {
    auto f = s_.facts.find(key);
    bool have = f != s_.facts.end() && f->second.present;
    if (have == present) return;
  }
  s_.pending[key] = present;
}

void WmSync::clear() {
  s_.facts.clear();
  s_.pending.clear();
  s_.changes.clear();
}

void WmSync::clear_and_resync() {
  clear();
  s_.synced = false;
  s_.sync_started = s_.now;
  s_.last_sync_request = -1e9;
}

int64_t WmSync::stamp_for(const std::string& key) const {
  int64_t tick = static_cast<int64_t>(std::llround(s_.now / config_.tick_s));
  int64_t stamp = tick * 8 + config_.self;
  auto f = s_.facts.find(key);
  if (f != s_.facts.end() && stamp <= f->second.stamp) stamp = (f->second.stamp / 8 + 1) * 8 + config_.self;
  return stamp;
}

rcll::wm_update_t WmSync::make_msg(bool full) const {
  rcll::wm_update_t m;
  m.team = static_cast<int8_t>(config_.team);
  m.sender = config_.self;
  m.seq = 0;
  m.full = full;
  m.nfacts = 0;
  m.request_sync = false;
  return m;
}

void WmSync::append(std::vector<rcll::wm_update_t>& out, std::size_t& bytes, bool full, const std::string& key,
                    bool present, int64_t stamp) const {
  const std::size_t fact_bytes = key.size() + 5 + 1 + 8;  // string (length, text, NUL), boolean, int64
  if (out.empty() || (out.back().nfacts > 0 && bytes + fact_bytes > config_.max_message_bytes)) {
    out.push_back(make_msg(full));
    bytes = static_cast<std::size_t>(out.back().getEncodedSize());
  }
  bytes += fact_bytes;
  auto& m = out.back();
  m.key.push_back(key);
  m.present.push_back(present);
  m.stamp.push_back(stamp);
  m.nfacts = static_cast<int32_t>(m.key.size());
}

std::vector<rcll::wm_update_t> WmSync::step(double now, const std::vector<rcll::wm_update_t>& received) {
  s_.now = now;
  if (!s_.started) {
    s_.started = true;
    s_.sync_started = now;
    s_.last_full_dump = now;
  }
  s_.changes.clear();

  std::vector<const rcll::wm_update_t*> in;
  for (const auto& m : received)
    if (m.team == config_.team && m.sender != config_.self) in.push_back(&m);
  std::stable_sort(in.begin(), in.end(), [](const rcll::wm_update_t* a, const rcll::wm_update_t* b) {
    return a->sender != b->sender ? a->sender < b->sender : a->seq < b->seq;
  });
  for (const auto* m : in) {
    if (m->request_sync) s_.dump_requested = true;
    if (m->full) s_.synced = true;
    std::size_t n = std::min({static_cast<std::size_t>(std::max(m->nfacts, 0)), m->key.size(), m->present.size(),
                              m->stamp.size()});
    for (std::size_t i = 0; i < n; ++i) {
      const std::string& key = m->key[i];
      int64_t stamp = m->stamp[i];
      bool present = m->present[i] != 0;
      auto f = s_.facts.find(key);
      if (f != s_.facts.end() && stamp <= f->second.stamp) continue;  // older or the same write
      bool was = f != s_.facts.end() && f->second.present;
      int writer = static_cast<int>(((stamp % 8) + 8) % 8);
      s_.facts[key] = WmFact{present, stamp, writer};
      if (was != present) s_.changes.push_back({key, present, writer});
    }
  }

  std::vector<rcll::wm_update_t> out;
  std::vector<rcll::wm_update_t> delta;
  std::size_t bytes = 0;
  for (const auto& [key, present] : s_.pending) {
    int64_t stamp = stamp_for(key);
    s_.facts[key] = WmFact{present, stamp, config_.self};
    append(delta, bytes, false, key, present, stamp);
  }
  s_.pending.clear();

  bool periodic = config_.full_dump_period_s > 0 && now - s_.last_full_dump >= config_.full_dump_period_s;
  bool full = s_.synced && (s_.dump_requested || periodic);
  if (full) {  // includes this step's local changes
    bytes = 0;
    for (const auto& [key, f] : s_.facts) append(out, bytes, true, key, f.present, f.stamp);
    if (out.empty()) out.push_back(make_msg(true));
    s_.last_full_dump = now;
    s_.dump_requested = false;
  } else {
    out = std::move(delta);
  }
  if (!s_.synced) {
    s_.dump_requested = false;  // nothing worth dumping yet
    if (now - s_.sync_started >= config_.resync_timeout_s) {
      s_.synced = true;  // nobody answered: alone in the game
    } else if (now - s_.last_sync_request >= config_.resync_interval_s) {
      if (out.empty()) out.push_back(make_msg(false));
      out.back().request_sync = true;
      s_.last_sync_request = now;
    }
  }
  for (auto& m : out) m.seq = ++s_.seq;
  return out;
}

bool WmSync::present(const std::string& key) const {
  auto f = s_.facts.find(key);
  return f != s_.facts.end() && f->second.present;
}

std::vector<std::string> WmSync::present_keys() const {
  std::vector<std::string> v;
  for (const auto& [key, f] : s_.facts)
    if (f.present) v.push_back(key);
  return v;
}

}  // namespace rcll::agent::coord

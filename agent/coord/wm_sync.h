#pragma once
// Shared world-model sync of one team (digest section 5) over rcll::wm_update_t on the team
// channel "<TEAM>/WM_UPDATE" (wm_channel()). Each agent owns a replica of the synced facts
// (key -> present/retracted, with a stamp). A step function; time is passed in.
//
// - Local changes (set/assert_fact/retract_fact) are published as one delta per step.
// - A remote fact is applied iff (stamp, writer) is newer than what we have: last-writer-wins,
//   stamp first, then the writer's robot number. Retractions are kept as tombstones so they
//   win over older assertions. The result is independent of arrival order.
// - stamp = tick * 8 + self (tick = round(now / tick_s)), raised above the stamp we have for
//   the key, so a local change always overrides what this agent has seen (Lamport clock).
// - A rejoining agent (config.rejoining, or after clear_and_resync()) sends request_sync every
//   resync_interval_s until a full dump arrives (or resync_timeout_s passes); peers answer with
//   full dumps. A full dump is also sent every full_dump_period_s (0 = never) so replicas
//   converge after lost deltas. Messages larger than max_message_bytes are split in several.
//
//   WmSync wm({/*team*/0, /*self*/2});
//   wm.assert_fact("wp-at(WP1,C-CS1,OUTPUT)");
//   auto out = wm.step(now, received);       // publish on wm_channel(0)
//   for (auto& c : wm.changes()) ...;        // remote changes applied in this step
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "rcll/wm_update_t.hpp"

namespace rcll::agent::coord {

/// "CYAN/WM_UPDATE" (team 0) or "MAGENTA/WM_UPDATE" (team 1).
std::string wm_channel(int team);
/// The predicates the 2019 agent syncs (digest 5, with the mis-named prefixes fixed:
/// bs-prepared-color and ds-prepared-order are synced), e.g. "wp-at", "wp-usable".
const std::set<std::string>& rcll_synced_predicates();
/// Predicate of a key: "wp-at(WP1,C-CS1,OUTPUT)" -> "wp-at".
std::string key_predicate(const std::string& key);

struct WmSyncConfig {
  int team = 0;                      // 0 CYAN, 1 MAGENTA
  int self = 1;                      // robot number 1..7 (fits the 3 low bits of a stamp)
  double tick_s = 0.1;               // bus tick period, s
  double full_dump_period_s = 10.0;  // periodic anti-entropy dump; 0 = off
  double resync_interval_s = 1.0;    // request_sync resend while not synced
  double resync_timeout_s = 5.0;     // give up waiting for a dump (alone in the game)
  bool rejoining = false;            // restarted: rebuild from peers first
  std::size_t max_message_bytes = 32 * 1024;  // larger deltas/dumps are split (bus packets hold 48 KB)
};

/// One fact of the replica.
struct WmFact {
  bool present = false;
  int64_t stamp = 0;
  int writer = 0;  // robot number of the last writer
};

/// A change applied to the replica from a peer.
struct WmChange {
  std::string key;
  bool present = false;
  int writer = 0;
};

class WmSync {
 public:
  explicit WmSync(WmSyncConfig config);

  /// Local changes; published on the next step. No-op if the fact already has that value.
  void set(const std::string& key, bool present);
  void assert_fact(const std::string& key) { set(key, true); }
  void retract_fact(const std::string& key) { set(key, false); }
  /// Forgets everything (SETUP flush) without asking peers.
  void clear();
  /// Forgets everything and rebuilds from peers (as a restarted agent does).
  void clear_and_resync();

  /// One step at simulated time `now` (s). Applies `received` in (sender, seq) order, then
  /// returns this agent's outgoing messages (delta, full dump, sync request).
  std::vector<rcll::wm_update_t> step(double now, const std::vector<rcll::wm_update_t>& received);

  bool present(const std::string& key) const;
  /// Keys of present facts, sorted.
  std::vector<std::string> present_keys() const;
  /// All facts including tombstones.
  const std::map<std::string, WmFact>& facts() const { return s_.facts; }
  /// Remote changes applied by the last step, in the order applied.
  const std::vector<WmChange>& changes() const { return s_.changes; }
  /// False while a rejoining agent waits for its first full dump.
  bool synced() const { return s_.synced; }
  const WmSyncConfig& config() const { return config_; }

 private:
  struct Mut {
    std::map<std::string, WmFact> facts;
    std::map<std::string, bool> pending;  // local changes not yet published (key -> present)
    std::vector<WmChange> changes;
    int64_t seq = 0;
    bool synced = true;
    bool started = false;
    double sync_started = 0, last_sync_request = -1e9, last_full_dump = 0;
    bool dump_requested = false;
    double now = 0;
  };

  int64_t stamp_for(const std::string& key) const;
  rcll::wm_update_t make_msg(bool full) const;
  // Appends (key, present, stamp) to the last message of `out`, starting a new one when that
  // would exceed max_message_bytes; `bytes` tracks the size of the last message.
  void append(std::vector<rcll::wm_update_t>& out, std::size_t& bytes, bool full, const std::string& key,
              bool present, int64_t stamp) const;

  const WmSyncConfig config_;
  Mut s_;
};

}  // namespace rcll::agent::coord

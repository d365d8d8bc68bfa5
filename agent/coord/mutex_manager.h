#pragma once
// Distributed mutexes of one team (digest section 5, paper section 5.2), over rcll::mutex_t on
// the team channel "<TEAM>/MUTEX" (mutex_channel()). A step function: time is passed in
// (simulated seconds), nothing reads a clock, no randomness.
//
// Protocol (majority leases):
// - Every agent is a voter. A voter promises its vote for a mutex to at most one owner at a time.
//   The promise lasts until that owner RELEASEs it or until max_age_s (30 s) pass without a
//   REQUEST/RENEW from the owner (measured from when the voter received it).
// - request(name): the agent votes for itself (if its vote is free) and broadcasts REQUEST.
//   Voters answer GRANT (vote given or renewed) or DENY (vote promised to someone else;
//   mutex_t.owner of a DENY is the requester, time is the voter's time).
//   LOCKED once a majority of team_size votes (2 of 3, own included) are held; REJECTED once a
//   majority is impossible or after request_timeout_s; votes then got are released.
// - The holder renews every renew_interval_s (5 s). Its lease from a voter runs until
//   (send time of the acknowledged REQUEST/RENEW) + max_age_s, which is never later than the
//   voter's promise, so two agents are never LOCKED at the same time (simulated time is common
//   to all agents). A holder whose majority of leases lapses becomes REJECTED ("lost lock").
// - Ties: a voter handles messages in the order given (the bus delivers in canonical
//   sender/seq order). An agent that is itself PENDING yields its own vote to a competing
//   request with priority (earlier request time, then lower robot number) and turns REJECTED.
// - A rejoining agent (restarted mid-game, config.rejoining) grants nothing for max_age_s:
//   any lease based on a promise it forgot has expired by then.
// - Stale messages are recognised by request_id: it grows with every REQUEST/RENEW/RELEASE an
//   agent sends (GRANT/DENY echo the request's id) and starts at (ms of its first step) << 20,
//   so a restarted agent's ids exceed its earlier ones. Thus a RELEASE frees a promise only if it is
//   newer than what created it, and a REQUEST older than a RELEASE of its sender is ignored.
//   REQUEST carries the session's start time in mutex_t.time (the tie priority); the other
//   kinds carry the sender's current time.
// Location locks are plain mutexes named location_mutex(machine, side) = "loc:C-BS-INPUT".
// Goal resources may use "resource-<res>" (digest 5); names are free-form.
//
//   MutexManager m({/*team*/0, /*self*/1});
//   m.request("C-BS");
//   auto out = m.step(now, received);      // publish `out` on mutex_channel(0); feed peers' msgs
//   if (m.state("C-BS") == MutexState::LOCKED) ...;  m.release("C-BS");
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "rcll/mutex_t.hpp"

namespace rcll::agent::coord {

enum class MutexState { FREE, PENDING, LOCKED, REJECTED };
const char* to_string(MutexState s);

/// "CYAN/MUTEX" (team 0) or "MAGENTA/MUTEX" (team 1).
std::string mutex_channel(int team);
/// Name of the location lock of a machine side: "loc:<machine>-<side>", e.g. "loc:C-BS-INPUT".
std::string location_mutex(const std::string& machine, const std::string& side);
/// One mutex message with every field set (the lock services' only way to build one).
rcll::mutex_t mutex_message(int team, int sender, int8_t kind, const std::string& name, int owner, int64_t request_id,
                            double time);

struct MutexConfig {
  int team = 0;                    // 0 CYAN, 1 MAGENTA; messages of the other team are ignored
  int self = 1;                    // robot number 1..team_size
  int team_size = 3;               // voters; majority = team_size / 2 + 1
  double renew_interval_s = 5.0;   // holder renews this often
  double max_age_s = 30.0;         // promise / lease lifetime without renewal
  double request_timeout_s = 2.0;  // PENDING -> REJECTED without a majority after this long
  double resend_interval_s = 0.5;  // REQUEST re-sent to silent voters this often while PENDING
  bool rejoining = false;          // restarted mid-game: no votes for max_age_s after first step
};

/// What a manager knows about one mutex (for tests and logging).
struct MutexInfo {
  MutexState state = MutexState::FREE;
  int vote_owner = 0;        // robot our vote is promised to (0 = free)
  double vote_expiry = 0.0;  // when that promise lapses, s
  int grants = 0;            // valid votes we hold for our own request/lock, own included
  double locked_since = 0.0; // s, when state became LOCKED
};

class MutexManager {
 public:
  explicit MutexManager(MutexConfig config);

  /// Asks for the mutex. FREE/REJECTED -> PENDING (decided in later steps); PENDING or LOCKED:
  /// no change. REJECTED at once (next step) if our vote is promised to another agent.
  void request(const std::string& name);
  /// Gives the mutex up (LOCKED or PENDING -> FREE; RELEASE is sent on the next step).
  /// Releasing a FREE/REJECTED mutex just sets FREE (no hanging, cf. fawkes #134).
  void release(const std::string& name);
  /// Releases every mutex we hold or request (e.g. in the SETUP phase or on shutdown).
  void release_all();

  /// One step at simulated time `now` (s, non-decreasing): handles `received` in the order
  /// given (own and other teams' messages are ignored), expires promises and leases, renews,
  /// resends, times out. Returns the messages to broadcast on mutex_channel(team).
  std::vector<rcll::mutex_t> step(double now, const std::vector<rcll::mutex_t>& received);

  MutexState state(const std::string& name) const;
  /// Who holds the mutex as far as this agent knows: self if LOCKED, else the owner our vote
  /// is promised to (0 if none / unknown).
  int holder(const std::string& name) const;
  MutexInfo info(const std::string& name) const;
  /// Names of mutexes we hold (state LOCKED), sorted.
  std::vector<std::string> held() const;
  /// Names this manager has any state for (own or voting), sorted.
  std::vector<std::string> known() const;
  const MutexConfig& config() const { return config_; }
  int majority() const { return config_.team_size / 2 + 1; }

 private:
  struct Entry {
    // our own request / lock
    MutexState state = MutexState::FREE;
    bool want = false;                 // request() called, not yet started in a step
    int64_t session_id = -1;           // request_id of the REQUEST that started the session
    double request_time = 0;           // when the session started, s
    double last_resend = 0;            // s
    double last_renew = 0;             // s
    double locked_since = 0;           // s
    std::map<int64_t, double> sent;    // our REQUEST/RENEW ids of this session -> send time, s
    std::map<int, double> lease_start; // voter -> send time of its newest acknowledged msg, s
    std::map<int, bool> denied;        // voter -> answered DENY to the current session
    bool release_pending = false;      // broadcast a RELEASE on the next step
    // our vote
    int vote_owner = 0;
    int64_t vote_last_id = -1;         // newest request_id of the owner that the vote covers
    double vote_expiry = 0;            // s
    double vote_owner_request_time = 0;// owner's request time (tie priority), s
    std::map<int, int64_t> release_seen; // robot -> newest RELEASE id seen from it
  };
  struct Mut {
    std::map<std::string, Entry> entries;
    int64_t next_id = 1;
    bool started = false;
    double start_time = 0;
    double now = 0;
    std::vector<rcll::mutex_t> out;
  };

  bool vote_free(const Entry& e, double now) const;
  bool may_vote(double now) const;
  void handle(const rcll::mutex_t& m);
  void emit(const std::string& name, int8_t kind, int owner, int64_t id);
  int64_t send_own(const std::string& name, Entry& e, int8_t kind);
  int valid_grants(const Entry& e, double now) const;
  void give_up(const std::string& name, Entry& e, MutexState to);
  void evaluate(const std::string& name, Entry& e);

  const MutexConfig config_;
  Mut s_;
};

}  // namespace rcll::agent::coord

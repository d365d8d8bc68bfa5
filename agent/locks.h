#pragma once
// Team mutexes as the executive sees them (cx-agent-2019.md section 5): machine locks
// ("C-BS"), location locks ("loc:C-BS-OUTPUT") and goal resources ("res:C-CS1-INPUT").
//
// LockService is the small interface the executive codes against. PeerLocks is the built-in
// implementation over the MUTEX channel until agent/coord provides the majority mutexes:
// a REQUEST is broadcast; a peer that owns the lock, or has an earlier pending request,
// answers DENY; without a DENY within `grace_s` the lock is ours. Owners RENEW every 5 s;
// locks not renewed for 30 s expire (EXPIRE-LOCKS). With no peers configured it grants at once.
#include <rcll/mutex_t.hpp>

#include <map>
#include <string>
#include <vector>

namespace rcll::agent {

enum class LockState { None, Pending, Acquired, Rejected };
const char* to_string(LockState s);

class LockService {
 public:
  virtual ~LockService() = default;
  /// Asks for a lock (idempotent while pending/acquired); returns the current state.
  /// A Rejected result is reported once; the next request starts a new attempt.
  virtual LockState request(const std::string& name, double now) = 0;
  virtual LockState state(const std::string& name) const = 0;
  virtual void release(const std::string& name, double now) = 0;
  /// Held (or being requested) by another agent as far as we know.
  virtual bool held_by_other(const std::string& name) const = 0;
  /// Expires locks older than max_age_s (any owner).
  virtual void expire(double now, double max_age_s) = 0;
  /// Processes incoming messages and timers; appends messages to send.
  virtual void step(const std::vector<mutex_t>& in, double now, std::vector<mutex_t>& out) = 0;
  /// Forgets everything (SETUP phase flush).
  virtual void flush() = 0;
};

class PeerLocks : public LockService {
 public:
  struct Config {
    int8_t team = 0;
    int robot = 1;
    bool has_peers = true;    // false: single agent, grants at once
    double grace_s = 0.25;    // wait for DENYs this long (message takes one tick each way)
    double renew_s = 5.0;     // auto-renew period of own locks
    double max_age_s = 30.0;  // others' locks we have not heard about for this long are free
  };
  explicit PeerLocks(Config c) : cfg_(c) {}
  LockState request(const std::string& name, double now) override;
  LockState state(const std::string& name) const override;
  void release(const std::string& name, double now) override;
  bool held_by_other(const std::string& name) const override;
  void expire(double now, double max_age_s) override;
  void step(const std::vector<mutex_t>& in, double now, std::vector<mutex_t>& out) override;
  void flush() override { mine_.clear(); others_.clear(); outbox_.clear(); }

 private:
  struct Mine {
    LockState state = LockState::None;
    double since = 0;      // request time
    double renewed = 0;
    int64_t request_id = 0;
  };
  struct Other {
    int owner = 0;
    double heard = 0;      // last message time (our clock)
    double req_time = 0;   // owner's request time
  };
  mutex_t msg(int8_t kind, const std::string& name, int owner, int64_t rid, double now) const;
  const Config cfg_;
  std::map<std::string, Mine> mine_;
  std::map<std::string, Other> others_;
  std::vector<mutex_t> outbox_;
  int64_t next_request_ = 1;
};

}  // namespace rcll::agent

#pragma once
// The component processes of a multi-process game: started with their output in the run
// directory, reaped, killed on purpose (scheduled outages) or at the end. Every child dies with
// its parent (PR_SET_PDEATHSIG), so nothing outlives rcll-bench.
#include <sys/types.h>

#include <map>
#include <string>
#include <vector>

#include "bench/game.h"

namespace rcll::bench {

/// "rcll-sim", "rcll-refbox" or "rcll-agent" for a node id.
std::string program_of(int node);
/// "SIGSEGV (Segmentation fault)".
std::string signal_name(int sig);
/// "exit 0", "killed by SIGKILL (Killed)" from a wait status.
std::string describe_status(int status);

class Supervisor {
 public:
  Supervisor(std::string bin_dir, std::string out_dir, std::string scenario_file);
  ~Supervisor();

  /// Extra arguments and inherited descriptors for a node's program (rcll-gateway --fds).
  void set_extra(int node, std::vector<std::string> args, std::vector<int> keep_fds);
  /// Starts (or restarts) the node's program on the bus of the game.
  void start(int node);
  /// Kills a node on purpose (a scheduled outage) and reaps it.
  void kill_node(int node);
  /// Non-empty if the node's process has exited: how it ended (reaps it).
  std::string gone(int node);
  /// Gives every child `grace_s` wall seconds to exit on its own, then kills what is left.
  void wait_all(double grace_s);
  void kill_all();
  std::vector<ProcessRecord> records() const;

 private:
  struct Child {
    int node = 0;
    pid_t pid = -1;
    bool running = false;
    bool expected_exit = false;  // killed on purpose (scheduled outage)
    int status = 0;
    long max_rss_kb = 0;
    int starts = 0;
    std::string reason;          // how it ended
  };
  long peak_rss_from_log(int node) const;
  void reap(Child& c, bool block);

  std::string bin_dir_, out_dir_, scenario_;
  std::map<int, Child> children_;
  std::map<int, std::pair<std::vector<std::string>, std::vector<int>>> extra_;
};

}  // namespace rcll::bench

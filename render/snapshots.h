#pragma once
// Snapshots while a game is played, when the scenario asks for them:
//
//   render:
//     every_s: 60                       # a frame every 60 simulated seconds (0: none)
//     on: [delivery, fault, broken]     # and one after each such event
//     width: 1280                       # optional frame size
//     height: 720
//
// Event kinds: delivery (a product reached a delivery station), fault (an injected handling or
// machine fault), broken (a machine went BROKEN), phase (the game phase changed), goal-failed
// (a robot's goal failed). A frame at time t shows the game after every message of that tick.
// LiveSnapshots follows the game log as the master writes it (on its own thread, reading the
// file only) and writes RUN_DIR/snapshots/snap_TTTT.T_<why>.png; the game itself is untouched
// (the same log hash with and without snapshots).
#include <atomic>
#include <memory>
#include <set>
#include <string>
#include <thread>

#include "domain/game_setup.h"
#include "domain/scenario.h"
#include "render/render.h"

namespace rcll::render {

struct SnapshotConfig {
  double every_s = 0;
  std::set<std::string> on;  // event kinds
  int width = 1280, height = 720;
  bool enabled() const { return every_s > 0 || !on.empty(); }
};

/// The event kinds `on:` accepts.
const std::set<std::string>& snapshot_event_kinds();

/// Reads the scenario's `render` section strictly: unknown keys, a negative interval or an
/// unknown event kind throw domain::InputError with file:line:col.
SnapshotConfig read_snapshot_config(const domain::Scenario& s);

/// File name of a snapshot: "snap_0262.2_delivery.png" (several reasons joined by '+').
std::string snapshot_name(double t_s, const std::string& why);

class LiveSnapshots {
 public:
  /// Starts following `log_path` (it may not exist yet) on a thread.
  LiveSnapshots(std::string log_path, domain::FieldLayout layout, SnapshotConfig cfg, std::string out_dir);
  ~LiveSnapshots();
  LiveSnapshots(const LiveSnapshots&) = delete;
  LiveSnapshots& operator=(const LiveSnapshots&) = delete;

  /// The game is over (the log is complete): reads the rest, writes the remaining snapshots,
  /// stops. Returns the number written; throws what went wrong on the thread (a damaged log,
  /// an unwritable folder).
  int finish();
  const std::string& out_dir() const { return out_; }

 private:
  void run();
  std::string log_, out_;
  domain::FieldLayout layout_;
  SnapshotConfig cfg_;
  std::atomic<bool> done_{false};
  int written_ = 0;
  std::string error_;
  std::thread th_;
};

}  // namespace rcll::render

#pragma once
// The 2019 refbox rules as data: timings, the scoring table, publication periods
// (rcll-rules-2019.md sections 1, 3, 6, 8). One readable place; the game logic reads these.
#include <array>
#include <cstdint>

namespace rcll::refbox {

/// Machine timings of the 2019 code (seconds).
struct MachineTimings {
  double prepare_timeout_s = 45;     // PREPARED without a workpiece (or DS still PROCESSING) -> BROKEN (rulebook: 30)
  double processing_timeout_s = 90;  // PROCESSING/PROCESSED since proc-start -> BROKEN
  double broken_s = 30;              // BROKEN -> IDLE
  double wait_idle_s = 5;            // WAIT-IDLE -> IDLE
  double ss_retrieve_delay_s = 5;    // SS prepare -> the stored piece is moved out
  bool prepare_timeout_during_down = true;  // 2019: the 45 s clock runs on while DOWN (issue #6)
  double prepared_blink_s = 3;       // PREPARED: green blinks this long, then steady
  int rs_slide_max = 3;              // unused bases an RS slide holds; one more breaks it
  double down_min_s = 30, down_max_s = 60;  // down-time duration range
};

/// Robot timings (seconds).
struct RobotTimings {
  double lost_after_s = 5;           // no beacon -> lost (attention only)
  double removed_after_s = 1080;     // no beacon -> forgotten
  double maintenance_warn_s = 105;   // maintenance warning
  double maintenance_max_s = 135;    // 120 s + 15 s grace -> DISQUALIFIED
  int maintenance_max_cycles = 2;    // the third maintenance disqualifies
};

/// Publication periods (seconds).
struct Periods {
  double game_state = 1.0;
  double order_info = 2.0, order_info_burst = 0.5; int order_info_burst_count = 10;
  double machine_info = 2.0, machine_info_burst = 0.5; int machine_info_burst_count = 30;
  double ring_info = 2.0;
  double robot_info = 2.5;
  double machine_report_info = 1.0;  // EXPLORATION only
};

/// The 2019 production scoring table (points).
struct ScoringTable {
  int additional_base = 2;                 // per base fed to an RS slide (refunded if unused at a break)
  int cap_retrieved = 2;                   // CS retrieve (refunded if buffered at a break)
  std::array<int, 3> ring_mounted{5, 10, 20};   // by the colour's cost CC0/CC1/CC2
  std::array<int, 4> last_ring{0, 10, 30, 80};  // pre-cap bonus by complexity C0..C3
  int cap_mounted = 10;
  int ss_retrieve = -10;
  int delivery = 20;                       // in time
  double late_slope = 1.5;                 // 0 < late < late_window: trunc(delivery - slope * floor(late))
  double late_window_s = 10;
  int late_after_window = 5;               // late >= late_window
  int beyond_quantity = 1;
  int competitive_first = 10;
  int competitive_second_max_loss = 10;    // second team loses min(delivery points, this)
  std::array<int, 2> maintenance{0, -5};   // by maintenance cycle
  int exploration_correct = 1, exploration_wrong = -1;

  /// Delivery points for a delivery `late_s` seconds after the window end (<= 0: in time).
  int delivery_points(double late_s) const;
};

/// The game's default phase lengths (seconds): used by the order table.
constexpr int kProductionNominal = 1020;

}  // namespace rcll::refbox

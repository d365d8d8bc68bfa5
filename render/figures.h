#pragma once
// The paper's figures, drawn in software with FreeType text, written as PNG:
//   Figure 5  production time of delivered products per complexity, box plots;
//   Figure 6  per-goal-class statistics of the dispatched simple goals, bar charts;
//   Figure 7  goal schedule of one game: a row per robot, a bar per goal coloured by its class,
//             and under it the outcome strip (black completed, red failed);
//   Figure 8  durations of successfully executed actions, a box plot per action, coloured by
//             the paper's task types.
// They draw plain data; what a report says is worked out by bench/figure_data.h, which reads
// report.json through its schema. Deterministic: the same data give byte-identical pixels.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace rcll::render {

struct Image {
  int w = 0, h = 0;
  std::vector<uint8_t> rgba;  // top row first
};

// --- what the figures draw ---

/// A delivered product: complexity (0..3) and its production time, seconds.
struct ProductionTime {
  int complexity = 0;
  double seconds = 0;
};

/// One goal class's dispatched goals: completed / failed and their summed durations, s.
struct ClassTotals {
  int finished = 0, failed = 0;
  double t_finished = 0, t_failed = 0;
};

/// A successfully executed action and how long it took, seconds.
struct ActionTime {
  std::string action;
  double seconds = 0;
};

/// One dispatched goal of a game's schedule (game seconds).
struct GoalBar {
  std::string robot, cls;
  double start = 0, end = 0;
  bool failed = false;  // else completed
};
struct Schedule {
  std::string scenario;
  uint64_t seed = 0;
  double sim_seconds = 0;       // the game's length (the time axis is at least this long)
  std::vector<GoalBar> goals;
};

/// Colour of a goal class in Figures 6 and 7 (fixed for the agent's classes).
struct ClassColor {
  uint8_t r, g, b;
};
ClassColor goal_class_color(const std::string& cls);

// --- figures ---
// `games`: how many games the data come from (the subtitle).
Image figure_production_times(const std::vector<ProductionTime>& times, std::size_t games, int width = 900);
Image figure_goal_stats(const std::map<std::string, ClassTotals>& classes, std::size_t games, int width = 1200);
Image figure_goal_schedule(const Schedule& game, int width = 1400);
/// Actions in the order of the paper's task types (moves, conveyor and discard, shelf and slide,
/// machine steps, lock waits, then any other by name); actions that take no time left out.
Image figure_action_times(const std::vector<ActionTime>& times, std::size_t games, int width = 1200);

}  // namespace rcll::render

#pragma once
// The paper's figures from report.json (bench/report.cpp writes it), drawn in software with
// FreeType text, written as PNG:
//   Figure 5  production time of delivered products per complexity, box plots;
//   Figure 6  per-goal-class statistics of the dispatched simple goals, bar charts;
//   Figure 7  goal schedule of one game: a row per robot, a bar per goal coloured by its class,
//             and under it the outcome strip (black completed, red failed).
// Deterministic: the same reports give byte-identical pixels.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rcll::render {

struct Image {
  int w = 0, h = 0;
  std::vector<uint8_t> rgba;  // top row first
};

// --- data, as the figures use it (tests check these against hand-counted reports) ---

/// A delivered product: complexity (0..3) and its production time, seconds: from the start of
/// the first dispatched goal on its workpiece (COMPLETED or FAILED, not REJECTED) to the end of
/// the COMPLETED DELIVER goal that delivered it. Deliveries whose order or workpiece cannot be
/// traced in the report are left out.
struct ProductionTime {
  int complexity = 0;
  double seconds = 0;
};
std::vector<ProductionTime> production_times(const nlohmann::json& report);

/// Per goal class: dispatched goals that completed / failed and their summed durations, s.
struct GoalStats {
  int finished = 0, failed = 0;
  double t_finished = 0, t_failed = 0;
};
std::map<std::string, GoalStats> goal_stats(const std::vector<const nlohmann::json*>& reports);

/// Colour of a goal class in Figures 6 and 7 (fixed for the agent's classes).
struct ClassColor {
  uint8_t r, g, b;
};
ClassColor goal_class_color(const std::string& cls);

// --- figures ---
Image figure_production_times(const std::vector<const nlohmann::json*>& reports, int width = 900);
Image figure_goal_stats(const std::vector<const nlohmann::json*>& reports, int width = 1200);
Image figure_goal_schedule(const nlohmann::json& report, int width = 1400);

}  // namespace rcll::render

#pragma once
// Everything a frame shows, accumulated from the game log message by message: the sim's world
// state, the refbox's game state, orders, machine info of both teams and robot info, the
// prepared operations (from the agents' PREPARE_MACHINE), what each robot is doing and where it
// drives (VIEW/ROBOT, VIEW/PATH), and a ticker of the last events (from REPORT).
#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <rcll/game_state_t.hpp>
#include <rcll/machine_t.hpp>
#include <rcll/order_t.hpp>
#include <rcll/robot_path_t.hpp>
#include <rcll/robot_t.hpp>
#include <rcll/robot_view_t.hpp>
#include <rcll/world_state_t.hpp>

#include "domain/game_setup.h"
#include "render/log_reader.h"
#include "render/render.h"

namespace rcll::render {

struct TickerLine {
  double t = 0;       // simulated seconds
  std::string text;
  Rgb color{0, 0, 0};
};

struct Scene {
  bool have_ws = false, have_gs = false, have_orders = false;
  rcll::world_state_t ws{};
  rcll::game_state_t gs{};
  std::vector<rcll::order_t> orders;
  std::map<std::string, rcll::machine_t> machines;   // refbox view by name (both teams)
  std::map<std::string, std::string> prepared;       // machine -> prepared operation, as text
  using RobotKey = std::pair<int, int>;              // (team, number)
  std::map<RobotKey, rcll::robot_view_t> views;      // goal and action
  std::map<RobotKey, rcll::robot_path_t> paths;      // planned path
  std::map<RobotKey, rcll::robot_t> robot_info;      // refbox view (maintenance)
  std::deque<TickerLine> ticker;                     // newest last, at most kTickerLines
  static constexpr size_t kTickerLines = 7;
  int64_t t_us = 0;                                  // timestamp of the last message applied

  /// Applies one log event. Channels a frame does not need are skipped. Throws LogError
  /// (file, byte offset) if a message on a known channel does not decode.
  void apply(const LogRecord& r, const std::string& file);
};

/// Text of a prepared operation ("OUTPUT RED", "RING BLUE", "MOUNT CAP", "order 3", ...).
std::string prepared_text(const std::string& type, int8_t bs_side, int8_t bs_color, int32_t ds_order,
                          int8_t ss_op, int8_t rs_ring, int8_t cs_op);

/// Machine placements from a log's MACHINE_INFO messages (for a bare game.lcmlog without its
/// scenario): each machine at its first known zone. Empty if the log never names a zone.
/// A damaged log throws LogError only if no placement was found before the damage.
domain::FieldLayout layout_from_log(const std::string& log_path);

}  // namespace rcll::render

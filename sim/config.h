#pragma once
// The sim's configuration: robot kinematics, skill and machine durations, shelf contents and
// injected failures, read strictly from the scenario's `sim:` section. Const after loading.
//
//   sim:
//     physics_hz: 40              # Box2D steps per simulated second (sub-steps of a tick)
//     robot: {radius: 0.23, max_speed: 1.0, max_omega: 1.0, max_accel: 1.0, max_alpha: 2.0}
//     nav: {cell: 0.1, clearance: 0.07, tight_clearance: 0.02, explore_range: 2.0, move_timeout_s: 90, replan_after_s: 1.5,
//           wait_beside_taken_point: false}
//     durations: {conveyor_get: 10, shelf_get: 10, conveyor_put: 8, slide_put: 8, discard: 2,
//                 in_to_mid: 1.538, mid_to_out: 2.656, cap: 17.5, ring: 17.308, dispense: 1.1,
//                 ss_retrieve: 5, ds_gates: [3.746, 4.746, 3.983]}
//     ss_piece: {base: BLACK, rings: [], cap: BLACK}     # what each SS holds; base NONE: empty
//     failures:                   # per action class: probability and consequence
//       conveyor_get: {p: 0.15, effect: retry}          # effect: retry | drop | misplace
//     stuck_p: 0.0                # chance that a conveyor move of a machine gets stuck
//     shelf_refill_s: 0           # the field crew refills an empty CS shelf after this long; 0 never
//     machine_faults: [{machine: C-RS1, at_s: 300}]   # the first move at/after at_s sticks
//     outages: [{robot: C-R2, at_s: 200, for_s: 60}]  # for_s absent or < 0: for good
//     profile: robotino-2019      # the robot and machine model (sim/profile.h); default ideal
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "domain/scenario.h"
#include "domain/types.h"
#include "sim/profile.h"

namespace rcll::sim {

/// Action classes that can fail (stream names: "sim/<class>/<team>/<robot>").
enum class ActionClass : int8_t { Move, ConveyorGet, ConveyorPut, ShelfGet, SlidePut, Discard };
constexpr int kActionClasses = 6;
const char* to_string(ActionClass c);  // "move", "conveyor_get", ...

/// What an injected handling failure does.
enum class FailEffect : int8_t {
  Retry,     // the skill fails, nothing changed
  Drop,      // the workpiece falls to the floor and is lost; the skill fails
  Misplace,  // the workpiece sits badly at the machine: its next operation jams
};
const char* to_string(FailEffect e);  // "retry", "drop", "misplace"

struct FailureSpec {
  double p = 0;                       // probability per action, 0..1
  FailEffect effect = FailEffect::Retry;
};

struct RobotParams {
  double radius = 0.23;     // m
  double max_speed = 1.0;   // m/s
  double max_omega = 1.0;   // rad/s
  double max_accel = 1.0;   // m/s^2
  double max_alpha = 2.0;   // rad/s^2
};

struct NavParams {
  double cell = 0.1;             // planner grid resolution, m
  double clearance = 0.07;       // extra distance kept from machines and walls, m
  double tight_clearance = 0.02; // used only where no path keeps `clearance` (narrow gaps), m
  double explore_range = 2.0;    // EXPLORE sees the machines whose centre is this close, m
  double move_timeout_s = 90;    // a move that has not arrived by then fails
  double replan_after_s = 1.5;   // a blocked robot replans around robots after this
  // A MOVE_TO_POINT (go-wait) whose point another robot stands on, or drives to, ends at the free
  // spot nearest the point beside the robots, as an EXPLORE look-out does; off: it pushes for
  // the move timeout. Per-side waiting points of neighbouring machines can be one zone and plans
  // do not reserve them (cx-agent-2019.md "Waiting positions").
  bool wait_beside_taken_point = false;
};

struct Durations {
  double conveyor_get = 10, shelf_get = 10, conveyor_put = 8, slide_put = 8, discard = 2;  // s
  double in_to_mid = 1.538, mid_to_out = 2.656;  // conveyor legs, s
  double cap = 17.5, ring = 17.308, dispense = 1.1, ss_retrieve = 5;  // s
  std::array<double, 3> ds_gates{3.746, 4.746, 3.983};  // DELIVER to gate 1..3, s
};

struct OutageSpec {
  domain::Team team = domain::Team::Cyan;
  int robot = 1;
  double at_s = 0;     // simulated seconds
  double for_s = -1;   // < 0: for good
};

struct MachineFaultSpec {
  std::string machine;  // e.g. "C-RS1"
  double at_s = 0;      // the first conveyor move starting at or after this time gets stuck
};

struct PieceSpec {
  domain::BaseColor base = domain::BaseColor::Black;  // None: nothing
  std::vector<domain::RingColor> rings;
  domain::CapColor cap = domain::CapColor::Black;
};

struct SimConfig {
  uint64_t seed = 1;
  int physics_hz = 40;
  RobotParams robot;
  NavParams nav;
  Durations dur;
  domain::Shelves shelves;  // CS name -> cap colour of its 3 carriers: the game setup's (field.shelves)
  PieceSpec ss_piece;
  std::array<FailureSpec, kActionClasses> failures{};
  double stuck_p = 0;
  double shelf_refill_s = 0;  // > 0: an empty CS shelf gets three new carriers after this long
  std::vector<MachineFaultSpec> machine_faults;
  std::vector<OutageSpec> outages;
  Profile profile;  // sim.profile: ideal (default) or robotino-2019 (sim/profile.h)
  int cyan_robots = 3, magenta_robots = 0;

  const FailureSpec& failure(ActionClass c) const { return failures[static_cast<int>(c)]; }
};

/// Defaults plus the scenario's `sim:` section; throws domain::InputError on unknown keys
/// or bad values (naming file, line and key).
SimConfig read_config(const domain::Scenario& scenario);

/// "C-R1" for cyan robot 1.
std::string robot_name(domain::Team team, int robot);

}  // namespace rcll::sim

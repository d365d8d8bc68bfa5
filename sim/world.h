#pragma once
// The physical world of a game: a Box2D field with walls, the 14 machines as static boxes,
// holonomic disc robots with their skills, the MPS mechanics and every workpiece.
// A step function: World::step(dt, skill commands, machine commands) -> what happened.
// Configuration is const after construction; all mutable state lives in World::State.
// No wall clock, no unseeded randomness: the same inputs give the same bits.
#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "domain/field.h"
#include "domain/game_setup.h"
#include "domain/random.h"
#include "sim/config.h"
#include "sim/controller.h"
#include "sim/navigation.h"

class b2World;
class b2Body;

namespace rcll::sim {

/// Skill codes and statuses: the values of rcll::skill_command_t / skill_status_t (each tied to
/// the generated constant by a static_assert in lcm_constants.cpp).
namespace skill {
constexpr int8_t kNone = 0, kMoveToMachine = 1, kMoveToPoint = 2, kGetFromConveyor = 3, kGetFromShelf = 4,
                 kPutOnConveyor = 5, kPutOnSlide = 6, kDiscard = 7, kEnterField = 8, kStop = 9, kExplore = 10;
constexpr int8_t kIdle = 0, kRunning = 1, kSucceeded = 2, kFailed = 3;
}  // namespace skill
/// Why a skill failed: the values of rcll::skill_status_t ERR_* (SkillStatus::error).
namespace skill_error {
constexpr int8_t kNone = 0, kBadCommand = 1, kBusy = 2, kOutOfOrder = 3, kAborted = 4, kUnreachable = 5,
                 kMoveTimeout = 6, kMoveFailed = 7, kGripperFull = 8, kGripperEmpty = 9, kNoWorkpiece = 10,
                 kShelfEmpty = 11, kOccupied = 12, kHandlingFailed = 13, kDropped = 14, kNotDetected = 15;
}  // namespace skill_error
/// Machine sides of a skill command: the values of rcll::skill_command_t SIDE_*.
namespace side {
constexpr int kInput = 1, kOutput = 2;
}  // namespace side
/// Machine command codes: the values of rcll::mps_command_t.
namespace mps {
constexpr int8_t kReset = 1, kDispenseBase = 2, kConveyorToMiddle = 3, kConveyorToOutput = 4, kMountRing = 5,
                 kRetrieveCap = 6, kMountCap = 7, kDeliver = 8, kSsRetrieve = 9, kSetLights = 10,
                 kConsumeSlide = 11;
}  // namespace mps
/// Where a workpiece is: the values of rcll::workpiece_t AT_*.
namespace at {
constexpr int8_t kNone = 0, kMachine = 1, kShelf = 2, kSlide = 3, kGripper = 4, kFloor = 5, kDiscarded = 6,
                 kDelivered = 7;
}  // namespace at
/// Machine slots of a workpiece at a machine (workpiece slot field); 3 = inside the SS store.
constexpr int kSlotInput = 0, kSlotMiddle = 1, kSlotOutput = 2, kSlotStore = 3;

struct SkillCommand {
  domain::Team team = domain::Team::Cyan;
  int robot = 1;              // 1..3
  int id = 0;                 // chosen by the agent, echoed
  int8_t skill = 0;           // skill::k*
  std::string machine;        // machine skills
  int side = 1;               // 1 input, 2 output
  int slot = 0;               // shelf slot 0..2
  double x = 0, y = 0, ori = 0;  // MOVE_TO_POINT / EXPLORE target
  std::string reject;         // non-empty: refused with this reason (e.g. sent on the wrong channel)
};

struct MpsCommand {
  std::string machine;
  int id = 0;
  int8_t command = 0;  // mps::k*
  int arg1 = 0, arg2 = 0, arg3 = 0;
};

struct SkillStatus {
  domain::Team team = domain::Team::Cyan;
  int robot = 1;
  int id = 0;
  int8_t skill = 0;
  int8_t status = skill::kIdle;
  std::string reason;                      // FAILED: why, for people
  int8_t error = skill_error::kNone;       // FAILED: why, for code (skill_error::k*)
  bool holding = false;
  double x = 0, y = 0, ori = 0;
  bool active = true;
  /// A machine in sight at the end of an EXPLORE (name, refbox zone code, rotation in degrees).
  struct Seen {
    std::string machine;
    int zone = 0, rotation = 0;
  };
  std::vector<Seen> seen;  // EXPLORE that SUCCEEDED only, nearest first
};

/// An injected fault (published on REPORT, section "faults").
struct FaultEvent {
  double t = 0;     // simulated seconds
  std::string json; // {"effect", "kind", "machine" or "robot", "t", ...}, keys sorted
};

struct Workpiece {
  int id = 0;  // barcode
  domain::BaseColor base = domain::BaseColor::Red;
  std::vector<domain::RingColor> rings;
  domain::CapColor cap = domain::CapColor::None;
  int8_t at = at::kNone;
  std::string holder;  // machine or robot name
  int slot = 0;
  double x = 0, y = 0;
};

struct MachineState {
  std::string name;
  domain::MachineType type = domain::MachineType::BS;
  domain::Pose2 pose;
  std::array<int, 3> wp{0, 0, 0};  // input, middle, output
  bool ready = false;
  int barcode = 0;
  int slide_count = 0;             // bases put on the slide since the last RESET
  std::vector<int> slide;          // workpieces physically on the slide, oldest first
  bool cap_buffered = false;
  domain::CapColor buffered_cap = domain::CapColor::None;
  std::array<int, 3> shelf{0, 0, 0};
  int store = 0;                   // SS: the stored piece
  std::array<int8_t, 3> lights{0, 0, 0};  // red, yellow, green
  std::array<domain::Pose2, 2> side_pose;  // where a robot docks: input, output
  int zone_code = 0, rotation = 0;         // layout placement (what EXPLORE reports)
  double shelf_empty_since = -1;           // CS: when the shelf ran empty (< 0: not empty)
  // PLC
  std::deque<MpsCommand> queue;
  bool op_active = false;
  bool op_waiting = false;  // waits for a workpiece at the input
  bool op_jammed = false;   // never finishes until RESET
  MpsCommand op;
  double op_end = 0;
  bool jam_next = false;    // a misplaced workpiece: the next operation jams
  int askew = 0;            // profile: a piece put askew on the input; the input sensor misses it
  int tilted = 0;           // profile: a carrier a cap retrieval left tilted; its get at the output fails
  std::vector<double> stuck_at;  // scheduled stuck faults not yet fired
  int last_command_id = 0;
  int deferred_id = 0;  // highest id of an immediate command (lights, slide) done while busy
  bool busy() const { return op_active || !queue.empty(); }
};

struct RobotState {
  domain::Team team = domain::Team::Cyan;
  int number = 1;
  std::string name;
  domain::Pose2 start;
  bool active = true;
  double back_at = -1;     // outage end (< 0: none; +inf: for good)
  int holding = 0;
  // current skill
  SkillCommand cmd;
  int8_t status = skill::kIdle;
  std::string reason;
  int8_t error = skill_error::kNone;
  enum class Phase : int8_t { None, Drive, Act } phase = Phase::None;
  domain::Pose2 goal;
  std::vector<Vec2> path;
  std::size_t wp = 0;
  double drive_start = 0, blocked_since = -1, next_replan = 0, act_end = 0;
  double path_len = 0, travelled = 0;
  double fail_at = -1;     // injected move failure after this distance travelled (< 0 none)
  bool detour = false;     // the path leads out of another robot's way, not to the goal
  std::vector<SkillStatus::Seen> seen;  // EXPLORE: machines in sight on arrival
  // profile processes (sim/profile.h); unused by the ideal robot
  double odo = 0;              // metres driven in the game
  double hiccup_at = 0;        // odometer reading of the next localisation hiccup
  double hold_until = -1;      // standing still (relocalising / finding no way) until then
  double unreachable_fail = -1;  // the move fails as unreachable at this time (< 0 none)
  bool fail_unreachable = false;  // the distance-drawn move failure is an unreachable target
  struct Blocked {
    double x = 0, y = 0, until = 0;
  };
  std::vector<Blocked> unreachable;  // positions this robot cannot reach for now
  double decal_until = -1;     // the gripper is decalibrated until then
  int askew_wp = 0;            // profile: this piece sits askew in the gripper (while it is held)
  double run_s = 0, inop_at = 0;  // seconds of running skills; the next inoperability at that count
  enum class Health : int8_t { Ok, Inoperable, Maintenance, Out } health = Health::Ok;
  double health_until = 0;     // Inoperable: taken out then; Maintenance: reinserted then
  int maintenances = 0;
};

class World {
 public:
  World(const SimConfig& config, const domain::FieldLayout& layout);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  struct StepResult {
    std::vector<SkillStatus> extra_statuses;  // answers to rejected / aborted commands
    std::vector<FaultEvent> faults;
    struct Maintenance {
      domain::Team team = domain::Team::Cyan;
      int robot = 1;
      bool out = true;  // taken out (true) or reinserted (false)
    };
    std::vector<Maintenance> maintenance;  // the field crew's requests to the referee (profile only)
  };
  /// Applies the commands at the current time, then advances the physics by dt seconds.
  StepResult step(double dt, const std::vector<SkillCommand>& skills, const std::vector<MpsCommand>& machines);

  const SimConfig& config() const { return cfg_; }
  double time() const { return static_cast<double>(time_us_) / 1e6; }
  int64_t time_us() const { return time_us_; }

  // ground truth
  const std::vector<RobotState>& robots() const { return robots_; }
  const RobotState* robot(domain::Team team, int number) const;
  domain::Pose2 robot_pose(std::size_t i) const;
  Vec2 robot_velocity(std::size_t i, double* omega = nullptr) const;
  SkillStatus status(std::size_t i) const;
  const std::map<std::string, MachineState>& machines() const { return machines_; }
  const MachineState* machine(const std::string& name) const;
  const std::map<int, Workpiece>& workpieces() const { return wps_; }
  const Workpiece* workpiece(int id) const;
  const GridPlanner& planner() const { return *planner_; }
  /// Hash of all robot poses and velocities and all workpiece states (determinism tests).
  uint64_t hash() const;

  // test hooks (a test builds a situation without the refbox or an agent)
  /// A new workpiece at a free machine slot (0 input, 1 middle, 2 output); its id, 0 if refused.
  int spawn_workpiece(domain::BaseColor base, const std::string& machine, int slot);
  /// A new workpiece in an empty gripper (nothing if the gripper is full).
  void give_workpiece(domain::Team team, int robot, domain::BaseColor base);
  void teleport(domain::Team team, int robot, domain::Pose2 pose);

 private:
  const SimConfig cfg_;
  const control::ControllerParams ctl_{};
  std::unique_ptr<b2World> b2_;
  std::unique_ptr<GridPlanner> planner_;
  std::unique_ptr<GridPlanner> tight_planner_;  // nav.tight_clearance: for gaps planner_ cannot pass
  std::vector<b2Body*> bodies_;  // per robot, same order as robots_
  std::vector<Obb> machine_boxes_;
  int64_t time_us_ = 0;
  double now_ = 0;  // time inside a step, s

  // mutable state
  std::vector<RobotState> robots_;  // cyan 1..n, then magenta 1..n
  std::map<std::string, MachineState> machines_;
  std::map<int, Workpiece> wps_;
  std::map<int, int> next_barcode_;  // base colour -> next id
  std::vector<std::vector<domain::Rng>> rng_;  // per robot, per ActionClass
  std::map<std::string, domain::Rng> stuck_rng_;
  // profile streams "sim/profile/<process>/<team>/<robot>" and "sim/profile/stuck/<machine>"
  enum PStream { kDrive, kUnreachable, kRobotHealth, kGripper, kAskew, kHandling0 };
  std::vector<std::vector<domain::Rng>> prng_;
  std::map<std::string, domain::Rng> pstuck_rng_;
  std::map<std::string, domain::Rng> ptilt_rng_;  // "sim/profile/tilt/<machine>"
  std::vector<OutageSpec> outages_pending_;
  StepResult* out_ = nullptr;

  void add_machine(const domain::MachinePlacement& mp);
  void add_robot(domain::Team team, int number);
  int new_workpiece(domain::BaseColor base);
  int robot_index(domain::Team team, int number) const;
  void fault(const std::string& who_key, const std::string& who, const std::string& kind, const std::string& effect,
             int workpiece = 0, const std::string& detail = "");

  // skills (skills.cpp)
  void on_skill_command(const SkillCommand& c);
  void reject_skill(std::size_t i, const SkillCommand& c, int8_t error, const std::string& why);  // refused
  struct Refusal {
    int8_t error = skill_error::kNone;  // kNone: the command can run
    std::string reason;
  };
  /// Why the command just accepted into robot i's cmd cannot run; m: its machine.
  Refusal check_skill(std::size_t i, const MachineState*& m);
  void drive_for_skill(std::size_t i, const MachineState* m);  // the skill's goal pose, then start_drive
  /// Ends robot i's skill; a failure carries its code (skill_error::k*) and reason.
  void finish_skill(std::size_t i, bool ok, const std::string& reason = "", int8_t error = skill_error::kNone);
  void start_drive(std::size_t i, domain::Pose2 goal);
  bool plan_path(std::size_t i, bool around_robots);
  void look_around(std::size_t i);  // EXPLORE arrival: the machines within nav.explore_range
  // where the other robots stand, and the goals of those that drive (spots to keep off)
  std::vector<Vec2> others_and_goals(std::size_t i) const;
  // how far a spot a robot is sent to keeps from those: two radii and a margin, m
  double keep_off_m() const { return 2 * cfg_.robot.radius + 0.15; }
  // the free spot nearest p that keeps off them (ENTER_FIELD, an EXPLORE look-out)
  std::optional<Vec2> free_spot_beside_others(std::size_t i, Vec2 p) const;
  bool move_look_out(std::size_t i, std::size_t blocker);  // EXPLORE, MOVE_TO_POINT: a new spot if `blocker` holds ours
  // driving (driving.cpp): the controller (sim/controller.h) applied to the bodies
  void control_robot(std::size_t i, double h);
  control::Twist drive(std::size_t i, double h, double speed);  // the target velocity of a driving robot
  void arrive(std::size_t i);
  void wait_for_blocker(std::size_t i, const control::Blocker& blk);  // wait, replan or back out
  bool inject_move_failure(std::size_t i, const domain::Pose2& p);   // true: the move failed now
  void retreat(std::size_t i, std::size_t blocker);
  void begin_act(std::size_t i);
  void end_act(std::size_t i);
  void update_outages();
  double act_duration(int8_t sk) const;
  void drop_to_floor(int wp, double x, double y);
  /// The end of a DISCARD, for both robot models: a failure that is retried keeps the piece
  /// (fault effect `retry_effect`), another drops it at (fx, fy); else it goes to the bin.
  void finish_discard(std::size_t i, const char* kind, bool failed, bool retry, const std::string& retry_effect,
                      double fx, double fy);
  /// How a handling action at a machine failed (none: it worked). Misplace is the ideal model's
  /// (the machine's next operation jams), Misalign, Undetected and Unseen the profile's (sim/profile.h).
  enum class HandlingFail : int8_t { None, Retry, Drop, Misplace, Misalign, Undetected, Unseen };
  /// The end of a get from `src` (a conveyor or shelf slot of m) and of a put on m's input
  /// conveyor or slide, for both robot models (handling.cpp); `effect` names the fault.
  void finish_get(std::size_t i, MachineState& m, int* src, HandlingFail f, const char* kind, const std::string& effect,
                  double fx, double fy);
  void finish_put(std::size_t i, MachineState& m, HandlingFail f, const char* kind, const std::string& effect,
                  double fx, double fy);
  // the robotino-2019 profile (handling_model.cpp)
  void init_profile();
  void profile_start_drive(std::size_t i);
  bool profile_drive_limits(std::size_t i, domain::Pose2 p, double& vmax);  // false: stand still
  void profile_end_act(std::size_t i);
  void profile_open_gripper(std::size_t i);  // a get starts by opening the gripper (drops what it holds)
  double profile_act_duration(std::size_t i, int8_t sk);
  void profile_robot_health(double dt);
  bool profile_stuck(MachineState& m, int8_t cmd);
  double machine_distance(double x, double y) const;

  // machines (mps.cpp)
  void on_mps_command(const MpsCommand& c);
  void update_machine(MachineState& m);
  void fill_shelf(MachineState& m);  // three carriers with the shelf's cap into the empty slots
  void refill_shelves();             // the field crew: shelf_refill_s after a CS shelf ran empty
  bool start_op(MachineState& m);
  void finish_op(MachineState& m);
  void finish_transport_op(MachineState& m, const MpsCommand& c);  // dispense, conveyor, deliver, SS
  void finish_station_op(MachineState& m, const MpsCommand& c);    // ring and cap operations
  void lose(int wp);
  void place_at_machine(MachineState& m, int wp, int slot);
  void update_piece_positions();
};

}  // namespace rcll::sim

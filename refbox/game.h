#pragma once
// The referee box as a pure library: Game::step(inputs, time) -> outputs, no bus, no clock.
// One Game runs one match of the 2019 rules (rcll-rules-2019.md): game clock and phases,
// orders, machine state machines commanding the sim's MPS, scoring, workpiece tracking,
// robots. The bus node (refbox_node.h) only decodes inputs and publishes outputs.
#include <array>
#include <cstdint>
#include <map>
#include <tuple>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "domain/field.h"
#include "domain/types.h"
#include "refbox/config.h"
#include "refbox/flows.h"
#include "refbox/orders.h"
#include "rcll/attention_t.hpp"
#include "rcll/beacon_t.hpp"
#include "rcll/game_state_t.hpp"
#include "rcll/machine_info_t.hpp"
#include "rcll/machine_report_info_t.hpp"
#include "rcll/machine_report_t.hpp"
#include "rcll/mps_command_t.hpp"
#include "rcll/mps_sensor_t.hpp"
#include "rcll/order_info_t.hpp"
#include "rcll/prepare_machine_t.hpp"
#include "rcll/referee_command_t.hpp"
#include "rcll/report_event_t.hpp"
#include "rcll/reset_machine_t.hpp"
#include "rcll/ring_info_t.hpp"
#include "rcll/robot_info_t.hpp"
#include "rcll/robot_maintenance_t.hpp"

namespace rcll::refbox {

using domain::Team;

/// What arrived since the last step. `channel_team` is the team of the channel a team
/// message came on (<TEAM>/...), which must match the message's own team field.
struct Inputs {
  template <class T>
  struct FromTeam {
    Team channel_team;
    T msg;
  };
  std::vector<FromTeam<rcll::beacon_t>> beacons;
  std::vector<FromTeam<rcll::prepare_machine_t>> prepares;
  std::vector<FromTeam<rcll::reset_machine_t>> resets;
  std::vector<FromTeam<rcll::machine_report_t>> reports;
  std::vector<rcll::mps_sensor_t> sensors;  // MPS_SENSOR
  std::vector<rcll::referee_command_t> referee;  // REFEREE (an outside controller, via rcll-gateway)
  std::vector<rcll::robot_maintenance_t> maintenance;  // ROBOT_MAINTENANCE (the field crew's SetRobotMaintenance)
  /// Messages that could not be decoded: (team of the channel or -1, description).
  std::vector<std::pair<int, std::string>> garbled;
};

/// One message to publish on a logical channel (lcmtypes/README.md).
using Payload = std::variant<rcll::game_state_t, rcll::order_info_t, rcll::machine_info_t, rcll::ring_info_t,
                             rcll::robot_info_t, rcll::attention_t, rcll::mps_command_t, rcll::report_event_t,
                             rcll::machine_report_info_t>;
struct Publication {
  std::string channel;
  Payload msg;
};
struct Outputs {
  std::vector<Publication> pubs;  // in publication order
  bool stop = false;              // POST_GAME reached: the bus should end the game
  /// All messages of type T on channel (tests).
  template <class T>
  std::vector<T> all(const std::string& channel) const {
    std::vector<T> r;
    for (const auto& p : pubs)
      if (p.channel == channel)
        if (const T* m = std::get_if<T>(&p.msg)) r.push_back(*m);
    return r;
  }
};

/// The refbox's record of a workpiece (keyed by barcode).
struct Workpiece {
  int id = 0;
  Team team = Team::Cyan;
  domain::BaseColor base = domain::BaseColor::None;
  std::vector<domain::RingColor> rings;
  std::vector<double> ring_t;          // production seconds of each ring step
  bool capped = false;
  double cap_t = 0;                    // production seconds of the cap step
  int order = 0;                       // tied order id, 0 none
  std::set<int> rings_paid;            // ring indices already scored
  bool last_ring_paid = false;
  std::string at;                      // machine it was last seen at
};

/// One machine and everything the refbox tracks about it.
struct Machine {
  std::string name;                    // "C-RS1"
  Team team = Team::Cyan;
  domain::MachineType type = domain::MachineType::BS;
  int zone = 0, rotation = 0;          // refbox zone code, degrees; 0 zone if unknown
  std::vector<domain::RingColor> rings;  // RS: dispenser 0, 1

  MState state = MState::Idle;
  MState down_prev = MState::Idle;     // state to return to after DOWN
  double state_t = 0;                  // production seconds: entered the current state
  double prepared_t = 0;               // production seconds of the prepare
  double proc_t = 0;                   // production seconds: processing started
  Task task = Task::None;
  int wait_cmd = 0;                    // id of the PLC command the task waits for, 0 none
  // prepared operation
  domain::BaseColor bs_color = domain::BaseColor::None;
  int bs_side = 1;
  int ds_order = 0;
  int cs_op = 0;                       // prepare_machine_t::CS_*
  domain::RingColor rs_color = domain::RingColor::None;
  // resources
  int slide_seen = 0;                  // bases fed to the slide since the refbox last cleared it
  int slide_seen_raw = 0;              // last slide_count the sim reported
  int slide_used = 0;                  // bases used by ring mounts since last reset
  int reset_cmd = 0;                   // id of the last RESET: sensors older than it are stale
  bool cap_buffered = false;           // CS
  bool ss_full = true;                 // SS still holds its C0
  // down time (production seconds), start < 0: none
  double down_start = -1, down_end = -1;
  bool down_done = false;
  double down_state_t = 0;             // state_t of the state interrupted by DOWN
  // sensors
  rcll::mps_state_t sensor{};
  int sensor_done = 0;                 // last_command_id
  bool sensor_seen = false;
  int wp = 0;                          // workpiece the current step is about
  bool step_untracked = false;         // a BS/RS step had no piece (fail-safe)
  std::array<int8_t, 3> lights{0, 0, 0};  // last lights sent (red, yellow, green)
  bool lights_sent = false;
  // SetMachineLights from the controller: held until the machine's state or the phase changes
  bool lights_override = false;
  MState override_state = MState::Idle;
  domain::Phase override_phase = domain::Phase::PreGame;
};

struct Robot {
  Team team = Team::Cyan;
  int number = 0;
  std::string name, team_name;
  double last_seen = 0;                // run seconds of the last beacon
  bool lost = false;
  int8_t state = 0;                    // robot_t ACTIVE / MAINTENANCE / DISQUALIFIED
  double maint_start = 0;              // run seconds
  int maint_cycles = 0;
  bool maint_warned = false;
  domain::Pose2 pose;                  // from the last beacon
};

struct Delivery {
  int id = 0;                          // delivery counter
  Team team = Team::Cyan;
  int order = 0;
  double t = 0;                        // production seconds
  int wp = 0;                          // tracked piece, 0 none
  bool confirmed = false, scored = false;
  int points = 0;                      // delivery points awarded
};
/// Its REPORT record (section "deliveries", domain/report_records.h), `extra` beside the typed keys.
nlohmann::json delivery_record(const Delivery& d, nlohmann::json extra = nlohmann::json::object());

/// Mutable state of a game (one struct: snapshots and tests are cheap).
struct GameState {
  bool started = false;
  int8_t state = rcll::game_state_t::STATE_RUNNING;
  std::string team_cyan, team_magenta;   // playing teams (the scenario's, or set by SetTeamName)
  double last_step = 0;                 // run seconds of the previous step (pauses, external referee)
  domain::Phase phase = domain::Phase::PreGame;
  double phase_start = 0;              // run seconds when the current phase began
  double now = 0;                      // run seconds of the current step
  double game_time = 0;                // seconds since the phase began
  bool overtime = false;
  std::map<std::string, Machine> machines;
  std::vector<domain::Order> orders;
  std::map<int, bool> order_active;
  std::map<std::pair<int, int>, int> delivered;      // (team, order) -> counted deliveries
  std::map<std::tuple<int, int, int>, int> step_count;  // (team, order, step) -> times scored (step: ring i / 10 last-ring / 20 cap)
  std::map<int, Workpiece> wps;
  std::vector<Delivery> deliveries;
  std::map<std::pair<int, int>, Robot> robots;        // (team, number)
  std::map<std::pair<int, int>, int> expl_zone;       // (team, machine index) -> +1/-1 once judged
  std::map<std::string, int> expl_zone_state, expl_rot_state;  // "C-BS" -> 0 none, 1 correct, 2 wrong
  std::map<std::pair<int, int>, int> phase_points;    // (team, phase) -> sum
  bool tracking = true;
  int next_cmd = 1;
  int next_delivery = 1;
  std::set<std::size_t> maint_done;
  std::set<std::size_t> breaks_done;   // indices of Config::breaks already applied
  bool setup_warned = false;
  // publication schedule (run seconds of the next due publication)
  double next_game_state = 0, next_order_info = 0, next_machine_info = 0, next_ring_info = 0, next_robot_info = 0;
  double next_report_info = 0;
  double next_machines_all = 0;        // MACHINE_INFO_ALL (gateway games only): next forced publication
  double next_machines_check = 0;      // next look for a change
  std::vector<uint8_t> last_machines_all;
  int order_burst_left = 0, machine_burst_left = 0;
  rcll::game_state_t last_gs{};
  bool gs_sent = false;
  bool ended = false;
  double post_game_at = 0;             // run seconds when POST_GAME began (end_game)
};

class Game {
 public:
  explicit Game(Config config);
  /// Runs one step at run time `now_s` (simulated seconds since the start of the run,
  /// non-decreasing) with the messages received since the previous step.
  Outputs step(const Inputs& in, double now_s);

  const Config& config() const { return cfg_; }
  const GameState& state() const { return st_; }
  GameState& mutable_state() { return st_; }   // tests: scripted situations
  int points(Team t) const;                      // total: sum of phase sums, each floored at 0
  const RingSetup& rings() const { return rings_; }
  double production_time() const;                // production seconds now (0 before production)
  int unused_slide_of(const std::string& machine) const;  // RS: unused bases on the slide (0 if unknown)

 private:
  const Config cfg_;
  RingSetup rings_;
  std::vector<domain::Order> order_setup_;
  GameState st_;
  Outputs* out_ = nullptr;

  // clock and publications
  void advance_phase();
  void enter_phase(domain::Phase p);
  /// The phase starts now: clock, report, the production message schedule (both ways in).
  void start_phase(domain::Phase p);
  void publish_periodic();
  rcll::game_state_t game_state_msg() const;
  rcll::machine_info_t machine_info_msg(Team t) const;
  rcll::order_info_t order_info_msg() const;
  rcll::ring_info_t ring_info_msg() const;
  rcll::robot_info_t robot_info_msg() const;
  void end_game();
  void report_setup();
  // messages
  void attention(int team, const std::string& text, double show_s = 5);
  void report(const std::string& section, const nlohmann::json& j);
  void award(Team t, int points, const std::string& kind, nlohmann::json extra = nlohmann::json::object());
  int send(const std::string& machine, int8_t command, int a1 = 0, int a2 = 0, int a3 = 0);
  // referee / controller (referee.cpp)
  void on_referee(const rcll::referee_command_t& c);
  void referee_machine(const rcll::referee_command_t& c);
  void referee_delivered(const rcll::referee_command_t& c);     // SetOrderDelivered
  void referee_maintenance(const rcll::referee_command_t& c);   // SetRobotMaintenance
  /// The `referee` report line answering c; a refusal is also an ATTENTION message (referee_refuse).
  void referee_answer(const rcll::referee_command_t& c, bool accepted, nlohmann::json j);
  void referee_refuse(const rcll::referee_command_t& c, const std::string& why);
  void enter_phase_exact(domain::Phase p);
  rcll::machine_info_t machine_info_all() const;
  void publish_machines_all();
  // robots
  void on_beacon(const Inputs::FromTeam<rcll::beacon_t>& b);
  void update_robots();
  void on_maintenance(const rcll::robot_maintenance_t& m);
  /// A robot goes into maintenance under the rules (one place for the scheduled, the field
  /// crew's and the referee's): the next cycle, DISQUALIFIED beyond the allowed cycles, else
  /// MAINTENANCE with the cycle's cost. Returns false if the robot was disqualified.
  bool start_maintenance(Robot& r);
  // exploration
  void on_report(const Inputs::FromTeam<rcll::machine_report_t>& r);
  // orders
  void update_orders();
  const domain::Order* find_order(int id) const;
  bool order_is_active(int id) const;
  int delivered_count(Team t, int order) const;  // counted deliveries of the order by the team
  // machines (machines.cpp)
  void init_machines();
  void on_prepare(const Inputs::FromTeam<rcll::prepare_machine_t>& p);
  void on_reset(const Inputs::FromTeam<rcll::reset_machine_t>& r);
  void on_sensor(const rcll::mps_sensor_t& s);
  /// The request's refusals (phase, team, machine, state); the machine if it may be prepared.
  Machine* preparable(const Inputs::FromTeam<rcll::prepare_machine_t>& in);
  /// Checks the prepared operation against the machine type and takes it; "" or why it is bad.
  std::string accept_prepare(Machine& m, const rcll::prepare_machine_t& p);
  void update_machines();
  void update_machine(Machine& m);
  /// DOWN times: true while the machine is down (nothing else happens to it).
  bool update_down(Machine& m);
  /// The states outside a flow (IDLE, DOWN, BROKEN, WAIT-IDLE, READY-AT-OUTPUT): true if m is in one.
  bool update_resting(Machine& m);
  /// The flow table (flows.h): the guard's timeout, then the steps that have ended.
  void run_flow(Machine& m);
  bool step_ended(const Machine& m, const FlowStep& s) const;
  void apply(Machine& m, Op op);
  void set_state(Machine& m, MState s);
  void break_machine(Machine& m, const std::string& why);
  bool cmd_done(const Machine& m) const;
  int unused_slide(const Machine& m) const;
  int ring_cost(domain::RingColor c) const;       // additional bases the colour costs (0 if unknown)
  void update_lights(Machine& m);
  // tracking and scoring (scoring.cpp)
  Workpiece* piece(int id, Team t);
  /// The piece a BS/RS step is about becomes m's; nullptr (and the step untracked) if unknown.
  Workpiece* step_piece(Machine& m, int id);
  void forget_location(int wp);                   // the tracked piece is at no machine any more
  void step_bs(Machine& m);
  void step_rs(Machine& m);
  void step_cs(Machine& m);
  void step_ss(Machine& m);
  void tie_order(Workpiece& w);
  void record_delivery(Machine& m);
  void confirm_deliveries();
  void score_delivery(Delivery& d);
  /// The tracked piece a delivery is about (the DS read, else the single fitting capped piece;
  /// fail-safe may turn tracking off); nullptr if none.
  Workpiece* delivered_piece(const Delivery& d, const domain::Order& o);
  /// A delivered piece is taken as the order's (the referee's word beats the scanner).
  void correct_to_order(Workpiece& w, const domain::Order& o);
  void pay_steps(Team t, const domain::Order& o, Workpiece& w, bool at_delivery);
};

}  // namespace rcll::refbox

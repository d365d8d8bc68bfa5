// The sim on the bus: decodes skill and machine commands, steps the World, encodes what it
// sees. All physics and mechanics live in sim/world.h.
#include "sim/sim_node.h"

#include <rcll/mps_command_t.hpp>
#include <rcll/mps_sensor_t.hpp>
#include <rcll/report_event_t.hpp>
#include <rcll/robot_maintenance_t.hpp>
#include <rcll/robot_path_t.hpp>
#include <rcll/skill_command_t.hpp>
#include <rcll/skill_status_t.hpp>
#include <rcll/world_state_t.hpp>

#include <map>

#include "bus/channels.h"
#include "domain/layout_rules.h"
#include "sim/world.h"
#include "bus/pose_fields.h"

namespace rcll::sim {
namespace {

const std::string kSkillCommand[2] = {bus::channel::kSkillCommand.name(domain::Team::Cyan), bus::channel::kSkillCommand.name(domain::Team::Magenta)};
const std::string kSkillStatus[2] = {bus::channel::kSkillStatus.name(domain::Team::Cyan), bus::channel::kSkillStatus.name(domain::Team::Magenta)};

rcll::mps_state_t encode_machine(const MachineState& m) {
  rcll::mps_state_t s;
  s.name = m.name;
  s.busy = m.busy();
  s.ready = m.ready;
  s.wp_input = m.wp[kSlotInput];
  s.wp_middle = m.wp[kSlotMiddle];
  s.wp_output = m.wp[kSlotOutput];
  s.barcode = m.barcode;
  s.slide_count = m.slide_count;
  s.cap_buffered = m.cap_buffered;
  if (m.type == domain::MachineType::CS) s.shelf.assign(m.shelf.begin(), m.shelf.end());
  s.nshelf = static_cast<int8_t>(s.shelf.size());
  s.light_red = m.lights[0];
  s.light_yellow = m.lights[1];
  s.light_green = m.lights[2];
  return s;
}

rcll::skill_status_t encode_status(const SkillStatus& st) {
  rcll::skill_status_t s;
  s.team = static_cast<int8_t>(st.team);
  s.robot = st.robot;
  s.id = st.id;
  s.skill = st.skill;
  s.status = st.status;
  s.reason = st.reason;
  s.error = st.error;
  s.holding = st.holding;
  s.x = st.x;
  s.y = st.y;
  s.ori = st.ori;
  s.active = st.active;
  for (const auto& x : st.seen) {
    s.seen_machine.push_back(x.machine);
    s.seen_zone.push_back(x.zone);
    s.seen_rotation.push_back(x.rotation);
  }
  s.nseen = static_cast<int32_t>(s.seen_machine.size());
  return s;
}

class SimNode : public bus::Node {
 public:
  SimNode(const SimConfig& cfg, const domain::FieldLayout& layout) : world_(cfg, layout) {}

  bool wants(const std::string& ch) const override {
    return ch == kSkillCommand[0] || ch == kSkillCommand[1] || bus::channel::kMpsCommand.is(ch);
  }

  void step(const bus::StepContext& ctx, const std::vector<bus::Message>& inbox, bus::Outbox& out) override {
    std::vector<SkillCommand> skills;
    std::vector<MpsCommand> mcmds;
    for (const auto& msg : inbox) {
      if (bus::channel::kMpsCommand.is(msg.channel)) {
        rcll::mps_command_t c;
        if (!msg.decode(c)) continue;
        mcmds.push_back(MpsCommand{c.machine, c.id, c.command, c.arg1, c.arg2, c.arg3});
      } else if (msg.channel == kSkillCommand[0] || msg.channel == kSkillCommand[1]) {
        rcll::skill_command_t c;
        if (!msg.decode(c)) continue;
        // the channel decides the team: a robot cannot command the other team's robots
        const auto team = msg.channel == kSkillCommand[0] ? domain::Team::Cyan : domain::Team::Magenta;
        std::string reject;
        if (c.team != static_cast<int8_t>(team))
          reject = std::string("command for team ") + std::to_string(c.team) + " on channel " + msg.channel;
        skills.push_back(SkillCommand{team, c.robot, c.id, c.skill, c.machine, c.side, c.slot, c.x, c.y, c.ori, reject});
      }
    }
    // the world's clock follows the bus: catch up if ticks were skipped
    double dt = static_cast<double>(ctx.time_us + ctx.tick_us - world_.time_us()) / 1e6;
    if (dt <= 0) dt = ctx.dt();
    World::StepResult res = world_.step(dt, skills, mcmds);

    for (const auto& st : res.extra_statuses)
      out.publish(kSkillStatus[static_cast<int>(st.team)], encode_status(st));
    for (std::size_t i = 0; i < world_.robots().size(); ++i) {
      SkillStatus st = world_.status(i);
      out.publish(kSkillStatus[static_cast<int>(st.team)], encode_status(st));
    }

    bool refresh = ctx.tick == 0 || world_.time_us() >= next_refresh_us_;
    if (refresh) next_refresh_us_ = world_.time_us() + 1000000;
    for (const auto& [name, m] : world_.machines()) {
      rcll::mps_sensor_t s;
      s.ncommand_done = 0;
      s.last_command_id = m.last_command_id;
      s.state = encode_machine(m);
      std::vector<uint8_t> buf(static_cast<std::size_t>(s.getEncodedSize()));
      s.encode(buf.data(), 0, static_cast<int>(buf.size()));
      auto& last = last_sensor_[name];
      if (refresh || buf != last) {
        last = buf;
        out.publish_raw(bus::channel::kMpsSensor.name, std::move(buf));
      }
    }

    for (const auto& f : res.faults) {
      rcll::report_event_t e;
      e.section = "faults";
      e.t = f.t;
      e.json = f.json;
      out.publish(bus::channel::kReport, e);
    }
    for (const auto& mr : res.maintenance) {
      rcll::robot_maintenance_t m;
      m.team = static_cast<int8_t>(mr.team);
      m.robot = mr.robot;
      m.maintenance = mr.out;
      out.publish(bus::channel::kRobotMaintenance, m);
    }
    out.publish(bus::channel::kWorldState, world_state());
    publish_paths(out);
  }

 private:
  // VIEW/PATH (log only, for replays): a robot's planned path whenever it changes; an empty
  // path once it stops driving. Points as float: centimetres are plenty for a picture.
  void publish_paths(bus::Outbox& out) {
    last_path_.resize(world_.robots().size());
    for (std::size_t i = 0; i < world_.robots().size(); ++i) {
      const RobotState& r = world_.robots()[i];
      std::vector<float> xy;
      if (r.phase == RobotState::Phase::Drive && r.active)
        for (const Vec2& p : r.path) {
          xy.push_back(static_cast<float>(p.x));
          xy.push_back(static_cast<float>(p.y));
        }
      if (xy == last_path_[i]) continue;
      last_path_[i] = xy;
      rcll::robot_path_t m;
      m.team = static_cast<int8_t>(r.team);
      m.robot = r.number;
      m.npoints = static_cast<int32_t>(xy.size() / 2);
      for (std::size_t k = 0; k + 1 < xy.size(); k += 2) {
        m.x.push_back(xy[k]);
        m.y.push_back(xy[k + 1]);
      }
      out.publish(bus::channel::kViewPath, m);
    }
  }

  rcll::world_state_t world_state() const {
    rcll::world_state_t w;
    w.time_us = world_.time_us();
    for (std::size_t i = 0; i < world_.robots().size(); ++i) {
      const RobotState& r = world_.robots()[i];
      rcll::robot_state_t s;
      s.team = static_cast<int8_t>(r.team);
      s.robot = r.number;
      domain::Pose2 p = world_.robot_pose(i);
      double om = 0;
      Vec2 v = world_.robot_velocity(i, &om);
      bus::set_pose(s, p);
      s.vx = v.x;
      s.vy = v.y;
      s.omega = om;
      s.holding = r.holding;
      s.skill = r.status == skill::kRunning ? r.cmd.skill : 0;
      s.active = r.active;
      w.robots.push_back(s);
    }
    w.nrobots = static_cast<int32_t>(w.robots.size());
    for (const auto& [id, p] : world_.workpieces()) {
      rcll::workpiece_t s;
      s.id = id;
      s.base_color = static_cast<int8_t>(p.base);
      for (auto rc : p.rings) s.ring_colors.push_back(static_cast<int8_t>(rc));
      s.nrings = static_cast<int8_t>(s.ring_colors.size());
      s.cap_color = static_cast<int8_t>(p.cap);
      s.at = p.at;
      s.holder = p.holder;
      s.slot = static_cast<int8_t>(p.slot);
      s.x = p.x;
      s.y = p.y;
      w.workpieces.push_back(s);
    }
    w.nworkpieces = static_cast<int32_t>(w.workpieces.size());
    for (const auto& [name, m] : world_.machines()) w.machines.push_back(encode_machine(m));
    w.nmachines = static_cast<int32_t>(w.machines.size());
    return w;
  }

  World world_;
  std::map<std::string, std::vector<uint8_t>> last_sensor_;
  std::vector<std::vector<float>> last_path_;  // per robot: the last VIEW/PATH sent (x, y pairs)
  int64_t next_refresh_us_ = 0;
};

}  // namespace

void validate_config(const domain::Scenario& scenario) { (void)read_config(scenario); }

std::unique_ptr<bus::Node> make_node(const domain::Scenario& scenario, int) {
  SimConfig cfg = read_config(scenario);
  return std::make_unique<SimNode>(cfg, domain::game_layout(scenario));
}

}  // namespace rcll::sim

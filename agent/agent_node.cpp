#include "agent/agent_node.h"

#include <rcll/beacon_t.hpp>
#include <rcll/game_state_t.hpp>
#include <rcll/machine_info_t.hpp>
#include <rcll/skill_command_t.hpp>
#include <rcll/skill_status_t.hpp>

#include <set>
#include <string>
#include <vector>

#include "domain/error.h"
#include "domain/field.h"
#include "domain/types.h"

namespace rcll::agent {
namespace {

struct Identity {
  domain::Team team = domain::Team::Cyan;
  int robot = 1;  // 1..3
  std::string team_channel() const { return domain::to_string(team); }
};

Identity identity_of(int node_id) {
  if (node_id < 2 || node_id > 7)
    throw domain::InputError("agent: node id " + std::to_string(node_id) + " is not an agent node (2..7)");
  Identity id;
  id.team = node_id <= 4 ? domain::Team::Cyan : domain::Team::Magenta;
  id.robot = node_id <= 4 ? node_id - 1 : node_id - 4;
  return id;
}

// Walking skeleton: beacon every second; once the game runs, enter the field and then drive
// between the sides of the team's machines, one skill at a time.
class SkeletonNode : public bus::Node {
 public:
  SkeletonNode(const domain::Scenario& s, int node_id) : id_(identity_of(node_id)) {
    const std::string ch = id_.team_channel();
    ch_beacon_ = ch + "/BEACON";
    ch_cmd_ = ch + "/SKILL_COMMAND";
    ch_status_ = ch + "/SKILL_STATUS";
    ch_minfo_ = ch + "/MACHINE_INFO";
    team_name_ = id_.team == domain::Team::Cyan ? s.cyan.name : s.magenta.name;
  }

  bool wants(const std::string& c) const override {
    return c == "GAME_STATE" || c == ch_status_ || c == ch_minfo_;
  }

  void step(const bus::StepContext& ctx, const std::vector<bus::Message>& inbox, bus::Outbox& out) override {
    for (const auto& m : inbox) {
      if (m.channel == "GAME_STATE") {
        game_state_t g;
        if (m.decode(g)) { state_ = g.state; phase_ = g.phase; game_time_ = g.game_time; }
      } else if (m.channel == ch_status_) {
        skill_status_t st;
        if (m.decode(st) && st.robot == id_.robot) {
          x_ = st.x; y_ = st.y; ori_ = st.ori;
          if (busy_ && st.id == cmd_id_ && (st.status == skill_status_t::SUCCEEDED || st.status == skill_status_t::FAILED))
            busy_ = false;
        }
      } else if (m.channel == ch_minfo_) {
        machine_info_t mi;
        if (m.decode(mi))
          for (const auto& mc : mi.machines)
            if (mc.team == static_cast<int8_t>(id_.team)) machines_.insert(mc.name);
      }
    }
    if (ctx.t() >= next_beacon_) {
      next_beacon_ = ctx.t() + 1.0;
      beacon_t b;
      b.team = static_cast<int8_t>(id_.team);
      b.number = id_.robot;
      b.team_name = team_name_;
      b.peer_name = "R-" + std::to_string(id_.robot);
      b.seq = beacon_seq_++;
      b.time = game_time_;
      b.x = x_; b.y = y_; b.ori = ori_;
      b.task = busy_ ? "skill " + std::to_string(cmd_id_) : "";
      out.publish(ch_beacon_, b);
    }
    const bool playing = state_ == game_state_t::STATE_RUNNING &&
                         (phase_ == game_state_t::PHASE_PRODUCTION || phase_ == game_state_t::PHASE_EXPLORATION);
    if (!playing || busy_) return;
    skill_command_t c{};
    c.team = static_cast<int8_t>(id_.team);
    c.robot = id_.robot;
    if (!entered_) {
      if (game_time_ < 10.0 * (id_.robot - 1)) return;
      c.skill = skill_command_t::ENTER_FIELD;
      entered_ = true;
    } else {
      if (machines_.empty()) return;
      std::vector<std::string> names(machines_.begin(), machines_.end());
      const std::size_t k = static_cast<std::size_t>(target_++ + id_.robot) % (names.size() * 2);
      c.skill = skill_command_t::MOVE_TO_MACHINE;
      c.machine = names[k / 2];
      c.side = k % 2 == 0 ? skill_command_t::SIDE_INPUT : skill_command_t::SIDE_OUTPUT;
    }
    c.id = ++cmd_id_;
    busy_ = true;
    out.publish(ch_cmd_, c);
  }

 private:
  Identity id_;
  std::string ch_beacon_, ch_cmd_, ch_status_, ch_minfo_, team_name_;
  int8_t state_ = 0, phase_ = 0;
  double game_time_ = 0, next_beacon_ = 0, x_ = 0, y_ = 0, ori_ = 0;
  int64_t beacon_seq_ = 0;
  int32_t cmd_id_ = 0;
  bool busy_ = false, entered_ = false;
  int target_ = 0;
  std::set<std::string> machines_;
};

}  // namespace

void validate_config(const domain::Scenario&) {}

std::unique_ptr<bus::Node> make_node(const domain::Scenario& scenario, int node_id) {
  return std::make_unique<SkeletonNode>(scenario, node_id);
}

}  // namespace rcll::agent

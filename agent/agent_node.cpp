#include "agent/agent_node.h"

#include <rcll/beacon_t.hpp>
#include <rcll/robot_view_t.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "agent/coord_adapters.h"
#include "agent/executive.h"
#include "agent/goal_classes.h"
#include "bus/channels.h"
#include "domain/error.h"
#include "domain/field.h"
#include "domain/types.h"

namespace rcll::agent {
namespace {

struct Identity {
  domain::Team team = domain::Team::Cyan;
  int robot = 1;  // 1..3
};

Identity identity_of(int node_id) {
  if (node_id < 2 || node_id > 7)
    throw domain::InputError("agent: node id " + std::to_string(node_id) + " is not an agent node (2..7)");
  Identity id;
  id.team = node_id <= 4 ? domain::Team::Cyan : domain::Team::Magenta;
  id.robot = node_id <= 4 ? node_id - 1 : node_id - 4;
  return id;
}

// Reads the scenario's `agent` section strictly (unknown keys are errors).
//   agent:
//     enable_bot: true
//     allowed_complexities: [C0, C1, C2, C3]
//     c1_after_cutoff: false             # 2019 gating: C1 only after 540 s, C2/C3 blocked then
//     competitive_priority: DEFAULT      # DEFAULT, HIGH, LOW
//     enter_field_delay_s: 10
//     report_bookkeeping: false
//     refill_shelves: false              # true: empty shelves are refilled (REFILL-SHELF, as in 2019)
//     peer_locks: false                  # use the simple built-in locks instead of agent/coord
//     special_role_robot: 0              # 1..3: that robot takes only production-critical goals; 0 off
//     domain: my-domain.pddl             # PDDL domain instead of the shipped agent/pddl/rcll-domain.pddl
//     action_latency_s: 0                # the 2019 CX agent's latency before every action (0 off)
ExecConfig read_config(const domain::Scenario& s, const Identity* id) {
  ExecConfig c;
  domain::YamlMap m = s.section(s.agent, "agent");
  c.enable_bot = m.get<bool>("enable_bot", true);
  if (m.has("allowed_complexities")) {
    c.allowed_complexities.clear();
    for (const auto& x : m.list<std::string>("allowed_complexities")) {
      if (x.size() != 2 || x[0] != 'C' || x[1] < '0' || x[1] > '3') m.fail("allowed_complexities", "expected C0..C3, got '" + x + "'");
      c.allowed_complexities.insert(x[1] - '0');
    }
  }
  c.c1_after_cutoff = m.get<bool>("c1_after_cutoff", false);
  c.competitive_priority = m.get<std::string>("competitive_priority", "DEFAULT");
  if (c.competitive_priority != "DEFAULT" && c.competitive_priority != "HIGH" && c.competitive_priority != "LOW")
    m.fail("competitive_priority", "expected DEFAULT, HIGH or LOW");
  c.shelves = s.setup.shelves;  // the shelf contents are the game setup's (scenario field.shelves)
  c.enter_field_delay_s = m.get<double>("enter_field_delay_s", 10.0);
  c.report_bookkeeping = m.get<bool>("report_bookkeeping", false);
  c.refill_shelves = m.get<bool>("refill_shelves", false);
  m.get<bool>("peer_locks", false);
  c.special_role_robot = m.get<int>("special_role_robot", 0);
  if (c.special_role_robot < 0 || c.special_role_robot > 3) m.fail("special_role_robot", "expected 0 (off) or a robot 1..3");
  if (c.special_role_robot > std::max(s.cyan.robots, s.magenta.robots))  // no agent would take the role
    m.fail("special_role_robot", "no team of this game has a robot " + std::to_string(c.special_role_robot) + " (cyan " +
                                     std::to_string(s.cyan.robots) + ", magenta " + std::to_string(s.magenta.robots) + ")");
  c.action_latency_s = m.get<double>("action_latency_s", 0.0);
  if (!(c.action_latency_s >= 0 && c.action_latency_s <= 30))
    m.fail("action_latency_s", "expected seconds 0..30 (0: off)");
  if (m.has("domain")) {
    c.domain_file = m.get<std::string>("domain");  // resolved by the scenario loader
    if (c.domain_file.empty()) m.fail("domain", "expected the path of a PDDL domain file");
    action_model_for(c.domain_file);                // parse errors name file:line:col
  }
  m.finish();
  if (id) {
    c.team = id->team;
    c.robot = id->robot;
    const domain::TeamSpec& ts = id->team == domain::Team::Cyan ? s.cyan : s.magenta;
    c.team_name = ts.name;
    c.team_size = std::max(1, ts.robots);
  }
  c.seed = s.seed;
  c.layout = s.setup.layout.machines;
  return c;
}

// The agent node: decodes what the robot needs, runs the executive, publishes its outputs.
class AgentNode : public bus::Node {
 public:
  AgentNode(const domain::Scenario& s, int node_id) : id_(identity_of(node_id)), exec_(make_exec(s, id_)) {
    namespace ch = bus::channel;
    ch_beacon_ = ch::kBeacon.name(id_.team);
    ch_cmd_ = ch::kSkillCommand.name(id_.team);
    ch_status_ = ch::kSkillStatus.name(id_.team);
    ch_minfo_ = ch::kMachineInfo.name(id_.team);
    ch_rinfo_ = ch::kRingInfo.name(id_.team);
    ch_prepare_ = ch::kPrepareMachine.name(id_.team);
    ch_reset_ = ch::kResetMachine.name(id_.team);
    ch_mutex_ = ch::kMutex.name(id_.team);
    ch_wm_ = ch::kWmUpdate.name(id_.team);
    ch_report_ = ch::kMachineReport.name(id_.team);
    ch_report_info_ = ch::kMachineReportInfo.name(id_.team);
  }

  bool wants(const std::string& c) const override {
    return bus::channel::kGameState.is(c) || bus::channel::kOrderInfo.is(c) || c == ch_status_ || c == ch_minfo_ || c == ch_rinfo_ || c == ch_mutex_ ||
           c == ch_wm_ || c == ch_report_info_;
  }

  void step(const bus::StepContext& ctx, const std::vector<bus::Message>& inbox, bus::Outbox& out) override {
    Inputs in;
    for (const auto& m : inbox) {
      if (bus::channel::kGameState.is(m.channel)) decode_into(m, in.game_states);
      else if (bus::channel::kOrderInfo.is(m.channel)) decode_into(m, in.order_infos);
      else if (m.channel == ch_minfo_) decode_into(m, in.machine_infos);
      else if (m.channel == ch_rinfo_) decode_into(m, in.ring_infos);
      else if (m.channel == ch_status_) decode_into(m, in.skill_status);
      else if (m.channel == ch_mutex_) decode_into(m, in.mutexes);
      else if (m.channel == ch_wm_) decode_into(m, in.wm_updates);
      else if (m.channel == ch_report_info_) decode_into(m, in.report_infos);
    }
    Outputs o = exec_->step(in, ctx.t());
    for (const auto& x : o.beacons) out.publish(ch_beacon_, x);
    for (const auto& x : o.skills) out.publish(ch_cmd_, x);
    for (const auto& x : o.prepares) out.publish(ch_prepare_, x);
    for (const auto& x : o.resets) out.publish(ch_reset_, x);
    for (const auto& x : o.mutexes) out.publish(ch_mutex_, x);
    for (const auto& x : o.wm_updates) out.publish(ch_wm_, x);
    for (const auto& x : o.reports) out.publish(bus::channel::kReport, x);
    for (const auto& x : o.machine_reports) out.publish(ch_report_, x);
    publish_view(out);
  }

  void finish(const bus::StepContext&) override {
    // diagnostics: RCLL_AGENT_DUMP=1 prints the final world model of every robot
    if (std::getenv("RCLL_AGENT_DUMP"))
      for (const auto& k : exec_->state().wm.keys()) std::fprintf(stderr, "%s R-%d %s\n", domain::to_string(id_.team), id_.robot, k.c_str());
  }

 private:
  static std::string join_params(const Params& p) {
    std::string s;
    for (const auto& [k, v] : p) s += (s.empty() ? "" : " ") + k + "=" + v;
    return s;
  }
  // VIEW/ROBOT (log only, for replays): what the robot works on, i.e. the dispatched simple
  // goal that is not bookkeeping, lowest id first, PROCESS-MPS (machine instructions beside the
  // robot's own work) only when there is nothing else; and the first unfinished action of its
  // plan. Sent whenever one of them changes.
  void publish_view(bus::Outbox& out) {
    rcll::robot_view_t v;
    v.team = static_cast<int8_t>(id_.team);
    v.robot = id_.robot;
    v.goal_id = 0;
    const ExecState& st = exec_->state();
    const Goal* pick = nullptr;
    for (const auto& [gid, g] : st.goals.goals()) {
      if (g.sub != SubType::Simple || g.mode != GoalMode::Dispatched) continue;
      const GoalClass* gc = find_goal_class(g.cls);
      if (gc && gc->bookkeeping) continue;
      if (!pick || (pick->cls == "PROCESS-MPS" && g.cls != "PROCESS-MPS")) pick = &g;
      if (pick->cls != "PROCESS-MPS") break;
    }
    if (pick) {
      v.goal_id = pick->id;
      v.goal_class = pick->cls;
      v.goal_params = join_params(pick->params);
      auto pit = st.plans.find(pick->id);
      if (pit != st.plans.end())
        for (const Action& a : pit->second)
          if (a.state != ActionState::Final && a.state != ActionState::Failed) {
            v.action = a.name;
            v.action_params = join_params(a.params);
            break;
          }
    }
    if (view_sent_ && v.goal_id == last_view_.goal_id && v.goal_class == last_view_.goal_class &&
        v.goal_params == last_view_.goal_params && v.action == last_view_.action &&
        v.action_params == last_view_.action_params)
      return;
    view_sent_ = true;
    last_view_ = v;
    out.publish(bus::channel::kViewRobot, v);
  }

  template <class T>
  static void decode_into(const bus::Message& m, std::vector<T>& v) {
    T x;
    if (m.decode(x)) v.push_back(std::move(x));
  }
  static std::unique_ptr<Executive> make_exec(const domain::Scenario& s, const Identity& id) {
    ExecConfig c = read_config(s, &id);
    domain::YamlMap m = s.section(s.agent, "agent");
    const bool peer_locks = m.get<bool>("peer_locks", false);
    std::unique_ptr<LockService> locks;
    if (!peer_locks) locks = make_coord_locks(c);
    return std::make_unique<Executive>(c, std::move(locks));
  }

  Identity id_;
  std::unique_ptr<Executive> exec_;
  rcll::robot_view_t last_view_;
  bool view_sent_ = false;
  std::string ch_beacon_, ch_cmd_, ch_status_, ch_minfo_, ch_rinfo_, ch_prepare_, ch_reset_, ch_mutex_, ch_wm_, ch_report_, ch_report_info_;
};

}  // namespace

void validate_config(const domain::Scenario& scenario) { read_config(scenario, nullptr); }

std::unique_ptr<bus::Node> make_node(const domain::Scenario& scenario, int node_id) {
  return std::make_unique<AgentNode>(scenario, node_id);
}

}  // namespace rcll::agent

// The paper's section 7 "Execution Monitoring" beside the bench's: "134 plan executions that
// contained at least one action retry; 22 % of those resolved the problem such that the
// respective goal was successful", and "422 actions that were stuck, because preconditions were
// not met until a timeout threshold was reached. 83 % of those stuck actions concern machine
// assembly steps". For reading: the issue sets no target on them.
#include <cstdio>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include "agent/action_registry.h"
#include "agent/goal_classes.h"
#include "bench/paper_compare.h"

namespace rcll::bench {

namespace {
bool starts_with(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

// An action the agent aborted because what it waited for did not come before its timeout: the
// machine's state (MACHINE-STUCK: a process that showed the same state too long; TIMEOUT,
// PREPARE-TIMEOUT, SENSED-EFFECTS-TIMEOUT) or its preconditions (NOT-EXECUTABLE). Not a skill
// that failed or ran too long, nor a broken machine.
bool stuck(const std::string& reason) {
  for (const char* p : {"MACHINE-STUCK", "NOT-EXECUTABLE", "TIMEOUT", "PREPARE-TIMEOUT", "SENSED-EFFECTS-TIMEOUT"})
    if (starts_with(reason, p)) return true;
  return false;
}

bool machine_step(const std::string& action) {
  const agent::ActionType* t = agent::find_action_type(action);
  return t && t->kind == agent::ActionKind::Exogenous;
}

std::string fault_robot(const FaultRecord& f) {
  const auto it = f.extra.find("robot");
  return it != f.extra.end() && it->is_string() ? it->get<std::string>() : "";
}

// A wp-get that was tried again: the agent retries every failed grasp twice (MAX-RETRIES-PICK),
// so one whose skill failed in the end ran three times, and one whose grasp the sim failed
// (a conveyor_get fault of its robot while it ran) ran at least twice.
bool retried_get(const ActionRecord& a, const std::vector<FaultRecord>& faults) {
  if (a.name != "wp-get") return false;
  if (a.outcome == ActionOutcome::Failed && starts_with(a.reason.value_or(""), "SKILL-FAILED")) return true;
  const std::string robot = a.robot.value_or("");
  for (const auto& f : faults)
    if (f.kind == "conveyor_get" && f.t >= a.start - 1e-6 && f.t <= a.end + 1e-6 && fault_robot(f) == robot) return true;
  return false;
}

double share(int part, int whole) { return whole ? static_cast<double>(part) / whole : 0.0; }

// a goal of the production tree: its robot runs one such plan at a time (the machines' own
// PROCESS-MPS and the other maintained goals run beside it)
bool production_plan(const std::string& cls) {
  const agent::GoalClass* gc = agent::find_goal_class(cls);
  return gc && !gc->node.empty();
}
}  // namespace

void add_monitoring(const Report& rep, Comparison& c) {
  c.monitoring.given = true;
  std::map<std::string, std::vector<std::pair<double, double>>> retried;  // robot -> retried wp-gets
  for (const auto& a : rep.actions) {
    if (a.outcome == ActionOutcome::Failed && stuck(a.reason.value_or(""))) {
      ++c.monitoring.stuck;
      c.stuck_machine += machine_step(a.name);
    }
    if (retried_get(a, rep.faults)) retried[a.robot.value_or("")].emplace_back(a.start, a.end);
  }
  // a plan with a retry: a finished or failed production goal of the robot during which one of
  // its wp-gets ran
  for (const auto& g : rep.goals) {
    if (g.outcome != GoalOutcome::Completed && g.outcome != GoalOutcome::Failed) continue;
    if (!production_plan(g.cls)) continue;
    const auto it = retried.find(g.robot.value_or(""));
    if (it == retried.end()) continue;
    for (const auto& [start, end] : it->second)
      if (start >= g.start - 1e-6 && end <= g.end + 1e-6) {
        ++c.monitoring.retried_plans;
        c.retried_finished += g.outcome == GoalOutcome::Completed;
        break;
      }
  }
}

void finish_monitoring(Comparison& c) {
  c.monitoring.retried_finished_share = share(c.retried_finished, c.monitoring.retried_plans);
  c.monitoring.stuck_machine_share = share(c.stuck_machine, c.monitoring.stuck);
}

int production_goals(const std::vector<Comparison::Row>& rows, bool bench) {
  int n = 0;
  for (const auto& r : rows)
    if (r.cls != "WAIT" && r.cls != "GO-WAIT" && r.cls != "WAIT-FOR-MPS") n += bench ? r.bench.n() : r.ref.n();
  return n;
}

double per_production_goal(const std::vector<Comparison::Row>& rows, int n, bool bench) {
  const int goals = production_goals(rows, bench);
  return goals ? static_cast<double>(n) / goals : 0.0;
}

std::string format_monitoring(const Comparison& c, const Reference& ref) {
  if (!c.monitoring.given) return "";
  const Monitoring& b = c.monitoring;
  const Monitoring& r = ref.monitoring;
  const int bn = production_goals(c.rows, true), rn = production_goals(c.rows, false);
  std::ostringstream os;
  os << "execution monitoring (paper section 7; for reading, no target; per goal: per finished or failed goal of the\n"
        " classes above but WAIT, GO-WAIT and WAIT-FOR-MPS, bench "
     << bn << ", " << ref.name << " " << rn << ")\n";
  // a share of none is no share: "-", not 0 %
  auto percent = [](int n, double sh, const char* fmt, const char* none) {
    char p[16];
    std::snprintf(p, sizeof p, n > 0 ? fmt : none, 100 * sh);
    return std::string(p);
  };
  // one figure: the bench's count, per goal and share, then the reference's (if it has them)
  auto figure = [&](const char* head, int n, double sh, const char* what, int ref_n, double ref_sh) {
    char line[512];
    std::snprintf(line, sizeof line, "  %-25s %6d, %.2f per goal, %s %-25s", head, n, per_production_goal(c.rows, n, true),
                  percent(n, sh, "%3.0f %%", "    -").c_str(), what);
    os << line;
    if (r.given) {
      std::snprintf(line, sizeof line, " %s: %d, %.2f, %s", ref.name.c_str(), ref_n, per_production_goal(c.rows, ref_n, false),
                    percent(ref_n, ref_sh, "%.0f %%", "-").c_str());
      os << line;
    }
    os << "\n";
  };
  figure("plans with a wp-get retry", b.retried_plans, b.retried_finished_share, "of their goals finished", r.retried_plans,
         r.retried_finished_share);
  figure("stuck actions aborted", b.stuck, b.stuck_machine_share, "machine steps", r.stuck, r.stuck_machine_share);
  os << "\n";
  return os.str();
}

void read_reference_monitoring(domain::YamlMap& root, Reference& r) {
  if (!root.has("monitoring")) {
    root.touch("monitoring");
    return;
  }
  domain::YamlMap m = root.map("monitoring");
  Monitoring& x = r.monitoring;
  x.given = true;
  x.retried_plans = m.get<int>("retried_plans");
  x.retried_finished_share = m.get<double>("retried_finished_share");
  x.stuck = m.get<int>("stuck_actions");
  x.stuck_machine_share = m.get<double>("stuck_machine_share");
  if (x.retried_plans < 0) m.fail("retried_plans", "expected a count >= 0");
  if (!(x.retried_finished_share >= 0 && x.retried_finished_share <= 1))
    m.fail("retried_finished_share", "expected a share 0..1 (0.22 for 22 %)");
  if (x.stuck < 0) m.fail("stuck_actions", "expected a count >= 0");
  if (!(x.stuck_machine_share >= 0 && x.stuck_machine_share <= 1))
    m.fail("stuck_machine_share", "expected a share 0..1 (0.83 for 83 %)");
  m.finish();
}

std::string reference_monitoring_yaml(const Reference& r) {
  if (!r.monitoring.given) return "";
  char b[512];
  std::snprintf(b, sizeof b,
                "monitoring:                  # optional: plans with an action retry, stuck actions (paper section 7)\n"
                "  retried_plans: %d\n  retried_finished_share: %g\n  stuck_actions: %d\n  stuck_machine_share: %g\n",
                r.monitoring.retried_plans, r.monitoring.retried_finished_share, r.monitoring.stuck,
                r.monitoring.stuck_machine_share);
  return b;
}

}  // namespace rcll::bench

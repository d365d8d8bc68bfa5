#include "bench/failure_causes.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "bus/exit_codes.h"
#include "domain/field.h"

namespace rcll::bench {

namespace {
bool alnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }
bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

/// Where a name may begin: at the start or after a character that joins no name ('-' does:
/// WAIT-C-RS2-INPUT keeps its C).
bool name_starts(const std::string& s, std::size_t i) { return i == 0 || (!alnum(s[i - 1]) && s[i - 1] != '-'); }

/// The end of the number at i (digits with at most one inner '.'), or i when none starts there.
std::size_t number_end(const std::string& s, std::size_t i) {
  std::size_t j = i;
  bool dot = false;
  while (j < s.size() && (digit(s[j]) || (!dot && s[j] == '.' && j + 1 < s.size() && digit(s[j + 1])))) {
    dot |= s[j] == '.';
    ++j;
  }
  return j;
}
}  // namespace

std::string normalize_cause(const std::string& reason) {
  if (reason.empty()) return "(no reason given)";
  std::string out;
  const std::size_t n = reason.size();
  for (std::size_t i = 0; i < n;) {
    const char c = reason[i];
    if (name_starts(reason, i) && (c == 'C' || c == 'M') && i + 1 < n && reason[i + 1] == '-') {
      std::size_t j = i + 2;
      while (j < n && alnum(reason[j])) ++j;
      if (domain::is_machine_name(reason.substr(i, j - i))) {  // C-CS1 -> CS1
        out.append(reason, i + 2, j - i - 2);
        i = j;
        continue;
      }
    }
    if (name_starts(reason, i) && (reason.compare(i, 3, "WP-") == 0 || reason.compare(i, 3, "CC-") == 0)) {
      std::size_t j = i + 3;  // WP-C2-2bf0e6, WP-UNK-C-R1 -> WP
      while (j < n && (alnum(reason[j]) || reason[j] == '-')) ++j;
      out.append(reason, i, 2);
      i = j;
      continue;
    }
    const bool sign = c == '-' && i + 1 < n && digit(reason[i + 1]) && (i == 0 || !alnum(reason[i - 1]));
    if ((digit(c) && (i == 0 || !alnum(reason[i - 1]))) || sign) {
      const std::size_t j = number_end(reason, sign ? i + 1 : i);
      if (j < n && alnum(reason[j])) {  // digits that begin a name (2bf0e6): kept
        out.append(reason, i, j - i);
      } else {
        out += 'N';
      }
      i = j;
      continue;
    }
    out += c;
    ++i;
  }
  return out;
}

std::string pickup_param(const std::string& cls) {
  if (cls == "PRODUCE-C0" || cls == "MOUNT-FIRST-RING") return "bs";
  if (cls == "PRODUCE-CX") return "rs";
  if (cls == "MOUNT-NEXT-RING") return "prev-rs";
  if (cls == "DELIVER") return "mps";
  return "";
}

bool went_to(const GoalRecord& g, const std::string& machine, const std::vector<const ActionRecord*>& robot_actions) {
  const std::string wait = "WAIT-" + machine + "-";
  auto it = std::lower_bound(robot_actions.begin(), robot_actions.end(), g.start - 0.01,
                             [](const ActionRecord* a, double t) { return a->start < t; });
  for (; it != robot_actions.end() && (*it)->start <= g.end + 0.01; ++it) {
    if (!(*it)->params) continue;
    for (const char* key : {"m", "name", "point"}) {
      auto p = (*it)->params->find(key);
      if (p != (*it)->params->end() && (p->second == machine || p->second.compare(0, wait.size(), wait) == 0))
        return true;
    }
  }
  return false;
}

namespace {
/// The actions of each robot of a report, by start time (ties in the report's order).
std::map<std::string, std::vector<const ActionRecord*>> actions_by_robot(const Report& rep) {
  std::map<std::string, std::vector<const ActionRecord*>> by;
  for (const auto& a : rep.actions)
    if (a.robot) by[*a.robot].push_back(&a);
  for (auto& [robot, v] : by)
    std::stable_sort(v.begin(), v.end(), [](const ActionRecord* a, const ActionRecord* b) { return a->start < b->start; });
  return by;
}
}  // namespace

std::vector<ClassCauses> failure_causes(const std::vector<Report>& reports, const Reference* ref) {
  std::map<std::string, GoalTally> tally;
  std::map<std::string, std::pair<GoalTally, GoalTally>> split;  // fetched, held
  std::map<std::string, std::map<std::string, CauseRow>> by_cause;
  const std::vector<const ActionRecord*> none;
  for (const auto& rep : reports) {
    const auto by_robot = actions_by_robot(rep);
    for (const auto& g : rep.goals) {
      tally[g.cls].add(g);
      const std::string key = pickup_param(g.cls);
      if (!key.empty() && g.params && g.params->count(key) && g.robot) {
        auto r = by_robot.find(*g.robot);
        const bool fetched = went_to(g, g.params->at(key), r == by_robot.end() ? none : r->second);
        (fetched ? split[g.cls].first : split[g.cls].second).add(g);
      }
      if (g.outcome != domain::GoalOutcome::Failed) continue;
      const std::string cause = normalize_cause(g.reason.value_or(""));
      CauseRow& row = by_cause[g.cls][cause];
      row.cause = cause;
      ++row.goals;
      row.seconds += g.end - g.start;
    }
  }
  auto make = [&](const std::string& cls) {
    ClassCauses cc{cls, tally[cls], {}, split[cls].first, split[cls].second};
    for (const auto& [cause, row] : by_cause[cls]) cc.causes.push_back(row);
    std::stable_sort(cc.causes.begin(), cc.causes.end(),
                     [](const CauseRow& a, const CauseRow& b) { return a.goals > b.goals; });  // map order breaks ties
    return cc;
  };
  std::vector<ClassCauses> out;
  std::vector<std::string> done;
  if (ref)
    for (const auto& rc : ref->order) {
      const std::string cls = bench_class(rc);
      if (tally.count(cls) && tally[cls].failed > 0 && std::find(done.begin(), done.end(), cls) == done.end()) {
        out.push_back(make(cls));
        done.push_back(cls);
      }
    }
  std::vector<ClassCauses> rest;
  for (const auto& [cls, t] : tally)
    if (t.failed > 0 && std::find(done.begin(), done.end(), cls) == done.end()) rest.push_back(make(cls));
  std::stable_sort(rest.begin(), rest.end(),
                   [](const ClassCauses& a, const ClassCauses& b) { return a.tally.failed > b.tally.failed; });
  out.insert(out.end(), rest.begin(), rest.end());
  return out;
}

namespace {
/// The reference's mean time of a failed goal of bench class `cls`, or -1.
double reference_failed_time(const Reference& ref, const std::string& cls) {
  for (const auto& rc : ref.order) {
    if (bench_class(rc) != cls) continue;
    auto it = ref.goals.find(rc);
    if (it != ref.goals.end() && it->second.failed > 0) return it->second.mean_failed();
  }
  return -1;
}

/// The first `top` rows as they are, then the rest summed in one row "(K more causes)".
std::vector<CauseRow> fold_rows(const std::vector<CauseRow>& rows, int top) {
  std::vector<CauseRow> out;
  CauseRow rest;
  int more = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (static_cast<int>(k) < top) {
      out.push_back(rows[k]);
    } else {
      ++more;
      rest.goals += rows[k].goals;
      rest.seconds += rows[k].seconds;
    }
  }
  rest.cause = "(" + std::to_string(more) + " more cause" + (more > 1 ? "s" : "") + ")";
  if (more) out.push_back(rest);
  return out;
}

std::string cause_line(double share, int goals, double seconds, const std::string& what) {
  char b[512];
  std::snprintf(b, sizeof b, "  %5.2f  %5d  %6.1fs  %s\n", share, goals, goals ? seconds / goals : 0.0, what.c_str());
  return b;
}
}  // namespace

std::string format_failure_causes(const std::vector<ClassCauses>& classes, int runs, const Reference* ref, int top) {
  std::ostringstream os;
  char b[512];
  std::snprintf(b, sizeof b,
                "why goals failed, %d run(s) pooled: a failed goal's cause is its recorded reason (the failed action\n"
                "and its error, or why the goal was aborted), numbers as N, machines without their team prefix;\n"
                "share = of the class's finished and failed goals (the shares add up to its failure rate)\n",
                runs);
  os << b;
  if (classes.empty()) os << "\nno goal failed\n";
  for (const auto& cc : classes) {
    const GoalTally& t = cc.tally;
    std::snprintf(b, sizeof b, "\n%s: %d goals, %d failed (%.2f); a failed one took %.1f s on average", cc.cls.c_str(), t.n(),
                  t.failed, t.failure_rate(), t.mean_failed());
    os << b;
    const double rt = ref ? reference_failed_time(*ref, cc.cls) : -1;
    if (rt >= 0) {
      std::snprintf(b, sizeof b, " (%s: %.1f s)", ref->name.c_str(), rt);
      os << b;
    }
    if (const std::string key = pickup_param(cc.cls); !key.empty() && cc.fetched.n() + cc.held.n() > 0) {
      auto part = [&](const char* what, const GoalTally& p) {
        std::snprintf(b, sizeof b, "\n  %s: %d goals, %d failed (%.2f), a failed one %.1f s, a finished one %.1f s", what,
                      p.n(), p.failed, p.failure_rate(), p.mean_failed(), p.mean_finished());
        os << b;
      };
      part(("fetched its workpiece (went to its '" + key + "')").c_str(), cc.fetched);
      part("held it already (skipped the pick-up)", cc.held);
    }
    os << "\n  share  goals  t(fail)  cause\n";
    const int n = t.n();
    for (const CauseRow& r : fold_rows(cc.causes, top))
      os << cause_line(n ? static_cast<double>(r.goals) / n : 0.0, r.goals, r.seconds, r.cause);
  }
  return os.str();
}

namespace {
bool names_machine(const GoalRecord& g, const std::string& machine) {
  if (g.reason && g.reason->find(machine) != std::string::npos) return true;
  if (g.params)
    for (const auto& [key, value] : *g.params)
      if (value == machine) return true;
  return false;
}
}  // namespace

ResetCauses reset_causes(const std::vector<Report>& reports) {
  std::map<std::string, CauseRow> rows;
  ResetCauses out;
  for (const auto& rep : reports) {
    std::set<std::string> teams;
    for (const auto& g : rep.goals)
      if (const std::string t = robot_team(g); !t.empty()) teams.insert(t);
    out.team_games += static_cast<int>(teams.size());
    for (const auto& reset : rep.goals) {
      if (reset.cls != "RESET-MPS" ||
          (reset.outcome != domain::GoalOutcome::Completed && reset.outcome != domain::GoalOutcome::Failed))
        continue;
      ++out.resets;
      const std::string machine =
          reset.params && reset.params->count("m") ? reset.params->at("m") : std::string();
      const GoalRecord* why = nullptr;
      for (const auto& g : rep.goals) {
        if (g.outcome != domain::GoalOutcome::Failed || &g == &reset || robot_team(g) != robot_team(reset)) continue;
        if (g.end > reset.start + 0.01 || g.end < reset.start - kResetLookbackS) continue;
        if (machine.empty() || !names_machine(g, machine)) continue;
        if (!why || g.end >= why->end) why = &g;
      }
      const std::string cause = why ? why->cls + ": " + normalize_cause(why->reason.value_or("")) : kNoResetCause;
      CauseRow& row = rows[cause];
      row.cause = cause;
      ++row.goals;
      row.seconds += reset.end - reset.start;
    }
  }
  for (const auto& [cause, row] : rows) out.after.push_back(row);
  std::stable_sort(out.after.begin(), out.after.end(),
                   [](const CauseRow& a, const CauseRow& b) { return a.goals > b.goals; });  // map order breaks ties
  return out;
}

std::string format_reset_causes(const ResetCauses& rc, int runs, const Reference* ref, int top) {
  if (rc.resets == 0) return "";
  std::ostringstream os;
  char b[512];
  std::snprintf(b, sizeof b, "\nmachine resets (RESET-MPS): %d in %d run(s) of %d team-games, %.1f per team-game", rc.resets,
                runs, rc.team_games, rc.team_games ? static_cast<double>(rc.resets) / rc.team_games : 0.0);
  os << b;
  if (ref) {
    auto it = ref->goals.find("RESET-MPS");
    if (it != ref->goals.end() && it->second.n() > 0) {
      std::snprintf(b, sizeof b, " (%s: %d RESET-MPS goals in all)", ref->name.c_str(), it->second.n());
      os << b;
    }
  }
  os << "\n  what asked for them: the failed goal of the team on that machine that ended last in the "
     << static_cast<int>(kResetLookbackS) << " s before\n  share  resets  cause\n";
  for (const CauseRow& r : fold_rows(rc.after, top)) {
    std::snprintf(b, sizeof b, "  %5.2f  %6d  %s\n", static_cast<double>(r.goals) / rc.resets, r.goals, r.cause.c_str());
    os << b;
  }
  return os.str();
}

int report_causes(const std::vector<std::string>& dirs) {
  std::vector<Report> reports;
  std::vector<std::size_t> set_end;
  if (int rc = load_report_sets(dirs, reports, set_end); rc != kExitOk) return rc;
  const int runs = static_cast<int>(reports.size());
  std::fputs((format_failure_causes(failure_causes(reports), runs) + format_reset_causes(reset_causes(reports), runs)).c_str(),
             stdout);
  return kExitOk;
}

}  // namespace rcll::bench

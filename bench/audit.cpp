#include "bench/audit.h"

#include <algorithm>

#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "bench/report.h"
#include "bus/channels.h"
#include "bus/log_reader.h"
#include "rcll/game_state_t.hpp"
#include "rcll/mutex_t.hpp"
#include "rcll/workpiece_t.hpp"
#include "rcll/world_state_t.hpp"

namespace rcll::bench {
using nlohmann::json;

std::string Audit::summary() const {
  std::string s;
  for (std::size_t i = 0; i < broken.size() && i < 3; ++i) s += (i ? "; " : "") + broken[i];
  if (broken.size() > 3) s += "; and " + std::to_string(broken.size() - 3) + " more (report.json: audit.broken)";
  return s;
}

namespace {

const char* place_name(int at) {
  switch (at) {
    case rcll::workpiece_t::AT_MACHINE: return "machine";
    case rcll::workpiece_t::AT_SHELF: return "shelf";
    case rcll::workpiece_t::AT_SLIDE: return "slide";
    case rcll::workpiece_t::AT_GRIPPER: return "gripper";
    case rcll::workpiece_t::AT_FLOOR: return "lost";
    case rcll::workpiece_t::AT_DISCARDED: return "discarded";
    case rcll::workpiece_t::AT_DELIVERED: return "delivered";
    default: return "nowhere";
  }
}

std::string robot_label(int team, int robot) { return std::string(team == 0 ? "C" : "M") + "-R" + std::to_string(robot); }

// --- mutex votes ------------------------------------------------------------------------
struct Promise {
  int owner = 0;
  int64_t echoed_id = 0;  // request id the vote answers (self vote: the session's REQUEST id)
  double start = 0, renewed = 0, end = 1e300;  // end: the owner's RELEASE
};

struct VoteAudit {
  double max_age_s = 30;
  // (team, mutex, voter) -> current promise
  std::map<std::tuple<int, std::string, int>, Promise> promises;
  std::map<std::tuple<int, int>, double> killed_at, rejoin_until;  // (team, robot)
  // (team, mutex, owner) -> highest request id of the owner's RELEASEs so far: a vote given
  // later for an older request is freed by it as soon as the voter reads it
  std::map<std::tuple<int, std::string, int>, int64_t> released;
  // (team, mutex, requester) -> start time of its current session (a REQUEST's time field)
  std::map<std::tuple<int, std::string, int>, double> session_start;
  std::vector<std::string> broken;
  int64_t grants = 0, sessions = 0;
  std::set<std::string> names;

  bool active(const Promise& p, double t) const { return t < p.end && t < p.renewed + max_age_s; }

  void take(int team, const std::string& name, int voter, int owner, int64_t id, double t, bool renew_only) {
    auto key = std::make_tuple(team, name, voter);
    auto it = promises.find(key);
    auto rel = released.find(std::make_tuple(team, name, owner));
    const bool stale = rel != released.end() && rel->second > id;  // already released: freed on arrival
    if (it != promises.end() && active(it->second, t)) {
      if (it->second.owner == owner) {
        it->second.renewed = t;
        it->second.echoed_id = std::max(it->second.echoed_id, id);
        if (stale) it->second.end = std::min(it->second.end, t);
        return;
      }
      if (broken.size() < 20)
        broken.push_back("mutex " + name + ": " + robot_label(team, voter) + " gave its vote to " +
                         robot_label(team, owner) + " at " + json(t).dump() + " s while it was promised to " +
                         robot_label(team, it->second.owner) + " (two holders possible)");
      else if (broken.size() == 20)
        broken.push_back("(further mutex conflicts not listed)");
    }
    if (renew_only) return;
    Promise p;
    p.owner = owner;
    p.echoed_id = id;
    p.start = p.renewed = t;
    if (stale) p.end = t;
    promises[key] = p;
  }

  void on(const rcll::mutex_t& m, double t) {
    const int team = m.team;
    names.insert(m.name);
    switch (m.kind) {
      case rcll::mutex_t::GRANT:
        ++grants;
        take(team, m.name, m.sender, m.owner, m.request_id, t, false);
        break;
      case rcll::mutex_t::REQUEST: {
        if (m.owner != m.sender) break;
        auto key = std::make_tuple(team, m.name, m.sender);
        // sent before a RELEASE of its sender that the log shows first (a delayed message): its
        // session is over, it is no vote
        if (auto rel = released.find(key); rel != released.end() && rel->second > m.request_id) break;
        // A REQUEST carries its session's start time: a resend (the same session, not released
        // since) keeps the session's vote as it is, wherever the voter has given it meanwhile.
        auto [st, fresh] = session_start.try_emplace(key, m.time);
        if (!fresh && st->second == m.time) break;
        st->second = m.time;
        // A session a rejoining agent began inside its quiet time has no vote of its own, also
        // when it is resent after that time (the agent votes for itself only when it begins one).
        auto rj = rejoin_until.find({team, m.sender});
        if (rj != rejoin_until.end() && m.time < rj->second) break;
        auto it = promises.find(key);
        if (it != promises.end() && it->second.owner == m.sender && active(it->second, t)) break;
        ++sessions;
        take(team, m.name, m.sender, m.sender, m.request_id, t, false);
        break;
      }
      case rcll::mutex_t::RENEW: {
        auto key = std::make_tuple(team, m.name, m.sender);
        auto it = promises.find(key);
        if (it != promises.end() && it->second.owner == m.sender && active(it->second, t)) it->second.renewed = t;
        break;
      }
      case rcll::mutex_t::RELEASE: {
        if (m.owner != m.sender) break;
        session_start.erase(std::make_tuple(team, m.name, m.sender));  // its session has ended
        {
          int64_t& r = released[std::make_tuple(team, m.name, m.sender)];
          r = std::max(r, m.request_id);
        }
        // frees every vote promised to the sender for a request older than this release
        for (auto& [key, p] : promises)
          if (std::get<0>(key) == team && std::get<1>(key) == m.name && p.owner == m.sender && m.request_id > p.echoed_id)
            p.end = std::min(p.end, std::max(p.start, t));
        break;
      }
      default:
        break;
    }
  }

  void kill(int team, int robot, double t, double restart_t) {
    for (auto& [key, p] : promises)
      if (std::get<0>(key) == team && (std::get<2>(key) == robot || p.owner == robot)) p.end = std::min(p.end, t);
    for (auto it = session_start.begin(); it != session_start.end();)
      it = std::get<0>(it->first) == team && std::get<2>(it->first) == robot ? session_start.erase(it) : std::next(it);
    killed_at[{team, robot}] = t;
    if (restart_t >= 0) rejoin_until[{team, robot}] = restart_t + max_age_s + 1.0;
  }
};

// A scheduled outage of an agent (scenario restarts): its votes end when it is killed.
struct Outage {
  int team, robot;
  double kill_s, restart_s;
  bool done = false;
};

}  // namespace

// What the audit needs from the game log, read in the one pass.
struct AuditLog {
  std::map<int, rcll::workpiece_t> first_seen;  // every workpiece ever in a WORLD_STATE
  rcll::world_state_t last_ws;
  bool have_ws = false;
  rcll::game_state_t last_gs;
  bool have_gs = false;
  VoteAudit votes;
  bool coord_locks = true;
  uint64_t decode_failures = 0;
  std::vector<Outage> outages;
  rcll::world_state_t ws;  // decoding buffers
  rcll::mutex_t mx;
};

AuditCollector::AuditCollector(const domain::Scenario& s) : L_(std::make_unique<AuditLog>()) {
  try {
    L_->coord_locks = !s.section(s.agent, "agent").get<bool>("peer_locks", false);
  } catch (const domain::InputError&) {  // validated before the game; keep the default
  }
  for (const auto& r : s.restarts) {
    int id = domain::node_id_from_name(r.node);
    if (id < 2) continue;
    L_->outages.push_back({id <= 4 ? 0 : 1, id <= 4 ? id - 1 : id - 4, r.kill_at_s,
                           r.restart_after_s < 0 ? -1.0 : r.kill_at_s + r.restart_after_s});
  }
}

AuditCollector::~AuditCollector() = default;

void AuditCollector::on_event(const bus::LogEvent& ev) {
  AuditLog& L = *L_;
  const double t = ev.timestamp_us / 1e6;
  for (auto& o : L.outages)
    if (!o.done && t >= o.kill_s) {
      L.votes.kill(o.team, o.robot, o.kill_s, o.restart_s);
      o.done = true;
    }
  if (bus::channel::kWorldState.is(ev.channel)) {
    if (!bus::decode_message(L.ws, ev.data)) {
      ++L.decode_failures;
      return;
    }
    for (const auto& w : L.ws.workpieces) L.first_seen.emplace(w.id, w);
    L.last_ws = L.ws;
    L.have_ws = true;
  } else if (bus::channel::kGameState.is(ev.channel)) {
    if (bus::decode_message(L.last_gs, ev.data)) L.have_gs = true;
    else ++L.decode_failures;
  } else if (L.coord_locks && bus::channel::kMutex.is_any(ev.channel)) {
    if (bus::decode_message(L.mx, ev.data)) L.votes.on(L.mx, t);
    else ++L.decode_failures;
  }
}

namespace {
// Workpieces: each made once, in one place at the end, consistent with grippers and deliveries.
void audit_workpieces(const AuditLog& L, const Report& report, Audit& a) {
  json wp = json::object();
  std::map<std::string, int> places;
  json lost = json::array();
  if (L.have_ws) {
    std::map<int, const rcll::workpiece_t*> final_by_id;
    for (const auto& w : L.last_ws.workpieces)
      if (!final_by_id.emplace(w.id, &w).second)
        a.broken.push_back("workpiece " + std::to_string(w.id) + " is in two places at the end");
    std::map<int, const FaultRecord*> drop_fault;  // workpiece -> the fault that dropped it
    for (const auto& f : report.faults)  // a drop, or a slide put that missed the slide (sim/profile.h)
      if ((f.effect == "drop" || (f.effect == "misalign" && f.kind == "slide_put")) && f.workpiece)
        drop_fault[*f.workpiece] = &f;
    std::map<std::string, int> holding;  // robot label -> workpiece held
    for (const auto& r : L.last_ws.robots)
      if (r.holding) holding[robot_label(r.team, r.robot)] = r.holding;
    std::map<std::tuple<std::string, int, int>, int> position;  // (holder, at, slot) -> id
    for (const auto& [id, w0] : L.first_seen) {
      auto it = final_by_id.find(id);
      if (it == final_by_id.end()) {
        a.broken.push_back("workpiece " + std::to_string(id) + " vanished (made, then missing from the sim's final state)");
        continue;
      }
      const rcll::workpiece_t& w = *it->second;
      const std::string place = place_name(w.at);
      ++places[place];
      if (place == "nowhere") a.broken.push_back("workpiece " + std::to_string(id) + " is nowhere (at=" + std::to_string(w.at) + ")");
      if (w.at == rcll::workpiece_t::AT_GRIPPER) {
        auto h = holding.find(w.holder);
        if (h == holding.end() || h->second != id)
          a.broken.push_back("workpiece " + std::to_string(id) + " is in the gripper of " + w.holder +
                             ", which holds " + (h == holding.end() ? std::string("nothing") : std::to_string(h->second)));
      }
      if (w.at == rcll::workpiece_t::AT_MACHINE || w.at == rcll::workpiece_t::AT_SHELF) {
        auto key = std::make_tuple(w.holder, static_cast<int>(w.at), static_cast<int>(w.slot));
        auto [pit, fresh] = position.emplace(key, id);
        if (!fresh)
          a.broken.push_back("workpieces " + std::to_string(pit->second) + " and " + std::to_string(id) + " share " +
                             w.holder + " " + (w.at == rcll::workpiece_t::AT_SHELF ? "shelf slot " : "position ") +
                             std::to_string(w.slot));
      }
      if (w.at == rcll::workpiece_t::AT_FLOOR) {
        auto f = drop_fault.find(id);
        if (f == drop_fault.end())
          a.broken.push_back("workpiece " + std::to_string(id) + " lies on the floor without a fault that dropped it");
        else
          lost.push_back({{"workpiece", id}, {"cause", to_json(*f->second)}});
      }
    }
    for (const auto& [robot, id] : holding) {
      auto it = final_by_id.find(id);
      if (it == final_by_id.end() || it->second->at != rcll::workpiece_t::AT_GRIPPER || it->second->holder != robot)
        a.broken.push_back(robot + " holds workpiece " + std::to_string(id) + ", which is not in its gripper");
    }
    for (const auto& d : report.deliveries) {
      const int id = d.workpiece;
      if (id <= 0) continue;
      auto it = final_by_id.find(id);
      if (it == final_by_id.end() || it->second->at != rcll::workpiece_t::AT_DELIVERED)
        a.broken.push_back("the refbox recorded delivery of workpiece " + std::to_string(id) + ", which the sim has " +
                           (it == final_by_id.end() ? "never made" : place_name(it->second->at)));
    }
  }
  wp["made"] = L.first_seen.size();
  wp["places"] = places;
  wp["lost"] = lost;
  a.details["workpieces"] = wp;
}

// Score: the awards add up to the refbox's phase totals and the final score.
void audit_score(const AuditLog& L, const Report& report, Audit& a) {
  json score = json::object();
  std::map<std::string, std::map<std::string, long long>> awards;  // team -> phase -> sum
  for (const auto& p : report.points) awards[p.team][p.phase.value_or("?")] += p.points;
  std::map<std::string, const PhaseTotal*> totals;
  for (const auto& t : report.phase_totals) totals[t.team] = &t;
  for (const char* team : {"CYAN", "MAGENTA"}) {
    long long floored = 0;
    json per_phase = json::object();
    for (const auto& [phase, sum] : awards[team]) {
      per_phase[phase] = sum;
      floored += std::max(0LL, sum);
    }
    const long long final_score = !L.have_gs ? -1 : std::string(team) == "CYAN" ? L.last_gs.points_cyan : L.last_gs.points_magenta;
    score[team] = {{"awards_per_phase", per_phase}, {"sum_floored", floored}, {"final", final_score}};
    if (L.have_gs && floored != final_score)
      a.broken.push_back(std::string("score of ") + team + ": the awards add up to " + std::to_string(floored) +
                         " but the final score is " + std::to_string(final_score));
    auto tt = totals.find(team);
    if (tt != totals.end()) {
      for (const auto& [phase, total] : tt->second->phases) {
        long long want = awards[team].count(phase) ? awards[team][phase] : 0;
        if (total != want)
          a.broken.push_back(std::string("score of ") + team + ": the refbox's total for " + phase + " is " +
                             std::to_string(total) + " but its awards add up to " + std::to_string(want));
      }
      if (L.have_gs && tt->second->total != final_score)
        a.broken.push_back(std::string("score of ") + team + ": phase_totals.total " + std::to_string(tt->second->total) +
                           " differs from the final score " + std::to_string(final_score));
    }
    if (!L.have_gs) a.broken.push_back("game log: no GAME_STATE (no final score to audit)");
    if (!L.have_gs) break;
  }
  a.details["score"] = score;
}

// Mutexes: no two agents ever hold one at once.
void audit_mutexes(const AuditLog& L, Audit& a) {
  json mx = json::object();
  if (!L.coord_locks) {
    mx["checked"] = false;
    mx["why"] = "agent.peer_locks: the built-in DENY-based locks send no L.votes to audit";
  } else {
    mx["checked"] = true;
    mx["mutexes"] = L.votes.names.size();
    mx["sessions"] = L.votes.sessions;
    mx["grants"] = L.votes.grants;
    mx["conflicts"] = L.votes.broken;
    for (const auto& b : L.votes.broken) a.broken.push_back(b);
  }
  a.details["mutexes"] = mx;
}
}  // namespace

Audit AuditCollector::finish(const Report& report, const std::string& log_problem) {
  const AuditLog& L = *L_;
  Audit a;
  if (!log_problem.empty()) a.broken.push_back("game log: " + log_problem);
  if (L.decode_failures) a.broken.push_back("game log: " + std::to_string(L.decode_failures) + " messages that do not decode");
  if (!L.have_ws) a.broken.push_back("game log: no WORLD_STATE (no ground truth to audit)");
  if (!report.rejected_records.empty())
    a.broken.push_back("game log: " + std::to_string(report.rejected_records.size()) +
                       " REPORT records that do not fit the report schema (report.json: rejected_records)");
  audit_workpieces(L, report, a);
  audit_score(L, report, a);
  audit_mutexes(L, a);
  return a;
}

Audit audit_game(const domain::Scenario& s, const std::string& log_path, const Report& report) {
  AuditCollector c(s);
  const std::string problem = scan_game_log(log_path, [&](const bus::LogEvent& ev) { c.on_event(ev); });
  return c.finish(report, problem);
}

std::vector<std::string> check_expectations(const domain::Expectations& e, const Report& report) {
  std::vector<std::string> out;
  const char* teams[2] = {"cyan", "magenta"};
  const char* upper[2] = {"CYAN", "MAGENTA"};
  for (int t = 0; t < 2; ++t) {
    const int score = t == 0 ? report.score.cyan : report.score.magenta;
    if (e.min_score[t] >= 0 && score < e.min_score[t])
      out.push_back(std::string("expect.min_score.") + teams[t] + ": " + std::to_string(score) + " < " + std::to_string(e.min_score[t]));
    if (e.max_score[t] >= 0 && score > e.max_score[t])
      out.push_back(std::string("expect.max_score.") + teams[t] + ": " + std::to_string(score) + " > " + std::to_string(e.max_score[t]));
    if (e.min_deliveries[t] >= 0) {
      const auto n = std::count_if(report.deliveries.begin(), report.deliveries.end(),
                                   [&](const DeliveryRecord& d) { return d.team == upper[t]; });
      if (n < e.min_deliveries[t])
        out.push_back(std::string("expect.min_deliveries.") + teams[t] + ": " + std::to_string(n) + " < " +
                      std::to_string(e.min_deliveries[t]));
    }
  }
  return out;
}

}  // namespace rcll::bench

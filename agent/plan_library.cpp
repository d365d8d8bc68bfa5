#include "agent/plan_library.h"

#include <rcll/skill_command_t.hpp>

#include <algorithm>

#include "agent/action.h"
#include "agent/exec_config.h"
#include "agent/exec_state.h"

namespace rcll::agent {

namespace {

struct Seq {
  std::vector<Action> v;
  Seq& a(const std::string& name, Params p) {
    Action x;
    x.name = name;
    x.params = std::move(p);
    v.push_back(std::move(x));
    return *this;
  }
  // S(m, s): go-wait W(m,s); location-lock m s; move W(m,s) -> m s
  Seq& S(const std::string& m, const std::string& side) {
    a("go-wait", {{"point", "WAIT-" + m + "-" + side}});
    a("location-lock", {{"m", m}, {"side", side}});
    return a("move", {{"m", m}, {"side", side}, {"from", "WAIT-" + m + "-" + side}});
  }
  // L: location-unlock m s; go-wait to the next waiting point
  Seq& L(const std::string& m, const std::string& side, const std::string& next = "") {
    a("location-unlock", {{"m", m}, {"side", side}});
    return a("go-wait", {{"point", next.empty() ? "WAIT-" + m + "-" + side : next}});
  }
  // GB: S(BS,side); lock BS; prepare-bs; bs-dispense; wp-get; unlock BS; L
  Seq& GB(const std::string& bs, const std::string& side, const std::string& color, const std::string& wp,
          const std::string& next) {
    S(bs, side);
    a("lock", {{"name", bs}});
    a("prepare-bs", {{"m", bs}, {"side", side}, {"color", color}});
    a("bs-dispense", {{"m", bs}, {"side", side}, {"wp", wp}, {"color", color}});
    a("wp-get", {{"m", bs}, {"side", side}, {"wp", wp}});
    a("unlock", {{"name", bs}});
    return L(bs, side, next);
  }
};

std::string P(const Goal& g, const char* k) {
  auto it = g.params.find(k);
  return it == g.params.end() ? "" : it->second;
}
std::string W(const std::string& m, const std::string& side) { return "WAIT-" + m + "-" + side; }

using PlanBody = std::function<void(const Goal&, const Ctx&, Seq&)>;

void add(std::map<std::string, PlanEntry>& r, const char* cls, const char* doc, PlanBody f) {
  r[cls] = PlanEntry{cls, doc, [f](const Goal& g, const Ctx& c) {
                       Seq s;
                       f(g, c, s);
                       return s.v;
                     }};
}

// Roots' leaves and maintenance: entering the field, exploring, beacons, locks, spawning,
// shelves, the machines' processes and resets.
void add_maintenance_plans(std::map<std::string, PlanEntry>& r) {
  add(r, "ENTER-FIELD", "wait (R-n: (n-1)*10 s); enter-field", [](const Goal& g, const Ctx& c, Seq& s) {
    const double delay = (c.cfg.robot - 1) * c.cfg.enter_field_delay_s;
    if (delay > 0) s.a("wait", {{"duration", std::to_string(delay)}});
    s.a("enter-field", {{"r", c.robot()}});
  });
  add(r, "EXPLORATION", "explore-zone over the robot's look-outs (exploration_zones())", [](const Goal&, const Ctx& c, Seq& s) {
    for (const auto& z : exploration_zones(c.cfg.team, c.cfg.robot, c.cfg.team_size)) s.a("explore-zone", {{"zone", z}});
  });
  add(r, "SEND-BEACON", "send-beacon", [](const Goal&, const Ctx&, Seq& s) { s.a("send-beacon", {}); });
  add(r, "EXPIRE-LOCKS", "expire-locks", [](const Goal&, const Ctx&, Seq& s) { s.a("expire-locks", {}); });
  add(r, "SPAWN-WP", "spawn-wp", [](const Goal& g, const Ctx&, Seq& s) {
    s.a("spawn-wp", {{"wp", P(g, "wp")}, {"robot", P(g, "robot")}});
  });
  add(r, "REFILL-SHELF", "lock m; refill-shelf; unlock m", [](const Goal& g, const Ctx&, Seq& s) {
    s.a("lock", {{"name", P(g, "mps")}}).a("refill-shelf", {{"m", P(g, "mps")}}).a("unlock", {{"name", P(g, "mps")}});
  });
  add(r, "PROCESS-MPS", "lock m; prepare-cs|prepare-rs; cs-mount-cap|cs-retrieve-cap|rs-mount-ring; unlock m",
      [](const Goal& g, const Ctx&, Seq& s) {
        const std::string m = P(g, "m"), op = P(g, "op");
        s.a("lock", {{"name", m}});
        if (op == "MOUNT_CAP" || op == "RETRIEVE_CAP") {
          s.a("prepare-cs", {{"m", m}, {"op", op}});
          s.a(op == "MOUNT_CAP" ? "cs-mount-cap" : "cs-retrieve-cap", {{"m", m}, {"wp", P(g, "wp")}, {"color", P(g, "color")}});
        } else {
          s.a("prepare-rs", {{"m", m}, {"color", P(g, "color")}});
          s.a("rs-mount-ring", {{"m", m}, {"wp", P(g, "wp")}, {"color", P(g, "color")}, {"ring-pos", P(g, "ring-pos")},
                                {"cost", P(g, "cost")}});
        }
        s.a("unlock", {{"name", m}});
      });
  add(r, "RESET-MPS", "reset-mps", [](const Goal& g, const Ctx&, Seq& s) { s.a("reset-mps", {{"m", P(g, "m")}}); });
}

// The production tree's leaves that make and deliver products.
void add_production_plans(std::map<std::string, PlanEntry>& r) {
  add(r, "CLEAR-MPS", "S(m side); wp-get; L", [](const Goal& g, const Ctx&, Seq& s) {
    const std::string m = P(g, "mps"), side = P(g, "side");
    s.S(m, side).a("wp-get", {{"m", m}, {"side", side}, {"wp", P(g, "wp")}}).L(m, side);
  });
  add(r, "DELIVER",
      "(if not holding: S(mps OUTPUT); lock; wp-get; unlock; L); S(DS INPUT); lock DS; wp-put; prepare-ds; "
      "fulfill-order; unlock; L",
      [](const Goal& g, const Ctx& c, Seq& s) {
        const std::string m = P(g, "mps"), ds = P(g, "ds"), wp = P(g, "wp");
        if (!m.empty() && c.held() != wp) {
          s.S(m, "OUTPUT").a("lock", {{"name", m}}).a("wp-get", {{"m", m}, {"side", "OUTPUT"}, {"wp", wp}});
          s.a("unlock", {{"name", m}}).L(m, "OUTPUT", W(ds, "INPUT"));
        }
        s.S(ds, "INPUT").a("lock", {{"name", ds}}).a("wp-put", {{"m", ds}, {"wp", wp}});
        s.a("prepare-ds", {{"m", ds}, {"order", P(g, "order")}});
        const std::string rings = P(g, "ring-colors");
        const std::string cx = std::to_string(rings.empty() || rings == "0" ? 0 : rings.size());
        s.a("fulfill-order", {{"m", ds}, {"order", P(g, "order")}, {"wp", wp}, {"complexity", cx}});
        s.a("unlock", {{"name", ds}}).L(ds, "INPUT");
      });
  add(r, "PRODUCE-C0", "(if not holding: GB); S(CS INPUT); wp-put; request-cs-mount-cap; L",
      [](const Goal& g, const Ctx& c, Seq& s) {
        const std::string cs = P(g, "mps"), wp = P(g, "wp");
        if (c.held() != wp) s.GB(P(g, "bs"), P(g, "bs-side"), P(g, "bs-color"), wp, W(cs, "INPUT"));
        s.S(cs, "INPUT").a("wp-put", {{"m", cs}, {"wp", wp}});
        s.a("request-cs-mount-cap", {{"m", cs}, {"wp", wp}, {"color", P(g, "cs-color")}}).L(cs, "INPUT");
      });
  add(r, "MOUNT-FIRST-RING", "(if not holding: GB); S(RS INPUT); wp-put; request-rs-mount-ring ONE; L",
      [](const Goal& g, const Ctx& c, Seq& s) {
        const std::string rs = P(g, "mps"), wp = P(g, "wp");
        if (c.held() != wp) s.GB(P(g, "bs"), P(g, "bs-side"), P(g, "bs-color"), wp, W(rs, "INPUT"));
        s.S(rs, "INPUT").a("wp-put", {{"m", rs}, {"wp", wp}});
        s.a("request-rs-mount-ring", {{"m", rs}, {"wp", wp}, {"color", P(g, "ring-color")}, {"ring-pos", "1"},
                                      {"cost", P(g, "rs-req")}});
        s.L(rs, "INPUT");
      });
  add(r, "MOUNT-NEXT-RING", "(if not holding: S(prev OUTPUT); wp-get; L); S(RS INPUT); wp-put; request-rs-mount-ring; L",
      [](const Goal& g, const Ctx& c, Seq& s) {
        const std::string rs = P(g, "mps"), wp = P(g, "wp"), prev = P(g, "prev-rs");
        if (!prev.empty() && c.held() != wp)
          s.S(prev, "OUTPUT").a("wp-get", {{"m", prev}, {"side", "OUTPUT"}, {"wp", wp}}).L(prev, "OUTPUT", W(rs, "INPUT"));
        s.S(rs, "INPUT").a("wp-put", {{"m", rs}, {"wp", wp}});
        s.a("request-rs-mount-ring", {{"m", rs}, {"wp", wp}, {"color", P(g, "ring-color")}, {"ring-pos", P(g, "ring-pos")},
                                      {"cost", P(g, "rs-req")}});
        s.L(rs, "INPUT");
      });
  add(r, "PRODUCE-CX", "(if not holding: S(RS OUTPUT); lock; wp-get; unlock; L); S(CS INPUT); wp-put; request-cs-mount-cap; L",
      [](const Goal& g, const Ctx& c, Seq& s) {
        const std::string cs = P(g, "mps"), wp = P(g, "wp"), rs = P(g, "rs");
        if (!rs.empty() && c.held() != wp) {
          s.S(rs, "OUTPUT").a("lock", {{"name", rs}}).a("wp-get", {{"m", rs}, {"side", "OUTPUT"}, {"wp", wp}});
          s.a("unlock", {{"name", rs}}).L(rs, "OUTPUT", W(cs, "INPUT"));
        }
        s.S(cs, "INPUT").a("wp-put", {{"m", cs}, {"wp", wp}});
        s.a("request-cs-mount-cap", {{"m", cs}, {"wp", wp}, {"color", P(g, "cs-color")}}).L(cs, "INPUT");
      });
}

// The production tree's leaves that prepare resources, wait or idle.
void add_resource_plans(std::map<std::string, PlanEntry>& r) {
  add(r, "FILL-CAP", "S(CS INPUT); (if not holding: wp-get-shelf); wp-put; request-cs-retrieve-cap; L",
      [](const Goal& g, const Ctx& c, Seq& s) {
    const std::string cs = P(g, "mps"), cc = P(g, "cc");
    s.S(cs, "INPUT");
    if (c.held() != cc) s.a("wp-get-shelf", {{"m", cs}, {"slot", P(g, "slot")}, {"wp", cc}, {"color", P(g, "cap-color")}});
    s.a("wp-put", {{"m", cs}, {"wp", cc}});
    s.a("request-cs-retrieve-cap", {{"m", cs}, {"wp", cc}, {"color", P(g, "cap-color")}}).L(cs, "INPUT");
  });
  add(r, "WAIT-FOR-MPS-PROCESS", "wait 5 s at pos, else go-wait pos", [](const Goal& g, const Ctx& c, Seq& s) {
    if (c.stands_at(P(g, "pos"))) s.a("wait", {{"duration", "5"}});
    else s.a("go-wait", {{"point", P(g, "pos")}});
  });
  add(r, "GET-BASE-TO-FILL-RS", "GB (the robot keeps the base)", [](const Goal& g, const Ctx&, Seq& s) {
    s.GB(P(g, "bs"), P(g, "bs-side"), P(g, "bs-color"), P(g, "wp"), "");
  });
  add(r, "GET-SHELF-TO-FILL-RS", "S(CS INPUT); wp-get-shelf; L", [](const Goal& g, const Ctx&, Seq& s) {
    const std::string cs = P(g, "mps");
    s.S(cs, "INPUT").a("wp-get-shelf", {{"m", cs}, {"slot", P(g, "slot")}, {"wp", P(g, "cc")}, {"color", P(g, "cap-color")}});
    s.L(cs, "INPUT");
  });
  add(r, "FILL-RS", "S(RS INPUT); wp-put-slide-cc; L", [](const Goal& g, const Ctx&, Seq& s) {
    const std::string rs = P(g, "mps");
    s.S(rs, "INPUT").a("wp-put-slide-cc", {{"m", rs}, {"wp", P(g, "wp")}}).L(rs, "INPUT");
  });
  add(r, "DISCARD-UNKNOWN", "wp-discard", [](const Goal& g, const Ctx&, Seq& s) { s.a("wp-discard", {{"wp", P(g, "wp")}}); });
  add(r, "WAIT", "wait 5 s", [](const Goal&, const Ctx&, Seq& s) { s.a("wait", {{"duration", "5"}}); });
  add(r, "GO-WAIT", "go-wait point", [](const Goal& g, const Ctx&, Seq& s) { s.a("go-wait", {{"point", P(g, "point")}}); });
}

std::map<std::string, PlanEntry> build() {
  std::map<std::string, PlanEntry> r;
  add_maintenance_plans(r);
  add_production_plans(r);
  add_resource_plans(r);
  return r;
}

}  // namespace

std::vector<std::string> exploration_zones(domain::Team team, int robot, int team_size) {
  // 24 look-outs 2 m / 2-3 m apart: zone centres x = +-0.5, 2.5, 4.5, 6.5 and y = 1.5, 4.5, 6.5,
  // so every point of the field is within 1.8 m of one (EXPLORE sees 2 m); snake order
  std::vector<std::string> all;
  const int cols[8][2] = {{'C', 7}, {'C', 5}, {'C', 3}, {'C', 1}, {'M', 1}, {'M', 3}, {'M', 5}, {'M', 7}};
  for (int k = 0; k < 8; ++k) {
    const int c = team == domain::Team::Cyan ? k : 7 - k;  // start on the own half (insertion side)
    std::vector<int> rows{2, 5, 7};
    if (k % 2) std::reverse(rows.begin(), rows.end());
    for (int y : rows)
      all.push_back(std::string(1, static_cast<char>(cols[c][0])) + "_Z" + std::to_string(cols[c][1]) + std::to_string(y));
  }
  const int n = std::max(1, team_size), r = std::clamp(robot, 1, n);
  const std::size_t from = all.size() * static_cast<std::size_t>(r - 1) / static_cast<std::size_t>(n);
  const std::size_t to = all.size() * static_cast<std::size_t>(r) / static_cast<std::size_t>(n);
  return std::vector<std::string>(all.begin() + static_cast<long>(from), all.begin() + static_cast<long>(to));
}

std::string pddl_operator(const std::string& action, const Params& params) {
  auto get = [&](const char* k, const char* def) {
    auto it = params.find(k);
    return it == params.end() || it->second.empty() ? std::string(def) : it->second;
  };
  if (action == "rs-mount-ring") return "rs-mount-ring" + get("ring-pos", "1");
  if (action == "fulfill-order") return "fulfill-order-c" + get("complexity", "0");
  return action;
}

const std::map<std::string, PlanEntry>& plan_library() {
  static const std::map<std::string, PlanEntry> lib = build();
  return lib;
}

std::vector<Action> expand_plan(const Goal& g, const Ctx& c) {
  auto it = plan_library().find(g.cls);
  if (it == plan_library().end()) return {};
  std::vector<Action> v = it->second.expand(g, c);
  for (std::size_t i = 0; i < v.size(); ++i) v[i].id = static_cast<int>(i) + 1;
  return v;
}

}  // namespace rcll::agent

#include "render/scene.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

#include <rcll/machine_info_t.hpp>
#include <rcll/order_info_t.hpp>
#include <rcll/prepare_machine_t.hpp>
#include <rcll/report_event_t.hpp>
#include <rcll/robot_info_t.hpp>

#include "bus/channels.h"
#include "domain/field.h"
#include "domain/report_records.h"

namespace rcll::render {
namespace {

template <class T>
void decode_or_throw(T& m, const LogRecord& r, const std::string& file) {
  if (m.decode(r.data.data(), 0, int(r.data.size())) != int(r.data.size()))
    throw LogError(file, r.offset, "message on " + r.channel + " does not decode as rcll." + T::getTypeName());
}

const char* ring_name(int c) {
  switch (c) {
    case 1: return "BLUE";
    case 2: return "GREEN";
    case 3: return "ORANGE";
    case 4: return "YELLOW";
    default: return "?";
  }
}
const char* base_name(int c) {
  switch (c) {
    case 1: return "RED";
    case 2: return "BLACK";
    case 3: return "SILVER";
    case 4: return "CLEAR";
    default: return "?";
  }
}

std::string mmss(double t) {
  const int s = int(std::floor(std::max(0.0, t)));
  char b[16];
  std::snprintf(b, sizeof b, "%02d:%02d", s / 60, s % 60);
  return b;
}

constexpr Rgb kTickerText{40, 40, 44};
constexpr Rgb kTickerBad{200, 30, 30};
constexpr Rgb kTickerGood{20, 130, 50};
constexpr Rgb kTickerWarn{190, 110, 0};

std::string str(const nlohmann::json& j, const char* k) {
  return j.contains(k) && j[k].is_string() ? j[k].get<std::string>() : std::string();
}

// A ticker line from one of the typed REPORT records (domain/report_records.h); false if the
// section is not one of them or the record does not fit its description (no line for it).
bool typed_ticker_line(const std::string& section, const nlohmann::json& j, TickerLine& out) try {
  using namespace domain;
  if (section == "points") {
    const auto p = record_from_json<PointAward>(j, section);
    const int pts = int(p.points);
    std::string what = p.kind;
    if (!str(p.extra, "machine").empty()) what += " " + str(p.extra, "machine");
    if (p.extra.contains("order"))
      what += " order " + (p.extra["order"].is_number() ? std::to_string(p.extra["order"].get<int>()) : str(p.extra, "order"));
    out.text = p.team + (pts >= 0 ? " +" : " ") + std::to_string(pts) + " " + what;
    out.color = pts >= 0 ? kTickerGood : kTickerBad;
    return true;
  }
  if (section == "deliveries") {
    const auto d = record_from_json<DeliveryRecord>(j, section);
    out.text = d.team + " delivered order " + std::to_string(d.order);
    out.color = kTickerGood;
    return true;
  }
  if (section == "faults") {
    const auto f = record_from_json<FaultRecord>(j, section);
    std::string who = str(f.extra, "who").empty() ? str(f.extra, "robot") : str(f.extra, "who");
    if (who.empty()) who = str(f.extra, "machine");
    out.text = "fault " + who + ": " + f.kind + (f.effect.empty() ? "" : " (" + f.effect + ")");
    out.color = kTickerBad;
    return true;
  }
  if (section == "goals") {
    const auto g = record_from_json<GoalRecord>(j, section);
    if (g.outcome != GoalOutcome::Failed) return false;
    const std::string reason = g.reason.value_or("");
    out.text = g.robot.value_or("") + " " + g.cls + " failed" + (reason.empty() ? "" : ": " + reason);
    out.color = kTickerWarn;
    return true;
  }
  return false;
} catch (const domain::SchemaError&) {
  return false;
}

// One ticker line from a REPORT entry, or false if the entry is not worth a line.
bool ticker_line(const std::string& section, const nlohmann::json& j, TickerLine& out) {
  if (section == "points" || section == "deliveries" || section == "faults" || section == "goals")
    return typed_ticker_line(section, j, out);
  auto s = [&](const char* k) { return str(j, k); };
  if (section == "machines" && s("event") == "broken") {
    out.text = s("machine") + " BROKEN" + (s("reason").empty() ? "" : ": " + s("reason"));
    out.color = kTickerBad;
    return true;
  }
  if (section == "machines" && s("to") == "DOWN") {
    out.text = s("machine") + " DOWN";
    out.color = kTickerWarn;
    return true;
  }
  return false;
}

}  // namespace

std::string prepared_text(const std::string& type, int8_t bs_side, int8_t bs_color, int32_t ds_order, int8_t ss_op,
                          int8_t rs_ring, int8_t cs_op) {
  if (type == "BS") return std::string(bs_side == 1 ? "INPUT " : "OUTPUT ") + base_name(bs_color);
  if (type == "DS") return "order " + std::to_string(ds_order);
  if (type == "RS") return std::string("RING ") + ring_name(rs_ring);
  if (type == "CS") return cs_op == 1 ? "RETRIEVE CAP" : "MOUNT CAP";
  if (type == "SS") return ss_op == 1 ? "STORE" : "RETRIEVE";
  return "";
}

void Scene::apply(const LogRecord& r, const std::string& file) {
  t_us = r.timestamp_us;
  const std::string& c = r.channel;
  if (bus::channel::kWorldState.is(c)) {
    decode_or_throw(ws, r, file);
    have_ws = true;
  } else if (bus::channel::kGameState.is(c)) {
    decode_or_throw(gs, r, file);
    have_gs = true;
  } else if (bus::channel::kOrderInfo.is(c)) {
    rcll::order_info_t oi;
    decode_or_throw(oi, r, file);
    orders = oi.orders;
    have_orders = true;
  } else if (bus::channel::kRobotInfo.is(c)) {
    rcll::robot_info_t ri;
    decode_or_throw(ri, r, file);
    for (const auto& x : ri.robots) robot_info[{x.team, x.number}] = x;
  } else if (bus::channel::kViewRobot.is(c)) {
    rcll::robot_view_t v;
    decode_or_throw(v, r, file);
    views[{v.team, v.robot}] = v;
  } else if (bus::channel::kViewPath.is(c)) {
    rcll::robot_path_t p;
    decode_or_throw(p, r, file);
    paths[{p.team, p.robot}] = p;
  } else if (bus::channel::kMachineInfo.is_any(c)) {
    rcll::machine_info_t mi;
    decode_or_throw(mi, r, file);
    for (const auto& m : mi.machines) machines[m.name] = m;
  } else if (bus::channel::kPrepareMachine.is_any(c)) {
    rcll::prepare_machine_t p;
    decode_or_throw(p, r, file);
    std::string type = p.machine.size() > 2 ? p.machine.substr(2, 2) : "";
    prepared[p.machine] =
        prepared_text(type, p.bs_side, p.bs_color, p.ds_order_id, p.ss_operation, p.rs_ring_color, p.cs_operation);
  } else if (bus::channel::kReport.is(c)) {
    rcll::report_event_t e;
    decode_or_throw(e, r, file);
    nlohmann::json j = nlohmann::json::parse(e.json, nullptr, false);
    if (!j.is_object()) return;  // bookkeeping text, not for the ticker
    TickerLine line;
    if (ticker_line(e.section, j, line)) {
      line.t = e.t;
      line.text = mmss(e.t) + "  " + line.text;
      ticker.push_back(std::move(line));
      while (ticker.size() > kTickerLines) ticker.pop_front();
    }
  }
}

domain::FieldLayout layout_from_log(const std::string& log_path) {
  std::map<std::string, domain::MachinePlacement> found;
  try {
  read_game_log(log_path, [&](const LogRecord& r) {
    const std::string& c = r.channel;
    if (bus::channel::kMachineInfo.is_any(c)) {
      rcll::machine_info_t mi;
      if (mi.decode(r.data.data(), 0, int(r.data.size())) != int(r.data.size()))
        throw LogError(log_path, r.offset, "message on " + c + " does not decode as rcll.machine_info_t");
      for (const auto& m : mi.machines) {
        if (found.count(m.name) || m.zone == 0) continue;
        auto z = domain::zone_from_code(m.zone);
        if (!z || !domain::is_machine_name(m.name)) continue;
        found[m.name] = domain::MachinePlacement{m.name, *z, m.rotation, 0};
      }
      if (found.size() == domain::all_machine_names().size()) return false;
    }
    return true;
  });
  } catch (const LogError&) {
    // A damaged log: the placements before the damage will do (drawing stops at the damage).
    if (found.empty()) throw;
  }
  domain::FieldLayout l;
  l.source = log_path;
  for (auto& [n, m] : found) l.machines.push_back(m);
  return l;
}

}  // namespace rcll::render

#include "render/snapshots.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include <rcll/report_event_t.hpp>

#include "bus/channels.h"
#include "domain/error.h"
#include "domain/report_records.h"
#include "render/log_reader.h"
#include "render/scene.h"

namespace rcll::render {
namespace fs = std::filesystem;

const std::set<std::string>& snapshot_event_kinds() {
  static const std::set<std::string> k = {"delivery", "fault", "broken", "phase", "goal-failed"};
  return k;
}

SnapshotConfig read_snapshot_config(const domain::Scenario& s) {
  SnapshotConfig c;
  if (!s.render.IsDefined() || s.render.IsNull()) return c;
  domain::YamlMap m = s.section(s.render, "render");
  c.every_s = m.get<double>("every_s", 0.0);
  if (!(c.every_s >= 0) || !std::isfinite(c.every_s)) m.fail("every_s", "expected seconds >= 0 (0: no periodic snapshots)");
  c.width = m.get<int>("width", 1280);
  if (c.width < 320 || c.width > 7680) m.fail("width", "expected pixels 320..7680");
  c.height = m.get<int>("height", 720);
  if (c.height < 200 || c.height > 4320) m.fail("height", "expected pixels 200..4320");
  if (m.has("on")) {
    const YAML::Node on = m.node()["on"];
    if (!on.IsSequence()) m.fail("on", "expected a list of event kinds, e.g. [delivery, fault, broken]");
    std::string kinds;
    for (const auto& k : snapshot_event_kinds()) kinds += (kinds.empty() ? "" : ", ") + k;
    for (std::size_t i = 0; i < on.size(); ++i) {
      const YAML::Node e = on[i];
      const std::string v = e.IsScalar() ? e.Scalar() : "";
      if (!snapshot_event_kinds().count(v))
        throw domain::InputError(domain::format_location(m.file(), e.Mark().line + 1, e.Mark().column + 1,
                                                         m.path_of("on") + "[" + std::to_string(i) + "]",
                                                         "unknown event kind '" + (e.IsScalar() ? v : "<not a name>") +
                                                             "', expected one of: " + kinds));
      c.on.insert(v);
    }
  }
  m.touch("on");
  m.finish();
  return c;
}

std::string snapshot_name(double t_s, const std::string& why) {
  char b[96];
  std::snprintf(b, sizeof b, "snap_%06.1f_%s.png", t_s, why.c_str());
  return b;
}

LiveSnapshots::LiveSnapshots(std::string log_path, domain::FieldLayout layout, SnapshotConfig cfg, std::string out_dir)
    : log_(std::move(log_path)), out_(std::move(out_dir)), layout_(std::move(layout)), cfg_(std::move(cfg)) {
  th_ = std::thread([this] { run(); });
}

LiveSnapshots::~LiveSnapshots() {
  done_ = true;
  if (th_.joinable()) th_.join();
}

int LiveSnapshots::finish() {
  done_ = true;
  if (th_.joinable()) th_.join();
  if (!error_.empty()) throw std::runtime_error(error_);
  return written_;
}

namespace {

// The snapshot kind a REPORT entry triggers, "" if none.
std::string kind_of(const LogRecord& r) {
  rcll::report_event_t e;
  if (e.decode(r.data.data(), 0, int(r.data.size())) != int(r.data.size())) return "";
  if (e.section == "deliveries") return "delivery";
  if (e.section == "faults") return "fault";
  if (e.section != "machines" && e.section != "game" && e.section != "goals") return "";
  nlohmann::json j = nlohmann::json::parse(e.json, nullptr, false);
  if (!j.is_object()) return "";
  auto str = [&](const char* k) { return j.contains(k) && j[k].is_string() ? j[k].get<std::string>() : std::string(); };
  if (e.section == "machines" && str("event") == "broken") return "broken";
  if (e.section == "game" && str("event") == "phase") return "phase";
  if (e.section == "goals") {  // a typed record (domain/report_records.h)
    try {
      return domain::record_from_json<domain::GoalRecord>(j, "goals").outcome == domain::GoalOutcome::Failed ? "goal-failed" : "";
    } catch (const domain::SchemaError&) {
      return "";
    }
  }
  return "";
}

}  // namespace

void LiveSnapshots::run() {
  try {
    using namespace std::chrono_literals;
    // Wall-clock polling only decides when to look at the file again; what is drawn depends
    // on the log alone.
    while (!fs::exists(log_)) {
      if (done_) return;
      std::this_thread::sleep_for(50ms);
    }
    std::error_code ec;
    fs::create_directories(out_, ec);
    if (ec) throw std::runtime_error("render: cannot create directory '" + out_ + "': " + ec.message());
    FrameOptions fo;
    fo.width = cfg_.width;
    fo.height = cfg_.height;
    FrameRenderer fr(fo);
    Scene sc;
    std::unique_ptr<bus::LogReader> rd = open_log(log_);
    LogRecord rec;
    int64_t last_us = INT64_MIN;
    std::map<int64_t, std::set<std::string>> wanted;  // time (us) -> reasons
    int64_t next_every_us = cfg_.every_s > 0 ? 0 : INT64_MAX;
    const int64_t every_us = int64_t(std::llround(cfg_.every_s * 1e6));
    int64_t last_ws_us = -1;
    auto draw_before = [&](int64_t limit_us) {
      while (next_every_us < limit_us) {
        wanted[next_every_us].insert("every");
        next_every_us += every_us;
      }
      while (!wanted.empty() && wanted.begin()->first < limit_us) {
        const auto [t_us, why] = *wanted.begin();
        wanted.erase(wanted.begin());
        if (!sc.have_ws) continue;
        std::string name;
        for (const auto& w : why) name += (name.empty() ? "" : "+") + w;
        const auto& px = fr.draw(layout_, sc);
        write_png((fs::path(out_) / snapshot_name(t_us / 1e6, name)).string(), px, fo.width, fo.height);
        ++written_;
      }
    };
    for (;;) {
      const bool was_done = done_;
      if (rd->next(rec)) {
        check_order(log_, rec, last_us);
        draw_before(rec.timestamp_us);
        sc.apply(rec, log_);
        if (bus::channel::kWorldState.is(rec.channel)) last_ws_us = rec.timestamp_us;
        if (bus::channel::kReport.is(rec.channel) && !cfg_.on.empty()) {
          const std::string k = kind_of(rec);
          if (!k.empty() && cfg_.on.count(k)) wanted[rec.timestamp_us].insert(k);
        }
        continue;
      }
      if (!rd->problem().empty() && !rd->truncated()) fail_stopped(*rd);  // corrupt
      if (!was_done) {  // the game goes on: look again soon
        std::this_thread::sleep_for(100ms);
        rd->follow();
        continue;
      }
      if (rd->truncated()) fail_stopped(*rd);
      // The end: the pending snapshots up to the last world state (periodic ones no further).
      if (last_ws_us >= 0) {
        if (next_every_us <= last_ws_us) draw_before(last_ws_us + 1);
        next_every_us = INT64_MAX;
        draw_before(INT64_MAX);
      }
      return;
    }
  } catch (const std::exception& e) {
    error_ = e.what();
  }
}

}  // namespace rcll::render

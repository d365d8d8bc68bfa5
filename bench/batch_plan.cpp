// Planning a batch: seed lists and the jobs (scenario x layout x seed, each its run directory).
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "bench/batch.h"
#include "bench/game.h"
#include "bench/gateway_launch.h"
#include "domain/error.h"
#include "domain/layout_rules.h"
#include "domain/scenario.h"

namespace rcll::bench {
namespace fs = std::filesystem;

namespace {
std::string sanitize(const std::string& s) {
  std::string o;
  for (char c : s) o += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' || c == '=') ? c : '_';
  return o.empty() ? "_" : o;
}

std::string seed_dir(long long seed) {
  char b[32];
  std::snprintf(b, sizeof b, "seed%04lld", seed);
  return b;
}

std::string yaml_quote(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}
}  // namespace

std::vector<long long> parse_seeds(const std::string& spec, const std::string& what) {
  std::vector<long long> out;
  std::set<long long> seen;
  auto bad = [&](const std::string& why) -> void { throw domain::InputError(what + ": " + why); };
  std::stringstream ss(spec);
  std::string part;
  while (std::getline(ss, part, ',')) {
    auto dash = part.find('-', 1);
    try {
      std::size_t used = 0;
      long long a = std::stoll(part, &used);
      long long b = a;
      if (dash != std::string::npos) {
        if (used != dash) bad("expected N or N-M, got '" + part + "'");
        std::size_t u2 = 0;
        b = std::stoll(part.substr(dash + 1), &u2);
        if (u2 != part.size() - dash - 1) bad("expected N or N-M, got '" + part + "'");
      } else if (used != part.size()) {
        bad("expected N or N-M, got '" + part + "'");
      }
      if (a < 0 || b < a) bad("expected 0 <= N <= M in '" + part + "'");
      if (b - a > 1000000) bad("more than a million seeds in '" + part + "'");
      for (long long s = a; s <= b; ++s)
        if (seen.insert(s).second) out.push_back(s);
    } catch (const std::logic_error&) {
      bad("expected seeds such as 1-100 or 1,5,9, got '" + part + "'");
    }
  }
  if (out.empty()) bad("no seeds");
  return out;
}

std::vector<Job> plan_batch(const BatchSpec& spec) {
  if (spec.scenarios.empty()) throw domain::InputError("batch: no scenario given");
  std::vector<long long> seeds;
  if (!spec.seeds.empty()) seeds = parse_seeds(spec.seeds, "--seeds " + spec.seeds);
  std::vector<std::string> layouts;  // absolute paths
  if (!spec.layouts_dir.empty()) {
    if (!fs::is_directory(spec.layouts_dir))
      throw domain::InputError("--layouts " + spec.layouts_dir + ": not a directory");
    for (const auto& e : fs::directory_iterator(spec.layouts_dir)) {
      std::string ext = e.path().extension().string();
      if (e.is_regular_file() && (ext == ".json" || ext == ".yaml" || ext == ".yml"))
        layouts.push_back(fs::absolute(e.path()).lexically_normal().string());
    }
    std::sort(layouts.begin(), layouts.end());
    if (layouts.empty())
      throw domain::InputError("--layouts " + spec.layouts_dir + ": no layout files (*.json refbox reports, *.yaml)");
  }
  std::vector<Job> jobs;
  std::set<std::string> labels;
  for (const auto& sc : spec.scenarios) {
    std::vector<std::string> lays = layouts.empty() ? std::vector<std::string>{""} : layouts;
    std::string label;
    for (const auto& lay : lays) {
      std::vector<std::string> ov = sc.overrides;
      if (!lay.empty()) ov.push_back("field={layout: " + yaml_quote(lay) + "}");
      // Everything is checked here (scenario, overrides, layout, every component section).
      domain::Scenario base;
      {
        domain::Scenario full = load_and_validate(sc.file, -1, ov);
        base = domain::load_scenario(sc.file, domain::parse_overrides(ov));
        if (label.empty()) {
          label = sc.label.empty() ? full.name : sc.label;
          std::string l = label;
          for (int k = 2; labels.count(l); ++k) l = label + "-" + std::to_string(k);
          label = l;
          labels.insert(label);
        }
      }
      std::string lay_name = !lay.empty() ? fs::path(lay).stem().string()
                             : base.layout_generate ? "generated"
                             : !base.layout_file.empty() ? fs::path(base.layout_file).stem().string()
                                                         : "inline";
      std::vector<long long> ss = seeds.empty() ? std::vector<long long>{static_cast<long long>(base.seed)} : seeds;
      // a gateway's sockets live on the host's loopback in-process and with bind: host-loopback
      // (elsewhere in the game's own network namespace): two such games would want the same ports
      const GatewayPlan gw = gateway_plan(base);
      const bool host_ports = gw.enabled && (gw.host_loopback || !spec.multi_process);
      for (long long seed : ss) {
        Job j;
        j.label = label;
        j.scenario_file = fs::absolute(sc.file).lexically_normal().string();
        j.layout = lay_name;
        j.overrides = ov;
        j.seed = seed;
        j.host_ports = host_ports;
        j.dir = sanitize(label) + "/" + (lay.empty() ? "" : sanitize(lay_name) + "/") + seed_dir(seed);
        domain::Scenario s = base;
        s.seed = static_cast<uint64_t>(seed);
        if (s.layout_generate) {
          s.setup.layout = domain::generate_layout(s.seed);
          s.layout_generate = false;
        }
        j.resolved = s.resolved_yaml();
        jobs.push_back(std::move(j));
      }
    }
  }
  return jobs;
}

}  // namespace rcll::bench

// The channel table (bus/channels.h) against the wire contract's documented table
// (lcmtypes/README.md): every channel named once, each with the type the README names.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

#include "bus/channels.h"
#include "bus/node.h"

namespace rcll::bus {
namespace {

// `| `GAME_STATE` | game_state_t | ...` -> {"GAME_STATE", "game_state_t"}; also the physical
// channels named in the README's prose ("`RCLL_TICK`, `RCLL_PKT`, `RCLL_JOIN`").
std::map<std::string, std::string> documented_channels() {
  std::ifstream f(std::string(RCLL_SOURCE_DIR) + "/lcmtypes/README.md");
  EXPECT_TRUE(f) << "lcmtypes/README.md";
  std::map<std::string, std::string> out;
  const std::regex row(R"(^\| `([A-Z_<>/]+)` \| ([a-z_]+_t)\b)");
  std::string line;
  std::smatch m;
  while (std::getline(f, line))
    if (std::regex_search(line, m, row)) out[m[1]] = m[2];
  return out;
}

// Tests that every application channel of the table is documented with the same type, and
// that every documented channel is in the table.
TEST(Channels, TableMatchesTheWireContract) {
  std::map<std::string, std::string> doc = documented_channels();
  ASSERT_GE(doc.size(), 20u);
  std::set<std::string> names;
  for (const auto& r : channel::all()) {
    EXPECT_TRUE(names.insert(r.name).second) << r.name << " is in the table twice";
    if (r.name.rfind("RCLL_", 0) == 0) continue;  // bus control: documented in prose
    auto it = doc.find(r.name);
    ASSERT_NE(it, doc.end()) << r.name << " is not in lcmtypes/README.md";
    EXPECT_EQ(it->second, r.type) << r.name;
  }
  for (const auto& [name, type] : doc) EXPECT_TRUE(names.count(name)) << name << " (" << type << ") is not in bus/channels.h";
}

// Tests that team channels spell the team prefix of the wire ("CYAN/", "MAGENTA/", team 0 and 1).
TEST(Channels, TeamChannelNames) {
  EXPECT_EQ(channel::kBeacon.name(domain::Team::Cyan), "CYAN/BEACON");
  EXPECT_EQ(channel::kSkillStatus.name(1), "MAGENTA/SKILL_STATUS");
  EXPECT_TRUE(channel::kMutex.is("CYAN/MUTEX", domain::Team::Cyan));
  EXPECT_FALSE(channel::kMutex.is("CYAN/MUTEX", domain::Team::Magenta));
  EXPECT_TRUE(channel::kMachineInfo.is_any("MAGENTA/MACHINE_INFO"));
  EXPECT_FALSE(channel::kMachineInfo.is_any("MACHINE_INFO_ALL"));
  EXPECT_FALSE(channel::kMachineInfo.is_any("CYAN/MACHINE_INFO_X"));
}

// Tests that the typed publish puts the message on the table's name, encoded as its type.
TEST(Channels, TypedPublish) {
  Outbox out;
  rcll::beacon_t b{};
  b.number = 2;
  out.publish(channel::kBeacon, domain::Team::Magenta, b);
  rcll::report_event_t e{};
  e.section = "faults";
  out.publish(channel::kReport, e);
  ASSERT_EQ(out.items().size(), 2u);
  EXPECT_EQ(out.items()[0].first, "MAGENTA/BEACON");
  EXPECT_EQ(out.items()[1].first, "REPORT");
  Message m;
  m.data = out.items()[0].second;
  rcll::beacon_t back;
  ASSERT_TRUE(m.decode(back));
  EXPECT_EQ(back.number, 2);
}

}  // namespace
}  // namespace rcll::bus

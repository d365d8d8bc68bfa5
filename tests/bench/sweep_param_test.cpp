// `sweep --param key=...`: the value list, with ranges lo:hi:step expanded.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bench/sweep.h"
#include "domain/error.h"
#include "tests/common/refusal.h"

namespace rcll::bench {
namespace {

using V = std::vector<std::string>;

// Tests that lo:hi:step expands to its values as short decimals (0.3, not 0.30000000000000004),
// that hi is reached despite rounding, that ranges and plain values mix, that a value with
// colons that is no range stays a value, and that bad ranges are refused naming the argument.
TEST(SweepParam, RangesExpand) {
  SweepParam p = parse_sweep_param("sim.profile.machines.stuck_dispense_p=0:0.3:0.1");
  EXPECT_EQ(p.key, "sim.profile.machines.stuck_dispense_p");
  EXPECT_EQ(p.values, (V{"0", "0.1", "0.2", "0.3"}));
  EXPECT_EQ(parse_sweep_param("k=0.05,0.5:1:0.25").values, (V{"0.05", "0.5", "0.75", "1"}));
  EXPECT_EQ(parse_sweep_param("k=1:10:4").values, (V{"1", "5", "9"})) << "stops at the last value not above hi";
  EXPECT_EQ(parse_sweep_param("k=2:2:1").values, (V{"2"}));
  EXPECT_EQ(parse_sweep_param("k=a,b").values, (V{"a", "b"}));
  EXPECT_EQ(parse_sweep_param("k=/x:y:z").values, (V{"/x:y:z"})) << "no range: a value";
  EXPECT_EQ(parse_sweep_param("k=0:1:0.5:2").values, (V{"0:1:0.5:2"})) << "four parts: no range";
  auto refused = [](const std::string& a) { return rcll_test::refusal_of([&] { parse_sweep_param(a); }); };
  std::string m = refused("k=1:0:0.1");
  EXPECT_NE(m.find("--param k=1:0:0.1: range 1:0:0.1: expected lo:hi:step with lo <= hi and step > 0"), std::string::npos) << m;
  EXPECT_NE(refused("k=0:1:0").find("step > 0"), std::string::npos);
  EXPECT_NE(refused("k=0:1:-0.1").find("step > 0"), std::string::npos);
  EXPECT_NE(refused("k=0:100000:1").find("more than 1000 values"), std::string::npos);
  EXPECT_NE(refused("k=0.1,0:0.2:0.1").find("value 0.1 given twice"), std::string::npos);
}

}  // namespace
}  // namespace rcll::bench

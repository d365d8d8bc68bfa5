#pragma once
// The real refbox's machine placement rules (rcll-rules-2019.md section 2): checking a layout
// and generating one from a seed.
//
// Rules are stated in the "magenta frame": zone digits x 1..7 (outward from the centre line),
// y 1..8, grid +x = field -x, rotations in field degrees (the input faces theta). The refbox
// places the 7 magenta machines under the solver constraints, mirrors them to cyan (same digits,
// (180 - theta) mod 360, wall exception for CS/RS), then swaps one RS and one CS pair.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "domain/game_setup.h"
#include "domain/scenario.h"

namespace rcll::domain {

struct LayoutViolation {
  std::string machine;  // machine the rule is about ("" for whole-layout rules)
  std::string rule;     // short rule id, e.g. "edge-angle", "three-in-a-row"
  std::string message;  // human readable
};

/// A machine in the magenta frame (zone digits and field rotation).
struct FramePlacement {
  MachineType type = MachineType::BS;
  std::string name;     // suffix name: "BS", "CS1", "RS2", ...
  int x = 0, y = 0;     // zone digits 1..7, 1..8
  int rotation = 0;     // degrees, multiple of 45
};

/// Zones (digits) a machine blocks besides its own: in front of its input and output
/// (orthogonal), or the 3 zones around each of those corners (diagonal); DS: input only.
std::vector<std::pair<int, int>> blocked_zones(MachineType type, int x, int y, int rotation);
/// The cyan twin's rotation of a magenta machine at digits (x, y): (180 - theta) mod 360,
/// except CS/RS in a wall zone (y=8 -> 180, y in {1,2} -> 0, x=7 -> 90).
int mirror_rotation(MachineType type, int x, int y, int rotation);
/// Rules of one machine alone (zone exists, edge angles, Z62/Z72, corners, blocked zones inside).
std::vector<LayoutViolation> check_single(const FramePlacement& p);
/// Every solver rule over the 7 magenta-frame machines (single rules, one per type, overlaps,
/// forbidden pairs, three in a row).
std::vector<LayoutViolation> check_frame(const std::vector<FramePlacement>& machines);

/// Every rule the layout breaks (empty: valid): the 14 machines, each pair C-X / M-X split
/// over both halves as mirror twins, exactly one RS and one CS pair swapped, and the solver
/// rules on the magenta-frame placement.
std::vector<LayoutViolation> check_layout_rules(const FieldLayout& layout);
/// A layout made from the seed (stream "domain/layout") under the generator's constraints;
/// always passes the checker.
FieldLayout generate_layout(uint64_t seed);
/// The layout a game uses: the scenario's, or generated from its seed (field.generate).
FieldLayout game_layout(const Scenario& scenario);

}  // namespace rcll::domain

#pragma once
// The 14 m x 8 m field: zones, machine names and machine geometry.
// Frame: origin at the centre of the field's back wall; x in [-7, 7] (cyan x > 0), y in [0, 8].
#include <array>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "domain/types.h"

namespace rcll::domain {

constexpr double kFieldHalfWidth = 7.0;  // metres
constexpr double kFieldHeight = 8.0;     // metres
constexpr double kMachineDepth = 0.35;   // metres, along the output->input axis
constexpr double kMachineWidth = 0.70;   // metres, across it (input/output faces)

/// A 1 m x 1 m zone: C_Zxy = [x-1, x] x [y-1, y]; M_Zxy has x negated.
struct Zone {
  Team half = Team::Cyan;  // which half (C or M)
  int x = 0;               // 1..7, outward from the centre line
  int y = 0;               // 1..8
  bool operator==(const Zone& o) const { return half == o.half && x == o.x && y == o.y; }
  bool operator<(const Zone& o) const {
    return std::tie(half, x, y) < std::tie(o.half, o.x, o.y);
  }
  int code() const;              // refbox enum: C 10x+y, M 1000+10x+y
  std::string name() const;      // "C_Z44"
  double cx() const;             // centre, metres
  double cy() const;
  /// Zones Z51, Z61, Z71 are the insertion area and do not exist for machines.
  bool exists() const;
};

std::optional<Zone> zone_from_name(const std::string& s);  // "C_Z44", "M_Z67", "C-Z44"
std::optional<Zone> zone_from_code(int code);
std::optional<Zone> zone_at(double x, double y);           // zone containing a point

/// The fourteen machine names, cyan first: C-BS C-CS1 C-CS2 C-DS C-RS1 C-RS2 C-SS M-BS ...
const std::vector<std::string>& all_machine_names();
bool is_machine_name(const std::string& name);
Team machine_team(const std::string& name);          // from the prefix
MachineType machine_type(const std::string& name);   // from the suffix
std::string machine_name(Team t, MachineType type, int index = 0);  // index 1/2 for CS, RS

/// A machine side (where a robot docks).
enum class Side : int8_t { Input = 1, Output = 2 };
const char* to_string(Side s);

struct Pose2 {
  double x = 0, y = 0, ori = 0;  // metres, radians
};

/// Centre and orientation of a machine standing in a zone with a rotation (degrees, the
/// input faces this direction).
Pose2 machine_pose(const Zone& z, int rotation_deg);
/// Where a robot stands to work at a side: `distance` metres in front of the face, facing it.
Pose2 machine_side_pose(const Zone& z, int rotation_deg, Side side, double distance = 0.45);

}  // namespace rcll::domain

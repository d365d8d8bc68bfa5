#include "domain/field.h"

#include <cmath>

#include "domain/geometry2d.h"

namespace rcll::domain {

int Zone::code() const { return (half == Team::Cyan ? 0 : 1000) + 10 * x + y; }
std::string Zone::name() const {
  return std::string(team_prefix(half)) + "_Z" + std::to_string(x) + std::to_string(y);
}
double Zone::cx() const { return (half == Team::Cyan ? 1.0 : -1.0) * (x - 0.5); }
double Zone::cy() const { return y - 0.5; }
bool Zone::exists() const {
  if (x < 1 || x > 7 || y < 1 || y > 8) return false;
  return !(y == 1 && x >= 5);
}

std::optional<Zone> zone_from_name(const std::string& s) {
  if (s.size() != 5 || (s[1] != '_' && s[1] != '-') || s[2] != 'Z') return std::nullopt;
  auto t = team_from_string(s.substr(0, 1));
  if (!t || !std::isdigit(static_cast<unsigned char>(s[3])) || !std::isdigit(static_cast<unsigned char>(s[4])))
    return std::nullopt;
  Zone z{*t, s[3] - '0', s[4] - '0'};
  if (z.x < 1 || z.x > 7 || z.y < 1 || z.y > 8) return std::nullopt;
  return z;
}

std::optional<Zone> zone_from_code(int code) {
  Team t = code >= 1000 ? Team::Magenta : Team::Cyan;
  int r = code % 1000;
  Zone z{t, r / 10, r % 10};
  if (z.x < 1 || z.x > 7 || z.y < 1 || z.y > 8) return std::nullopt;
  return z;
}

std::optional<Zone> zone_at(double x, double y) {
  if (std::fabs(x) >= kFieldHalfWidth || y <= 0 || y >= kFieldHeight) return std::nullopt;
  Zone z{x >= 0 ? Team::Cyan : Team::Magenta, static_cast<int>(std::floor(std::fabs(x))) + 1,
         static_cast<int>(std::floor(y)) + 1};
  return z;
}

const std::vector<std::string>& all_machine_names() {
  static const std::vector<std::string> names = {"C-BS", "C-CS1", "C-CS2", "C-DS", "C-RS1", "C-RS2", "C-SS",
                                                 "M-BS", "M-CS1", "M-CS2", "M-DS", "M-RS1", "M-RS2", "M-SS"};
  return names;
}
bool is_machine_name(const std::string& name) {
  for (const auto& n : all_machine_names())
    if (n == name) return true;
  return false;
}
Team machine_team(const std::string& name) { return name.rfind("M-", 0) == 0 ? Team::Magenta : Team::Cyan; }
MachineType machine_type(const std::string& name) {
  auto t = machine_type_from_string(name.size() >= 4 ? name.substr(2, 2) : "");
  return t ? *t : MachineType::BS;
}
std::string machine_name(Team t, MachineType type, int index) {
  std::string n = std::string(team_prefix(t)) + "-" + to_string(type);
  if (type == MachineType::CS || type == MachineType::RS) n += std::to_string(index <= 0 ? 1 : index);
  return n;
}

const char* to_string(Side s) { return s == Side::Input ? "INPUT" : "OUTPUT"; }

Pose2 machine_pose(const Zone& z, int rotation_deg) {
  return Pose2{z.cx(), z.cy(), rotation_deg * M_PI / 180.0};
}

Pose2 machine_side_pose(const Zone& z, int rotation_deg, Side side, double distance) {
  const Pose2 m = machine_pose(z, rotation_deg);
  const double out = m.ori + (side == Side::Input ? 0.0 : M_PI);  // out of the side's face
  const double d = kMachineDepth / 2 + distance;
  return geom::pose(geom::xy(m) + d * geom::heading(out), geom::normalize_angle(out + M_PI));
}

}  // namespace rcll::domain

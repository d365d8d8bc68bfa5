#include "domain/types.h"

#include <algorithm>
#include <cctype>
#include <utility>
#include <vector>

namespace rcll::domain {
namespace {
std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  return s;
}
std::string strip_prefix(const std::string& s, const std::string& p) {
  return s.rfind(p, 0) == 0 ? s.substr(p.size()) : s;
}
}  // namespace

const char* to_string(Team t) { return t == Team::Cyan ? "CYAN" : "MAGENTA"; }
const char* to_lower(Team t) { return t == Team::Cyan ? "cyan" : "magenta"; }
const char* team_prefix(Team t) { return t == Team::Cyan ? "C" : "M"; }
Team other(Team t) { return t == Team::Cyan ? Team::Magenta : Team::Cyan; }
std::optional<Team> team_from_string(const std::string& s) {
  std::string u = upper(s);
  if (u == "CYAN" || u == "C") return Team::Cyan;
  if (u == "MAGENTA" || u == "M") return Team::Magenta;
  return std::nullopt;
}

const char* to_string(BaseColor c) {
  switch (c) {
    case BaseColor::Red: return "BASE_RED";
    case BaseColor::Black: return "BASE_BLACK";
    case BaseColor::Silver: return "BASE_SILVER";
    case BaseColor::Clear: return "BASE_CLEAR";
    default: return "BASE_NONE";
  }
}
const char* to_string(RingColor c) {
  switch (c) {
    case RingColor::Blue: return "RING_BLUE";
    case RingColor::Green: return "RING_GREEN";
    case RingColor::Orange: return "RING_ORANGE";
    case RingColor::Yellow: return "RING_YELLOW";
    default: return "RING_NONE";
  }
}
const char* to_string(CapColor c) {
  switch (c) {
    case CapColor::Black: return "CAP_BLACK";
    case CapColor::Grey: return "CAP_GREY";
    default: return "CAP_NONE";
  }
}
const char* to_string(MachineType t) {
  switch (t) {
    case MachineType::BS: return "BS";
    case MachineType::DS: return "DS";
    case MachineType::SS: return "SS";
    case MachineType::RS: return "RS";
    case MachineType::CS: return "CS";
  }
  return "?";
}
const char* to_string(Phase p) {
  switch (p) {
    case Phase::PreGame: return "PRE_GAME";
    case Phase::Setup: return "SETUP";
    case Phase::Exploration: return "EXPLORATION";
    case Phase::Production: return "PRODUCTION";
    case Phase::PostGame: return "POST_GAME";
  }
  return "?";
}
namespace {
template <class E>
using Names = std::vector<std::pair<std::string, E>>;
template <class E>
std::optional<E> find_name(const std::string& u, const Names<E>& names) {
  for (const auto& [n, e] : names)
    if (n == u) return e;
  return std::nullopt;
}
}  // namespace

std::optional<BaseColor> base_from_string(const std::string& s) {
  static const Names<BaseColor> k{{"RED", BaseColor::Red}, {"BLACK", BaseColor::Black}, {"SILVER", BaseColor::Silver},
                                  {"CLEAR", BaseColor::Clear}};
  return find_name(strip_prefix(upper(s), "BASE_"), k);
}
std::optional<RingColor> ring_from_string(const std::string& s) {
  static const Names<RingColor> k{{"BLUE", RingColor::Blue}, {"GREEN", RingColor::Green}, {"ORANGE", RingColor::Orange},
                                  {"YELLOW", RingColor::Yellow}};
  return find_name(strip_prefix(upper(s), "RING_"), k);
}
std::optional<CapColor> cap_from_string(const std::string& s) {
  static const Names<CapColor> k{{"BLACK", CapColor::Black}, {"GREY", CapColor::Grey}, {"GRAY", CapColor::Grey}};
  return find_name(strip_prefix(upper(s), "CAP_"), k);
}
std::optional<MachineType> machine_type_from_string(const std::string& s) {
  static const Names<MachineType> k{{"BS", MachineType::BS}, {"DS", MachineType::DS}, {"SS", MachineType::SS},
                                    {"RS", MachineType::RS}, {"CS", MachineType::CS}};
  return find_name(upper(s), k);
}
BaseColor base_of_barcode(int32_t id) {
  if (id >= 1001 && id <= 1999) return BaseColor::Red;
  if (id >= 2001 && id <= 2999) return BaseColor::Black;
  if (id >= 3001 && id <= 3999) return BaseColor::Silver;
  if (id >= 4001 && id <= 4999) return BaseColor::Clear;
  return BaseColor::None;
}

}  // namespace rcll::domain

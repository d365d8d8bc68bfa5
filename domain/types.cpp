#include "domain/types.h"

#include <algorithm>
#include <cctype>
#include <iterator>

#include "domain/enum_names.h"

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

namespace {
// Names by value (the enums' values are 0, 1, ... in this order; the sizes are checked below).
constexpr const char* kBases[] = {"BASE_NONE", "BASE_RED", "BASE_BLACK", "BASE_SILVER", "BASE_CLEAR"};
constexpr const char* kRings[] = {"RING_NONE", "RING_BLUE", "RING_GREEN", "RING_ORANGE", "RING_YELLOW"};
constexpr const char* kCaps[] = {"CAP_NONE", "CAP_BLACK", "CAP_GREY"};
constexpr const char* kTypes[] = {"BS", "DS", "SS", "RS", "CS"};
static_assert(std::size(kBases) == static_cast<std::size_t>(BaseColor::Clear) + 1);
static_assert(std::size(kRings) == static_cast<std::size_t>(RingColor::Yellow) + 1);
static_assert(std::size(kCaps) == static_cast<std::size_t>(CapColor::Grey) + 1);
static_assert(std::size(kTypes) == static_cast<std::size_t>(MachineType::CS) + 1);
constexpr EnumName<Phase> kPhases[] = {{Phase::PreGame, "PRE_GAME"},
                                       {Phase::Setup, "SETUP"},
                                       {Phase::Exploration, "EXPLORATION"},
                                       {Phase::Production, "PRODUCTION"},
                                       {Phase::PostGame, "POST_GAME"}};

// A colour given with or without its prefix, in any case ("red", "BASE_RED"); the NONE colour
// is not a colour one can ask for.
template <class E, std::size_t N>
std::optional<E> colour_named(const char* const (&names)[N], std::string u, const std::string& prefix) {
  std::optional<E> e = value_at<E>(names, prefix + strip_prefix(u, prefix));
  if (e && *e == E::None) return std::nullopt;
  return e;
}
}  // namespace

const char* to_string(BaseColor c) { return name_at(kBases, c, "BASE_NONE"); }
const char* to_string(RingColor c) { return name_at(kRings, c, "RING_NONE"); }
const char* to_string(CapColor c) { return name_at(kCaps, c, "CAP_NONE"); }
const char* to_string(MachineType t) { return name_at(kTypes, t); }
const char* to_string(Phase p) { return name_of(kPhases, p); }

std::optional<BaseColor> base_from_string(const std::string& s) {
  return colour_named<BaseColor>(kBases, upper(s), "BASE_");
}
std::optional<RingColor> ring_from_string(const std::string& s) {
  return colour_named<RingColor>(kRings, upper(s), "RING_");
}
std::optional<CapColor> cap_from_string(const std::string& s) {
  std::string u = upper(s);
  if (u == "GRAY" || u == "CAP_GRAY") u = "CAP_GREY";  // both spellings occur in setups; GREY is printed
  return colour_named<CapColor>(kCaps, u, "CAP_");
}
std::optional<MachineType> machine_type_from_string(const std::string& s) {
  return value_at<MachineType>(kTypes, upper(s));
}
BaseColor base_of_barcode(int32_t id) {
  if (id >= 1001 && id <= 1999) return BaseColor::Red;
  if (id >= 2001 && id <= 2999) return BaseColor::Black;
  if (id >= 3001 && id <= 3999) return BaseColor::Silver;
  if (id >= 4001 && id <= 4999) return BaseColor::Clear;
  return BaseColor::None;
}

}  // namespace rcll::domain

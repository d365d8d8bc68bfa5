#pragma once
// RCLL vocabulary shared by every component: teams, colours, machine types, phases.
// Numeric values follow the refbox protobufs (rcll-rules-2019.md section 8).
#include <cstdint>
#include <optional>
#include <string>

namespace rcll::domain {

enum class Team : int8_t { Cyan = 0, Magenta = 1 };
enum class BaseColor : int8_t { None = 0, Red = 1, Black = 2, Silver = 3, Clear = 4 };
enum class RingColor : int8_t { None = 0, Blue = 1, Green = 2, Orange = 3, Yellow = 4 };
enum class CapColor : int8_t { None = 0, Black = 1, Grey = 2 };
enum class MachineType : int8_t { BS, DS, SS, RS, CS };
enum class Phase : int8_t { PreGame = 0, Setup = 10, Exploration = 20, Production = 30, PostGame = 40 };

const char* to_string(Team t);          // "CYAN" / "MAGENTA"
const char* to_lower(Team t);           // "cyan" / "magenta"
const char* team_prefix(Team t);        // "C" / "M"
Team other(Team t);
std::optional<Team> team_from_string(const std::string& s);  // CYAN, cyan, C, MAGENTA, ...

const char* to_string(BaseColor c);     // "BASE_RED" ...
const char* to_string(RingColor c);     // "RING_BLUE" ...
const char* to_string(CapColor c);      // "CAP_BLACK" ...
const char* to_string(MachineType t);   // "BS" ...
const char* to_string(Phase p);         // "PRODUCTION" ...
std::optional<BaseColor> base_from_string(const std::string& s);   // BASE_RED or RED
std::optional<RingColor> ring_from_string(const std::string& s);   // RING_BLUE or BLUE
std::optional<CapColor> cap_from_string(const std::string& s);     // CAP_GREY or GREY
std::optional<MachineType> machine_type_from_string(const std::string& s);

/// Base colour encoded in a workpiece barcode: RED 1001-1999, BLACK 2001.., SILVER 3001.., CLEAR 4001..
BaseColor base_of_barcode(int32_t id);

}  // namespace rcll::domain

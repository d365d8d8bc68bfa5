#pragma once
// The names of the team's locks (mutex_t.name on the wire), built from their parts in one place
// and kept with those parts: a location lock remembers the machine side it guards, so nothing
// parses a name back.
#include <string>

#include "agent/coord/mutex_manager.h"

namespace rcll::agent {

/// A team lock the executive holds or asks for.
struct LockName {
  std::string name;           // wire name: "loc:C-BS-INPUT" (location), "C-BS" (a plan's lock)
  std::string machine, side;  // a location lock's machine side; empty otherwise
  static LockName location(const std::string& m, const std::string& side) { return {coord::location_mutex(m, side), m, side}; }
  static LockName plain(const std::string& n) { return {n, "", ""}; }
  bool is_location() const { return !machine.empty(); }
};

/// The lock of a goal resource (required/acquired), "res:<resource>".
inline std::string resource_lock(const std::string& r) { return "res:" + r; }

}  // namespace rcll::agent

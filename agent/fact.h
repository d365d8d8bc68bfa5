#pragma once
// The team's shared facts as typed atoms: a predicate id and its arguments (object names), the
// way a planner keeps a ground atom (Fast Downward: a variable and a value; here: a predicate
// of a fixed arity). Facts are parsed once when they arrive (own changes and peers' WM_UPDATE
// keys) and are read by predicate from then on; the key string "wp-at(WP-1,C-BS,OUTPUT)" is
// only the wire form the replica (agent/coord WmSync) syncs, and its bytes are unchanged.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rcll::agent {

/// The shared predicates. Names (and argument order) are the PDDL domain's where the domain has
/// them (wp-at, spawned-for, cs-buffered); the others are the executive's own bookkeeping.
enum class Pred : uint8_t {
  Wp,           // wp(w): the workpiece exists
  WpCol,        // wp-col(w, base, rings, cap): colours as codes, rings as digits ("0" none, "12" blue+green)
  WpAt,         // wp-at(w, m, side)
  WpHeld,       // wp-held(w, robot)
  WpOrder,      // wp-order(w, order-id)
  SpawnedFor,   // spawned-for(w, robot): a base reserved for a robot's next BS dispense
  CsBuffered,   // cs-buffered(m, cap)
  RsFilled,     // rs-filled(m, n): bases on the RS slide
  ShelfTaken,   // shelf-taken(m, slot)
  MpsHandling,  // mps-handling(m, op, colour, w, ring-pos, cost): a machine process to run
  ResetMps,     // reset-mps(m): the machine needs a reset
  KeepFree,     // keep-free(m): keep the RS output free for the wp's next ring
  Delivered,    // delivered(order-id, n): our own delivery count
  Explored,     // explored(m, zone, rotation)
};
constexpr int kPredCount = static_cast<int>(Pred::Explored) + 1;

const char* to_string(Pred p);  // "wp-at"
int arity(Pred p);
std::optional<Pred> pred_from_string(const std::string& name);

/// One ground atom of the shared facts.
struct Fact {
  Pred pred = Pred::Wp;
  std::vector<std::string> args;  // exactly arity(pred) object names
  /// The wire form "name(a,b,c)".
  std::string key() const;
  /// The atom of a wire key; nullopt for an unknown predicate or a wrong number of arguments.
  static std::optional<Fact> parse(const std::string& key);
  const std::string& operator[](std::size_t i) const { return args[i]; }
  bool operator==(const Fact& o) const { return pred == o.pred && args == o.args; }
  bool operator!=(const Fact& o) const { return !(*this == o); }
};

}  // namespace rcll::agent

#pragma once
// The team's shared facts as typed atoms: a predicate id and a fixed number of typed values,
// the way a planner keeps a ground atom (Fast Downward's FactPair: a variable and a value;
// here: a predicate of a fixed arity over object ids, numbers and the colours and sides of
// domain/). Facts are parsed once when they arrive (peers' WM_UPDATE keys) and are built typed
// by the agent's own code; from then on they are compared as integers. The key string
// "wp-at(WP-1,C-BS,OUTPUT)" is only the wire form the replica (agent/coord WmSync) syncs, and
// its bytes are unchanged: names and codes are written only there (key()), in logs and in the
// PDDL projection.
#include <array>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "agent/objects.h"
#include "domain/field.h"
#include "domain/types.h"

namespace rcll::agent {

/// The shared predicates. Names (and argument order) are the PDDL domain's where the domain has
/// them (wp-at, spawned-for, cs-buffered); the others are the executive's own bookkeeping.
enum class Pred : uint8_t {
  Wp,           // wp(w): the workpiece exists
  WpCol,        // wp-col(w, base, rings, cap): wire codes, rings as digits ("0" none, "12" blue+green)
  WpAt,         // wp-at(w, m, side)
  WpHeld,       // wp-held(w, robot)
  WpOrder,      // wp-order(w, order-id)
  SpawnedFor,   // spawned-for(w, robot): a base reserved for a robot's next BS dispense
  CsBuffered,   // cs-buffered(m, cap)
  RsFilled,     // rs-filled(m, n): bases on the RS slide
  ShelfTaken,   // shelf-taken(m, slot)
  MpsHandling,  // mps-handling(m, op, colour code, w, ring-pos, cost): a machine process to run
  ResetMps,     // reset-mps(m): the machine needs a reset
  KeepFree,     // keep-free(m): keep the RS output free for the wp's next ring
  Delivered,    // delivered(order-id, n): our own delivery count
  Explored,     // explored(m, zone, rotation)
};
constexpr int kPredCount = static_cast<int>(Pred::Explored) + 1;
constexpr int kMaxArity = 6;

/// What one argument of a predicate is (and how the wire writes it).
enum class ArgKind : uint8_t {
  Object,  // an interned name (Obj)
  Int,     // a decimal number
  Base,    // domain::BaseColor, its code 0..4
  Rings,   // mounted ring colours, first first: "0" none, else one digit 1..4 per ring (at most 3)
  Cap,     // domain::CapColor, its code 0..2
  Side,    // domain::Side, INPUT / OUTPUT
};

const char* to_string(Pred p);  // "wp-at"
int arity(Pred p);
ArgKind arg_kind(Pred p, int i);
std::optional<Pred> pred_from_string(const std::string& name);

/// Mounted rings, first first (at most three).
using Rings = std::vector<domain::RingColor>;

/// One typed argument value, for building and matching facts.
struct Val {
  ArgKind kind = ArgKind::Object;
  int32_t v = 0;
  Val(Obj o) : kind(ArgKind::Object), v(static_cast<int32_t>(o.id())) {}
  Val(const std::string& name) : Val(Obj(name)) {}
  Val(const char* name) : Val(Obj(name)) {}
  Val(int n) : kind(ArgKind::Int), v(n) {}
  Val(domain::BaseColor c) : kind(ArgKind::Base), v(static_cast<int32_t>(c)) {}
  Val(domain::CapColor c) : kind(ArgKind::Cap), v(static_cast<int32_t>(c)) {}
  Val(domain::Side s) : kind(ArgKind::Side), v(static_cast<int32_t>(s)) {}
  Val(const Rings& r);
  /// The number a decimal text names ("3"); throws std::logic_error for anything else
  /// (plans keep numbers as text in their parameters; a fact keeps the number).
  static Val number(const std::string& text);
  static Val raw(ArgKind k, int32_t v) {
    Val x(0);
    x.kind = k;
    x.v = v;
    return x;
  }
  bool operator==(const Val& o) const { return kind == o.kind && v == o.v; }
};

/// One ground atom of the shared facts.
struct Fact {
  Pred pred = Pred::Wp;
  std::array<int32_t, kMaxArity> v{};  // the first arity(pred) are used, the rest 0

  Fact() = default;
  /// Throws std::logic_error for a wrong number of arguments or an argument of the wrong kind.
  Fact(Pred p, std::initializer_list<Val> args);
  int size() const { return arity(pred); }
  Val at(int i) const { return Val::raw(arg_kind(pred, i), v[static_cast<std::size_t>(i)]); }
  Obj obj(int i) const;
  const std::string& name(int i) const { return obj(i).name(); }
  int num(int i) const;
  domain::BaseColor base(int i) const;
  domain::CapColor cap(int i) const;
  domain::Side side(int i) const;
  Rings rings(int i) const;
  /// Whether argument `i` is `x` (of the same kind).
  bool is(int i, const Val& x) const { return at(i) == x; }

  /// The wire form "name(a,b,c)".
  std::string key() const;
  /// The atom of a wire key; nullopt for an unknown predicate, a wrong number of arguments or
  /// an argument that is not of its kind (a colour code out of range, a side that is none).
  static std::optional<Fact> parse(const std::string& key);
  bool operator==(const Fact& o) const { return pred == o.pred && v == o.v; }
  bool operator!=(const Fact& o) const { return !(*this == o); }
};

}  // namespace rcll::agent

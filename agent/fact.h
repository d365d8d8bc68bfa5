#pragma once
// The team's shared facts as typed atoms: a predicate id and a fixed number of typed values,
// the way a planner keeps a ground atom (Fast Downward's FactPair: a variable and a value;
// here: a predicate of a fixed arity over object ids, numbers and the colours, sides, ring
// counts and shelf spots of domain/). The predicates that describe workpieces and machines are
// the PDDL domain's own (agent/pddl/rcll-domain.pddl: names, argument order and constants), so
// the PDDL projection is a filter over these atoms (fact_pddl.h); the few the domain does not
// model are the executive's bookkeeping. Facts are parsed once when they arrive (peers'
// WM_UPDATE keys) and are built typed by the agent's own code; from then on they are compared
// as integers. The wire key is the atom's PDDL text, "wp-base-color(WP-1,BASE_RED)"; names and
// constants are written only there (key()), in logs and in the projection.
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

/// The shared predicates. The first group is the domain's; the default values of its
/// functions are not kept (a colour *_NONE, a slide filled with ZERO): a missing atom reads as
/// the default, and the projection writes it out (closed world).
enum class Pred : uint8_t {
  WpUsable,      // wp-usable(w): the workpiece exists and is in play
  WpBaseColor,   // wp-base-color(w, B)
  WpRing1Color,  // wp-ring1-color(w, R), and ring 2 and 3: the mounted rings, first first
  WpRing2Color,
  WpRing3Color,
  WpCapColor,    // wp-cap-color(w, C)
  WpAt,          // wp-at(w, m, side)
  Holding,       // holding(r, w)
  WpSpawnedFor,  // wp-spawned-for(w, r): a base reserved for a robot's next BS dispense
  CsBuffered,    // cs-buffered(m, C)
  RsFilledWith,  // rs-filled-with(m, N): bases on the RS slide, ZERO..THREE
  SpotFree,      // spot-free(m, spot): the carrier of this shelf spot is gone
  // the executive's bookkeeping, which the domain does not model
  WpOrder,      // wp-order(w, order-id)
  MpsHandling,  // mps-handling(m, op, colour code, w, ring-pos, cost): a machine process to run
  ResetMps,     // reset-mps(m): the machine needs a reset
  KeepFree,     // keep-free(m): keep the RS output free for the wp's next ring
  Delivered,    // delivered(order-id, n): our own delivery count
  Explored,     // explored(m, zone, rotation)
};
constexpr int kPredCount = static_cast<int>(Pred::Explored) + 1;
/// A workpiece's colours: base, ring 1..3, cap.
constexpr Pred kColourPreds[] = {Pred::WpBaseColor, Pred::WpRing1Color, Pred::WpRing2Color, Pred::WpRing3Color, Pred::WpCapColor};
constexpr int kMaxArity = 6;

/// What one argument of a predicate is (and how the wire writes it: the domain's constants).
enum class ArgKind : uint8_t {
  Object,  // an interned name (Obj)
  Int,     // a decimal number
  Base,    // domain::BaseColor: BASE_NONE .. BASE_CLEAR
  Ring,    // domain::RingColor: RING_NONE .. RING_YELLOW
  Cap,     // domain::CapColor: CAP_NONE, CAP_BLACK, CAP_GREY
  Side,    // domain::Side: INPUT, OUTPUT
  Count,   // a ring count 0..3: ZERO .. THREE
  Spot,    // a shelf spot 0..2: LEFT, MIDDLE, RIGHT
};

const char* to_string(Pred p);  // "wp-at"
int arity(Pred p);
ArgKind arg_kind(Pred p, int i);
std::optional<Pred> pred_from_string(const std::string& name);
/// The argument a fact is about: the workpiece of holding(r, w), else the first.
int subject_arg(Pred p);
/// Whether `p` holds at most one value per subject (a colour, a place, a holder, a count).
bool functional(Pred p);
/// The colour predicate of ring `i` (0..2).
Pred ring_pred(int i);
/// The domain's constant of value `v` of kind `k` ("BASE_RED", "TWO", "LEFT"), for the typed
/// kinds; throws std::invalid_argument out of range and for Object and Int.
std::string constant_name(ArgKind k, int32_t v);
/// And back; nullopt for a name that is no constant of that kind (WAIT is no machine side).
std::optional<int32_t> constant_value(ArgKind k, const std::string& name);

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
  Val(domain::RingColor c) : kind(ArgKind::Ring), v(static_cast<int32_t>(c)) {}
  Val(domain::CapColor c) : kind(ArgKind::Cap), v(static_cast<int32_t>(c)) {}
  Val(domain::Side s) : kind(ArgKind::Side), v(static_cast<int32_t>(s)) {}
  /// A ring count (0..3) and a shelf spot (0..2); throw std::logic_error out of range.
  static Val count(int n);
  static Val spot(int slot);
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
  Pred pred = Pred::WpUsable;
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
  domain::RingColor ring(int i) const;
  domain::CapColor cap(int i) const;
  domain::Side side(int i) const;
  /// The object the fact is about (argument subject_arg(pred)).
  Obj subject() const { return obj(subject_arg(pred)); }
  /// Whether argument `i` is `x` (of the same kind).
  bool is(int i, const Val& x) const { return at(i) == x; }

  /// Argument `i` as the wire and the domain write it (a name, a number, a constant).
  std::string arg_text(int i) const;
  /// The wire form "name(a,b,c)", the atom's PDDL text.
  std::string key() const;
  /// Whether the store keeps it: not a domain function's default (a colour *_NONE, ZERO bases).
  bool kept() const;
  /// The atom of a wire key; nullopt for an unknown predicate, a wrong number of arguments or
  /// an argument that is not of its kind (a colour that is no constant, a side that is none).
  static std::optional<Fact> parse(const std::string& key);
  /// The same from a predicate name and its arguments' text.
  static std::optional<Fact> parse(const std::string& pred, const std::vector<std::string>& args);
  bool operator==(const Fact& o) const { return pred == o.pred && v == o.v; }
  bool operator!=(const Fact& o) const { return !(*this == o); }
};

/// The colour atoms of a workpiece that the store keeps (none for *_NONE): base, rings, cap.
/// Throws std::logic_error for more than three rings or a mounted ring without a colour.
std::vector<Fact> colour_facts(const Val& w, domain::BaseColor b, const Rings& rings, domain::CapColor c);

}  // namespace rcll::agent

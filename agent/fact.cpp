#include "agent/fact.h"

#include <stdexcept>

namespace rcll::agent {

namespace {
using K = ArgKind;
struct PredInfo {
  const char* name;
  int arity;
  std::array<ArgKind, kMaxArity> kinds;
};
// The schema of the shared facts: names, arities and argument kinds (the domain's where the
// domain has the predicate: agent/pddl/rcll-domain.pddl).
const PredInfo kPreds[kPredCount] = {
    {"wp-usable", 1, {K::Object}},
    {"wp-base-color", 2, {K::Object, K::Base}},
    {"wp-ring1-color", 2, {K::Object, K::Ring}},
    {"wp-ring2-color", 2, {K::Object, K::Ring}},
    {"wp-ring3-color", 2, {K::Object, K::Ring}},
    {"wp-cap-color", 2, {K::Object, K::Cap}},
    {"wp-at", 3, {K::Object, K::Object, K::Side}},
    {"holding", 2, {K::Object, K::Object}},
    {"wp-spawned-for", 2, {K::Object, K::Object}},
    {"cs-buffered", 2, {K::Object, K::Cap}},
    {"rs-filled-with", 2, {K::Object, K::Count}},
    {"spot-free", 2, {K::Object, K::Spot}},
    {"wp-order", 2, {K::Object, K::Int}},
    {"mps-handling", 6, {K::Object, K::Object, K::Int, K::Object, K::Int, K::Int}},
    {"reset-mps", 1, {K::Object}},
    {"keep-free", 1, {K::Object}},
    {"delivered", 2, {K::Int, K::Int}},
    {"explored", 3, {K::Object, K::Int, K::Int}},
};

// The domain's constants of the typed kinds, by value.
const std::vector<std::string>& constants(ArgKind k) {
  static const std::vector<std::string> base{"BASE_NONE", "BASE_RED", "BASE_BLACK", "BASE_SILVER", "BASE_CLEAR"};
  static const std::vector<std::string> ring{"RING_NONE", "RING_BLUE", "RING_GREEN", "RING_ORANGE", "RING_YELLOW"};
  static const std::vector<std::string> cap{"CAP_NONE", "CAP_BLACK", "CAP_GREY"};
  static const std::vector<std::string> side{"", "INPUT", "OUTPUT"};  // domain::Side's values: no 0
  static const std::vector<std::string> count{"ZERO", "ONE", "TWO", "THREE"};
  static const std::vector<std::string> spot{"LEFT", "MIDDLE", "RIGHT"};
  static const std::vector<std::string> none;
  switch (k) {
    case K::Base: return base;
    case K::Ring: return ring;
    case K::Cap: return cap;
    case K::Side: return side;
    case K::Count: return count;
    case K::Spot: return spot;
    default: return none;
  }
}

// A canonical decimal ("0", "12", "-3"; no sign-only, no leading zeros, fits 9 digits).
std::optional<int32_t> parse_int(const std::string& s) {
  const std::size_t start = !s.empty() && s[0] == '-' ? 1 : 0;
  const std::size_t digits = s.size() - start;
  if (digits == 0 || digits > 9 || (s[start] == '0' && digits > 1) || (start && s == "-0")) return std::nullopt;
  for (std::size_t i = start; i < s.size(); ++i)
    if (s[i] < '0' || s[i] > '9') return std::nullopt;
  return static_cast<int32_t>(std::stol(s));
}

std::optional<int32_t> parse_arg(ArgKind k, const std::string& s) {
  if (k == K::Object) return static_cast<int32_t>(Obj(s).id());
  if (k == K::Int) return parse_int(s);
  return constant_value(k, s);
}

std::string format_arg(ArgKind k, int32_t v) {
  if (k == K::Object) return Obj::from_id(static_cast<uint32_t>(v)).name();
  if (k == K::Int) return std::to_string(v);
  return constant_name(k, v);
}

const char* const kKindNames[] = {"object", "number", "base colour", "ring colour", "cap colour", "side", "ring count", "shelf spot"};
}  // namespace

const char* to_string(Pred p) { return kPreds[static_cast<int>(p)].name; }
int arity(Pred p) { return kPreds[static_cast<int>(p)].arity; }
ArgKind arg_kind(Pred p, int i) { return kPreds[static_cast<int>(p)].kinds[static_cast<std::size_t>(i)]; }
int subject_arg(Pred p) { return p == Pred::Holding ? 1 : 0; }

bool functional(Pred p) {
  switch (p) {
    case Pred::WpBaseColor: case Pred::WpRing1Color: case Pred::WpRing2Color: case Pred::WpRing3Color:
    case Pred::WpCapColor: case Pred::WpAt: case Pred::Holding: case Pred::WpSpawnedFor: case Pred::CsBuffered:
    case Pred::RsFilledWith:
      return true;
    default:
      return false;
  }
}

Pred ring_pred(int i) {
  if (i < 0 || i > 2) throw std::logic_error("no ring " + std::to_string(i + 1));
  return static_cast<Pred>(static_cast<int>(Pred::WpRing1Color) + i);
}

std::optional<Pred> pred_from_string(const std::string& name) {
  for (int i = 0; i < kPredCount; ++i)
    if (name == kPreds[i].name) return static_cast<Pred>(i);
  return std::nullopt;
}

std::string constant_name(ArgKind k, int32_t v) {
  const auto& names = constants(k);
  if (v < 0 || v >= static_cast<int32_t>(names.size()) || names[static_cast<std::size_t>(v)].empty())
    throw std::invalid_argument(std::string("no PDDL constant for ") + kKindNames[static_cast<int>(k)] + " " + std::to_string(v));
  return names[static_cast<std::size_t>(v)];
}

std::optional<int32_t> constant_value(ArgKind k, const std::string& name) {
  const auto& names = constants(k);
  for (std::size_t i = 0; i < names.size(); ++i)
    if (!name.empty() && names[i] == name) return static_cast<int32_t>(i);
  return std::nullopt;
}

Val Val::count(int n) {
  if (n < 0 || n > 3) throw std::logic_error("ring count " + std::to_string(n) + " out of 0..3");
  return raw(ArgKind::Count, n);
}

Val Val::spot(int slot) {
  if (slot < 0 || slot > 2) throw std::logic_error("shelf spot " + std::to_string(slot) + " out of 0..2");
  return raw(ArgKind::Spot, slot);
}

Val Val::number(const std::string& text) {
  auto n = parse_int(text);
  if (!n) throw std::logic_error("not a number: '" + text + "'");
  return Val(static_cast<int>(*n));
}

Fact::Fact(Pred p, std::initializer_list<Val> args) : pred(p) {
  if (static_cast<int>(args.size()) != arity(p))
    throw std::logic_error(std::string("fact ") + to_string(p) + " with " + std::to_string(args.size()) + " arguments");
  int i = 0;
  for (const Val& a : args) {
    if (a.kind != arg_kind(p, i))
      throw std::logic_error(std::string("fact ") + to_string(p) + ": argument " + std::to_string(i + 1) + " of the wrong kind");
    v[static_cast<std::size_t>(i++)] = a.v;
  }
}

Obj Fact::obj(int i) const {
  if (arg_kind(pred, i) != ArgKind::Object) throw std::logic_error(std::string(to_string(pred)) + ": argument is no object");
  return Obj::from_id(static_cast<uint32_t>(v[static_cast<std::size_t>(i)]));
}
int Fact::num(int i) const { return v[static_cast<std::size_t>(i)]; }
domain::BaseColor Fact::base(int i) const { return static_cast<domain::BaseColor>(v[static_cast<std::size_t>(i)]); }
domain::RingColor Fact::ring(int i) const { return static_cast<domain::RingColor>(v[static_cast<std::size_t>(i)]); }
domain::CapColor Fact::cap(int i) const { return static_cast<domain::CapColor>(v[static_cast<std::size_t>(i)]); }
domain::Side Fact::side(int i) const { return static_cast<domain::Side>(v[static_cast<std::size_t>(i)]); }

std::string Fact::arg_text(int i) const { return format_arg(arg_kind(pred, i), v[static_cast<std::size_t>(i)]); }

std::string Fact::key() const {
  std::string s = std::string(to_string(pred)) + "(";
  for (int i = 0; i < size(); ++i) s += (i ? "," : "") + arg_text(i);
  return s + ")";
}

bool Fact::kept() const {
  switch (pred) {
    case Pred::WpBaseColor: case Pred::WpRing1Color: case Pred::WpRing2Color: case Pred::WpRing3Color:
    case Pred::WpCapColor: case Pred::RsFilledWith: case Pred::CsBuffered:
      return v[1] != 0;  // BASE_NONE, RING_NONE, CAP_NONE, ZERO
    default:
      return true;
  }
}

std::optional<Fact> Fact::parse(const std::string& key) {
  const auto open = key.find('(');
  if (open == std::string::npos || key.back() != ')') return std::nullopt;
  std::vector<std::string> parts;
  const std::string inner = key.substr(open + 1, key.size() - open - 2);
  for (std::size_t start = 0; !inner.empty();) {
    const auto comma = inner.find(',', start);
    parts.push_back(inner.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return parse(key.substr(0, open), parts);
}

std::optional<Fact> Fact::parse(const std::string& pred, const std::vector<std::string>& args) {
  const auto p = pred_from_string(pred);
  if (!p || static_cast<int>(args.size()) != arity(*p)) return std::nullopt;
  Fact f;
  f.pred = *p;
  // values first, names last: a rejected key interns nothing
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < arity(*p); ++i) {
      const ArgKind k = arg_kind(*p, i);
      if ((k == ArgKind::Object) != (pass == 1)) continue;
      auto x = parse_arg(k, args[static_cast<std::size_t>(i)]);
      if (!x) return std::nullopt;
      f.v[static_cast<std::size_t>(i)] = *x;
    }
  return f;
}

std::vector<Fact> colour_facts(const Val& w, domain::BaseColor b, const Rings& rings, domain::CapColor c) {
  if (rings.size() > 3) throw std::logic_error("more than three rings");
  std::vector<Fact> out;
  if (b != domain::BaseColor::None) out.push_back(Fact{Pred::WpBaseColor, {w, b}});
  for (std::size_t i = 0; i < rings.size(); ++i) {
    if (rings[i] == domain::RingColor::None) throw std::logic_error("a mounted ring without a colour");
    out.push_back(Fact{ring_pred(static_cast<int>(i)), {w, rings[i]}});
  }
  if (c != domain::CapColor::None) out.push_back(Fact{Pred::WpCapColor, {w, c}});
  return out;
}

}  // namespace rcll::agent

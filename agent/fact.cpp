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
// The schema of the shared facts: names, arities and argument kinds.
const PredInfo kPreds[kPredCount] = {
    {"wp", 1, {K::Object}},
    {"wp-col", 4, {K::Object, K::Base, K::Rings, K::Cap}},
    {"wp-at", 3, {K::Object, K::Object, K::Side}},
    {"wp-held", 2, {K::Object, K::Object}},
    {"wp-order", 2, {K::Object, K::Int}},
    {"spawned-for", 2, {K::Object, K::Object}},
    {"cs-buffered", 2, {K::Object, K::Cap}},
    {"rs-filled", 2, {K::Object, K::Int}},
    {"shelf-taken", 2, {K::Object, K::Int}},
    {"mps-handling", 6, {K::Object, K::Object, K::Int, K::Object, K::Int, K::Int}},
    {"reset-mps", 1, {K::Object}},
    {"keep-free", 1, {K::Object}},
    {"delivered", 2, {K::Int, K::Int}},
    {"explored", 3, {K::Object, K::Int, K::Int}},
};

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
  if (k == K::Side) {
    if (s == "INPUT") return static_cast<int32_t>(domain::Side::Input);
    if (s == "OUTPUT") return static_cast<int32_t>(domain::Side::Output);
    return std::nullopt;
  }
  auto n = parse_int(s);
  if (!n) return std::nullopt;
  if (k == K::Base && (*n < 0 || *n > 4)) return std::nullopt;
  if (k == K::Cap && (*n < 0 || *n > 2)) return std::nullopt;
  if (k == K::Rings) {
    if (*n == 0) return 0;
    if (s.size() > 3) return std::nullopt;
    for (char ch : s)
      if (ch < '1' || ch > '4') return std::nullopt;
  }
  return n;
}

std::string format_arg(ArgKind k, int32_t v) {
  if (k == K::Object) return Obj::from_id(static_cast<uint32_t>(v)).name();
  if (k == K::Side) return domain::to_string(static_cast<domain::Side>(v));
  return std::to_string(v);
}
}  // namespace

const char* to_string(Pred p) { return kPreds[static_cast<int>(p)].name; }
int arity(Pred p) { return kPreds[static_cast<int>(p)].arity; }
ArgKind arg_kind(Pred p, int i) { return kPreds[static_cast<int>(p)].kinds[static_cast<std::size_t>(i)]; }

std::optional<Pred> pred_from_string(const std::string& name) {
  for (int i = 0; i < kPredCount; ++i)
    if (name == kPreds[i].name) return static_cast<Pred>(i);
  return std::nullopt;
}

Val::Val(const Rings& r) : kind(ArgKind::Rings) {
  if (r.size() > 3) throw std::logic_error("more than three rings");
  for (auto c : r) {
    if (c == domain::RingColor::None) throw std::logic_error("a mounted ring without a colour");
    v = v * 10 + static_cast<int32_t>(c);
  }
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
domain::CapColor Fact::cap(int i) const { return static_cast<domain::CapColor>(v[static_cast<std::size_t>(i)]); }
domain::Side Fact::side(int i) const { return static_cast<domain::Side>(v[static_cast<std::size_t>(i)]); }

Rings Fact::rings(int i) const {
  Rings out;
  for (int32_t n = v[static_cast<std::size_t>(i)]; n > 0; n /= 10) out.insert(out.begin(), static_cast<domain::RingColor>(n % 10));
  return out;
}

std::string Fact::key() const {
  std::string s = std::string(to_string(pred)) + "(";
  for (int i = 0; i < size(); ++i) s += (i ? "," : "") + format_arg(arg_kind(pred, i), v[static_cast<std::size_t>(i)]);
  return s + ")";
}

std::optional<Fact> Fact::parse(const std::string& key) {
  const auto open = key.find('(');
  if (open == std::string::npos || key.back() != ')') return std::nullopt;
  const auto p = pred_from_string(key.substr(0, open));
  if (!p) return std::nullopt;
  std::vector<std::string> parts;
  const std::string inner = key.substr(open + 1, key.size() - open - 2);
  for (std::size_t start = 0; !inner.empty();) {
    const auto comma = inner.find(',', start);
    parts.push_back(inner.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (static_cast<int>(parts.size()) != arity(*p)) return std::nullopt;
  Fact f;
  f.pred = *p;
  // values first, names last: a rejected key interns nothing
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < arity(*p); ++i) {
      const ArgKind k = arg_kind(*p, i);
      if ((k == ArgKind::Object) != (pass == 1)) continue;
      auto x = parse_arg(k, parts[static_cast<std::size_t>(i)]);
      if (!x) return std::nullopt;
      f.v[static_cast<std::size_t>(i)] = *x;
    }
  return f;
}

}  // namespace rcll::agent

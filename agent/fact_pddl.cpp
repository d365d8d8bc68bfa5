#include "agent/fact_pddl.h"

#include <algorithm>
#include <stdexcept>

namespace rcll::agent {

namespace {
using pddl::Atom;

const std::vector<std::string> kBase{"BASE_NONE", "BASE_RED", "BASE_BLACK", "BASE_SILVER", "BASE_CLEAR"};
const std::vector<std::string> kRing{"RING_NONE", "RING_BLUE", "RING_GREEN", "RING_ORANGE", "RING_YELLOW"};
const std::vector<std::string> kCap{"CAP_NONE", "CAP_BLACK", "CAP_GREY"};
const std::vector<std::string> kNum{"ZERO", "ONE", "TWO", "THREE"};
const std::vector<std::string> kSpot{"LEFT", "MIDDLE", "RIGHT"};

std::string name_of(int c, const std::vector<std::string>& names, const char* what) {
  if (c < 0 || c >= static_cast<int>(names.size()))
    throw std::invalid_argument(std::string("no PDDL constant for ") + what + " " + std::to_string(c));
  return names[static_cast<std::size_t>(c)];
}
std::optional<int> index_of(const std::string& n, const std::vector<std::string>& names) {
  auto it = std::find(names.begin(), names.end(), n);
  if (it == names.end()) return std::nullopt;
  return static_cast<int>(it - names.begin());
}

// A workpiece's colours: base, three ring slots, cap.
void colours(std::vector<Atom>& out, const std::string& w, domain::BaseColor b, const Rings& rs, domain::CapColor c) {
  out.push_back({"wp-base-color", {w, pddl_name(b)}});
  for (std::size_t i = 0; i < 3; ++i)
    out.push_back({"wp-ring" + std::to_string(i + 1) + "-color", {w, pddl_name(i < rs.size() ? rs[i] : domain::RingColor::None)}});
  out.push_back({"wp-cap-color", {w, pddl_name(c)}});
}
}  // namespace

bool in_domain(Pred p) {
  switch (p) {
    case Pred::Wp: case Pred::WpCol: case Pred::WpAt: case Pred::WpHeld: case Pred::SpawnedFor:
    case Pred::CsBuffered: case Pred::RsFilled: case Pred::ShelfTaken:
      return true;
    default:
      return false;
  }
}

std::vector<Atom> domain_atoms(const Fact& f) {
  std::vector<Atom> out;
  switch (f.pred) {
    case Pred::Wp: out.push_back({"wp-usable", {f.name(0)}}); break;
    case Pred::WpCol: colours(out, f.name(0), f.base(1), f.rings(2), f.cap(3)); break;
    case Pred::WpAt: out.push_back({"wp-at", {f.name(0), f.name(1), domain::to_string(f.side(2))}}); break;
    case Pred::WpHeld: out.push_back({"holding", {f.name(1), f.name(0)}}); break;
    case Pred::SpawnedFor:
      out.push_back({"wp-spawned-for", {f.name(0), f.name(1)}});
      out.push_back({"wp-unused", {f.name(0)}});
      colours(out, f.name(0), domain::BaseColor::None, {}, domain::CapColor::None);
      break;
    case Pred::CsBuffered:
      if (f.cap(1) != domain::CapColor::None) out.push_back({"cs-buffered", {f.name(0), pddl_name(f.cap(1))}});
      break;
    case Pred::RsFilled: out.push_back({"rs-filled-with", {f.name(0), pddl_num(std::min(f.num(1), 3))}}); break;
    case Pred::ShelfTaken:
      if (f.num(1) >= 0 && f.num(1) < 3) out.push_back({"spot-free", {f.name(0), pddl_spot(f.num(1))}});
      break;
    default: break;  // the executive's bookkeeping
  }
  return out;
}

namespace {
// The last atom of `pred` whose argument `i` is `x`.
const Atom* last_atom(const pddl::State& s, const char* pred, std::size_t i, const std::string& x) {
  const Atom* found = nullptr;
  for (const auto& a : s.atoms)
    if (a.predicate == pred && a.args.size() > i && a.args[i] == x) found = &a;
  return found;
}
std::string arg_or(const Atom* a, std::size_t i, const char* none) { return a && a->args.size() > i ? a->args[i] : none; }
}  // namespace

std::optional<Fact> domain_fact(const pddl::State& s, Pred p, const std::string& subject) {
  const std::string& w = subject;
  switch (p) {
    case Pred::Wp:
      if (s.holds(Atom{"wp-usable", {w}})) return Fact{Pred::Wp, {w}};
      return std::nullopt;
    case Pred::WpCol: {
      Rings rings;
      for (const char* k : {"wp-ring1-color", "wp-ring2-color", "wp-ring3-color"})
        for (const auto& a : s.atoms)
          if (a.predicate == k && a.args.size() == 2 && a.args[0] == w && a.args[1] != "RING_NONE")
            rings.push_back(ring_of_pddl(a.args[1]).value_or(domain::RingColor::None));
      const auto b = base_of_pddl(arg_or(last_atom(s, "wp-base-color", 0, w), 1, "BASE_NONE"));
      const auto c = cap_of_pddl(arg_or(last_atom(s, "wp-cap-color", 0, w), 1, "CAP_NONE"));
      return Fact{Pred::WpCol, {w, b.value_or(domain::BaseColor::None), rings, c.value_or(domain::CapColor::None)}};
    }
    case Pred::WpAt: {
      const Atom* a = last_atom(s, "wp-at", 0, w);
      if (!a || a->args.size() != 3) return std::nullopt;
      const auto side = side_of_pddl(a->args[2]);
      if (!side) throw std::logic_error("wp-at with side " + a->args[2]);
      return Fact{Pred::WpAt, {w, a->args[1], *side}};
    }
    case Pred::WpHeld: {
      const Atom* a = last_atom(s, "holding", 1, w);
      if (!a || a->args.size() != 2) return std::nullopt;
      return Fact{Pred::WpHeld, {w, a->args[0]}};
    }
    case Pred::SpawnedFor: {
      const Atom* a = last_atom(s, "wp-spawned-for", 0, w);
      if (!a || a->args.size() != 2) return std::nullopt;
      return Fact{Pred::SpawnedFor, {w, a->args[1]}};
    }
    case Pred::CsBuffered: {
      const Atom* a = last_atom(s, "cs-buffered", 0, w);
      if (!a || a->args.size() != 2) return std::nullopt;
      return Fact{Pred::CsBuffered, {w, cap_of_pddl(a->args[1]).value_or(domain::CapColor::None)}};
    }
    case Pred::RsFilled: {
      const Atom* a = last_atom(s, "rs-filled-with", 0, w);
      if (!a || a->args.size() != 2 || a->args[1] == "ZERO") return std::nullopt;
      return Fact{Pred::RsFilled, {w, num_of_pddl(a->args[1]).value_or(0)}};
    }
    default:
      return std::nullopt;
  }
}

std::vector<Fact> domain_shelf(const pddl::State& s, const std::string& m) {
  std::vector<Fact> out;
  for (int n = 0; n < 3; ++n)
    if (s.holds(Atom{"spot-free", {m, pddl_spot(n)}})) out.push_back(Fact{Pred::ShelfTaken, {m, n}});
  return out;
}

std::string pddl_base(int c) { return name_of(c, kBase, "base colour"); }
std::string pddl_ring(int c) { return name_of(c, kRing, "ring colour"); }
std::string pddl_cap(int c) { return name_of(c, kCap, "cap colour"); }
std::string pddl_num(int n) { return name_of(n, kNum, "ring count"); }
std::string pddl_spot(int slot) { return name_of(slot, kSpot, "shelf slot"); }
std::string pddl_order(int id) { return "O" + std::to_string(id); }

std::optional<domain::BaseColor> base_of_pddl(const std::string& n) {
  auto i = index_of(n, kBase);
  return i ? std::optional(static_cast<domain::BaseColor>(*i)) : std::nullopt;
}
std::optional<domain::RingColor> ring_of_pddl(const std::string& n) {
  auto i = index_of(n, kRing);
  return i ? std::optional(static_cast<domain::RingColor>(*i)) : std::nullopt;
}
std::optional<domain::CapColor> cap_of_pddl(const std::string& n) {
  auto i = index_of(n, kCap);
  return i ? std::optional(static_cast<domain::CapColor>(*i)) : std::nullopt;
}
std::optional<int> num_of_pddl(const std::string& n) { return index_of(n, kNum); }
std::optional<domain::Side> side_of_pddl(const std::string& n) {
  if (n == "INPUT") return domain::Side::Input;
  if (n == "OUTPUT") return domain::Side::Output;
  return std::nullopt;
}

}  // namespace rcll::agent

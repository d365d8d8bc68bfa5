#include "agent/fact_pddl.h"

namespace rcll::agent {

bool in_domain(Pred p) { return static_cast<int>(p) <= static_cast<int>(Pred::SpotFree); }

std::optional<pddl::Atom> domain_atom(const Fact& f) {
  if (!in_domain(f.pred)) return std::nullopt;
  pddl::Atom a{to_string(f.pred), {}};
  for (int i = 0; i < f.size(); ++i) a.args.push_back(f.arg_text(i));
  return a;
}

std::optional<Fact> fact_of_atom(const pddl::Atom& a) {
  auto f = Fact::parse(a.predicate, a.args);
  if (!f || !in_domain(f->pred)) return std::nullopt;
  return f;
}

std::vector<Fact> state_facts(const pddl::State& s, Pred p, const std::string& subject) {
  std::vector<Fact> out;
  const char* name = to_string(p);
  const auto i = static_cast<std::size_t>(subject_arg(p));
  for (const auto& a : s.atoms)
    if (a.predicate == name && a.args.size() > i && a.args[i] == subject)
      if (auto f = fact_of_atom(a)) out.push_back(*f);
  return out;
}

std::optional<Fact> last_state_fact(const pddl::State& s, Pred p, const std::string& subject) {
  auto all = state_facts(s, p, subject);
  if (all.empty()) return std::nullopt;
  return all.back();
}

std::string pddl_base(int c) { return constant_name(ArgKind::Base, c); }
std::string pddl_ring(int c) { return constant_name(ArgKind::Ring, c); }
std::string pddl_cap(int c) { return constant_name(ArgKind::Cap, c); }
std::string pddl_num(int n) { return constant_name(ArgKind::Count, n); }
std::string pddl_spot(int slot) { return constant_name(ArgKind::Spot, slot); }
std::string pddl_order(int id) { return "O" + std::to_string(id); }

}  // namespace rcll::agent

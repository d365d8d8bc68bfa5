#pragma once
// The shared facts as the PDDL domain's atoms (agent/pddl/rcll-domain.pddl). The facts of the
// first group of Pred (fact.h) are the domain's own atoms, with the same names, argument order
// and constants, so reading them in the domain is a filter, and reading a domain state back
// is parsing its atoms; the executive's bookkeeping (wp-order, mps-handling, reset-mps,
// keep-free, delivered, explored) has no atom. What the store does not keep (a colour *_NONE,
// a slide with ZERO bases) is the closed world the projection adds (pddl_bridge.cpp).
#include <optional>
#include <string>
#include <vector>

#include "agent/fact.h"
#include "agent/pddl/state.h"

namespace rcll::agent {

/// Whether predicate `p` is one of the domain's (the first group of Pred).
bool in_domain(Pred p);
/// The domain atom of `f` (in_domain(f.pred)), e.g. wp-base-color(WP-1,BASE_RED); nullopt for
/// the executive's bookkeeping.
std::optional<pddl::Atom> domain_atom(const Fact& f);
/// The fact of a domain atom; nullopt for an atom of a predicate that is not shared (can-hold,
/// mps-state, a goal's private atoms) or whose arguments are not of their kinds.
std::optional<Fact> fact_of_atom(const pddl::Atom& a);
/// The facts of `p` about `subject` (argument subject_arg(p)) that state `s` holds, in the
/// state's order (the last counts for a functional predicate).
std::vector<Fact> state_facts(const pddl::State& s, Pred p, const std::string& subject);
/// The last of them, if any.
std::optional<Fact> last_state_fact(const pddl::State& s, Pred p, const std::string& subject);

// The domain's constants of the typed values (constant_name() of fact.h); they throw
// std::invalid_argument out of range (the colour codes of the refbox messages, which are ints).
std::string pddl_base(int c);     // 0 BASE_NONE, 1 BASE_RED .. 4 BASE_CLEAR
std::string pddl_ring(int c);     // 0 RING_NONE, 1 RING_BLUE .. 4 RING_YELLOW
std::string pddl_cap(int c);      // 0 CAP_NONE, 1 CAP_BLACK, 2 CAP_GREY
std::string pddl_num(int n);      // 0 ZERO .. 3 THREE
std::string pddl_spot(int slot);  // 0 LEFT, 1 MIDDLE, 2 RIGHT
std::string pddl_order(int id);   // "O3"
inline std::string pddl_name(domain::BaseColor c) { return pddl_base(static_cast<int>(c)); }
inline std::string pddl_name(domain::RingColor c) { return pddl_ring(static_cast<int>(c)); }
inline std::string pddl_name(domain::CapColor c) { return pddl_cap(static_cast<int>(c)); }

}  // namespace rcll::agent

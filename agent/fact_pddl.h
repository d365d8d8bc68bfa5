#pragma once
// The shared facts in the PDDL domain's vocabulary (agent/pddl/rcll-domain.pddl): the one table
// that says how each shared predicate reads as domain atoms, and the domain's constants for the
// typed values (colours, sides, ring counts, shelf spots) in both directions. The projection
// (pddl_bridge.cpp) selects the facts about an action's objects and reads them through
// domain_atoms(); the write-back reads an effect's atoms back into facts through the same names.
#include <optional>
#include <string>
#include <vector>

#include "agent/fact.h"
#include "agent/pddl/state.h"

namespace rcll::agent {

/// How a shared fact reads in the domain:
///   wp(w)                  wp-usable(w)
///   wp-col(w, b, rs, c)    wp-base-color(w, B), wp-ring1..3-color(w, R or RING_NONE), wp-cap-color(w, C)
///   wp-at(w, m, side)      wp-at(w, m, SIDE)
///   wp-held(w, r)          holding(r, w)
///   spawned-for(w, r)      wp-spawned-for(w, r), wp-unused(w) and no colours (*_NONE): a base not yet dispensed
///   cs-buffered(m, c)      cs-buffered(m, C) (none for CAP_NONE)
///   rs-filled(m, n)        rs-filled-with(m, N) (N at most THREE, the domain's largest count)
///   shelf-taken(m, slot)   spot-free(m, LEFT|MIDDLE|RIGHT) (a spot whose carrier is gone)
/// and no atoms for the executive's bookkeeping the domain does not model (wp-order,
/// mps-handling, reset-mps, keep-free, delivered, explored). Throws std::invalid_argument for a
/// value the domain has no constant for (a negative slide count).
std::vector<pddl::Atom> domain_atoms(const Fact& f);
/// Whether predicate `p` has a reading in the domain (the first group above).
bool in_domain(Pred p);

/// And back, the same table read the other way: the fact of predicate `p` (in_domain(p), not
/// shelf-taken) about `subject` that domain state `s` holds, or nullopt. The last matching atom
/// counts; wp-col is always a fact (a colour without its atom reads as none); wp-at, wp-held
/// and spawned-for read their place, holder and robot; rs-filled is none at ZERO. Throws
/// std::logic_error for a wp-at whose side is no machine side.
std::optional<Fact> domain_fact(const pddl::State& s, Pred p, const std::string& subject);
/// The taken shelf slots of machine `m` in `s` (shelf-taken per spot-free atom).
std::vector<Fact> domain_shelf(const pddl::State& s, const std::string& m);

// The domain's constants of the typed values; pddl_* of an int throw std::invalid_argument
// out of range (the colour codes of the refbox messages, which are ints).
std::string pddl_base(int c);   // 0 BASE_NONE, 1 BASE_RED .. 4 BASE_CLEAR
std::string pddl_ring(int c);   // 0 RING_NONE, 1 RING_BLUE .. 4 RING_YELLOW
std::string pddl_cap(int c);    // 0 CAP_NONE, 1 CAP_BLACK, 2 CAP_GREY
std::string pddl_num(int n);    // 0 ZERO .. 3 THREE
std::string pddl_spot(int slot);  // 0 LEFT, 1 MIDDLE, 2 RIGHT
std::string pddl_order(int id);  // "O3"
inline std::string pddl_name(domain::BaseColor c) { return pddl_base(static_cast<int>(c)); }
inline std::string pddl_name(domain::RingColor c) { return pddl_ring(static_cast<int>(c)); }
inline std::string pddl_name(domain::CapColor c) { return pddl_cap(static_cast<int>(c)); }

// And back: nullopt for a name that is no such constant.
std::optional<domain::BaseColor> base_of_pddl(const std::string& n);
std::optional<domain::RingColor> ring_of_pddl(const std::string& n);
std::optional<domain::CapColor> cap_of_pddl(const std::string& n);
std::optional<int> num_of_pddl(const std::string& n);   // ZERO .. THREE
std::optional<domain::Side> side_of_pddl(const std::string& n);  // INPUT, OUTPUT (WAIT is no machine side of a workpiece)

}  // namespace rcll::agent

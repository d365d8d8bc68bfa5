#pragma once
// A PDDL domain as parsed from a file: the subset the RCLL production domain needs.
//
//   (define (domain NAME)
//     (:requirements :strips :typing ...)      ; recorded, not interpreted
//     (:types a b - parent c)                   ; "object" is the implicit root type
//     (:constants X Y - type)
//     (:predicates (p ?x - type ?y - type) ...)
//     (:action NAME :parameters (?x - type ...) :precondition F :effect E) ...)
//
// Formulas F: (and F*) (or F*) (not F) (= t t) (imply F F) (p t*); terms are ?variables
// (parameters) or constants. Effects E: (and E*) (not (p t*)) (p t*) (when F E).
// Comments start with ';'. Names are case-sensitive. The parser checks declared types,
// predicates, constants, arities, argument types and unbound variables, and throws
// rcll::domain::InputError "file:line:col: expected ..." on the first problem.
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace rcll::agent::pddl {

/// A term of a formula: a parameter (index into Action::params) or a constant name.
struct Term {
  bool is_var = false;
  int var = -1;            // parameter index when is_var
  std::string name;        // constant name, or the variable name including '?'
};

/// A precondition / condition formula.
struct Formula {
  enum class Kind { And, Or, Not, Imply, Equals, Atom };
  Kind kind = Kind::And;
  std::vector<Formula> children;  // And/Or: any number; Not: 1; Imply: 2 (if, then)
  std::string predicate;          // Atom
  std::vector<Term> terms;        // Atom: arguments; Equals: the two terms
  int line = 0, col = 0;          // position in the domain file
};

/// An effect: a literal, or a conditional effect (when cond then*), in a flat list.
struct Effect {
  bool conditional = false;
  // literal (conditional == false)
  bool positive = true;
  std::string predicate;
  std::vector<Term> terms;
  // conditional
  Formula condition;
  std::vector<Effect> then;
};

struct TypedName {
  std::string name;  // "?m" for parameters
  std::string type;  // "object" if none was given
};

struct PredicateDecl {
  std::string name;
  std::vector<TypedName> params;
};

struct ActionDecl {
  std::string name;
  std::vector<TypedName> params;
  Formula precondition;          // empty And = always true
  std::vector<Effect> effects;   // the top-level conjunction, flattened
  int line = 0;                  // line of "(:action"
};

/// The parsed domain. Const after parsing.
struct Domain {
  std::string name;
  std::string file;                                   // as given to the parser
  std::vector<std::string> requirements;              // e.g. ":typing", in file order
  std::map<std::string, std::string> type_parent;     // type -> parent ("object" -> "")
  std::map<std::string, std::string> constants;       // constant -> type
  std::map<std::string, PredicateDecl> predicates;
  std::map<std::string, ActionDecl> actions;
  std::vector<std::string> action_order;              // names in file order

  /// True if `type` is `ancestor` or one of its descendants.
  bool is_subtype(const std::string& type, const std::string& ancestor) const;
  const ActionDecl* action(const std::string& name) const;
};

/// Parses domain text. `file` is used in error messages only.
/// Throws rcll::domain::InputError("file:line:col: expected ...").
Domain parse_domain(const std::string& text, const std::string& file = "<pddl>");
/// Reads and parses a file (InputError if it cannot be read).
Domain load_domain(const std::string& path);
/// Directory of the shipped domain files (the RCLL_AGENT_PDDL_DIR compile definition).
std::string pddl_dir();
/// pddl_dir() + "/rcll-domain.pddl".
std::string rcll_domain_path();

}  // namespace rcll::agent::pddl

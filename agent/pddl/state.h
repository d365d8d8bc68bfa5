#pragma once
// The symbolic state the PDDL action model works on: a set of ground atoms plus the typed
// objects they talk about. Closed world: an atom not in the set is false. Ordered containers
// only, so iteration (and everything printed from it) is deterministic.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace rcll::agent::pddl {

/// A ground atom, e.g. wp-at(WP1, C-CS1, OUTPUT). Names are case-sensitive, as written.
struct Atom {
  std::string predicate;
  std::vector<std::string> args;

  /// The canonical key "wp-at(WP1,C-CS1,OUTPUT)" (nullary: "self()" is written "self").
  /// This is also the key format of rcll::wm_update_t.
  std::string key() const;
  /// Parses a key as written by key(); also accepts PDDL syntax "(wp-at WP1 C-CS1 OUTPUT)".
  /// Returns nullopt on malformed text.
  static std::optional<Atom> parse(const std::string& text);

  bool operator<(const Atom& o) const { return predicate != o.predicate ? predicate < o.predicate : args < o.args; }
  bool operator==(const Atom& o) const { return predicate == o.predicate && args == o.args; }
  bool operator!=(const Atom& o) const { return !(*this == o); }
};

/// A possibly negated atom (an effect or a pending sensed fact).
struct Literal {
  Atom atom;
  bool positive = true;
  std::string str() const { return (positive ? "" : "!") + atom.key(); }
  bool operator<(const Literal& o) const { return atom != o.atom ? atom < o.atom : positive < o.positive; }
  bool operator==(const Literal& o) const { return atom == o.atom && positive == o.positive; }
};

/// Facts and objects. Objects map a name to its most specific type (e.g. "WP1" -> "workpiece");
/// the domain's constants are known to the action model and need not be added here.
struct State {
  std::set<Atom> atoms;
  std::map<std::string, std::string> objects;

  bool holds(const Atom& a) const { return atoms.count(a) > 0; }
  /// holds(Atom::parse(key)); false for a malformed key.
  bool holds(const std::string& key) const;
  void add(const Atom& a) { atoms.insert(a); }
  void remove(const Atom& a) { atoms.erase(a); }
  /// Adds the atom of a key (throws std::invalid_argument on a malformed key).
  void add(const std::string& key);
  void remove(const std::string& key);
  void apply(const Literal& l) { l.positive ? add(l.atom) : remove(l.atom); }
  void add_object(const std::string& name, const std::string& type) { objects[name] = type; }
};

}  // namespace rcll::agent::pddl

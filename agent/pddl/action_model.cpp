#include "agent/pddl/action_model.h"

#include <algorithm>
#include <stdexcept>

namespace rcll::agent::pddl {

namespace {

const std::string& ground_term(const Term& t, const std::vector<std::string>& args) {
  return t.is_var ? args[static_cast<std::size_t>(t.var)] : t.name;
}

Atom ground_atom(const std::string& pred, const std::vector<Term>& terms, const std::vector<std::string>& args) {
  Atom a;
  a.predicate = pred;
  for (const auto& t : terms) a.args.push_back(ground_term(t, args));
  return a;
}

bool eval(const Formula& f, const std::vector<std::string>& args, const State& s) {
  switch (f.kind) {
    case Formula::Kind::And:
      for (const auto& c : f.children)
        if (!eval(c, args, s)) return false;
      return true;
    case Formula::Kind::Or:
      for (const auto& c : f.children)
        if (eval(c, args, s)) return true;
      return false;
    case Formula::Kind::Not:
      return !eval(f.children[0], args, s);
    case Formula::Kind::Imply:
      return !eval(f.children[0], args, s) || eval(f.children[1], args, s);
    case Formula::Kind::Equals:
      return ground_term(f.terms[0], args) == ground_term(f.terms[1], args);
    case Formula::Kind::Atom:
      return s.holds(ground_atom(f.predicate, f.terms, args));
  }
  return false;
}

std::string describe(const Formula& f, const std::vector<std::string>& args) {
  switch (f.kind) {
    case Formula::Kind::Atom:
      return ground_atom(f.predicate, f.terms, args).key();
    case Formula::Kind::Equals:
      return "(= " + ground_term(f.terms[0], args) + " " + ground_term(f.terms[1], args) + ")";
    case Formula::Kind::Not: {
      const Formula& c = f.children[0];
      if (c.kind == Formula::Kind::Atom) return "!" + describe(c, args);
      return "(not " + describe(c, args) + ")";
    }
    default: {
      std::string s = f.kind == Formula::Kind::And ? "(and" : f.kind == Formula::Kind::Or ? "(or" : "(imply";
      for (const auto& c : f.children) s += " " + describe(c, args);
      return s + ")";
    }
  }
}

void collect(const std::vector<Effect>& effects, const std::vector<std::string>& args, const State& s,
             std::vector<Literal>& out) {
  for (const auto& e : effects) {
    if (e.conditional) {
      if (eval(e.condition, args, s)) collect(e.then, args, s, out);
    } else {
      out.push_back({ground_atom(e.predicate, e.terms, args), e.positive});
    }
  }
}

template <class T>
void sort_unique(std::vector<T>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

ModelConfig rcll_model_config() {
  ModelConfig c;
  c.sensed_predicates = {"mps-state", "location-locked"};
  c.non_waiting_operators = {"wp-put", "wp-get", "prepare-bs", "prepare-rs", "prepare-ds", "prepare-cs", "location-unlock"};
  c.exogenous_operators = {"bs-dispense",     "cs-mount-cap",    "cs-retrieve-cap",  "rs-mount-ring1",
                           "rs-mount-ring2",  "rs-mount-ring3",  "fulfill-order-c0", "fulfill-order-c1",
                           "fulfill-order-c2", "fulfill-order-c3", "ss-retrieve-c0"};
  return c;
}

std::string GroundAction::str() const { return Atom{name, args}.key(); }

ActionModel::ActionModel(Domain domain, ModelConfig config) : domain_(std::move(domain)), config_(std::move(config)) {}

GroundAction ActionModel::ground(const std::string& name, const std::vector<std::string>& args) const {
  const ActionDecl* a = domain_.action(name);
  if (!a) throw std::invalid_argument("unknown action '" + name + "'");
  if (args.size() != a->params.size())
    throw std::invalid_argument("action '" + name + "' expects " + std::to_string(a->params.size()) +
                                " argument(s), got " + std::to_string(args.size()));
  return GroundAction{name, args};
}

GroundAction ActionModel::ground_named(const std::string& name, const std::map<std::string, std::string>& params) const {
  const ActionDecl* a = domain_.action(name);
  if (!a) throw std::invalid_argument("unknown action '" + name + "'");
  GroundAction g{name, {}};
  std::string missing;
  std::set<std::string> known;
  for (const auto& p : a->params) {
    std::string n = p.name.substr(1);
    known.insert(n);
    auto it = params.find(n);
    if (it == params.end())
      missing += (missing.empty() ? "" : ", ") + n;
    else
      g.args.push_back(it->second);
  }
  std::string unknown;
  for (const auto& [k, v] : params)
    if (!known.count(k)) unknown += (unknown.empty() ? "" : ", ") + k;
  if (!missing.empty() || !unknown.empty())
    throw std::invalid_argument("action '" + name + "': " + (missing.empty() ? "" : "missing parameter(s) " + missing) +
                                (!missing.empty() && !unknown.empty() ? "; " : "") +
                                (unknown.empty() ? "" : "unknown parameter(s) " + unknown));
  return g;
}

std::string ActionModel::type_of(const std::string& object, const State& state) const {
  auto c = domain_.constants.find(object);
  if (c != domain_.constants.end()) return c->second;
  auto o = state.objects.find(object);
  return o == state.objects.end() ? std::string() : o->second;
}

Check ActionModel::check(const GroundAction& g, const State& state) const {
  Check r;
  const ActionDecl* a = domain_.action(g.name);
  if (!a) {
    r.unmet.push_back("unknown action '" + g.name + "'");
    return r;
  }
  if (g.args.size() != a->params.size()) {
    r.unmet.push_back("action '" + g.name + "' expects " + std::to_string(a->params.size()) + " argument(s)");
    return r;
  }
  for (std::size_t i = 0; i < g.args.size(); ++i) {
    std::string t = type_of(g.args[i], state);
    const std::string& want = a->params[i].type;
    if (t.empty()) {
      if (config_.strict_objects)
        r.unmet.push_back("argument " + std::to_string(i + 1) + " '" + g.args[i] + "' of " + g.name +
                          " is an unknown object");
    } else if (!domain_.is_subtype(t, want)) {
      r.unmet.push_back("argument " + std::to_string(i + 1) + " '" + g.args[i] + "' of " + g.name + " is a " + t +
                        ", expected " + want);
    }
  }
  const Formula& pre = a->precondition;
  if (pre.kind == Formula::Kind::And) {
    for (const auto& c : pre.children)
      if (!eval(c, g.args, state)) r.unmet.push_back(describe(c, g.args));
  } else if (!eval(pre, g.args, state)) {
    r.unmet.push_back(describe(pre, g.args));
  }
  r.ok = r.unmet.empty();
  return r;
}

Effects ActionModel::effects(const GroundAction& g, const State& state) const {
  Effects e;
  const ActionDecl* a = domain_.action(g.name);
  if (!a || g.args.size() != a->params.size()) throw std::invalid_argument("cannot take effects of '" + g.str() + "'");
  std::vector<Literal> lits;
  collect(a->effects, g.args, state, lits);
  for (auto& l : lits) {
    if (is_sensed(l.atom.predicate))
      e.sensed.push_back(l);
    else
      (l.positive ? e.add : e.del).push_back(l.atom);
  }
  sort_unique(e.add);
  sort_unique(e.del);
  sort_unique(e.sensed);
  return e;
}

void ActionModel::apply(const Effects& e, State& state, bool include_sensed) const {
  for (const auto& a : e.del) state.remove(a);
  if (include_sensed)
    for (const auto& l : e.sensed)
      if (!l.positive) state.remove(l.atom);
  for (const auto& a : e.add) state.add(a);
  if (include_sensed)
    for (const auto& l : e.sensed)
      if (l.positive) state.add(l.atom);
}

std::vector<Literal> ActionModel::unconfirmed(const Effects& e, const State& state) const {
  std::vector<Literal> v;
  for (const auto& l : e.sensed)
    if (state.holds(l.atom) != l.positive) v.push_back(l);
  return v;
}

bool ActionModel::execute(const GroundAction& a, State& state, bool include_sensed) const {
  if (!check(a, state).ok) return false;
  Effects e = effects(a, state);
  apply(e, state, include_sensed);
  return true;
}

}  // namespace rcll::agent::pddl

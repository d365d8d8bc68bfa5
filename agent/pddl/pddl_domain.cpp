#include "agent/pddl/pddl_domain.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "domain/bounded_file.h"
#include "domain/error.h"

#ifndef RCLL_AGENT_PDDL_DIR
#define RCLL_AGENT_PDDL_DIR "agent/pddl"
#endif

namespace rcll::agent::pddl {

namespace {

using rcll::domain::InputError;

// An s-expression with its position.
struct SExpr {
  bool list = false;
  std::string atom;
  std::vector<SExpr> items;
  int line = 0, col = 0;
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

class Reader {
 public:
  Reader(const std::string& text, const std::string& file) : t_(text), file_(file) {}

  SExpr read_document() {
    skip();
    if (pos_ >= t_.size()) fail(line_, col_, "expected '(define (domain ...) ...)', found end of file");
    SExpr e = read(0);
    skip();
    if (pos_ < t_.size()) fail(line_, col_, "expected end of file after the domain definition");
    return e;
  }

  [[noreturn]] void fail(int line, int col, const std::string& what) const {
    throw InputError(rcll::domain::format_location(file_, line, col, "", what));
  }

 private:
  void advance() {
    if (t_[pos_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++pos_;
  }
  void skip() {
    while (pos_ < t_.size()) {
      char c = t_[pos_];
      if (c == ';') {
        while (pos_ < t_.size() && t_[pos_] != '\n') advance();
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        advance();
      } else {
        break;
      }
    }
  }
  SExpr read(int depth) {
    SExpr e;
    e.line = line_;
    e.col = col_;
    char c = t_[pos_];
    if (c == ')') fail(line_, col_, "unexpected ')'");
    if (c == '(') {
      // The reader (and the formula builder after it) recurse once per level: bound the depth
      // so that no input can overflow the stack. The RCLL domain nests 7 levels.
      if (depth >= kMaxDepth)
        fail(line_, col_, "expressions nested deeper than " + std::to_string(kMaxDepth) + " levels");
      e.list = true;
      advance();
      while (true) {
        skip();
        if (pos_ >= t_.size())
          fail(line_, col_, "expected ')' to close the '(' at line " + std::to_string(e.line) + ", column " +
                                std::to_string(e.col) + ", found end of file");
        if (t_[pos_] == ')') {
          advance();
          return e;
        }
        e.items.push_back(read(depth + 1));
      }
    }
    while (pos_ < t_.size()) {
      char d = t_[pos_];
      if (std::isspace(static_cast<unsigned char>(d)) || d == '(' || d == ')' || d == ';') break;
      e.atom += d;
      advance();
    }
    return e;
  }

  static constexpr int kMaxDepth = 100;
  const std::string& t_;
  const std::string& file_;
  std::size_t pos_ = 0;
  int line_ = 1, col_ = 1;
};

class Builder {
 public:
  Builder(const std::string& file, Reader& r) : r_(r) { d_.file = file; }

  Domain build(const SExpr& root) {
    if (!root.list || root.items.empty() || root.items[0].list || lower(root.items[0].atom) != "define")
      fail(root, "expected '(define (domain NAME) ...)'");
    if (root.items.size() < 2 || !root.items[1].list || root.items[1].items.size() != 2 ||
        !is_atom(root.items[1].items[0], "domain") || root.items[1].items[1].list)
      fail(root.items.size() < 2 ? root : root.items[1], "expected '(domain NAME)'");
    d_.name = root.items[1].items[1].atom;
    d_.type_parent["object"] = "";

    std::vector<const SExpr*> types, constants, predicates, actions;
    std::set<std::string> seen;
    for (std::size_t i = 2; i < root.items.size(); ++i) {
      const SExpr& s = root.items[i];
      if (!s.list || s.items.empty() || s.items[0].list)
        fail(s, "expected a section '(:requirements|:types|:constants|:predicates|:action ...)'");
      std::string k = lower(s.items[0].atom);
      if (k != ":action" && !seen.insert(k).second) fail(s.items[0], "expected each section once, '" + k + "' repeats");
      if (k == ":requirements") {
        for (std::size_t j = 1; j < s.items.size(); ++j) {
          if (s.items[j].list || s.items[j].atom.empty() || s.items[j].atom[0] != ':')
            fail(s.items[j], "expected a requirement like ':typing'");
          d_.requirements.push_back(lower(s.items[j].atom));
        }
      } else if (k == ":types") {
        types.push_back(&s);
      } else if (k == ":constants") {
        constants.push_back(&s);
      } else if (k == ":predicates") {
        predicates.push_back(&s);
      } else if (k == ":action") {
        actions.push_back(&s);
      } else {
        fail(s.items[0], "expected one of :requirements, :types, :constants, :predicates, :action; found '" +
                             s.items[0].atom + "'");
      }
    }
    for (auto* s : types) parse_types(*s);
    for (auto* s : constants) parse_constants(*s);
    for (auto* s : predicates) parse_predicates(*s);
    for (auto* s : actions) parse_action(*s);
    return std::move(d_);
  }

 private:
  [[noreturn]] void fail(const SExpr& at, const std::string& what) const { r_.fail(at.line, at.col, what); }
  static bool is_atom(const SExpr& e, const char* kw) { return !e.list && lower(e.atom) == kw; }

  // A typed list "a b - t c": returns (name, type, position) in order.
  struct Typed {
    std::string name, type;
    const SExpr* at;
    const SExpr* type_at;
  };
  std::vector<Typed> typed_list(const SExpr& list, std::size_t from, bool vars, const char* what) {
    std::vector<Typed> out;
    std::size_t untyped_from = 0;
    for (std::size_t i = from; i < list.items.size(); ++i) {
      const SExpr& e = list.items[i];
      if (e.list) fail(e, std::string("expected ") + what + " name or '-'");
      if (e.atom == "-") {
        if (i + 1 >= list.items.size()) fail(e, "expected a type name after '-'");
        const SExpr& t = list.items[i + 1];
        if (t.list) fail(t, "expected a type name after '-' ('either' is not supported)");
        if (untyped_from == out.size()) fail(e, std::string("expected ") + what + " name before '-'");
        for (std::size_t j = untyped_from; j < out.size(); ++j) {
          out[j].type = t.atom;
          out[j].type_at = &t;
        }
        untyped_from = out.size();
        ++i;
        continue;
      }
      if (vars && e.atom[0] != '?') fail(e, "expected a variable '?name', found '" + e.atom + "'");
      if (!vars && e.atom[0] == '?') fail(e, std::string("expected ") + what + " name, found variable '" + e.atom + "'");
      out.push_back({e.atom, "object", &e, nullptr});
    }
    return out;
  }

  void check_type(const std::string& type, const SExpr* at, const SExpr& fallback) {
    if (!d_.type_parent.count(type)) fail(at ? *at : fallback, "expected a declared type, found unknown type '" + type + "'");
  }

  void parse_types(const SExpr& s) {
    auto list = typed_list(s, 1, false, "a type");
    for (auto& t : list) {
      if (t.name == "object") fail(*t.at, "expected a type name other than 'object'");
      if (d_.type_parent.count(t.name)) fail(*t.at, "expected each type once, '" + t.name + "' repeats");
      d_.type_parent[t.name] = t.type;
    }
    for (auto& t : list) check_type(t.type, t.type_at, *t.at);
    for (auto& t : list) {  // cycles
      std::string cur = t.name;
      for (std::size_t n = 0; !cur.empty(); ++n) {
        if (n > d_.type_parent.size()) fail(*t.at, "expected a type hierarchy without cycles at '" + t.name + "'");
        cur = d_.type_parent[cur];
      }
    }
  }

  void parse_constants(const SExpr& s) {
    for (auto& c : typed_list(s, 1, false, "a constant")) {
      check_type(c.type, c.type_at, *c.at);
      if (d_.constants.count(c.name)) fail(*c.at, "expected each constant once, '" + c.name + "' repeats");
      d_.constants[c.name] = c.type;
    }
  }

  std::vector<TypedName> params(const SExpr& list, std::size_t from) {
    std::vector<TypedName> out;
    std::set<std::string> names;
    for (auto& p : typed_list(list, from, true, "a parameter")) {
      check_type(p.type, p.type_at, *p.at);
      if (!names.insert(p.name).second) fail(*p.at, "expected distinct parameter names, '" + p.name + "' repeats");
      out.push_back({p.name, p.type});
    }
    return out;
  }

  void parse_predicates(const SExpr& s) {
    for (std::size_t i = 1; i < s.items.size(); ++i) {
      const SExpr& p = s.items[i];
      if (!p.list || p.items.empty() || p.items[0].list || p.items[0].atom[0] == '?')
        fail(p, "expected a predicate declaration '(name ?x - type ...)'");
      PredicateDecl decl;
      decl.name = p.items[0].atom;
      decl.params = params(p, 1);
      if (d_.predicates.count(decl.name)) fail(p.items[0], "expected each predicate once, '" + decl.name + "' repeats");
      d_.predicates[decl.name] = decl;
    }
  }

  void parse_action(const SExpr& s) {
    if (s.items.size() < 2 || s.items[1].list) fail(s, "expected '(:action NAME :parameters ...)'");
    ActionDecl a;
    a.name = s.items[1].atom;
    a.line = s.line;
    if (d_.actions.count(a.name)) fail(s.items[1], "expected each action once, '" + a.name + "' repeats");
    const SExpr *pre = nullptr, *eff = nullptr;
    bool have_params = false;
    for (std::size_t i = 2; i < s.items.size(); i += 2) {
      const SExpr& k = s.items[i];
      if (k.list) fail(k, "expected :parameters, :precondition or :effect");
      std::string key = lower(k.atom);
      if (key != ":parameters" && key != ":precondition" && key != ":effect")
        fail(k, "expected :parameters, :precondition or :effect, found '" + k.atom + "'");
      if (i + 1 >= s.items.size()) fail(k, "expected a value after " + key);
      const SExpr& v = s.items[i + 1];
      if (key == ":parameters") {
        if (have_params) fail(k, "expected :parameters once");
        if (!v.list) fail(v, "expected a parameter list '(?x - type ...)'");
        a.params = params(v, 0);
        have_params = true;
      } else if (key == ":precondition") {
        if (pre) fail(k, "expected :precondition once");
        pre = &v;
      } else {
        if (eff) fail(k, "expected :effect once");
        eff = &v;
      }
    }
    cur_ = &a;
    if (pre) a.precondition = formula(*pre);
    if (eff) effect(*eff, a.effects);
    cur_ = nullptr;
    d_.actions[a.name] = a;
    d_.action_order.push_back(a.name);
  }

  Term term(const SExpr& e, std::string& type) {
    if (e.list) fail(e, "expected a variable or a constant, found a list");
    Term t;
    t.name = e.atom;
    if (e.atom[0] == '?') {
      for (std::size_t i = 0; i < cur_->params.size(); ++i)
        if (cur_->params[i].name == e.atom) {
          t.is_var = true;
          t.var = static_cast<int>(i);
          type = cur_->params[i].type;
          return t;
        }
      fail(e, "expected a parameter of action '" + cur_->name + "', found unbound variable '" + e.atom + "'");
    }
    auto it = d_.constants.find(e.atom);
    if (it == d_.constants.end()) fail(e, "expected a declared constant or a variable, found unknown name '" + e.atom + "'");
    type = it->second;
    return t;
  }

  bool compatible(const std::string& a, const std::string& b) const { return d_.is_subtype(a, b) || d_.is_subtype(b, a); }

  void atom_terms(const SExpr& e, const std::string& pred, std::vector<Term>& terms) {
    auto it = d_.predicates.find(pred);
    if (it == d_.predicates.end()) fail(e.items[0], "expected a declared predicate, found unknown predicate '" + pred + "'");
    const auto& decl = it->second;
    std::size_t n = e.items.size() - 1;
    if (n != decl.params.size())
      fail(e, "expected " + std::to_string(decl.params.size()) + " argument(s) for predicate '" + pred + "', found " +
                  std::to_string(n));
    for (std::size_t i = 0; i < n; ++i) {
      std::string type;
      terms.push_back(term(e.items[i + 1], type));
      if (!compatible(type, decl.params[i].type))
        fail(e.items[i + 1], "expected argument " + std::to_string(i + 1) + " of '" + pred + "' to be a " +
                                 decl.params[i].type + ", found '" + e.items[i + 1].atom + "' of type " + type);
    }
  }

  Formula formula(const SExpr& e) {
    Formula f;
    f.line = e.line;
    f.col = e.col;
    if (!e.list) fail(e, "expected a formula '(...)', found '" + e.atom + "'");
    if (e.items.empty()) return f;  // () = true
    if (e.items[0].list) fail(e.items[0], "expected a connective or a predicate name");
    std::string head = lower(e.items[0].atom);
    if (head == "and" || head == "or") {
      f.kind = head == "and" ? Formula::Kind::And : Formula::Kind::Or;
      for (std::size_t i = 1; i < e.items.size(); ++i) f.children.push_back(formula(e.items[i]));
    } else if (head == "not") {
      if (e.items.size() != 2) fail(e, "expected exactly one formula in '(not ...)'");
      f.kind = Formula::Kind::Not;
      f.children.push_back(formula(e.items[1]));
    } else if (head == "imply") {
      if (e.items.size() != 3) fail(e, "expected two formulas in '(imply IF THEN)'");
      f.kind = Formula::Kind::Imply;
      f.children.push_back(formula(e.items[1]));
      f.children.push_back(formula(e.items[2]));
    } else if (head == "=") {
      if (e.items.size() != 3) fail(e, "expected two terms in '(= a b)'");
      f.kind = Formula::Kind::Equals;
      std::string t1, t2;
      f.terms.push_back(term(e.items[1], t1));
      f.terms.push_back(term(e.items[2], t2));
    } else if (head == "forall" || head == "exists" || head == "when") {
      fail(e.items[0], "expected and/or/not/imply/= or a predicate; '" + head + "' is not supported in formulas");
    } else {
      f.kind = Formula::Kind::Atom;
      f.predicate = e.items[0].atom;
      atom_terms(e, f.predicate, f.terms);
    }
    return f;
  }

  void literal(const SExpr& e, bool positive, std::vector<Effect>& out) {
    if (!e.list || e.items.empty() || e.items[0].list) fail(e, "expected an atom '(predicate ...)' in an effect");
    std::string head = lower(e.items[0].atom);
    if (head == "and" || head == "or" || head == "not" || head == "when" || head == "=" || head == "forall")
      fail(e.items[0], std::string("expected an atom ") + (positive ? "" : "inside '(not ...)' ") + "in an effect, found '" +
                           head + "'");
    Effect x;
    x.positive = positive;
    x.predicate = e.items[0].atom;
    atom_terms(e, x.predicate, x.terms);
    out.push_back(std::move(x));
  }

  void effect(const SExpr& e, std::vector<Effect>& out) {
    if (!e.list) fail(e, "expected an effect '(...)', found '" + e.atom + "'");
    if (e.items.empty()) return;
    if (e.items[0].list) fail(e.items[0], "expected 'and', 'not', 'when' or a predicate name");
    std::string head = lower(e.items[0].atom);
    if (head == "and") {
      for (std::size_t i = 1; i < e.items.size(); ++i) effect(e.items[i], out);
    } else if (head == "not") {
      if (e.items.size() != 2) fail(e, "expected exactly one atom in '(not ...)'");
      literal(e.items[1], false, out);
    } else if (head == "when") {
      if (e.items.size() != 3) fail(e, "expected '(when CONDITION EFFECT)'");
      Effect w;
      w.conditional = true;
      w.condition = formula(e.items[1]);
      effect(e.items[2], w.then);
      out.push_back(std::move(w));
    } else {
      literal(e, true, out);
    }
  }

  Reader& r_;
  Domain d_;
  const ActionDecl* cur_ = nullptr;
};

}  // namespace

bool Domain::is_subtype(const std::string& type, const std::string& ancestor) const {
  std::string cur = type;
  for (std::size_t n = 0; n <= type_parent.size() + 1; ++n) {
    if (cur == ancestor) return true;
    auto it = type_parent.find(cur);
    if (it == type_parent.end() || it->second.empty()) return false;
    cur = it->second;
  }
  return false;
}

const ActionDecl* Domain::action(const std::string& name) const {
  auto it = actions.find(name);
  return it == actions.end() ? nullptr : &it->second;
}

Domain parse_domain(const std::string& text, const std::string& file) {
  Reader reader(text, file);
  SExpr root = reader.read_document();
  Builder b(file, reader);
  return b.build(root);
}

Domain load_domain(const std::string& path) {
  return parse_domain(rcll::domain::read_bounded_file(path, "PDDL domain file"), path);
}

std::string pddl_dir() { return RCLL_AGENT_PDDL_DIR; }
std::string rcll_domain_path() { return pddl_dir() + "/rcll-domain.pddl"; }

}  // namespace rcll::agent::pddl

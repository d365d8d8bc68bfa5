#include "agent/pddl/state.h"

#include <cctype>
#include <stdexcept>

namespace rcll::agent::pddl {

namespace {

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

bool valid_name(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (std::isspace(static_cast<unsigned char>(c)) || c == '(' || c == ')' || c == ',') return false;
  return true;
}

}  // namespace

std::string Atom::key() const {
  if (args.empty()) return predicate;
  std::string s = predicate + "(";
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (i) s += ",";
    s += args[i];
  }
  return s + ")";
}

std::optional<Atom> Atom::parse(const std::string& text) {
  std::string t = trim(text);
  if (t.empty()) return std::nullopt;
  Atom a;
  if (t.front() == '(') {  // PDDL syntax
    if (t.back() != ')') return std::nullopt;
    std::string body = t.substr(1, t.size() - 2);
    std::vector<std::string> words;
    std::string w;
    for (char c : body) {
      if (c == '(' || c == ')') return std::nullopt;
      if (std::isspace(static_cast<unsigned char>(c))) {
        if (!w.empty()) words.push_back(w), w.clear();
      } else {
        w += c;
      }
    }
    if (!w.empty()) words.push_back(w);
    if (words.empty()) return std::nullopt;
    a.predicate = words[0];
    a.args.assign(words.begin() + 1, words.end());
    return a;
  }
  auto open = t.find('(');
  if (open == std::string::npos) {
    if (!valid_name(t)) return std::nullopt;
    a.predicate = t;
    return a;
  }
  if (t.back() != ')') return std::nullopt;
  a.predicate = trim(t.substr(0, open));
  if (!valid_name(a.predicate)) return std::nullopt;
  std::string body = t.substr(open + 1, t.size() - open - 2);
  if (trim(body).empty()) return a;
  std::size_t start = 0;
  while (true) {
    auto comma = body.find(',', start);
    std::string arg = trim(body.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (!valid_name(arg)) return std::nullopt;
    a.args.push_back(arg);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return a;
}

bool State::holds(const std::string& key) const {
  auto a = Atom::parse(key);
  return a && holds(*a);
}

void State::add(const std::string& key) {
  auto a = Atom::parse(key);
  if (!a) throw std::invalid_argument("malformed atom '" + key + "'");
  add(*a);
}

void State::remove(const std::string& key) {
  auto a = Atom::parse(key);
  if (!a) throw std::invalid_argument("malformed atom '" + key + "'");
  remove(*a);
}

}  // namespace rcll::agent::pddl

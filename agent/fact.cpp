#include "agent/fact.h"

#include <stdexcept>

namespace rcll::agent {

namespace {
struct PredInfo {
  const char* name;
  int arity;
};
constexpr PredInfo kPreds[kPredCount] = {
    {"wp", 1},          {"wp-col", 4},    {"wp-at", 3},        {"wp-held", 2},   {"wp-order", 2},
    {"spawned-for", 2}, {"cs-buffered", 2}, {"rs-filled", 2},  {"shelf-taken", 2}, {"mps-handling", 6},
    {"reset-mps", 1},   {"keep-free", 1}, {"delivered", 2},    {"explored", 3},
};
}  // namespace

const char* to_string(Pred p) { return kPreds[static_cast<int>(p)].name; }
int arity(Pred p) { return kPreds[static_cast<int>(p)].arity; }

std::optional<Pred> pred_from_string(const std::string& name) {
  for (int i = 0; i < kPredCount; ++i)
    if (name == kPreds[i].name) return static_cast<Pred>(i);
  return std::nullopt;
}

std::string Fact::key() const {
  std::string s = std::string(to_string(pred)) + "(";
  for (std::size_t i = 0; i < args.size(); ++i) s += (i ? "," : "") + args[i];
  return s + ")";
}

std::optional<Fact> Fact::parse(const std::string& key) {
  const auto open = key.find('(');
  if (open == std::string::npos || key.back() != ')') return std::nullopt;
  const auto p = pred_from_string(key.substr(0, open));
  if (!p) return std::nullopt;
  Fact f{*p, {}};
  const std::string inner = key.substr(open + 1, key.size() - open - 2);
  for (std::size_t start = 0; !inner.empty();) {
    const auto comma = inner.find(',', start);
    f.args.push_back(inner.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (static_cast<int>(f.args.size()) != arity(*p)) return std::nullopt;
  return f;
}

}  // namespace rcll::agent

#include "agent/objects.h"

#include <deque>
#include <mutex>
#include <unordered_map>

namespace rcll::agent {

namespace {
// Append-only: names_ never moves an element (deque), ids index it.
struct Table {
  std::mutex mu;
  std::deque<std::string> names{""};
  std::unordered_map<std::string, uint32_t> ids{{"", 0}};
};
Table& table() {
  static Table t;
  return t;
}
}  // namespace

Obj::Obj(const std::string& name) {
  Table& t = table();
  std::lock_guard<std::mutex> lock(t.mu);
  auto [it, fresh] = t.ids.emplace(name, static_cast<uint32_t>(t.names.size()));
  if (fresh) t.names.push_back(name);
  id_ = it->second;
}

const std::string& Obj::name() const {
  Table& t = table();
  std::lock_guard<std::mutex> lock(t.mu);
  return t.names[id_];
}

uint32_t Obj::lookup(const std::string& name) {
  Table& t = table();
  std::lock_guard<std::mutex> lock(t.mu);
  auto it = t.ids.find(name);
  return it == t.ids.end() ? 0 : it->second;
}

std::size_t Obj::table_size() {
  Table& t = table();
  std::lock_guard<std::mutex> lock(t.mu);
  return t.names.size();
}

}  // namespace rcll::agent

#pragma once
// The one way the agent looks a key up in a map it may not hold: a pointer to the value, or
// nullptr (registries of goal classes and actions, the goal tree, the refbox view).
namespace rcll::agent {

template <class Map, class Key>
auto find_ptr(Map& m, const Key& k) -> decltype(&m.find(k)->second) {
  auto it = m.find(k);
  return it == m.end() ? nullptr : &it->second;
}

}  // namespace rcll::agent

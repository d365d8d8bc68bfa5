#pragma once
// One table of names per enum: printing and parsing both read it, so each name is written once
// (instead of a switch to print and a second list to parse). Two kinds of table:
// - names by value, for an enum whose values are 0, 1, ... N-1 in order: `const char* kNames[]`;
// - {value, name} pairs for any other enum (gaps, or several names for one value: the first is printed).
#include <cstddef>
#include <optional>
#include <string_view>

namespace rcll::domain {

/// The name of `e` in a table of names by value, or `fallback` when `e` is out of its range.
template <class E, std::size_t N>
constexpr const char* name_at(const char* const (&names)[N], E e, const char* fallback = "?") {
  const auto i = static_cast<std::size_t>(e);
  return i < N ? names[i] : fallback;
}

/// The value named exactly `s` in a table of names by value; nullopt for any other string.
template <class E, std::size_t N>
constexpr std::optional<E> value_at(const char* const (&names)[N], std::string_view s) {
  for (std::size_t i = 0; i < N; ++i)
    if (s == names[i]) return static_cast<E>(i);
  return std::nullopt;
}

template <class E>
struct EnumName {
  E value;
  const char* name;
};

/// The first name of `e` in `table`, or `fallback` when the table has none.
template <class E, std::size_t N>
constexpr const char* name_of(const EnumName<E> (&table)[N], E e, const char* fallback = "?") {
  for (const auto& n : table)
    if (n.value == e) return n.name;
  return fallback;
}

/// The value named exactly `s` in `table`; nullopt for any other string.
template <class E, std::size_t N>
constexpr std::optional<E> value_of(const EnumName<E> (&table)[N], std::string_view s) {
  for (const auto& n : table)
    if (s == n.name) return n.value;
  return std::nullopt;
}

}  // namespace rcll::domain

#pragma once
// Typed JSON records, each described once: `fields(io, record)` names the keys a record types,
// in one chain, and the same description reads (Reader: checks each key's type, names the key
// path in a SchemaError) and writes (write()). A record's further keys are kept in the member
// that `extra_of(record)` returns (nullptr: dropped on reading). `fields`, `extra_of` and, for
// enums, `enum_values` and `to_string` are found by argument-dependent lookup, so each module
// describes its own records (domain/report_records.h, bench/report_schema.h).
#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "domain/error.h"

namespace rcll::domain {

/// A record does not fit its description. The message names the key path and what was
/// expected: "key 'goals[3].outcome': expected one of COMPLETED, ... (got "done")".
class SchemaError : public InputError {
 public:
  using InputError::InputError;
};

namespace record_io {
using json = nlohmann::json;

/// A key written always but optional on reading (files that lack it keep the default).
template <class T>
struct Def {
  T& v;
};
template <class T>
Def<T> def(T& v) {
  return {v};
}
/// A boolean that older files wrote as the integer 0 / 1.
struct Legacy01 {
  std::optional<bool>& v;
};

[[noreturn]] inline void fail(const std::string& key, const std::string& what) {
  throw SchemaError("key '" + key + "': " + what);
}

template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {};
template <class T>
struct IsMap : std::false_type {};
template <class V>
struct IsMap<std::map<std::string, V>> : std::true_type {};

template <class E>
std::string enum_choices() {
  std::string s;
  for (E e : enum_values(E{})) s += std::string(s.empty() ? "" : ", ") + to_string(e);
  return "one of " + s;
}

template <class T>
std::string what() {
  if constexpr (std::is_enum_v<T>) return enum_choices<T>();
  else if constexpr (IsVector<T>::value) return "an array";
  else if constexpr (std::is_same_v<T, std::string>) return "a string";
  else if constexpr (std::is_same_v<T, bool>) return "true or false";
  else if constexpr (std::is_floating_point_v<T>) return "a number";
  else if constexpr (std::is_unsigned_v<T>) return "an integer >= 0";
  else if constexpr (std::is_integral_v<T>) return "an integer";
  else return "an object";
}

template <class T>
void read(const json& v, const std::string& key, T& out);

/// Reads the keys of one JSON object; what it did not name is `rest()`.
class Reader {
 public:
  Reader(const json& j, std::string where) : j_(j), where_(std::move(where)) {
    if (!j_.is_object()) fail(where_, "expected an object");
  }
  std::string key(const char* k) const { return where_.empty() ? k : where_ + "." + k; }
  template <class T>
  Reader& operator()(const char* k, T& v) {
    const json* x = find(k);
    if (!x) fail(key(k), "expected " + what<T>() + " (missing)");
    read(*x, key(k), v);
    return *this;
  }
  template <class T>
  Reader& operator()(const char* k, std::optional<T>& v) {
    if (const json* x = find(k)) read(*x, key(k), v.emplace());
    return *this;
  }
  template <class T>
  Reader& operator()(const char* k, Def<T> d) {
    if (const json* x = find(k)) read(*x, key(k), d.v);
    return *this;
  }
  Reader& operator()(const char* k, Legacy01 d) {
    const json* x = find(k);
    if (x && x->is_number_unsigned() && x->get<uint64_t>() <= 1) d.v = x->get<uint64_t>() == 1;
    else if (x) read(*x, key(k), d.v.emplace());
    return *this;
  }
  json rest() const {
    json r = json::object();
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (std::find(read_.begin(), read_.end(), it.key()) == read_.end()) r[it.key()] = it.value();
    return r;
  }

 private:
  const json* find(const char* k) {
    read_.push_back(k);
    auto it = j_.find(k);
    return it == j_.end() ? nullptr : &*it;
  }
  const json& j_;
  std::string where_;
  std::vector<std::string> read_;
};

template <class E>
void read_enum(const json& v, const std::string& key, E& out) {
  if (!v.is_string()) fail(key, "expected " + enum_choices<E>());
  for (E e : enum_values(E{}))
    if (v.get<std::string>() == to_string(e)) {
      out = e;
      return;
    }
  fail(key, "expected " + enum_choices<E>() + " (got \"" + v.get<std::string>() + "\")");
}

template <class T>
void read(const json& v, const std::string& key, T& out) {
  if constexpr (std::is_same_v<T, json>) {
    out = v;
  } else if constexpr (std::is_enum_v<T>) {
    read_enum(v, key, out);
  } else if constexpr (std::is_same_v<T, std::string> || std::is_same_v<T, bool> || std::is_floating_point_v<T>) {
    const bool ok = std::is_same_v<T, std::string> ? v.is_string() : std::is_same_v<T, bool> ? v.is_boolean() : v.is_number();
    if (!ok) fail(key, "expected " + what<T>());
    out = v.get<T>();
  } else if constexpr (std::is_integral_v<T>) {
    const bool ok = std::is_unsigned_v<T> ? v.is_number_unsigned() : v.is_number_integer();
    if (!ok) fail(key, "expected " + what<T>());
    using Wide = std::conditional_t<std::is_unsigned_v<T>, uint64_t, int64_t>;
    const Wide n = v.get<Wide>();
    if (n < static_cast<Wide>(std::numeric_limits<T>::min()) || n > static_cast<Wide>(std::numeric_limits<T>::max()))
      fail(key, "expected " + what<T>() + " (out of range)");
    out = static_cast<T>(n);
  } else if constexpr (IsVector<T>::value) {
    if (!v.is_array()) fail(key, "expected an array");
    out.clear();
    for (std::size_t i = 0; i < v.size(); ++i) read(v[i], key + "[" + std::to_string(i) + "]", out.emplace_back());
  } else if constexpr (IsMap<T>::value) {
    if (!v.is_object()) fail(key, "expected an object");
    for (auto it = v.begin(); it != v.end(); ++it) read(it.value(), key + "." + it.key(), out[it.key()]);
  } else {  // a record
    Reader r(v, key);
    fields(r, out);
    if (json* e = extra_of(out)) *e = r.rest();
  }
}

template <class T>
json write(const T& v);

class Writer {
 public:
  explicit Writer(json& j) : j_(j) {}
  template <class T>
  Writer& operator()(const char* k, const T& v) {
    j_[k] = write(v);
    return *this;
  }
  template <class T>
  Writer& operator()(const char* k, const std::optional<T>& v) {
    if (v) j_[k] = write(*v);
    return *this;
  }
  template <class T>
  Writer& operator()(const char* k, Def<T> d) {
    return (*this)(k, d.v);
  }
  Writer& operator()(const char* k, Legacy01 d) { return (*this)(k, d.v); }

 private:
  json& j_;
};

template <class T>
json write(const T& v) {
  if constexpr (std::is_same_v<T, json>) {
    return v;
  } else if constexpr (std::is_enum_v<T>) {
    return to_string(v);
  } else if constexpr (IsVector<T>::value) {
    json a = json::array();
    for (const auto& x : v) a.push_back(write(x));
    return a;
  } else if constexpr (IsMap<T>::value) {
    json o = json::object();
    for (const auto& [k, x] : v) o[k] = write(x);
    return o;
  } else if constexpr (std::is_same_v<T, std::string> || std::is_arithmetic_v<T>) {
    return v;
  } else {  // a record: its further keys, then the described ones (the writer only reads the record)
    T& r = const_cast<T&>(v);
    json j = json::object();
    if (json* e = extra_of(r)) j = *e;
    Writer w(j);
    fields(w, r);
    return j;
  }
}

}  // namespace record_io
}  // namespace rcll::domain

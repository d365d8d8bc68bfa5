#pragma once
// Tests write shared facts in their wire form: F("wp-at(WP-1,C-BS,OUTPUT)").
#include <stdexcept>
#include <string>

#include "agent/fact.h"

namespace rcll::agent::test {

inline Fact F(const std::string& key) {
  auto f = Fact::parse(key);
  if (!f) throw std::invalid_argument("not a fact: " + key);
  return *f;
}

}  // namespace rcll::agent::test

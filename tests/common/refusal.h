#pragma once
// What a reader refused: the message of the domain::InputError (or of a subclass E, such as
// domain::SchemaError) that a call threw, "" when it threw none. The tests' many "error_of"
// helpers are this one call around their own reader.
#include <string>

#include "domain/error.h"

namespace rcll_test {
template <class E = rcll::domain::InputError, class F>
std::string refusal_of(F&& call) {
  try {
    call();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}
}  // namespace rcll_test

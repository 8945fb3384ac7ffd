#pragma once
// Helpers shared by the C++ tests.
#include <string>

#include "manikin/core/error.hpp"

namespace manikin::test {

/// The message of the InvalidArgument that f() throws, or "<no error>".
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "<no error>";
}

}  // namespace manikin::test

#pragma once
// The message of the InputError a call throws: what the tests of every user mistake compare.
#include <gtest/gtest.h>

#include <string>

#include "base/error.h"

namespace dof::test {

// The InputError message of `f`, or "" and a test failure where it throws none.
template <typename F>
std::string inputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError thrown";
  return "";
}

}  // namespace dof::test

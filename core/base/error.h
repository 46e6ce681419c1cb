#pragma once
// Two kinds of failure: a mistake in what the user supplied (graph file, scene, command line,
// plugin) exits 2 with one message saying where; anything else is an internal error, exit 1.
#include <stdexcept>
#include <string>

namespace dof {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Where a user mistake sits, as the message prefix "file: pass 'p': field 'f': ".
struct Where {
  std::string file;
  std::string pass;
  std::string field;

  std::string prefix() const {
    std::string s;
    if (!file.empty()) s += file + ": ";
    if (!pass.empty()) s += "pass '" + pass + "': ";
    if (!field.empty()) s += "field '" + field + "': ";
    return s;
  }
  Where withPass(std::string p) const { return {file, std::move(p), field}; }
  Where withField(std::string f) const { return {file, pass, std::move(f)}; }
  // A field inside this one: "scenes[2]" then "set" is "scenes[2].set".
  Where within(const std::string& f) const {
    return withField(field.empty() ? f : field + "." + f);
  }
};

[[noreturn]] inline void fail(const Where& where, const std::string& message) {
  throw InputError(where.prefix() + message);
}

}  // namespace dof

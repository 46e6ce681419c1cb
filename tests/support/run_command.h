#pragma once
// Runs a shell command and collects what it printed (stdout and stderr together).
#include <string>

namespace dof::test {

struct CommandResult {
  int code;  // the exit status; -1 where it did not exit normally
  std::string output;
};

CommandResult runCommand(const std::string& command);
// `dofgraph ARGS`, from the build tree, with ENV assignments before it.
CommandResult dofgraph(const std::string& args, const std::string& env = "");

}  // namespace dof::test

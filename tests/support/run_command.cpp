#include "run_command.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>

#include "test_paths.h"

namespace dof::test {

CommandResult runCommand(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return {-1, "popen failed: " + command};
  std::string out;
  std::array<char, 4096> buf{};
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

CommandResult dofgraph(const std::string& args, const std::string& env) {
  return runCommand(env + " " + dofgraphExe() + " " + args);
}

}  // namespace dof::test

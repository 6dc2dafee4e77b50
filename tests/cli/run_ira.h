#pragma once
// Runs the built `ira` executable the way a user does from a shell, for the CLI tests.

#include <string>

namespace ira::test {

struct CommandResult {
  int exitCode = -1;
  std::string output;  // stdout and stderr together
};

// Runs a shell command line (stdin from /dev/null, stderr into the output).
CommandResult runShell(const std::string& command);

// Runs `ira <arguments>` (arguments as typed in a shell) in `workingDir` (default: current).
CommandResult runIra(const std::string& arguments, const std::string& workingDir = "");

}  // namespace ira::test

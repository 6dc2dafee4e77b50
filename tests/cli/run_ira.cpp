#include "run_ira.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>

namespace ira::test {

CommandResult runShell(const std::string& command) {
  CommandResult result;
  FILE* pipe = ::popen((command + " 2>&1 </dev/null").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

CommandResult runIra(const std::string& arguments, const std::string& workingDir) {
  std::string command;
  if (!workingDir.empty()) command += "cd '" + workingDir + "' && ";
  return runShell(command + "'" IRA_EXECUTABLE "' " + arguments);
}

}  // namespace ira::test

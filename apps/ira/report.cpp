#include "report.h"

#include "commands.h"
#include "ira/core/log.h"

namespace ira::cli {

int& exitCode() {
  static int code = 0;
  return code;
}

int reportError(const std::string& command, const Error& error) {
  logError("ira {}: {}", command, error.message());
  return error.code() == ErrorCode::kCancelled ? kExitInterrupted : kExitFailure;
}

}  // namespace ira::cli

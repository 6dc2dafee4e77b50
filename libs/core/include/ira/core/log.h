#pragma once
// Logging through spdlog, to stderr. Verbosity is process-wide: `--quiet` shows warnings and
// errors only, `--verbose` adds debug lines.

#include <spdlog/spdlog.h>

namespace ira {

enum class Verbosity { kQuiet, kNormal, kVerbose };

void setVerbosity(Verbosity verbosity);
Verbosity verbosity();

// The shared logger ("ira"), created on first use.
spdlog::logger& logger();

template <class... Args>
void logInfo(spdlog::format_string_t<Args...> format, Args&&... args) {
  logger().info(format, std::forward<Args>(args)...);
}
template <class... Args>
void logWarn(spdlog::format_string_t<Args...> format, Args&&... args) {
  logger().warn(format, std::forward<Args>(args)...);
}
template <class... Args>
void logError(spdlog::format_string_t<Args...> format, Args&&... args) {
  logger().error(format, std::forward<Args>(args)...);
}
template <class... Args>
void logDebug(spdlog::format_string_t<Args...> format, Args&&... args) {
  logger().debug(format, std::forward<Args>(args)...);
}

}  // namespace ira

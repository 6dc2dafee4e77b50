#include "ira/core/log.h"

#include <spdlog/sinks/stdout_color_sinks.h>

#include <atomic>
#include <mutex>

namespace ira {
namespace {

std::atomic<Verbosity> gVerbosity{Verbosity::kNormal};

spdlog::level::level_enum levelFor(Verbosity v) {
  switch (v) {
    case Verbosity::kQuiet: return spdlog::level::warn;
    case Verbosity::kVerbose: return spdlog::level::debug;
    case Verbosity::kNormal: break;
  }
  return spdlog::level::info;
}

}  // namespace

spdlog::logger& logger() {
  static std::shared_ptr<spdlog::logger> instance = [] {
    auto created = spdlog::stderr_color_mt("ira");
    created->set_pattern("%^[%l]%$ %v");
    created->set_level(levelFor(gVerbosity.load()));
    return created;
  }();
  return *instance;
}

void setVerbosity(Verbosity v) {
  gVerbosity.store(v);
  logger().set_level(levelFor(v));
}

Verbosity verbosity() { return gVerbosity.load(); }

}  // namespace ira

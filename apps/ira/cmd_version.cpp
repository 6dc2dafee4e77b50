// `ira version`: the toolkit version and the library versions it was built with.

#include <OpenImageIO/oiioversion.h>
#include <embree3/rtcore_config.h>
#include <tbb/version.h>

#include <Eigen/Core>
#include <iostream>

#include "commands.h"
#include "ira/core/version.h"

namespace ira::cli {

void addVersionCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("version", "Print Ira's version and its libraries' versions");
  cmd->callback([] {
    std::cout << "ira " << versionString() << "\n"
              << "  Eigen " << EIGEN_WORLD_VERSION << "." << EIGEN_MAJOR_VERSION << "." << EIGEN_MINOR_VERSION
              << ", oneTBB " << TBB_VERSION_MAJOR << "." << TBB_VERSION_MINOR
              << ", OpenImageIO " << OIIO_VERSION_STRING
              << ", Embree " << RTC_VERSION_MAJOR << "." << RTC_VERSION_MINOR << "." << RTC_VERSION_PATCH << "\n";
    exitCode() = 0;
  });
}

}  // namespace ira::cli

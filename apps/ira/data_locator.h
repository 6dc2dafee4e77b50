#pragma once
// Finds the shared data folder for `ira demo` and other commands: --data DIR, then $IRA_DATA,
// then ../shared/data from the working folder, then the folder configured at build time.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ira::cli {

struct DataLocation {
  std::filesystem::path root;  // empty when none was found
  std::string how;             // "--data", "$IRA_DATA", "../shared/data", "build default"
};

// Returns the first candidate that is an existing folder; an explicit --data that does not exist
// is returned anyway (how = "--data (missing)") so the caller can report it.
DataLocation locateData(const std::optional<std::filesystem::path>& explicitDir);

// The ICT-FaceKit folder for a command with --ict DIR and --data DIR: ict when given, else
// <locateData(data).root>/ict-facekit (loadIctFaceKit names what is missing there).
std::filesystem::path ictFolder(const std::optional<std::filesystem::path>& ict,
                                const std::optional<std::filesystem::path>& data);

// One asset the demo can use, and whether it is present under the root.
struct Asset {
  std::string name;                  // "ICT-FaceKit neutral mesh"
  std::filesystem::path relative;    // "ict-facekit/FaceXModel/generic_neutral_mesh.obj"
  bool present = false;
};

std::vector<Asset> demoAssets(const std::filesystem::path& root);

}  // namespace ira::cli

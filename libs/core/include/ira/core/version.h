#pragma once

namespace ira {

// "MAJOR.MINOR.PATCH" of this build (from CMake's project version).
const char* versionString();

}  // namespace ira

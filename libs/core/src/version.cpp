#include "ira/core/version.h"

namespace ira {

const char* versionString() { return IRA_VERSION_STRING; }

}  // namespace ira

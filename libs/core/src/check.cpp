#include "ira/core/check.h"

namespace ira {

void throwContractViolation(const char* condition, const std::string& message, const char* file,
                            int line) {
  throw ContractViolation(std::string(file) + ":" + std::to_string(line) + ": contract '" +
                          condition + "' violated: " + message);
}

}  // namespace ira

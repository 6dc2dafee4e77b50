#pragma once
// Two kinds of failure (DESIGN.md section 4, after Filament's Panic.h):
//  - IRA_CHECK(cond, message): a caller broke a documented contract (wrong sizes, null input).
//    Always evaluated; throws ira::ContractViolation naming the condition, message and location.
//  - IRA_ASSERT(cond): an internal invariant of Ira itself. Evaluated in debug builds only.

#include <cassert>
#include <stdexcept>
#include <string>

namespace ira {

class ContractViolation : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void throwContractViolation(const char* condition, const std::string& message,
                                         const char* file, int line);

}  // namespace ira

#define IRA_CHECK(cond, message)                                                   \
  do {                                                                             \
    if (!(cond)) ::ira::throwContractViolation(#cond, (message), __FILE__, __LINE__); \
  } while (false)

#define IRA_ASSERT(cond) assert(cond)

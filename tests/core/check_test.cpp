#include "ira/core/check.h"

#include <gtest/gtest.h>

namespace ira {
namespace {

int firstElement(const std::vector<int>& v) {
  IRA_CHECK(!v.empty(), "input must not be empty");
  return v.front();
}

TEST(Check, ThrowsContractViolationNamingConditionAndMessage) {
  EXPECT_EQ(firstElement({5}), 5);
  try {
    firstElement({});
    FAIL() << "expected a ContractViolation";
  } catch (const ContractViolation& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("!v.empty()"), std::string::npos) << what;
    EXPECT_NE(what.find("input must not be empty"), std::string::npos) << what;
    EXPECT_NE(what.find("check_test.cpp"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace ira

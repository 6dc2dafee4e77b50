#include "ira/core/error.h"

#include <gtest/gtest.h>

#include <memory>

namespace ira {
namespace {

TEST(Error, MessageNamesFileLineAndField) {
  Error e = Error::invalidInput("expected 3 numbers").inFile("head.obj").atLine(12);
  EXPECT_EQ(e.message(), "head.obj:12: expected 3 numbers");
  EXPECT_EQ(e.code(), ErrorCode::kInvalidInput);

  Error f = Error::invalidInput("expected a number, got a string").inFile("scene.json").atField("lights[0].power");
  EXPECT_EQ(f.message(), "scene.json: 'lights[0].power': expected a number, got a string");

  EXPECT_EQ(Error::io("disk full").message(), "disk full");
  EXPECT_EQ(Error::notFound("x").atLine(3).message(), "line 3: x");
}

Expected<int> half(int x) {
  if (x % 2 != 0) return Error::invalidInput("odd number " + std::to_string(x));
  return x / 2;
}

Expected<int> quarter(int x) {
  IRA_TRY_ASSIGN(int h, half(x));
  IRA_TRY_ASSIGN(int q, half(h));
  return q;
}

Status checkEven(int x) {
  IRA_TRY(half(x));
  return {};
}

TEST(Expected, CarriesValueOrError) {
  Expected<int> ok = half(8);
  ASSERT_TRUE(ok);
  EXPECT_EQ(*ok, 4);
  Expected<int> bad = half(3);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().what(), "odd number 3");
  EXPECT_THROW((void)bad.value(), BadExpectedAccess);
}

TEST(Expected, TryMacrosPropagateTheFirstError) {
  EXPECT_EQ(*quarter(8), 2);
  Expected<int> failed = quarter(6);  // 6/2 = 3 is odd
  ASSERT_FALSE(failed);
  EXPECT_EQ(failed.error().what(), "odd number 3");
  EXPECT_TRUE(checkEven(4));
  EXPECT_FALSE(checkEven(5));
}

TEST(Expected, HoldsMoveOnlyTypes) {
  Expected<std::unique_ptr<int>> p = std::make_unique<int>(7);
  ASSERT_TRUE(p);
  std::unique_ptr<int> taken = std::move(p).value();
  EXPECT_EQ(*taken, 7);
}

TEST(Status, DefaultIsSuccess) {
  Status s;
  EXPECT_TRUE(s.ok());
  EXPECT_NO_THROW(s.value());
  Status e = Error::cancelled();
  EXPECT_FALSE(e.ok());
  EXPECT_EQ(e.error().code(), ErrorCode::kCancelled);
  EXPECT_THROW(e.value(), BadExpectedAccess);
}

}  // namespace
}  // namespace ira

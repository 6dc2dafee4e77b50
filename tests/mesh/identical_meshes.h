#pragma once
// GoogleTest predicate for bit-exact mesh equality: EXPECT_TRUE(identical(a, b)).

#include <gtest/gtest.h>

#include "ira/mesh/mesh_difference.h"

namespace ira::mesh {

inline ::testing::AssertionResult identical(const Mesh& a, const Mesh& b) {
  const std::string difference = meshDifference(a, b);
  if (difference.empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << difference;
}

}  // namespace ira::mesh

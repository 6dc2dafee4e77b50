#include "ira/flow/flow_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ira::flow {
namespace {

TEST(FlowField, MakeIsZeroTwoChannelNamedUv) {
  const image::Image f = makeFlowField(7, 5);
  EXPECT_EQ(f.width(), 7);
  EXPECT_EQ(f.height(), 5);
  EXPECT_EQ(f.channels(), 2);
  EXPECT_EQ(f.channelNames(), (std::vector<std::string>{"u", "v"}));
  for (float v : f.values()) EXPECT_EQ(v, 0.0f);
  EXPECT_TRUE(isFlowField(f));
  EXPECT_FALSE(isFlowField(image::Image(3, 3, 3)));
  EXPECT_FALSE(isFlowField(image::Image()));
}

TEST(FlowField, UnknownMarkers) {
  EXPECT_FALSE(isUnknownFlow(0.0f, 0.0f));
  EXPECT_FALSE(isUnknownFlow(-500.0f, 1e8f));
  EXPECT_TRUE(isUnknownFlow(kUnknownFlowValue, 0.0f));
  EXPECT_TRUE(isUnknownFlow(0.0f, -kUnknownFlowValue));
  EXPECT_TRUE(isUnknownFlow(std::numeric_limits<float>::quiet_NaN(), 0.0f));
  EXPECT_TRUE(isUnknownFlow(0.0f, std::numeric_limits<float>::infinity()));
}

}  // namespace
}  // namespace ira::flow

#include "ira/flow/flow_method.h"

#include <gtest/gtest.h>

namespace ira::flow {
namespace {

TEST(FlowMethod, NamesRoundTrip) {
  for (FlowMethod m : {FlowMethod::kDisUltrafast, FlowMethod::kDisFast, FlowMethod::kDisMedium,
                       FlowMethod::kDisVariational, FlowMethod::kDeepFlow, FlowMethod::kTvl1,
                       FlowMethod::kIra}) {
    const auto parsed = parseFlowMethod(flowMethodName(m));
    ASSERT_TRUE(parsed.has_value()) << flowMethodName(m);
    EXPECT_EQ(*parsed, m);
    EXPECT_NE(flowMethodNames().find(flowMethodName(m)), std::string::npos);
  }
  EXPECT_FALSE(parseFlowMethod("DIS").has_value());
  EXPECT_FALSE(parseFlowMethod("").has_value());
  EXPECT_FALSE(isOpenCvFlowMethod(FlowMethod::kIra));
  EXPECT_TRUE(isOpenCvFlowMethod(FlowMethod::kTvl1));
  EXPECT_EQ(FlowParams{}.method, FlowMethod::kDisVariational);
}

}  // namespace
}  // namespace ira::flow

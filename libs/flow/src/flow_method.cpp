#include "ira/flow/flow_method.h"

#include <array>
#include <utility>

namespace ira::flow {
namespace {

constexpr std::array<std::pair<FlowMethod, const char*>, 7> kNames = {{
    {FlowMethod::kDisUltrafast, "dis-ultrafast"},
    {FlowMethod::kDisFast, "dis-fast"},
    {FlowMethod::kDisMedium, "dis-medium"},
    {FlowMethod::kDisVariational, "dis-variational"},
    {FlowMethod::kDeepFlow, "deepflow"},
    {FlowMethod::kTvl1, "tvl1"},
    {FlowMethod::kIra, "ira"},
}};

}  // namespace

const char* flowMethodName(FlowMethod method) {
  for (const auto& [m, name] : kNames) {
    if (m == method) return name;
  }
  return "unknown";
}

std::optional<FlowMethod> parseFlowMethod(std::string_view name) {
  for (const auto& [m, n] : kNames) {
    if (name == n) return m;
  }
  return std::nullopt;
}

std::string flowMethodNames() {
  std::string names;
  for (const auto& [m, n] : kNames) {
    if (!names.empty()) names += ", ";
    names += n;
  }
  return names;
}

bool isOpenCvFlowMethod(FlowMethod method) { return method != FlowMethod::kIra; }

}  // namespace ira::flow

#pragma once
// The relit static flows' options shared by the solve benchmarks (solve_bench.cpp,
// solve_drift_bench.cpp): --static-flow METHOD (flow_method.h name), --static-flows
// forward|checked|both (SolveLoadOptions::staticFlowDirections; default both),
// --static-flow-consistency REL,ABS (SolveLoadOptions::staticFlowConsistency).
#include <cstdio>
#include <functional>
#include <string>

#include "ira/capture/solve_problem.h"
#include "ira/flow/flow_method.h"

namespace ira::capture::bench {

struct StaticFlowArgs {
  flow::FlowMethod method = flow::FlowMethod::kDisVariational;
  SolveLoadOptions::StaticFlowDirections directions = SolveLoadOptions::StaticFlowDirections::kBoth;
  flow::ConsistencyParams consistency;

  // True when `arg` is one of the options (its value taken with next()); error is set for a bad value.
  bool parse(const std::string& arg, const std::function<std::string()>& next, std::string& error) {
    if (arg == "--static-flow") {
      const std::string name = next();
      const auto m = flow::parseFlowMethod(name);
      if (!m) error = "--static-flow expects one of " + flow::flowMethodNames() + ", got '" + name + "'";
      else method = *m;
      return true;
    }
    if (arg == "--static-flows") {
      const std::string v = next();
      using D = SolveLoadOptions::StaticFlowDirections;
      if (v == "forward") directions = D::kForward;
      else if (v == "checked") directions = D::kChecked;
      else if (v == "both") directions = D::kBoth;
      else error = "--static-flows expects forward, checked or both, got '" + v + "'";
      return true;
    }
    if (arg == "--static-flow-consistency") {
      const std::string v = next();
      float relative = 0, absolute = 0;
      if (std::sscanf(v.c_str(), "%f,%f", &relative, &absolute) != 2 || relative < 0 || absolute <= 0) {
        error = "--static-flow-consistency expects RELATIVE,ABSOLUTE (e.g. 0.002,0.1), got '" + v + "'";
      } else {
        consistency.relative = relative, consistency.absolute = absolute;
      }
      return true;
    }
    return false;
  }

  void apply(SolveLoadOptions& lo) const {
    lo.staticFlow = method;
    lo.staticFlowDirections = directions;
    lo.staticFlowConsistency = consistency;
  }
};

}  // namespace ira::capture::bench

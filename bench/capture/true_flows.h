#pragma once
// Oracle flows for the solve benchmarks (solve_bench.cpp, solve_drift_bench.cpp): every flow of
// the chosen edges replaced by the true flow of the drawn meshes (surface_raster.h trueFlow),
// confidence 1 where known: what the solve reaches when the flows are perfect. A posed static
// (SolveEdge::posedSource, relit statics) is drawn at its rest shape moved by (sourceR, sourceT),
// as its images show it.
#include <vector>

#include "ira/capture/ground_truth.h"
#include "ira/capture/part_mesh.h"
#include "ira/capture/solve_problem.h"
#include "ira/capture/surface_raster.h"
#include "ira/capture/synthetic_capture.h"
#include "ira/face/face_model.h"

namespace ira::capture::bench {

// temporal / statics: which edges get the oracle (input.temporal, input.statics). Errors: truth
// positions that cannot be read.
inline Status useTrueFlows(SolveInput& input, const face::FaceModel& model, const GroundTruth& truth,
                           bool temporal = true, bool statics = true) {
  const PartMesh drawn = extractParts(model, syntheticCaptureParts());
  auto positions = [&](bool isStatic, int index) -> Expected<std::vector<Vec3f>> {
    IRA_TRY_ASSIGN(const std::vector<Vec3f> all, isStatic ? readStaticPositions(truth, index) : readTruthPositions(truth, index));
    return drawn.gather(all);
  };
  auto replace = [&](SolveEdge& e, bool staticSource) -> Status {
    IRA_TRY_ASSIGN(std::vector<Vec3f> a, positions(staticSource, e.p));
    if (e.posedSource) {
      for (Vec3f& v : a) v = (e.sourceR * v.cast<double>() + e.sourceT).cast<float>();
    }
    IRA_TRY_ASSIGN(const std::vector<Vec3f> b, positions(false, e.q));
    for (std::size_t c = 0; c < input.cameras.size(); ++c) {
      e.views[c].flow = trueFlow(drawn.mesh, a, b, input.cameras[c]);
      e.views[c].confidence = image::Image(e.views[c].flow.width(), e.views[c].flow.height(), 1, 1.0f);
    }
    return {};
  };
  if (temporal) {
    for (SolveEdge& e : input.temporal) IRA_TRY(replace(e, false));
  }
  if (statics) {
    for (SolveEdge& e : input.statics) IRA_TRY(replace(e, true));
  }
  return {};
}

}  // namespace ira::capture::bench

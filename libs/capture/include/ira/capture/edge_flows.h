#pragma once
// Full-resolution flows and confidences for every retained edge of a flow graph, in every view,
// synchronised to the primary camera (course notes lines 564-566: "final HD resolution optical
// flows are computed for all active cameras and for all retained graph edges ... we synchronize
// all the flow sequences to a primary camera by warping each flow frame forward or backward in
// time based on the sub-frame synchronization offsets between cameras").
//
// Files, per view <cam> under outDir (flow_field.h convention, Middlebury .flo; confidences as
// 1-channel EXR):
//   <cam>/temporal_<f>.flo           frame f -> f+1, for f in [0, F-1)
//   <cam>/static_<pose>_<f>.flo      static pose image -> dynamic frame f
//   <cam>/static_<pose>_<f>_conf.exr NCC confidence of that flow (flow_confidence.h)
// Static flows of a camera with time offset d = time_offset_s * fps frames are synchronised:
// the dynamic image shows time f + d; the point it shows at q moves to about q - d * T(q) at the
// primary time f, T the camera's temporal flow f -> f+1 (of the last pair at the end), so
//   F_sync(p) = F(p) - d * T(p + F(p))   (T sampled bilinearly; synchronizeFlow).
// Temporal flows are kept as measured (a sub-frame shift changes a velocity only to second order).
// A file present is not recomputed (resumable); the confidence is recomputed only if missing.
#include <filesystem>
#include <functional>

#include "ira/capture/capture_folder.h"
#include "ira/capture/flow_graph.h"
#include "ira/core/error.h"
#include "ira/flow/compute_flow.h"
#include "ira/flow/flow_confidence.h"

namespace ira::capture {

struct EdgeFlowParams {
  // DIS with variational refinement at full resolution (flow_method.h default).
  flow::ComputeFlowParams flow;
  flow::ConfidenceParams confidence;
  bool synchronise = true;
  int maxViews = 0;  // 0 = all views; else the first maxViews (tests)
  std::function<void(std::size_t, std::size_t)> onFlow;  // (done, total), thread-safe callee
};

struct EdgeFlowStats {
  std::size_t flowsComputed = 0, flowsCached = 0;
  double seconds = 0.0;
};

// Computes the files above. Errors: reading frames, flow failures, writes, cancellation.
Expected<EdgeFlowStats> computeEdgeFlows(const Capture& capture, const FlowGraph& graph,
                                         const std::filesystem::path& outDir, const EdgeFlowParams& params = {});

// F_sync(p) = F(p) - offsetFrames * T(p + F(p)) (see above). Contract: flow and temporal are
// flow fields; temporal may have another size than flow only if it is the dynamic image's.
image::Image synchronizeFlow(const image::Image& flow, const image::Image& temporal, double offsetFrames);

// The reverse rule, for a flow B out of the late camera's dynamic image (frame -> static): the
// point at p' at the primary time sits at p = p' + d T(p') in this camera's image, so
//   B_sync(p') = d T(p') + B(p' + d T(p'))   (B bilinear; unknown where a tap of B is unknown).
// synchronizeFlow(F) and synchronizeReverseFlow(B) of a mutually inverse pair stay inverse to
// first order in d. Contract: flow and temporal are flow fields of the dynamic image's size.
image::Image synchronizeReverseFlow(const image::Image& flow, const image::Image& temporal, double offsetFrames);

}  // namespace ira::capture

#pragma once
// The inputs of the coupled performance-tracking solve (course notes lines 567-574; Fyffe et al.
// 2014, section 5): the artist mesh (the part of the ICT-FaceKit neutral that is tracked), the
// poses (static scans and dynamic frames) with their full-resolution flow-graph edges in every
// used view, and the rasterised scan surfaces of the static poses (shrink-wrap, notes 651-665).
// Loaded from a flow-graph folder written by `ira capture graph --full` (docs/capture.md) and the
// capture it names; docs/capture-solve.md.
//
// Frames of reference: every pose p has vertex positions x_i^p in common head coordinates and a
// rigid transform (R_p, t_p) head -> world (world = the capture's, cm). The neutral static pose's
// transform is the identity (the static scans of a synthetic capture are rendered with the head at
// rest; notes 677: "specified by the user").
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "ira/capture/capture_camera.h"
#include "ira/capture/capture_folder.h"
#include "ira/capture/flow_graph.h"
#include "ira/capture/head_region.h"
#include "ira/core/error.h"
#include "ira/core/math.h"
#include "ira/face/face_model.h"
#include "ira/flow/flow_consistency.h"
#include "ira/flow/flow_method.h"
#include "ira/image/image.h"

namespace ira::capture {

// A pose of the solve: a static pose (index into Capture::statics) or a dynamic frame.
struct SolvePoseId {
  bool isStatic = false;
  int index = 0;
  bool operator==(const SolvePoseId&) const = default;
};

// One flow-graph edge p -> q in one view: flow (2 channels, pixels, flow_field.h convention) from
// the image of pose p to the image of pose q, and its confidence (1 channel, [0, 1]). Empty images
// = this view has no flow for the edge.
struct SolveEdgeView {
  image::Image flow;        // p -> q, pixels of p's image (flow_field.h)
  image::Image confidence;  // tau_pq of (4), p's image
  // Optional q -> p flow and its confidence (q's image). When present, E_corr^qp of (2) uses it
  // (the notes' f_qp); else the p -> q flow inverted at the projection of y^q.
  image::Image reverseFlow;
  image::Image reverseConfidence;
};

// The rasterised surface of a static scan in one view (notes 656: "a set of precomputed rasterized
// views of the scan"): per pixel the world position and unit normal of the visible scan point (3
// channels each), covered = 1 where the scan is seen.
struct ScanView {
  image::Image position;
  image::Image normal;
  image::Image covered;
};

// The tracked mesh: a subset of the artist (ICT neutral) vertices with its triangles and edges.
struct SolveMesh {
  std::vector<std::uint32_t> modelVertex;              // local vertex -> FaceModel vertex
  std::vector<Vec3d> artist;                           // g_i (cm), head coordinates of the neutral
  std::vector<std::array<std::uint32_t, 3>> triangles; // local indices
  std::vector<std::array<std::uint32_t, 2>> edges;     // the mesh edge set E of (5), i < j
  std::vector<double> rigidity;                        // r_i of section 5.6
  std::vector<std::uint32_t> evaluation;               // local vertices of the error metrics
  mesh::Mesh topology;                                 // the part mesh (UVs, for output OBJs)
  std::size_t size() const { return modelVertex.size(); }
};

// The tracked mesh of the ICT-FaceKit: the "Face" part (skin of the face; no eyes, teeth or mouth
// interior), rigidity r_i = 1 on the kit's rigid (skull) vertices and on the vertices that no
// expression blendshape moves by more than 0.05 cm, `softRigidity` elsewhere,
// evaluation vertices = the "Narrow face area". Contract: model has a "Face" part.
SolveMesh makeSolveMesh(const face::FaceModel& model, double softRigidity = 0.01);

// An edge of the solve between pose slots p and q (indices into SolveInput::poses) with one
// SolveEdgeView per used view.
struct SolveEdge {
  int p = 0, q = 0;
  std::vector<SolveEdgeView> views;
  // Relit, posed statics (notes 683-689; relit_statics.h): the images of pose p on this edge show
  // p's at-rest world estimate moved by the world -> world rigid transform (sourceR, sourceT), i.e.
  // y = sourceR (R_p x + t_p) + sourceT (the head pose the static was rendered with). Identity for
  // the statics at rest and for temporal edges.
  bool posedSource = false;
  Mat3d sourceR = Mat3d::Identity();
  Vec3d sourceT = Vec3d::Zero();
};

struct SolveInput {
  Capture capture;
  FlowGraph graph;
  std::vector<int> viewIndices;            // capture views used (cameras[k] = capture view viewIndices[k])
  std::vector<CaptureCamera> cameras;
  SolveMesh mesh;
  std::vector<SolveEdge> temporal;         // frame f -> f+1 for every f (p = q - 1 = frame slots)
  std::vector<SolveEdge> statics;          // static pose -> frame, as graph.staticEdges
  std::vector<std::vector<ScanView>> scans;  // per static pose, per used view (empty: no scan)
  // An uncontrolled capture (section 6: arbitrary lighting and background): set by loadSolveInput
  // when the capture's description says "uncontrolled" (the capture format has no lighting field;
  // synthetic captures write ", uncontrolled lighting"). Turns on SolveParams::Background::kAuto.
  bool uncontrolled = false;
};

struct SolveLoadOptions {
  std::vector<int> views;      // capture view indices; empty = all
  bool neutralOnly = false;    // keep only the neutral's static edges (ablation, notes 7.5)
  bool scans = true;           // rasterise the scan surfaces (needs ground truth static positions)
  // Section 6 (notes 683-689): when the capture has relit, posed statics (<capture>/static_relit,
  // relit_statics.h), the static edges' flows are computed from the relit static of the frame's
  // key frame (method staticFlow below, full resolution, NCC confidence, synchronised as edge_flows.h) in
  // every used view (an error if one has no relit images), and the edge records the head pose the
  // static was drawn with: the key frame's transform in relit.json (version 2: the truth's or a
  // solve's estimate, whatever renderRelitStatics drew with), for a version-1 relit.json the
  // truth's head of the key frame. Flows are cached under <relitCacheDir>/<16 hex digits of a
  // hash of relit.json>/<method name>[+fb]/<cam>/ (a file present is read, not recomputed; a re-render
  // changes the hash, so flows of other relit images are never reused).
  bool relitStatics = true;
  std::filesystem::path relitCacheDir;  // flows cache root; empty = <graphDir>/flows/relit
  // The flow method of those relit static-to-frame flows (notes 563: the paper gives these flows
  // "a larger search window" than the temporal ones; notes 767: any better flow improves the
  // tracking). Measured by bench/capture/static_flow_bench.cpp.
  flow::FlowMethod staticFlow = flow::FlowMethod::kDisVariational;
  // Directions of those relit static flows (fifth pass in docs/capture-solve.md):
  //   kForward: static -> frame only; E_corr^qp inverts it (the first four passes).
  //   kChecked: also frame -> static (same method); the NCC confidence of the forward flow is
  //     multiplied by the soft forward-backward consistency (flow_consistency.h; Sundaram et al.
  //     2010): flows the reverse one contradicts (occlusions, regions the static does not share)
  //     lose their weight in (4).
  //   kBoth (default): as kChecked, and the backward flow (its confidence: NCC times the same
  //     consistency) is SolveEdgeView::reverseFlow, the notes' f_qp of E_corr^qp.
  // Cache folder <method> for kForward, <method>+fb otherwise.
  enum class StaticFlowDirections { kForward, kChecked, kBoth };
  StaticFlowDirections staticFlowDirections = StaticFlowDirections::kBoth;
  // The forward-backward thresholds of kChecked / kBoth (pixels², flow_consistency.h). The flows
  // and their confidences are cached in separate files (<stem>.flo, <stem>_conf[_fb<rel>_<abs>].exr,
  // the suffix only for thresholds other than Sundaram et al.'s), so other thresholds recompute
  // only the confidences.
  flow::ConsistencyParams staticFlowConsistency;
  // Relit static flows over the head only (seventh pass): in each view, over headRegion() of the
  // artist face posed by the edge's source transform (head_region.h), the flow unknown and its
  // confidence 0 outside. Both images are cropped to that box before the flow (flow_in_rect.h),
  // so the flow's cost scales with the head's area, not the frame's (DIS: 0.03 instead of 0.06 s
  // per flow at 640 x 360, the same error at the face vertices; Ira's flow: 0.94 s). Off by
  // default: the full-length solves were measured with full-frame flows. Cache suffix "+head".
  bool staticFlowsInHeadRegion = false;
  HeadRegionParams headRegion;
  // false: the static edges are posed from relit.json (posedSource, sourceR, sourceT) but keep
  // the graph's flows; for benches that compute the relit flows themselves.
  bool computeRelitFlows = true;
};

// Reads <graphDir>/graph.json, the capture it names, the full-resolution flows under
// <graphDir>/flows/full/<cam>/ (edge_flows.h) of the chosen views, computes the confidence of the
// temporal flows (NCC, flow_confidence.h: edge_flows.h stores none for them), and rasterises the
// scans of the static poses from the ground truth's static positions (a synthetic capture's
// "raw scans": the drawn skin parts "Face" + "Head and Neck" at each static pose). Errors: missing
// files (naming them), unreadable flows, views out of range.
Expected<SolveInput> loadSolveInput(const std::filesystem::path& graphDir, const face::FaceModel& model,
                                    const SolveLoadOptions& options = {});

}  // namespace ira::capture

#pragma once
// Which optical-flow algorithm to run, and its parameters (shared by every backend).
#include <optional>
#include <string>
#include <string_view>

namespace ira::flow {

enum class FlowMethod {
  kDisUltrafast,     // OpenCV DIS, PRESET_ULTRAFAST (Kroeger et al. 2016)
  kDisFast,          // OpenCV DIS, PRESET_FAST
  kDisMedium,        // OpenCV DIS, PRESET_MEDIUM
  kDisVariational,   // DIS medium down to finest scale 0 (full resolution), spatial propagation
                     // and variational refinement (FlowParams::disVariational*)
  kDeepFlow,         // OpenCV optflow DeepFlow (Weinzaepfel et al. 2013)
  kTvl1,             // OpenCV optflow Dual TV-L1 (Zach et al. 2007; Wedel et al. 2009)
  kIra,              // Ira's own multichannel refinement (refine_flow.h, another module file);
                     // NOT handled by computeOpenCvFlow, which returns kUnsupported for it
};

// Names used on the command line and in reports: "dis-ultrafast", "dis-fast", "dis-medium",
// "dis-variational", "deepflow", "tvl1", "ira".
const char* flowMethodName(FlowMethod method);

// Inverse of flowMethodName (exact, lower case); nullopt for an unknown name.
std::optional<FlowMethod> parseFlowMethod(std::string_view name);

// Comma-separated list of all names, for help and error messages.
std::string flowMethodNames();

// True for the methods computeOpenCvFlow (opencv_flow.h) runs: every method except kIra.
bool isOpenCvFlowMethod(FlowMethod method);

struct FlowParams {
  FlowMethod method = FlowMethod::kDisVariational;
  // kDisVariational: variational refinement per scale (OpenCV's names and defaults otherwise
  // for the preset: alpha 20 smoothness, delta 5 colour constancy, gamma 10 gradient constancy).
  int disVariationalIterations = 5;
  float disVariationalAlpha = 20.0f;
  float disVariationalDelta = 5.0f;
  float disVariationalGamma = 10.0f;
  // kDisVariational: the finest pyramid scale DIS searches patches at (0 = full resolution, 1 =
  // half, ...); the variational refinement still runs at every scale down to it and the result is
  // upsampled. 0 is the "finest scale 0"; 1 is about 3x faster (correspond preview mode).
  int disFinestScale = 0;
  // kDisVariational: DIS patch size and stride (pixels); 0 = the medium preset's (OpenCV's
  // DISOpticalFlow::getPatchSize / getPatchStride report them).
  int disPatchSize = 0;
  int disPatchStride = 0;
  // kDisVariational: gradient-descent iterations per patch; 0 = the preset's.
  int disGradientIterations = 0;
  // Before the 8-bit conversion: false = values are taken as display-range [0, 1] (clamped);
  // true = both images are jointly stretched so their common [min, max] maps to [0, 1] (for EXR
  // data in other ranges).
  bool normalizeIntensity = false;
};

}  // namespace ira::flow

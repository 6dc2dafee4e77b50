#include "demo_steps.h"

namespace ira::cli {

Status runStressStep(const DemoContext& context, DemoStepRecord& record);  // [STRESS] demo_step_stress.cpp
Status runEyesStep(const DemoContext& context, DemoStepRecord& record);  // [EYES] demo_step_eyes.cpp

std::filesystem::path DemoContext::asset(const std::string& relative) const {
  for (const Asset& a : assets) {
    if (a.relative == relative && a.present) return dataRoot / a.relative;
  }
  return {};
}

const std::vector<DemoStep>& demoSteps() {
  static const std::vector<DemoStep> steps = {
      {"01-face-mesh", "The face mesh: loading, normals, tangents, glTF export", runFaceMeshStep},
      {"02-game-mesh", "A game-resolution mesh: simplification that keeps seams and openings", runGameMeshStep},
      {"03-scan-maps", "Scan maps: a textured head scan in linear colour", runScanMapsStep},
      {"04-face-rig", "The face rig driven by an ARKit performance; the twelve facial regions", runFaceRigStep},
      {"05-skin-maps", "Procedural skin maps and their expression variants", runSkinMapsStep},
      {"06-synthetic-scans", "Synthetic expression scans with ground-truth correspondence", runSyntheticScansStep},
      {"07-optical-flow", "Dense optical flow: OpenCV's flows and Ira's multichannel refinement", runFlowStep},
      {"08-correspondence", "Scan correspondence (Vuvuzela): landmarks, Delaunay pre-warp, dense flow", runCorrespondStep},
      {"09-game-rig", "Animation compression: the performance as a 70-bone game rig (NNLS weights, rigid bones)", runGameRigStep},
      {"10-render", "Real-time rendering: skin, shadows, SSS, eyes and post effects in the notes' pass order", runRenderStep},
      {"11-stress", "Stress-driven detail: rest, compression and stretch maps blended by GPU vertex stress", runStressStep},  // [STRESS]
      {"12-eyes", "The eyes in close-up: reflections, wetness, refraction, caustics, redness on / off", runEyesStep},  // [EYES]
  };
  return steps;
}

}  // namespace ira::cli

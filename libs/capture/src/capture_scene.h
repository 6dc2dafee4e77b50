#pragma once
// The scene of a synthetic capture (internal): the drawn parts of a FaceModel with their
// materials, the procedural skin maps, the lights of a CaptureLighting, and one of the two
// renderers (ira::render headless, or the CPU fallback). makeSyntheticCapture and
// renderRelitStatics draw through it, so relit statics are rendered exactly as the capture was.
#include <memory>
#include <string>
#include <vector>

#include "ira/capture/capture_camera.h"
#include "ira/capture/synthetic_capture.h"
#include "ira/core/error.h"
#include "ira/face/face_model.h"
#include "ira/face/face_regions.h"
#include "ira/image/image.h"
#include "ira/render/camera.h"

namespace ira::capture::detail {

class CaptureScene {
 public:
  // ctx may be null only for CaptureRenderer::kCpu. skinMapSize >= 64; the skin maps use seed + 6
  // (as makeSyntheticCapture always did). Errors: Vulkan failures, a model without "Face".
  static Expected<std::unique_ptr<CaptureScene>> create(render::VulkanContext* ctx, const face::FaceModel& model,
                                                        int width, int height, CaptureLighting lighting,
                                                        CaptureRenderer renderer, int skinMapSize, std::uint32_t seed);
  ~CaptureScene();
  CaptureScene(const CaptureScene&) = delete;
  CaptureScene& operator=(const CaptureScene&) = delete;

  // Renders the model posed at `positions` (all model vertices, world cm) from `renderCamera`
  // (GPU path) / `camera` (CPU path; the same camera in OpenCV form). Linear RGB(A), no noise.
  Expected<image::Image> render(const std::vector<Vec3f>& positions, const render::Camera& renderCamera,
                                const CaptureCamera& camera);

  const face::FaceRegions& regions() const;
  // "name ms" per pass of the last GPU frame (empty on the CPU path).
  std::string gpuPassTimes() const;
  // The "Face" part's neutral bounding box (cameras are framed on it).
  AlignedBox3f faceBox() const;

  struct State;

 private:
  CaptureScene() = default;
  std::unique_ptr<State> state_;
};

// The render::Camera whose cameraFromRender is `camera` (no distortion, centred principal point;
// near/far bracket `depthCm` +- `rangeCm`).
render::Camera renderCameraFrom(const CaptureCamera& camera, float depthCm, float rangeCm);

}  // namespace ira::capture::detail

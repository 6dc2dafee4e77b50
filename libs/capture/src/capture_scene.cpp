#include "capture_scene.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "cpu_shading.h"
#include "ira/capture/part_mesh.h"
#include "ira/face/skin_maps.h"
#include "ira/render/deform/gpu_mesh_deformer.h"
#include "ira/render/renderer.h"
#include "ira/render/shading/light_evaluation.h"
#include "ira/render/vk/buffer.h"
#include "ira/render/vk/vulkan_context.h"

namespace ira::capture::detail {

namespace {

struct DrawnPart {
  PartMesh sub;
  render::Material material;
  render::Buffer upload;
  std::unique_ptr<render::GpuMeshDeformer> deformer;
};

std::vector<render::gpu::GpuLight> lightsFor(CaptureLighting lighting, Vec3f& ambient) {
  using render::shading::makeDirectionalLight;
  if (lighting == CaptureLighting::kEven) {
    ambient = Vec3f::Constant(0.12f);
    return {makeDirectionalLight(Vec3f(-0.45f, -0.35f, -0.82f).normalized(), Vec3f(1.0f, 0.97f, 0.93f), 2.2f),
            makeDirectionalLight(Vec3f(0.45f, -0.35f, -0.82f).normalized(), Vec3f(0.95f, 0.97f, 1.0f), 2.2f)};
  }
  ambient = Vec3f(0.02f, 0.025f, 0.035f);
  return {makeDirectionalLight(Vec3f(-0.85f, -0.3f, -0.43f).normalized(), Vec3f(1.0f, 0.85f, 0.65f), 5.0f)};
}

}  // namespace

struct CaptureScene::State {
  render::VulkanContext* ctx = nullptr;
  bool gpu = false;
  face::FaceRegions regions;
  face::SkinMaps maps;
  image::Image normalMap, specGloss;
  AlignedBox3f faceBox;
  std::unique_ptr<render::Renderer> renderer;
  std::vector<DrawnPart> parts;
  render::FrameInput input;
  // CPU path: one mesh of all parts with a material per face.
  mesh::Mesh cpuMesh;
  std::vector<std::uint32_t> cpuVertices;
  std::vector<int> cpuFaceMaterial;
  std::vector<CpuMaterial> cpuMaterials;
  std::vector<CpuLight> cpuLights;
  std::vector<Vec3f> cpuPositions;

  ~State() {
    if (!gpu || ctx == nullptr) return;
    ctx->waitIdle();
    for (DrawnPart& p : parts) {
      p.deformer.reset();
      render::destroyBuffer(*ctx, p.upload);
    }
  }
};

CaptureScene::~CaptureScene() = default;

const face::FaceRegions& CaptureScene::regions() const { return state_->regions; }
AlignedBox3f CaptureScene::faceBox() const { return state_->faceBox; }

Expected<std::unique_ptr<CaptureScene>> CaptureScene::create(render::VulkanContext* ctx, const face::FaceModel& model,
                                                             int width, int height, CaptureLighting lighting,
                                                             CaptureRenderer renderer, int skinMapSize,
                                                             std::uint32_t seed) {
  const bool gpu = renderer == CaptureRenderer::kVulkan;
  if (gpu && ctx == nullptr) return Error::invalidInput("the Vulkan renderer needs a VulkanContext").atField("renderer");
  const face::GeometryPart* facePart = model.part("Face");
  if (facePart == nullptr || model.landmarks68.size() != 68) {
    return Error::invalidInput("the face model needs a \"Face\" part and 68 landmarks");
  }
  std::unique_ptr<CaptureScene> scene(new CaptureScene());
  scene->state_ = std::make_unique<State>();
  State& s = *scene->state_;
  s.ctx = ctx;
  s.gpu = gpu;
  s.regions = face::computeFaceRegions(model.neutral, model.landmarks68, *facePart);
  for (std::uint32_t v = facePart->vertexBegin; v < facePart->vertexEnd; ++v) s.faceBox.extend(model.neutral.positions[v]);
  face::SkinMapParams skinParams;
  skinParams.size = skinMapSize;
  skinParams.seed = seed + 6;
  s.maps = face::makeSkinMaps(model.neutral, &s.regions.weights, skinParams);
  s.normalMap = image::Image(s.maps.normal.width(), s.maps.normal.height(), 3);
  s.specGloss = image::Image(s.maps.specular.width(), s.maps.specular.height(), 3, 1.0f);
  for (int y = 0; y < s.normalMap.height(); ++y) {
    for (int x = 0; x < s.normalMap.width(); ++x) {
      for (int c = 0; c < 3; ++c) s.normalMap.at(x, y, c) = 0.5f * s.maps.normal.at(x, y, c) + 0.5f;
      s.specGloss.at(x, y, 0) = std::clamp(s.maps.specular.at(x, y) / 1.2f, 0.0f, 1.0f);
    }
  }
  if (gpu) {
    IRA_TRY_ASSIGN(s.renderer, render::Renderer::create(*ctx, {std::uint32_t(width), std::uint32_t(height)}));
  }
  auto addPart = [&](std::vector<std::string> names, render::Material material) {
    DrawnPart part;
    part.sub = extractParts(model, names);
    part.material = material;
    if (!part.sub.mesh.positions.empty() && part.sub.mesh.faceCount() > 0) s.parts.push_back(std::move(part));
  };
  render::Material skin;
  skin.albedo = Vec3f::Ones();
  skin.albedoMap = &s.maps.albedo;
  skin.normalMap = &s.normalMap;
  skin.specGlossMap = &s.specGloss;
  addPart({"Face", "Head and Neck"}, skin);
  render::Material flat;
  flat.specularScale = 0.3f;
  flat.albedo = Vec3f(0.35f, 0.1f, 0.1f);
  addPart({"Mouth socket", "Gums and tongue"}, flat);
  flat.albedo = Vec3f(0.8f, 0.78f, 0.7f);
  addPart({"Teeth"}, flat);
  flat.albedo = Vec3f(0.78f, 0.76f, 0.74f);
  flat.specularScale = 1.0f;
  flat.gloss = 0.8f;
  addPart({"Sclera left", "Sclera right"}, flat);
  flat.albedo = Vec3f(0.12f, 0.07f, 0.04f);
  addPart({"Iris left", "Iris right"}, flat);
  if (!gpu) {
    s.cpuMesh.uvs = model.neutral.uvs;
    for (std::size_t i = 0; i < s.parts.size(); ++i) {
      const mesh::Mesh& sm = s.parts[i].sub.mesh;
      const std::uint32_t offset = std::uint32_t(s.cpuMesh.positions.size());
      s.cpuMesh.positions.insert(s.cpuMesh.positions.end(), sm.positions.begin(), sm.positions.end());
      s.cpuVertices.insert(s.cpuVertices.end(), s.parts[i].sub.vertices.begin(), s.parts[i].sub.vertices.end());
      for (std::size_t f = 0; f < sm.faceCount(); ++f) {
        std::vector<std::uint32_t> pos, uv;
        for (std::uint32_t k = 0; k < sm.faceSize(f); ++k) {
          pos.push_back(sm.cornerPosition[sm.corner(f, k)] + offset);
          if (sm.hasUvs()) uv.push_back(sm.cornerUv[sm.corner(f, k)]);
        }
        s.cpuMesh.addFace(pos, uv);
        s.cpuFaceMaterial.push_back(int(i));
      }
      const render::Material& rm = s.parts[i].material;
      CpuMaterial cm;
      cm.albedo = rm.albedo;
      cm.albedoMap = rm.albedoMap;
      cm.specular = 0.04f * rm.specularScale;
      cm.exponent = std::exp2(14.0f * rm.gloss);
      s.cpuMaterials.push_back(cm);
    }
    s.cpuPositions.resize(s.cpuVertices.size());
  }
  for (std::size_t i = 0; gpu && i < s.parts.size(); ++i) {
    IRA_TRY_ASSIGN(const std::uint32_t instance, s.renderer->addMesh(s.parts[i].sub.mesh, s.parts[i].material));
    IRA_TRY_ASSIGN(s.parts[i].upload, render::createBuffer(*ctx, s.parts[i].sub.vertices.size() * 3 * sizeof(float),
                                                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, render::MemoryUsage::kUpload));
    IRA_TRY_ASSIGN(s.parts[i].deformer,
                   render::GpuMeshDeformer::create(*ctx, s.parts[i].sub.mesh, s.renderer->gpuMesh(instance)));
  }
  if (gpu) {
    State* state = &s;
    s.renderer->addComputeStep([state](VkCommandBuffer cmd) {
      for (DrawnPart& p : state->parts) p.deformer->record(cmd, p.upload);
    });
  }
  s.input.lights = lightsFor(lighting, s.input.ambient);
  for (const auto& l : s.input.lights) {
    s.cpuLights.push_back({Vec3f(l.directionRange.x, l.directionRange.y, l.directionRange.z),
                           Vec3f(l.colorIntensity.x, l.colorIntensity.y, l.colorIntensity.z) * l.colorIntensity.w});
  }
  return scene;
}

Expected<image::Image> CaptureScene::render(const std::vector<Vec3f>& positions, const render::Camera& renderCamera,
                                            const CaptureCamera& camera) {
  State& s = *state_;
  if (!s.gpu) {
    for (std::size_t i = 0; i < s.cpuVertices.size(); ++i) s.cpuPositions[i] = positions[s.cpuVertices[i]];
    return renderCpu(s.cpuMesh, s.cpuPositions, s.cpuFaceMaterial, s.cpuMaterials, s.cpuLights, s.input.ambient, camera);
  }
  for (DrawnPart& p : s.parts) {
    float* dst = static_cast<float*>(p.upload.mapped);
    for (std::size_t i = 0; i < p.sub.vertices.size(); ++i) {
      std::memcpy(dst + 3 * i, positions[p.sub.vertices[i]].data(), 3 * sizeof(float));
    }
  }
  s.input.camera = renderCamera;
  IRA_TRY(s.renderer->render(s.input));
  return s.renderer->readOutput();
}

std::string CaptureScene::gpuPassTimes() const {
  std::string passes;
  if (!state_->gpu) return passes;
  for (const auto& [name, ms] : state_->renderer->lastFrame().gpu.passes) passes += " " + name + " " + std::to_string(ms);
  return passes;
}

render::Camera renderCameraFrom(const CaptureCamera& camera, float depthCm, float rangeCm) {
  const Mat3d flip = Vec3d(1.0, -1.0, -1.0).asDiagonal();
  const Mat3d viewRotation = flip * camera.R;  // rows: camera x, y (up), z (backwards)
  render::Camera out;
  out.position = camera.centre().cast<float>();
  out.target = (camera.centre() - viewRotation.row(2).transpose() * double(depthCm)).cast<float>();
  out.up = viewRotation.row(1).transpose().cast<float>();
  out.verticalFovDegrees = float(2.0 * std::atan(0.5 * camera.height / camera.fy) * 180.0 / kPi);
  out.nearCm = std::max(depthCm - rangeCm, depthCm * 0.01f);
  out.farCm = depthCm + rangeCm;
  return out;
}

}  // namespace ira::capture::detail

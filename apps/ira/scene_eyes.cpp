#include "scene_eyes.h"

#include <algorithm>

#include "ira/bake/eye_caustics.h"
#include "ira/bake/eye_caustics_io.h"
#include "ira/bake/ray_scene.h"
#include "ira/bake/reflection_occlusion.h"
#include "ira/face/eye_geometry.h"
#include "ira/face/eye_maps.h"
#include "ira/face/part_faces_mesh.h"
#include "ira/render/passes/eye_pass.h"

namespace ira::cli {
namespace {

render::EyePass* eyePass(render::Renderer& renderer) {
  return dynamic_cast<render::EyePass*>(renderer.passes().find("eyes"));
}


void applyGeometry(render::EyeParams& eye, const face::EyeGeometry& geometry,
                   const Affine3f& transform, const render::EyeSettings& settings) {
  const float scale = transform.linear().col(0).norm();
  eye.centre = transform * geometry.centre;
  eye.front = (transform.linear() * geometry.front).normalized();
  eye.up = (transform.linear() * Vec3f::UnitY()).normalized();
  eye.limbusRadius = geometry.limbusRadius * scale;
  eye.irisPlane = geometry.irisPlane * scale;
  eye.eyeRadius = geometry.eyeRadius * scale;
  if (settings.irisDepthCm >= 0.0f) eye.irisPlane = geometry.apex * scale - settings.irisDepthCm;
}

}  // namespace

std::string eyeShellPart(std::string_view part) {
  if (part == face::kPartEyeballLeft) return std::string(face::kPartScleraLeft);
  if (part == face::kPartEyeballRight) return std::string(face::kPartScleraRight);
  return {};
}

int eyeIndexOfPart(std::string_view part) {
  if (part == face::kPartEyeballLeft || part == face::kPartScleraLeft) return 0;
  if (part == face::kPartEyeballRight || part == face::kPartScleraRight) return 1;
  return -1;
}

Status setupSceneEyes(render::VulkanContext& ctx, render::Renderer& renderer,
                      const face::FaceModel& kit, std::span<const Vec3f> positions,
                      const Affine3f& transform, const render::EyeSettings& settings) {
  render::EyePass* eyes = eyePass(renderer);
  if (eyes == nullptr) return Error::unsupported("the renderer has no eyes pass");
  face::IrisMapParams irisParams;
  face::ScleraMapParams scleraParams;
  IRA_TRY(eyes->setMaps(ctx, face::makeIrisMap(irisParams), face::makeScleraMap(scleraParams)));
  const mesh::Mesh occluderMesh =
      face::partFacesMesh(kit, {"Face", "Eye socket left", "Eye socket right", "Eyelashes left", "Eyelashes right"}, positions);
  const bake::RayScene occluders(occluderMesh);
  face::EyeGeometry left;
  for (int side = 0; side < 2; ++side) {
    IRA_TRY_ASSIGN(const face::EyeGeometry geometry,
                   face::measureEyeGeometry(kit, positions, side == 0));
    if (side == 0) left = geometry;
    render::EyeParams& eye = eyes->eye(side);
    eye.enabled = true;
    render::applyEyeSettings(settings, *eyes, side);
    applyGeometry(eye, geometry, transform, settings);
    eye.irisPupilFraction = irisParams.pupilFraction;
    eye.scleraBlue = scleraParams.baseColor.z();
    bake::ReflectionOcclusionParams roParams;
    roParams.rayCount = 32;
    const mesh::Mesh shell =
        face::partFacesMesh(kit, {side == 0 ? face::kPartScleraLeft : face::kPartScleraRight}, positions);
    const auto ro = bake::texelReflectionOcclusion(shell, 128, 128, geometry.front, roParams, {},
                                                   &occluders);
    IRA_TRY(eyes->setReflectionOcclusion(ctx, side, ro.occlusion));
  }
  if (!settings.causticsAtlas.empty()) {  // an `ira bake caustics` output
    IRA_TRY_ASSIGN(const bake::EyeCausticsVolume baked, bake::readEyeCaustics(settings.causticsAtlas));
    return eyes->setCaustics(ctx, baked.slices, baked.ambient, baked.inclinations.back());
  }
  bake::EyeCausticsParams bakeParams;
  bakeParams.eye.corneaRadius = left.corneaRadius;
  bakeParams.eye.limbusRadius = left.limbusRadius;
  bakeParams.eye.irisDepth = std::max(left.apex - left.irisPlane, bakeParams.eye.capHeight());
  bakeParams.eye.pupilRadius = irisParams.pupilFraction * left.limbusRadius;
  bakeParams.photonsPerSide = 240;
  const bake::EyeCausticsVolume volume = bake::bakeEyeCaustics(bakeParams);
  return eyes->setCaustics(ctx, volume.slices, volume.ambient, bakeParams.maxInclination);
}

void updateSceneEyes(render::Renderer& renderer, const face::FaceModel& kit,
                     std::span<const Vec3f> positions, const Affine3f& transform,
                     const render::EyeSettings& settings) {
  render::EyePass* eyes = eyePass(renderer);
  if (eyes == nullptr) return;
  for (int side = 0; side < 2; ++side) {
    if (!eyes->eye(side).enabled) continue;
    auto geometry = face::measureEyeGeometry(kit, positions, side == 0);
    if (geometry) applyGeometry(eyes->eye(side), *geometry, transform, settings);
  }
}

Expected<std::vector<std::unique_ptr<render::TearFilmBlend>>> setupSceneTearFilms(
    render::VulkanContext& ctx, render::Renderer& renderer, const face::FaceModel& kit,
    std::span<const std::string> parts, std::span<const std::uint32_t> instances, float wetness) {
  std::vector<std::unique_ptr<render::TearFilmBlend>> blends;
  for (std::size_t i = 0; i < parts.size() && i < instances.size(); ++i) {
    const bool left = parts[i] == "Lacrimal fluid left";
    if (!left && parts[i] != "Lacrimal fluid right") continue;
    IRA_TRY_ASSIGN(const face::EyeGeometry eye, face::measureEyeGeometry(kit, kit.neutral.positions, left));
    IRA_TRY_ASSIGN(const std::vector<Vec3f> dry, face::dryTearFilm(kit, kit.neutral.positions, eye, left));
    const mesh::Mesh wet = face::partFacesMesh(kit, {parts[i]});
    IRA_TRY_ASSIGN(auto blend, render::TearFilmBlend::create(ctx, wet, dry, renderer.gpuMesh(instances[i])));
    blend->setWetness(wetness);
    render::TearFilmBlend* b = blend.get();
    renderer.addComputeStep([b](VkCommandBuffer cmd) { b->record(cmd); });
    blends.push_back(std::move(blend));
  }
  return blends;
}

std::vector<face::SparseDelta> tearFilmDryingShapes(const face::FaceModel& kit) {
  std::vector<face::SparseDelta> shapes;
  for (const bool left : {true, false}) {
    auto eye = face::measureEyeGeometry(kit, kit.neutral.positions, left);
    if (!eye) continue;
    auto dry = face::dryTearFilm(kit, kit.neutral.positions, *eye, left);
    if (!dry) continue;
    shapes.push_back(render::TearFilmBlend::dryingDelta(kit.neutral.positions, *dry));
  }
  return shapes;
}

std::vector<Vec3f> posedEyePositions(const face::FaceModel& kit, std::span<const float> weights) {
  std::vector<Vec3f> positions = kit.neutral.positions;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ranges;
  for (std::string_view name : {face::kPartEyeballLeft, face::kPartEyeballRight}) {
    if (const face::GeometryPart* part = kit.part(name)) {
      ranges.push_back({part->vertexBegin, part->vertexEnd});
    }
  }
  for (std::size_t e = 0; e < kit.expressions.size() && e < weights.size(); ++e) {
    if (weights[e] == 0.0f) continue;
    const face::SparseDelta& delta = kit.expressions[e];
    for (std::size_t i = 0; i < delta.vertices.size(); ++i) {
      const std::uint32_t v = delta.vertices[i];
      for (const auto& [begin, end] : ranges) {
        if (v >= begin && v < end) positions[v] += weights[e] * delta.offsets[i];
      }
    }
  }
  return positions;
}

}  // namespace ira::cli

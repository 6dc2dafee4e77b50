#include "viewer_scene.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "ira/face/ict_facekit.h"
#include "ira/face/part_faces_mesh.h"
#include "ira/image/image_io.h"
#include "ira/mesh/gltf_io.h"
#include "ira/mesh/obj_io.h"
#include "ira/render/passes/sss_pass.h"  // [SSS]
#include "ira/render/shading/light_evaluation.h"
#include "ira/render/shading/tone_map.h"
#include "scene_eyes.h"  // apps/ira: the eyes of `ira render` scenes

namespace ira::view {
namespace {

constexpr float kPi = 3.14159265358979f;

Expected<mesh::Mesh> readMeshFile(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".obj") return mesh::readObj(path);
  if (ext == ".gltf" || ext == ".glb") return mesh::readGltf(path);
  return Error::unsupported("unknown mesh extension '" + ext + "' (expected .obj, .gltf or .glb)")
      .inFile(path);
}

// The `ira render --ict` key light: from the upper left front, 4 lux, warm white.
ViewerLight keyLight() {
  ViewerLight light;
  light.name = "key";
  light.color = Vec3f(1.0f, 0.96f, 0.9f);
  light.intensity = 4.0f;
  light.setDirection(Vec3f(-0.5f, -0.6f, -0.8f).normalized());
  return light;
}

render::Material skinMaterial() {
  render::Material skin;
  skin.albedo = {0.72f, 0.52f, 0.42f};
  return skin;
}

}  // namespace

Vec3f ViewerLight::direction() const {
  const float yaw = yawDeg * kPi / 180.0f, pitch = pitchDeg * kPi / 180.0f;
  return Vec3f(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
}

void ViewerLight::setDirection(const Vec3f& d) {
  pitchDeg = std::asin(std::clamp(d.y(), -1.0f, 1.0f)) * 180.0f / kPi;
  yawDeg = std::atan2(d.x(), d.z()) * 180.0f / kPi;
}

render::gpu::GpuLight ViewerLight::gpuLight() const {
  const float i = std::max(intensity, 0.0f);
  const Vec3f c = color.cwiseMax(0.0f);
  switch (type) {
    case render::LightType::kPoint:
      return render::shading::makePointLight(positionCm, c, i, rangeCm, radiusCm);
    case render::LightType::kSpot: {
      const float outer = std::clamp(outerAngleDeg, 0.1f, 90.0f) * kPi / 180.0f;
      const float inner = std::clamp(innerAngleDeg * kPi / 180.0f, 0.0f, outer * 0.999f);
      return render::shading::makeSpotLight(positionCm, direction(), c, i, inner, outer, rangeCm,
                                            radiusCm);
    }
    case render::LightType::kDirectional:
    default:
      return render::shading::makeDirectionalLight(direction(), c, i);
  }
}

AlignedBox3f ViewerScene::bounds() const {
  AlignedBox3f box;
  for (const ViewerMesh& m : meshes) {
    const AlignedBox3f local = m.mesh.bounds();
    if (local.isEmpty()) continue;
    for (int corner = 0; corner < 8; ++corner) {
      box.extend(m.transform * local.corner(static_cast<AlignedBox3f::CornerType>(corner)));
    }
  }
  return box;
}

Status ViewerScene::upload(render::Renderer& renderer) const {
  for (const ViewerMesh& m : meshes) {
    IRA_TRY_ASSIGN(const std::uint32_t instance, renderer.addMesh(m.mesh, m.material, m.transform));
    renderer.setVisible(instance, m.visible);
  }
  for (const auto& [name, enabled] : passes) {
    if (renderer.passes().find(name) != nullptr) renderer.passes().setEnabled(name, enabled);
  }
  if (auto* sssPass = dynamic_cast<render::SssPass*>(renderer.passes().find("sss"))) {  // [SSS]
    sssPass->params() = sss;
  }
  for (const ViewerEyes& e : eyes) {
    IRA_TRY(cli::setupSceneEyes(renderer.context(), renderer, *e.kit, e.kit->neutral.positions, e.transform,
                                e.settings));
  }
  return {};
}

std::vector<render::gpu::GpuLight> ViewerScene::gpuLights() const {
  std::vector<render::gpu::GpuLight> out;
  std::uint32_t shadowMaps = 0;  // [SKIN] maps 0, 1 for "shadow" spot/directional lights
  for (const ViewerLight& light : lights) {
    if (light.enabled && out.size() < render::gpu::kMaxLights) {
      out.push_back(light.gpuLight());
      if (light.shadow && light.type != render::LightType::kPoint &&
          shadowMaps < render::gpu::kMaxShadowMaps) {
        out.back().spotShadow.z = float(shadowMaps++);
      }
    }
  }
  return out;
}

Expected<ViewerScene> ictScene(const std::filesystem::path& dataDir) {
  face::IctLoadOptions load;
  load.identities = false;
  IRA_TRY_ASSIGN(face::FaceModel kit, face::loadIctFaceKit(dataDir / "ict-facekit", load));
  ViewerScene scene;
  scene.title = "ICT-FaceKit neutral";
  ViewerMesh head;
  head.name = "ict-facekit";
  head.mesh = std::move(kit.neutral);
  head.material = skinMaterial();
  scene.meshes.push_back(std::move(head));
  scene.lights.push_back(keyLight());
  scene.camera = render::Camera::framing(scene.bounds(), Vec3f::UnitZ(), 25.0f, 0.95f);
  return scene;
}

Expected<ViewerScene> meshScene(const std::filesystem::path& meshPath) {
  ViewerScene scene;
  scene.title = meshPath.filename().string();
  ViewerMesh m;
  m.name = meshPath.stem().string();
  IRA_TRY_ASSIGN(m.mesh, readMeshFile(meshPath));
  m.material = skinMaterial();
  scene.meshes.push_back(std::move(m));
  scene.lights.push_back(keyLight());
  scene.camera = render::Camera::framing(scene.bounds(), Vec3f::UnitZ(), 25.0f, 0.95f);
  return scene;
}

Expected<ViewerScene> fileScene(const std::filesystem::path& scenePath,
                                const std::filesystem::path& dataDir) {
  render::SceneLoadOptions options;
  options.dataDir = dataDir;
  IRA_TRY_ASSIGN(const render::Scene file, render::loadScene(scenePath, options));
  ViewerScene scene;
  scene.title = file.description.empty() ? scenePath.filename().string() : file.description;
  for (const render::SceneMesh& sm : file.meshes) {
    ViewerMesh m;
    m.name = sm.name;
    m.transform = sm.transform.matrix();
    m.visible = sm.visible;
    std::vector<ViewerMesh> eyeShells;  // ICT eyeballs with an eye material, drawn as shells
    if (sm.source == render::MeshSource::kFile) {
      IRA_TRY_ASSIGN(m.mesh, readMeshFile(sm.file));
    } else if (sm.source == render::MeshSource::kIctFaceKit) {
      face::IctLoadOptions load;
      load.identities = false;
      IRA_TRY_ASSIGN(face::FaceModel kit, face::loadIctFaceKit(sm.file, load));
      // Eyeballs whose material is an eye material go to the "eyes" pass as their shells; the
      // rest of the listed parts (all parts when none are listed) stay one mesh.
      std::vector<std::string_view> rest;
      for (const face::GeometryPart& part : kit.parts) {
        if (!sm.parts.empty() && std::find(sm.parts.begin(), sm.parts.end(), part.name) == sm.parts.end()) continue;
        const auto override = sm.partMaterials.find(part.name);
        const render::SceneMaterial* partMaterial =
            file.material(override != sm.partMaterials.end() ? override->second : sm.material);
        const std::string shell = cli::eyeShellPart(part.name);
        if (partMaterial != nullptr && partMaterial->type == render::MaterialType::kEye && !shell.empty()) {
          ViewerMesh eye;
          eye.name = sm.name + " " + shell;
          eye.transform = sm.transform.matrix();
          eye.visible = sm.visible;
          eye.mesh = face::partFacesMesh(kit, {std::string_view(shell)});
          eye.material.albedo = partMaterial->albedo;
          eye.material.f0 = partMaterial->reflectance;
          eye.material.gloss = partMaterial->gloss;
          eye.material.castsShadow = partMaterial->castsShadow;
          eye.material.eye = cli::eyeIndexOfPart(part.name);
          eyeShells.push_back(std::move(eye));
        } else if (!part.name.starts_with("Eye occlusion") && !part.name.starts_with("Eye blend")) {
          rest.push_back(part.name);
        }
      }
      if (eyeShells.empty()) {
        m.mesh = std::move(kit.neutral);
      } else {
        m.mesh = face::partFacesMesh(kit, rest);
        scene.eyes.push_back({std::make_shared<const face::FaceModel>(std::move(kit)), sm.transform.matrix(),
                              file.settings.eyes});
      }
    } else {
      return Error::unsupported("mesh '" + sm.name +
                                "': source 'synthetic-subject' is not shown by ira-view yet")
          .inFile(scenePath);
    }
    const render::SceneMaterial* mat = file.material(sm.material);
    if (mat) {
      m.material.albedo = mat->albedo;
      m.material.f0 = mat->reflectance;
      m.material.gloss = mat->gloss;
      m.material.specularScale = mat->specularScale;
      m.material.sssStrength = mat->sssStrength;  // [SSS]
      m.material.transmittanceColor = mat->transmittanceColor;  // [SKIN] the panel's switches act
      m.material.castsShadow = mat->castsShadow;                // on these as in `ira render`
      m.material.microstructureStrength = mat->microstructureStrength;
      m.material.microstructureFrequency = mat->microstructureFrequency;
      m.material.cavityStrength = mat->cavityStrength;
      if (!mat->albedoMap.empty()) {
        IRA_TRY_ASSIGN(image::Image map, image::loadImage(mat->albedoMap));
        m.maps.push_back(std::make_shared<image::Image>(std::move(map)));
        m.material.albedoMap = m.maps.back().get();
      }
      if (!mat->normalMap.empty() && !mat->normalMapObjectSpace) {
        image::LoadOptions linear;
        linear.colorSpace = image::ColorSpace::kLinear;
        IRA_TRY_ASSIGN(image::Image map, image::loadImage(mat->normalMap, linear));
        m.maps.push_back(std::make_shared<image::Image>(std::move(map)));
        m.material.normalMap = m.maps.back().get();
      }
    }
    scene.meshes.push_back(std::move(m));
    for (ViewerMesh& eye : eyeShells) scene.meshes.push_back(std::move(eye));
  }
  for (const render::SceneLight& sl : file.lights) {
    ViewerLight light;
    light.name = sl.name;
    light.type = sl.type;
    light.color = sl.color;
    light.intensity = render::gpuLightIntensity(sl);
    light.positionCm = sl.positionCm;
    light.setDirection(sl.direction.normalized());
    light.innerAngleDeg = sl.innerAngleDeg;
    light.outerAngleDeg = sl.outerAngleDeg;
    light.rangeCm = sl.rangeCm;
    light.radiusCm = sl.radiusCm;
    light.shadow = sl.shadow;  // [SKIN]
    scene.lights.push_back(light);
  }
  scene.camera.position = file.camera.position();
  scene.camera.target = file.camera.targetCm;
  scene.camera.up = file.camera.up;
  scene.camera.verticalFovDegrees = file.camera.fovYDeg();
  scene.camera.nearCm = file.camera.nearCm;
  scene.camera.farCm = file.camera.farCm;
  scene.exposureStops = std::log2(render::shading::exposureFromEv100(file.settings.exposureEv100));
  scene.ambient = Vec3f::Zero();
  const render::RenderPasses& p = file.settings.passes;
  scene.passes = {{"z_prepass", p.zPrepass}, {"ssao", p.ssao},     {"forward", p.forward},
                  {"sss", p.sss},            {"transparency", p.transparency},
                  {"tonemap", p.toneMap},    {"smaa", p.smaa},     {"dof", p.dof},
                  {"bloom", p.bloom},        {"grain", p.grain}};
  scene.sss = file.settings.sss;  // [SSS]
  return scene;
}

}  // namespace ira::view

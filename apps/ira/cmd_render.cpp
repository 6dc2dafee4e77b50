// `ira render`: renders a scene file (docs/scene-format.md), a mesh or the ICT-FaceKit head
// headless with the Vulkan renderer and writes the image (or, with --frames A:B and a scene
// whose ICT rig has a performance, an image sequence or MP4); --stats prints the per-pass GPU
// times and CPU recording/submission times.
//   ira render docs/scenes/ict-head.json --out head.png --size 640x640
//   ira render docs/scenes/ict-head.json --frames 0:239 --out speech.mp4 --size 640x360
//   ira render --ict --out head.png --size 640x360 --stats
//   ira render --mesh head.obj --out head.png
//   ira render --ict --expression jawOpen=0.7 --expression mouthSmile_L --out smile.png
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "data_locator.h"
#include "render_scene.h"
#include "scene_eyes.h"
#include "scene_ambient_sss.h"  // [SKIN]
#include "ira/face/ict_facekit.h"
#include "ira/face/part_faces_mesh.h"
#include "ira/image/image_io.h"
#include "ira/render/deform/gpu_blendshapes.h"
#include "ira/render/deform/gpu_mesh_deformer.h"
#include "ira/render/deform/gpu_stress_deformer.h"  // [STRESS]
#include "ira/face/performance_csv.h"
#include "ira/face/performance_pose.h"
#include "ira/face/skin_maps.h"
#include "ira/video/image_sequence.h"
#include "ira/video/video_writer.h"
#include "subject.h"
#include "ira/render/environment_probe.h"
#include "ira/render/passes/sss_pass.h"  // [SSS]
#include "ira/render/passes/ssao_pass.h"  // [SKIN]
#include "ira/render/passes/shadow_pass.h"  // [SKIN] settings.transmittance
#include "ira/render/renderer.h"
#include "ira/render/scene.h"
#include "ira/render/shading/tone_map.h"
#include "ira/render/shading/light_evaluation.h"
#include "ira/render/vk/vulkan_context.h"
#include "mesh_file.h"
#include "report.h"
#include "render_post_options.h"  // [POST]
#include "scene_stress.h"  // [STRESS]

namespace ira::cli {
namespace {

struct RenderOptions {
  std::optional<std::filesystem::path> scenePath;
  std::filesystem::path performance;  // overrides the scene meshes' performance
  std::optional<std::filesystem::path> meshPath;
  bool ict = false;
  std::optional<std::filesystem::path> dataDir;
  std::filesystem::path out;
  std::string size = "640x360";
  std::string sizeGiven;  // --size as given (empty: the scene's settings, or 640x360)
  bool stats = false;
  bool validation = false;
  float exposure = 1.0f;
  std::string frames = "1";  // N (render N times, timings of the last) or A:B (performance frames)
  std::vector<std::string> expressions;  // NAME or NAME=WEIGHT, ICT only
  PostCliOptions post;  // [POST] --aa, --dof-fstop, ... (render_post_options.h)
};

Expected<std::pair<std::uint32_t, std::uint32_t>> parseSize(const std::string& text) {
  unsigned w = 0, h = 0;
  char x = 0;
  if (std::sscanf(text.c_str(), "%u%c%u", &w, &x, &h) != 3 || (x != 'x' && x != 'X') || w == 0 ||
      h == 0 || w > 16384 || h > 16384) {
    return Error::invalidInput("--size '" + text + "': expected WxH, e.g. 640x360");
  }
  return std::make_pair(std::uint32_t(w), std::uint32_t(h));
}




struct FrameSpec {
  int count = 1;          // N: render the same frame N times
  bool range = false;     // A:B: performance frames first..last (inclusive)
  int first = 0, last = 0;
};

Expected<FrameSpec> parseFrames(const std::string& text) {
  FrameSpec spec;
  int a = 0, b = 0;
  char colon = 0;
  if (std::sscanf(text.c_str(), "%d%c%d", &a, &colon, &b) == 3 && colon == ':' && a >= 0 && b >= a) {
    spec.range = true;
    spec.first = a;
    spec.last = b;
    return spec;
  }
  if (std::sscanf(text.c_str(), "%d", &a) == 1 && a >= 1 && text.find(':') == std::string::npos) {
    spec.count = a;
    return spec;
  }
  return Error::invalidInput("--frames '" + text + "': expected N (>= 1) or A:B (0 <= A <= B)");
}

Expected<image::Image> loadMap(const std::filesystem::path& path, image::ColorSpace space) {
  image::LoadOptions load;
  load.colorSpace = space;
  return image::loadImage(path, load);
}

// A scene material's maps as the renderer's Material (albedo sRGB-decoded, the rest linear data;
// specular and gloss maps packed into one R/G map).
struct LoadedMaterial {
  render::Material material;
  image::Image albedo, normal, specGloss;
  image::Image occlusion, bentNormal;  // [SKIN] R: AO, G: cavity; tangent-space bent normals
  // [SKIN] ambient SSS: the scene material (alive during runScene) and, per drawn mesh, its SH4
  const render::SceneMaterial* scene = nullptr;
  std::vector<std::array<float, 4>> shTransmittance;
  SceneStressMaps stress;  // [STRESS] scene_stress.h
};

Expected<LoadedMaterial> loadMaterial(const render::SceneMaterial& scene) {
  LoadedMaterial out;
  out.material.albedo = scene.albedo;
  out.material.f0 = scene.reflectance;
  out.material.gloss = scene.gloss;
  out.material.specularScale = scene.specularScale;
  out.material.sssStrength = scene.sssStrength;  // [SSS]
  // [SKIN] microstructure, cavity, baked AO + cavity (packed R/G), bent normals (docs/skin.md)
  out.material.microstructureStrength = scene.microstructureStrength;
  out.material.microstructureFrequency = scene.microstructureFrequency;
  out.material.cavityStrength = scene.cavityStrength;
  out.material.ambientSssStrength = scene.ambientSssStrength;  // [SKIN] scene_ambient_sss.h
  IRA_TRY_ASSIGN(out.stress, loadSceneStressMaps(scene));  // [STRESS] stress_maps (scene_stress.h)
  out.scene = &scene;
  if (!scene.aoMap.empty() || !scene.cavityMap.empty()) {
    image::Image ao, cavity;
    if (!scene.aoMap.empty()) {
      IRA_TRY_ASSIGN(ao, loadMap(scene.aoMap, image::ColorSpace::kLinear));
    }
    if (!scene.cavityMap.empty()) {
      IRA_TRY_ASSIGN(cavity, loadMap(scene.cavityMap, image::ColorSpace::kLinear));
    }
    const image::Image& shape = ao.empty() ? cavity : ao;
    out.occlusion = image::Image(shape.width(), shape.height(), 3, 1.0f);
    for (int y = 0; y < shape.height(); ++y) {
      for (int x = 0; x < shape.width(); ++x) {
        for (int c = 0; c < 2; ++c) {
          const image::Image& m = c == 0 ? ao : cavity;
          if (m.empty()) continue;
          out.occlusion.at(x, y, c) = m.at(std::min(x * m.width() / shape.width(), m.width() - 1),
                                           std::min(y * m.height() / shape.height(), m.height() - 1), 0);
        }
      }
    }
  }
  if (!scene.bentNormalMap.empty()) {
    IRA_TRY_ASSIGN(out.bentNormal, loadMap(scene.bentNormalMap, image::ColorSpace::kLinear));
  }
  out.material.transmittanceColor = scene.transmittanceColor;  // [SHADOWS]
  out.material.castsShadow = scene.castsShadow;                // [SHADOWS]
  if (!scene.albedoMap.empty()) {
    IRA_TRY_ASSIGN(out.albedo, loadMap(scene.albedoMap, image::ColorSpace::kAuto));
  }
  if (!scene.normalMap.empty()) {
    if (scene.normalMapObjectSpace) {
      return Error::unsupported("object-space normal maps are not supported yet").inFile(
          scene.normalMap);
    }
    IRA_TRY_ASSIGN(out.normal, loadMap(scene.normalMap, image::ColorSpace::kLinear));
  }
  if (!scene.specularMap.empty() || !scene.glossMap.empty()) {
    image::Image spec, gloss;
    if (!scene.specularMap.empty()) {
      IRA_TRY_ASSIGN(spec, loadMap(scene.specularMap, image::ColorSpace::kLinear));
    }
    if (!scene.glossMap.empty()) {
      IRA_TRY_ASSIGN(gloss, loadMap(scene.glossMap, image::ColorSpace::kLinear));
    }
    const image::Image& shape = spec.empty() ? gloss : spec;
    out.specGloss = image::Image(shape.width(), shape.height(), 3);
    for (int y = 0; y < shape.height(); ++y) {
      for (int x = 0; x < shape.width(); ++x) {
        auto read = [&](const image::Image& m) {
          if (m.empty()) return 1.0f;
          const int mx = std::min(x * m.width() / shape.width(), m.width() - 1);
          const int my = std::min(y * m.height() / shape.height(), m.height() - 1);
          return m.at(mx, my, 0);
        };
        out.specGloss.at(x, y, 0) = read(spec);
        out.specGloss.at(x, y, 1) = read(gloss);
        out.specGloss.at(x, y, 2) = 0.0f;
      }
    }
  }
  return out;
}

render::Material materialView(const LoadedMaterial& loaded) {
  render::Material m = loaded.material;
  m.albedoMap = loaded.albedo.empty() ? nullptr : &loaded.albedo;
  m.normalMap = loaded.normal.empty() ? nullptr : &loaded.normal;
  m.specGlossMap = loaded.specGloss.empty() ? nullptr : &loaded.specGloss;
  m.occlusionMap = loaded.occlusion.empty() ? nullptr : &loaded.occlusion;       // [SKIN]
  m.bentNormalMap = loaded.bentNormal.empty() ? nullptr : &loaded.bentNormal;    // [SKIN]
  m.shTransmittance = loaded.shTransmittance;                                    // [SKIN]
  if (loaded.scene) applySceneStress(*loaded.scene, loaded.stress, m);            // [STRESS]
  return m;
}

// The procedural skin maps of libs/face (face/skin_maps.h), as maps
// of the renderer's Material: albedo, tangent-space normal (encoded n/2 + 1/2), specular.
void setSkinMaps(const face::SkinMaps& maps, LoadedMaterial& material) {
  material.albedo = maps.albedo;
  material.material.albedo = Vec3f::Ones();
  material.normal = image::Image(maps.normal.width(), maps.normal.height(), 3);
  material.specGloss = image::Image(maps.specular.width(), maps.specular.height(), 3);
  for (int y = 0; y < maps.normal.height(); ++y) {
    for (int x = 0; x < maps.normal.width(); ++x) {
      for (int c = 0; c < 3; ++c) material.normal.at(x, y, c) = 0.5f * maps.normal.at(x, y, c) + 0.5f;
      material.specGloss.at(x, y, 0) = std::clamp(maps.specular.at(x, y, 0), 0.0f, 1.0f);
      material.specGloss.at(x, y, 1) = 1.0f;
      material.specGloss.at(x, y, 2) = 0.0f;
    }
  }
  if (material.occlusion.empty() && !maps.cavity.empty()) {  // [SKIN] cavity -> occlusion G
    material.occlusion = image::Image(maps.cavity.width(), maps.cavity.height(), 3, 1.0f);
    for (int y = 0; y < maps.cavity.height(); ++y) {
      for (int x = 0; x < maps.cavity.width(); ++x) material.occlusion.at(x, y, 1) = maps.cavity.at(x, y, 0);
    }
  }
}

render::gpu::GpuLight toGpuLight(const render::SceneLight& light) {
  const float intensity = render::gpuLightIntensity(light);
  constexpr float kDeg = float(kPi) / 180.0f;
  render::gpu::GpuLight out;
  switch (light.type) {
    case render::LightType::kDirectional:
      out = render::shading::makeDirectionalLight(light.direction, light.color, intensity);
      break;
    case render::LightType::kPoint:
      out = render::shading::makePointLight(light.positionCm, light.color, intensity, light.rangeCm,
                                            light.radiusCm);
      break;
    case render::LightType::kSpot:
      out = render::shading::makeSpotLight(light.positionCm, light.direction, light.color,
                                           intensity, light.innerAngleDeg * kDeg,
                                           light.outerAngleDeg * kDeg, light.rangeCm,
                                           light.radiusCm);
      break;
  }
  return out;
}

Status runScene(const RenderOptions& options) {
  render::SceneLoadOptions load;  // --data also resolves the scene's data: paths
  if (options.dataDir) load.dataDir = *options.dataDir;
  IRA_TRY_ASSIGN(render::Scene scene, render::loadScene(*options.scenePath, load));
  if (!options.performance.empty()) {
    for (render::SceneMesh& m : scene.meshes) {
      if (m.source != render::MeshSource::kFile) m.performance = options.performance;
    }
  }
  std::pair<std::uint32_t, std::uint32_t> size{std::uint32_t(scene.settings.width),
                                               std::uint32_t(scene.settings.height)};
  if (!options.sizeGiven.empty()) {
    IRA_TRY_ASSIGN(size, parseSize(options.sizeGiven));
  }
  render::ContextParams params;
  params.validation = options.validation;
  IRA_TRY_ASSIGN(auto ctx, render::VulkanContext::create(params));
  IRA_TRY_ASSIGN(auto renderer, render::Renderer::create(*ctx, {size.first, size.second}));
  if (auto* sss = dynamic_cast<render::SssPass*>(renderer->passes().find("sss"))) {  // [SSS]
    sss->params() = scene.settings.sss;
    sss->params().enabled = scene.settings.passes.sss;
  }
  if (render::SsaoPass* ssao = render::findSsaoPass(renderer->passes())) {  // [SKIN]
    ssao->params() = scene.settings.ssao;
    ssao->setEnabled(scene.settings.passes.ssao);
  }
  if (auto* shadows = dynamic_cast<render::ShadowPass*>(renderer->passes().find("shadows"))) {  // [SKIN]
    shadows->params().transmittance.mode = scene.settings.transmittanceMode;
    shadows->params().transmittance.sampleCount = scene.settings.transmittanceSamples;
  }
  IRA_TRY_ASSIGN(const FrameSpec frames, parseFrames(options.frames));
  IRA_TRY(applyScenePost(renderer->passes(), scene, options.post,  // [POST]
                         frames.range ? frames.last - frames.first + 1 : frames.count));
  std::vector<std::unique_ptr<LoadedMaterial>> materials;  // alive until addMesh returns
  std::size_t triangles = 0;
  // The ICT rig of a scene with a performance: one GpuBlendshapes feeding a deformer per part.
  struct Rig {
    Subject subject;
    face::Performance performance;
    face::MappedPerformance mapped;
    Affine3f transform = Affine3f::Identity();
    std::unique_ptr<render::GpuBlendshapes> shapes;
    std::vector<std::unique_ptr<render::GpuMeshDeformer>> deformers;
    std::vector<bool> stressed;  // [STRESS] per instance: its material has stress maps
    std::vector<std::unique_ptr<render::GpuStressDeformer>> stress;  // [STRESS]
    std::vector<std::uint32_t> instances;
    bool eyes = false;  // eyeballs drawn by the "eyes" pass (scene_eyes.h)
    std::vector<std::unique_ptr<render::TearFilmBlend>> tearFilms;  // [EYES] static scenes' wetness
    std::size_t dryingShapes = 0;  // [EYES] tear-film drying shapes after the kit's expressions
  };
  std::vector<std::unique_ptr<Rig>> rigs;
  auto addInstance = [&](const mesh::Mesh& mesh, std::unique_ptr<LoadedMaterial> material,
                         const Affine3f& transform) -> Expected<std::uint32_t> {
    if (material->scene) {  // [SKIN] ambient SSS from SH: read or bake per drawn mesh
      IRA_TRY_ASSIGN(material->shTransmittance, sceneShTransmittance(*material->scene, mesh));
    }
    IRA_TRY_ASSIGN(const std::uint32_t index,
                   renderer->addMesh(mesh, materialView(*material), transform));
    triangles += renderer->gpuMesh(index).indexCount / 3;
    materials.push_back(std::move(material));
    return index;
  };
  for (const render::SceneMesh& sceneMesh : scene.meshes) {
    if (!sceneMesh.visible) continue;
    if (sceneMesh.source == render::MeshSource::kIctFaceKit) {
      auto rig = std::make_unique<Rig>();
      IRA_TRY_ASSIGN(rig->subject, loadSubject(sceneMesh.file));
      const face::FaceModel& kit = rig->subject.model;
      rig->transform = sceneMesh.transform.matrix();
      // Procedural skin maps on the Face part's UV layout (apps/ira/demo_step_skin_maps.cpp).
      face::SkinMapParams mapParams;
      mapParams.size = 1024;
      const face::SkinMaps skinMaps =
          face::makeSkinMaps(rig->subject.skin, &rig->subject.regions.weights, mapParams);
      std::vector<std::string> parts = sceneMesh.parts;
      if (parts.empty()) {
        for (std::size_t i = 0; i < std::min<std::size_t>(17, kit.parts.size()); ++i) {
          parts.push_back(kit.parts[i].name);
        }
      }
      // The eyes' overlay parts (eye occlusion, eye blend) need textures the kit does not ship:
      // drawn they would cover the eyes. The lacrimal fluid is drawn as a tear film.
      std::erase_if(parts, [](const std::string& name) {
        return name.starts_with("Eye occlusion") || name.starts_with("Eye blend");
      });
      std::vector<std::string> drawnParts;  // per instance: the part actually drawn
      for (const std::string& partName : parts) {
        const face::GeometryPart* part = kit.part(partName);
        if (part == nullptr) {
          return Error::invalidInput("mesh '" + sceneMesh.name + "': the kit has no part '" +
                                     partName + "'");
        }
        const auto override = sceneMesh.partMaterials.find(partName);
        const std::string& materialName =
            override != sceneMesh.partMaterials.end() ? override->second : sceneMesh.material;
        const render::SceneMaterial* sceneMaterial = scene.material(materialName);
        IRA_TRY_ASSIGN(auto loaded, loadMaterial(*sceneMaterial));
        auto material = std::make_unique<LoadedMaterial>(std::move(loaded));
        if (sceneMaterial->type == render::MaterialType::kSkin && material->albedo.empty()) {
          if (partName == "Face") {
            setSkinMaps(skinMaps, *material);
          } else {  // skin outside the Face UV islands: the maps' base albedo (texel 0, 0)
            material->material.albedo = Vec3f(skinMaps.albedo.at(0, 0, 0),
                                              skinMaps.albedo.at(0, 0, 1),
                                              skinMaps.albedo.at(0, 0, 2));
          }
        }
        // Eyes (docs/eyes.md): an eyeball with an eye material is drawn as its outer shell by
        // the "eyes" pass; the lacrimal fluid is a tear film for the "transparency" pass.
        std::string drawn = partName;
        if (sceneMaterial->type == render::MaterialType::kEye && !eyeShellPart(partName).empty()) {
          drawn = eyeShellPart(partName);
          material->material.eye = eyeIndexOfPart(partName);
          rig->eyes = true;
        }
        if (partName.starts_with("Lacrimal fluid")) material->material.tearFilm = true;
        IRA_TRY_ASSIGN(const std::uint32_t index,
                       addInstance(face::partFacesMesh(kit, {drawn}), std::move(material),
                                   rig->transform));
        rig->instances.push_back(index);
        rig->stressed.push_back(!sceneMaterial->stressMaps.empty());  // [STRESS]
        drawnParts.push_back(drawn);
      }
      if (rig->eyes) {
        IRA_TRY(setupSceneEyes(*ctx, *renderer, kit, kit.neutral.positions, rig->transform,
                               scene.settings.eyes));  // [EYES] settings.eyes
      }
      if (rig->eyes && !(frames.range && !sceneMesh.performance.empty())) {  // [EYES] tear-film wetness
        IRA_TRY_ASSIGN(rig->tearFilms, setupSceneTearFilms(*ctx, *renderer, kit, drawnParts, rig->instances,
                                                           scene.settings.eyes.wetness));
      }
      if (frames.range && !sceneMesh.performance.empty()) {
        IRA_TRY_ASSIGN(rig->performance, face::readPerformanceCsv(sceneMesh.performance));
        IRA_TRY_ASSIGN(rig->mapped, face::mapToRig(rig->performance, face::defaultIctMapping(),
                                                   kit.expressionNames));
        // [EYES] with eyes, the tear films' drying shapes ride along (weight 1 - wetness)
        std::vector<face::SparseDelta> shapes = kit.expressions;
        if (rig->eyes) {
          for (face::SparseDelta& drying : tearFilmDryingShapes(kit)) shapes.push_back(std::move(drying));
        }
        rig->dryingShapes = shapes.size() - kit.expressions.size();
        IRA_TRY_ASSIGN(rig->shapes, render::GpuBlendshapes::create(*ctx, kit.neutral.positions, shapes));
        for (std::size_t i = 0; i < parts.size(); ++i) {
          IRA_TRY_ASSIGN(auto deformer,
                         render::GpuMeshDeformer::create(
                             *ctx, face::partFacesMesh(kit, {drawnParts[i]}),
                             renderer->gpuMesh(rig->instances[i])));
          rig->deformers.push_back(std::move(deformer));
          if (rig->stressed[i]) {  // [STRESS] vertex stress of the deformed part every frame
            IRA_TRY_ASSIGN(auto stress, render::GpuStressDeformer::create(
                                            *ctx, face::partFacesMesh(kit, {drawnParts[i]}),
                                            renderer->stressBuffer(rig->instances[i])));
            rig->stress.push_back(std::move(stress));
          }
        }
        Rig* r = rig.get();
        renderer->addComputeStep([r](VkCommandBuffer cmd) {
          r->shapes->record(cmd);
          for (auto& deformer : r->deformers) deformer->record(cmd, r->shapes->output());
          for (auto& stress : r->stress) stress->record(cmd, r->shapes->output());  // [STRESS]
        });
      }
      rigs.push_back(std::move(rig));
    } else if (sceneMesh.source == render::MeshSource::kFile) {
      IRA_TRY_ASSIGN(const mesh::Mesh mesh, readMeshFile(sceneMesh.file));
      IRA_TRY_ASSIGN(auto loaded, loadMaterial(*scene.material(sceneMesh.material)));
      IRA_TRY(addInstance(mesh, std::make_unique<LoadedMaterial>(std::move(loaded)),
                          sceneMesh.transform.matrix()));
    } else {
      return Error::unsupported("mesh '" + sceneMesh.name +
                                "': synthetic-subject is not rendered by ira render yet");
    }
  }

  double probeSeconds = 0.0;
  if (scene.environment.kind != render::EnvironmentKind::kNone) {
    render::shading::CubeMap cube;
    if (scene.environment.kind == render::EnvironmentKind::kCubeFaces) {
      IRA_TRY_ASSIGN(cube, render::shading::loadCubeMapFaces(scene.environment.path,
                                                             scene.environment.facePrefix));
    } else {
      IRA_TRY_ASSIGN(cube, render::shading::loadEquirectAsCube(scene.environment.path, 256));
    }
    render::EnvironmentProbeParams probeParams;
    probeParams.faceSize = std::min(256, cube.faceSize());
    probeParams.intensity = scene.environment.intensity;
    probeParams.rotationDeg = scene.environment.rotationDeg;
    const auto start = std::chrono::steady_clock::now();
    const render::EnvironmentProbe probe = render::makeEnvironmentProbe(cube, probeParams);
    probeSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    IRA_TRY(renderer->setEnvironment(probe));
  }

  render::FrameInput input;
  input.camera.position = scene.camera.position();
  input.camera.target = scene.camera.targetCm;
  input.camera.up = scene.camera.up;
  input.camera.verticalFovDegrees = scene.camera.fovYDeg();
  input.camera.nearCm = scene.camera.nearCm;
  input.camera.farCm = scene.camera.farCm;
  std::uint32_t shadowMaps = 0;  // [SHADOWS] "shadow": true spot/directional lights get maps 0, 1
  for (const render::SceneLight& light : scene.lights) {
    if (input.lights.size() >= render::gpu::kMaxLights) break;
    input.lights.push_back(toGpuLight(light));
    if (light.shadow && light.type != render::LightType::kPoint &&
        shadowMaps < render::gpu::kMaxShadowMaps) {
      input.lights.back().spotShadow.z = float(shadowMaps++);
    }
  }
  input.exposure = render::shading::exposureFromEv100(scene.settings.exposureEv100);
  input.skin = scene.settings.skin;  // [SKIN]
  input.environmentBackground = scene.environment.background;
  double frameMsSum = 0.0;
  int framesRendered = 0;
  if (!frames.range) {
    for (int f = 0; f < frames.count; ++f) {
      IRA_TRY(renderer->render(input));
      frameMsSum += renderer->lastFrame().waitMs;
      ++framesRendered;
    }
    IRA_TRY_ASSIGN(const image::Image image, renderer->readOutput());
    IRA_TRY(image::saveImage(options.out, image));
  } else {
    const bool mp4 = options.out.extension() == ".mp4";
    std::optional<video::VideoWriter> writer;
    if (mp4) {
      video::VideoWriterOptions videoOptions;
      videoOptions.inputEncoding = video::InputEncoding::kLinear;  // readOutput() is linear
      IRA_TRY_ASSIGN(auto opened, video::VideoWriter::open(options.out, int(size.first),
                                                            int(size.second),
                                                            scene.settings.fps, videoOptions));
      writer.emplace(std::move(opened));
    } else {
      IRA_TRY(video::sequenceFramePath(options.out, frames.first));  // a valid pattern
    }
    for (int f = frames.first; f <= frames.last; ++f) {
      for (auto& rig : rigs) {
        if (!rig->shapes) continue;
        const int row = std::min(f, rig->performance.frameCount() - 1);
        face::RigPose pose;
        face::poseFromPerformance(rig->performance, rig->mapped, row,
                                  face::headPivot(rig->subject.model), pose);
        std::vector<float> weights = pose.expressionWeights;
        weights.resize(rig->subject.model.expressions.size(), 0.0f);
        weights.resize(weights.size() + rig->dryingShapes,  // [EYES] the films' drying shapes
                       1.0f - std::clamp(scene.settings.eyes.wetness, 0.0f, 1.0f));
        rig->shapes->setWeights(weights);
        for (std::uint32_t instance : rig->instances) {
          renderer->setTransform(instance, rig->transform * pose.head);
        }
        if (rig->eyes) {
          updateSceneEyes(*renderer, rig->subject.model,
                          posedEyePositions(rig->subject.model, weights),
                          rig->transform * pose.head, scene.settings.eyes);  // [EYES]
        }
      }
      IRA_TRY(renderer->render(input));
      frameMsSum += renderer->lastFrame().waitMs;
      ++framesRendered;
      IRA_TRY_ASSIGN(const image::Image image, renderer->readOutput());
      if (writer) {
        IRA_TRY(writer->write(image));
      } else {
        IRA_TRY_ASSIGN(const auto path, video::sequenceFramePath(options.out, f));
        IRA_TRY(image::saveImage(path, image));
      }
    }
    if (writer) IRA_TRY(writer->finish());
  }
  if (options.stats) {
    const render::FrameStats& stats = renderer->lastFrame();
    nlohmann::ordered_json passes = nlohmann::ordered_json::object();
    for (const auto& [name, ms] : stats.gpu.passes) passes[name] = ms;
    std::cout << nlohmann::ordered_json{{"device", ctx->deviceName()},
                                        {"scene", options.scenePath->string()},
                                        {"width", size.first},
                                        {"height", size.second},
                                        {"triangles", triangles},
                                        {"probe_prefilter_s", probeSeconds},
                                        {"frames", framesRendered},
                                        {"mean_frame_wait_ms",
                                         framesRendered ? frameMsSum / framesRendered : 0.0},
                                        {"gpu_ms", passes},
                                        {"gpu_total_ms", stats.gpu.totalMs()},
                                        {"cpu_record_ms", stats.cpuRecordMs},
                                        {"cpu_submit_ms", stats.cpuSubmitMs},
                                        {"wait_ms", stats.waitMs}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << "wrote " << options.out.string() << " (" << size.first << "x" << size.second
              << ", " << ctx->deviceName() << ")\n";
  }
  return {};
}

Status run(const RenderOptions& options) {
  if (options.scenePath) return runScene(options);
  IRA_TRY_ASSIGN(const auto size,
                 parseSize(options.sizeGiven.empty() ? options.size : options.sizeGiven));
  mesh::Mesh mesh;
  face::FaceModel kit;
  std::vector<float> weights;
  if (!options.expressions.empty() && !options.ict) {
    return Error::invalidInput("--expression needs --ict");
  }
  if (options.ict) {
    const DataLocation data = locateData(options.dataDir);
    if (data.root.empty()) return Error::notFound("no data folder (use --data or $IRA_DATA)");
    face::IctLoadOptions load;
    load.identities = false;
    IRA_TRY_ASSIGN(kit, face::loadIctFaceKit(data.root / "ict-facekit", load));
    mesh = kit.neutral;
    weights.assign(kit.expressions.size(), 0.0f);
    for (const std::string& entry : options.expressions) {
      const auto eq = entry.find('=');
      const std::string name = entry.substr(0, eq);
      const int index = kit.expressionIndex(name);
      if (index < 0) {
        return Error::invalidInput("--expression '" + name + "': not an ICT-FaceKit expression");
      }
      float weight = 1.0f;
      if (eq != std::string::npos) {
        try {
          weight = std::stof(entry.substr(eq + 1));
        } catch (const std::exception&) {
          return Error::invalidInput("--expression '" + entry + "': weight is not a number");
        }
      }
      weights[static_cast<std::size_t>(index)] = weight;
    }
  } else {
    IRA_TRY_ASSIGN(mesh, readMeshFile(*options.meshPath));
  }
  render::ContextParams params;
  params.validation = options.validation;
  IRA_TRY_ASSIGN(auto ctx, render::VulkanContext::create(params));
  IRA_TRY_ASSIGN(auto renderer, render::Renderer::create(*ctx, {size.first, size.second}));
  render::Material skin;
  skin.albedo = {0.72f, 0.52f, 0.42f};
  IRA_TRY(renderer->addMesh(mesh, skin));
  std::unique_ptr<render::GpuBlendshapes> shapes;
  std::unique_ptr<render::GpuMeshDeformer> deformer;
  if (!options.expressions.empty()) {  // pose on the GPU: 57 shapes -> normals -> vertex stream
    IRA_TRY_ASSIGN(shapes, render::GpuBlendshapes::create(*ctx, kit.neutral.positions,
                                                          kit.expressions));
    IRA_TRY_ASSIGN(deformer, render::GpuMeshDeformer::create(*ctx, kit.neutral,
                                                             renderer->gpuMesh(0)));
    shapes->setWeights(weights);
    renderer->addComputeStep([&](VkCommandBuffer cmd) {
      shapes->record(cmd);
      deformer->record(cmd, shapes->output());
    });
  }
  render::FrameInput input;
  input.camera = render::Camera::framing(mesh.bounds(), Vec3f::UnitZ(), 25.0f, 0.95f);
  input.lights = {render::shading::makeDirectionalLight(Vec3f(-0.5f, -0.6f, -0.8f).normalized(),
                                                        Vec3f(1.0f, 0.96f, 0.9f), 4.0f)};
  input.ambient = Vec3f::Constant(0.08f);
  input.exposure = options.exposure;
  IRA_TRY(applyPostOptions(renderer->passes(), options.post,  // [POST]
                           (input.camera.target - input.camera.position).norm()));
  IRA_TRY_ASSIGN(const FrameSpec frames, parseFrames(options.frames));
  if (frames.range) return Error::invalidInput("--frames A:B needs a scene file with a performance");
  for (int f = 0; f < frames.count; ++f) IRA_TRY(renderer->render(input));
  IRA_TRY_ASSIGN(const image::Image image, renderer->readOutput());
  IRA_TRY(image::saveImage(options.out, image));
  if (options.stats) {
    const render::FrameStats& stats = renderer->lastFrame();
    nlohmann::ordered_json passes = nlohmann::ordered_json::object();
    for (const auto& [name, ms] : stats.gpu.passes) passes[name] = ms;
    std::cout << nlohmann::ordered_json{{"device", ctx->deviceName()},
                                {"width", size.first},
                                {"height", size.second},
                                {"triangles", renderer->gpuMesh(0).indexCount / 3},
                                {"gpu_ms", passes},
                                {"gpu_total_ms", stats.gpu.totalMs()},
                                {"cpu_record_ms", stats.cpuRecordMs},
                                {"cpu_submit_ms", stats.cpuSubmitMs},
                                {"wait_ms", stats.waitMs}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << "wrote " << options.out.string() << " (" << size.first << "x" << size.second
              << ", " << ctx->deviceName() << ")\n";
  }
  return {};
}

}  // namespace

Status renderSceneFile(const std::filesystem::path& scene, const std::filesystem::path& out,
                       const std::string& size) {
  RenderOptions options;
  options.scenePath = scene;
  options.out = out;
  options.sizeGiven = size;
  return runScene(options);
}

void addRenderCommand(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Render a mesh headless with the Vulkan renderer");
  cmd->add_option("scene", options->scenePath, "Scene file (docs/scene-format.md)");
  auto* meshOption = cmd->add_option("--mesh", options->meshPath, "OBJ or glTF mesh (cm, +y up)");
  auto* ictOption = cmd->add_flag("--ict", options->ict, "Render the ICT-FaceKit neutral head");
  meshOption->excludes(ictOption);
  cmd->add_option("--data", options->dataDir, "Shared data folder (for --ict and a scene's data: paths)");
  cmd->add_option("--out", options->out, "Output image (PNG, JPEG, EXR)")->required();
  cmd->add_option("--size", options->sizeGiven,
                  "Image size WxH (default: the scene's, or 640x360)");
  cmd->add_option("--exposure", options->exposure, "Luminance multiplier before the tone map")
      ->capture_default_str();
  cmd->add_option("--frames", options->frames,
                  "N: render N times (timings of the last); A:B (scene): performance frames A..B, "
                  "--out a pattern (frame_%04d.png) or .mp4")
      ->capture_default_str();
  cmd->add_option("--performance", options->performance,
                  "ARKit CSV driving the scene's ICT rig (overrides the scene's)");
  cmd->add_option("--expression", options->expressions,
                  "ICT expression NAME or NAME=WEIGHT, posed by GPU blendshapes (repeatable)");
  cmd->add_flag("--stats", options->stats, "Print per-pass GPU ms and CPU ms as JSON");
  cmd->add_flag("--validation", options->validation, "Enable the Vulkan validation layers");
  addPostOptions(*cmd, options->post);  // [POST]
  cmd->callback([options] {
    exitCode() = 0;
    if (!options->scenePath && !options->meshPath && !options->ict) {
      exitCode() = reportError("render", Error::invalidInput("give SCENE.json, --mesh FILE or --ict"));
      return;
    }
    Status status = run(*options);
    if (!status) exitCode() = reportError("render", status.error());
  });
}

}  // namespace ira::cli

#pragma once
// What the viewer shows, in editable CPU form: meshes with materials, lights, the initial camera,
// exposure and the initial pass switches. Built from a scene file (render/scene.h), the
// ICT-FaceKit neutral head (--ict) or one mesh file (--mesh), and uploaded into a Renderer (again
// after a window resize, since a Renderer has a fixed size).

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ira/core/error.h"
#include "ira/core/math.h"
#include "ira/image/image.h"
#include "ira/mesh/mesh.h"
#include "ira/face/face_model.h"
#include "ira/render/camera.h"
#include "ira/render/eye_settings.h"
#include "ira/render/material.h"
#include "ira/render/renderer.h"
#include "ira/render/scene.h"

namespace ira::view {

class RigPlayback;  // rig_playback.h

// The eyes of an ICT-FaceKit head whose scene gives its eyeballs an eye material: the eyeballs'
// shells are ViewerMeshes with Material::eye set, and upload() configures the renderer's "eyes"
// pass for them (apps/ira/scene_eyes.h, as `ira render` does), so the eye panel acts on them.
struct ViewerEyes {
  std::shared_ptr<const face::FaceModel> kit;
  Affine3f transform = Affine3f::Identity();
  render::EyeSettings settings;  // the scene's settings.eyes
};

// One light as the panel edits it. Intensity: lux (directional) or candela (point, spot).
struct ViewerLight {
  std::string name;
  render::LightType type = render::LightType::kDirectional;
  Vec3f color = Vec3f::Ones();
  float intensity = 4.0f;
  Vec3f positionCm = Vec3f(0.0f, 0.0f, 100.0f);
  float yawDeg = 0.0f, pitchDeg = 0.0f;  // direction the light travels, as the orbit angles
  float innerAngleDeg = 20.0f, outerAngleDeg = 30.0f;
  float rangeCm = 0.0f, radiusCm = 2.0f;
  bool enabled = true;
  bool shadow = false;  // [SKIN] scene "shadow": a shadow map (and transmittance), as `ira render`

  Vec3f direction() const;
  void setDirection(const Vec3f& unitDirection);
  render::gpu::GpuLight gpuLight() const;
};

struct ViewerMesh {
  std::string name;
  mesh::Mesh mesh;
  render::Material material;  // maps point into `maps`
  std::vector<std::shared_ptr<image::Image>> maps;
  Affine3f transform = Affine3f::Identity();
  bool visible = true;
};

struct ViewerScene {
  std::string title;
  std::vector<ViewerMesh> meshes;
  std::vector<ViewerLight> lights;
  render::Camera camera;
  float exposureStops = 0.0f;  // exposure = 2^stops (luminance multiplier before the tone map)
  Vec3f ambient = Vec3f::Constant(0.08f);
  std::map<std::string, bool> passes;  // renderer pass name -> enabled (absent: renderer default)
  render::SssParams sss;  // [SSS] the "sss" pass's parameters (scene settings.sss)
  // `ira-view rig`: the playback that poses meshes 0-2 every frame (null for other scenes).
  std::shared_ptr<RigPlayback> rig;
  std::vector<ViewerEyes> eyes;  // one per ICT head with eyes drawn by the "eyes" pass

  AlignedBox3f bounds() const;
  // Adds every mesh to `renderer`, applies `passes` and sets up `eyes` (the caustics and
  // reflection-occlusion bakes: ~2 s per head). Errors: from Renderer::addMesh, setupSceneEyes.
  Status upload(render::Renderer& renderer) const;
  // The frame's lights (enabled ones, at most gpu::kMaxLights).
  std::vector<render::gpu::GpuLight> gpuLights() const;
};

// The ICT-FaceKit neutral head with the `ira render --ict` look (one key light, skin albedo).
Expected<ViewerScene> ictScene(const std::filesystem::path& dataDir);
// One OBJ/glTF mesh, framed from +z, same light as ictScene.
Expected<ViewerScene> meshScene(const std::filesystem::path& meshPath);
// A scene file: meshes (file and ict-facekit sources), material factors and maps, lights, camera,
// exposure (EV100) and pass switches. Errors: loadScene's (file, line, key).
Expected<ViewerScene> fileScene(const std::filesystem::path& scenePath,
                                const std::filesystem::path& dataDir);

}  // namespace ira::view

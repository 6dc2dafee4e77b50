#pragma once
// Scene files: one JSON document describing what `ira render` draws: meshes, materials, lights,
// camera, environment and render settings (issue 4). Pure CPU data, no Vulkan; the renderer turns
// a Scene into GPU resources. docs/scene-format.md is the user reference with a full example.
//
// Units: centimetres for positions and sizes (DESIGN.md section 3, ICT-FaceKit), degrees for
// angles, millimetres for the lens (focal length, sensor), photometric light units as
// shaders/shared/light_data.h: lux for directional lights, candela (or lumen, converted) for point
// and spot lights; colours are linear Rec.709 RGB.
//
// Paths in the file are relative to the scene file's folder, absolute, or "data:<relative>" for
// the shared data folder (../shared/data; see SceneLoadOptions::dataDir for the lookup). In a
// loaded Scene every path is absolute and lexically normal.
//
// Errors: every problem is an Error naming the file, the line and the dotted key, e.g.
//   scene.json:14: 'lights[2].intensity': expected a number >= 0, got -3
// Unknown keys are errors (a typo is never silently ignored), with a suggestion when a known key
// is close: "unknown key 'intensty' (did you mean 'intensity'?)".

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "ira/render/passes/sss_params.h"  // [SSS]
#include "ira/render/passes/ssao_params.h"  // [SKIN]
#include "ira/render/passes/post_settings.h"  // [POST]
#include "ira/render/skin_settings.h"        // [SKIN]
#include "ira/render/eye_settings.h"         // [EYES]
#include "ira/render/shading/transmittance.h"  // [SKIN] settings.transmittance
#include "ira/core/error.h"
#include "ira/core/math.h"

namespace ira::render {

// Scene file format version written by saveScene and the only one loadScene accepts.
inline constexpr int kSceneVersion = 1;

// Placement of a mesh: p_world = translation + rotation * (scale ∘ p).
struct SceneTransform {
  Vec3f translationCm = Vec3f::Zero();
  // JSON: "rotation_deg": [x, y, z] (rotate about X, then Y, then Z, fixed axes: R = Rz Ry Rx)
  // or "rotation_quat": [x, y, z, w] (normalised on load). Saved as rotation_quat.
  Quatf rotation = Quatf::Identity();
  // JSON: a number (uniform) or [x, y, z]; each > 0. ICT-FaceKit is in cm already (scale 1).
  Vec3f scale = Vec3f::Ones();

  Affine3f matrix() const;
  bool operator==(const SceneTransform& other) const;
};

enum class MeshSource {
  kFile,              // "file": an OBJ, .gltf or .glb (ira::mesh readers)
  kIctFaceKit,        // "source": "ict-facekit": the ICT-FaceKit rig (ira::face::loadIctFaceKit)
  kSyntheticSubject,  // "source": "synthetic-subject": ira::face::syntheticSubject()
};

struct SceneMesh {
  std::string name;  // unique among meshes; default "mesh<i>"
  MeshSource source = MeshSource::kFile;
  // kFile: the mesh file. kIctFaceKit: the kit's folder (default "data:ict-facekit").
  // Empty for kSyntheticSubject.
  std::filesystem::path file;
  // kIctFaceKit / kSyntheticSubject: geometry parts to draw (face_model.h part names, e.g.
  // "Face", "Eyeball left"); empty = all parts. Not allowed for kFile.
  std::vector<std::string> parts;
  SceneTransform transform;
  std::string material = "default";  // a SceneMaterial name ("default" always exists)
  // Per-part material overrides, part name -> material name (e.g. "Eyeball left" -> "eye").
  std::map<std::string, std::string> partMaterials;
  // Optional ARKit-style CSV (face/performance_csv.h) that drives the rig; empty = rest pose.
  // Only for rig sources (kIctFaceKit, kSyntheticSubject).
  std::filesystem::path performance;
  bool visible = true;

  bool operator==(const SceneMesh&) const = default;
};

enum class MaterialType {
  kDefault,  // two-lobe specular + Lambert, no SSS
  kSkin,     // separable SSS, transmittance, two-lobe specular (notes 1532-1606, 1896-1913)
  kEye,      // eye shading (notes 3164-3764)
};

struct SceneMaterial {
  std::string name;
  MaterialType type = MaterialType::kDefault;
  // Texture maps (absolute paths; empty = none). Colour maps (albedo) are sRGB-decoded when 8-bit
  // (image_io.h); the others are data.
  std::filesystem::path albedoMap, normalMap, specularMap, glossMap, cavityMap, aoMap;
  // "tangent" (default) or "object": the space of normalMap.
  bool normalMapObjectSpace = false;
  // Linear RGB albedo, each in [0, 1]: multiplies the albedo map (as ira::render::Material), or
  // is the albedo without one. Default 0.8 grey without a map, 1 (the map as is) with one.
  Vec3f albedo = Vec3f::Constant(0.8f);
  // Normal-incidence Fresnel reflectance F0 in [0, 1]. Default by type: skin 0.028 (kSkinF0,
  // n = 1.4), eye 0.025 (cornea, n = 1.376), default 0.04.
  float reflectance = 0.04f;
  // Gloss in [0, 1]: Blinn-Phong power 2^(14 g) (shading_constants.h kGlossScale; notes 1913);
  // multiplies the gloss map when there is one. Defaults: with a gloss map 1; else by type: skin
  // 86/255 = 0.337 (the notes' "Main" preset, 1851 and 1873), eye 0.95, default 0.5.
  float gloss = 0.5f;
  // Multiplies the specular map (or 1 without one); >= 0.
  float specularScale = 1.0f;
  // [SSS] Screen-space subsurface scattering strength in [0, 1] ("sss_strength"; docs/sss.md).
  // Default by type: skin 1, else 0.
  float sssStrength = 0.0f;
  // [SHADOWS] Transmittance colour of the one-Gaussian profile (notes 3014, docs/shadows.md),
  // linear RGB, each >= 0 ("transmittance_color"). Default by type: skin (0.50, 0.021, 0.003)
  // (the least-squares fit of the notes' six-Gaussian profile over 0.5-3 mm), else black (none).
  Vec3f transmittanceColor = Vec3f::Zero();
  // [SHADOWS] Drawn into shadow maps ("casts_shadow"). Default by type: eye false (the notes'
  // shadow-map tip, 3666-3681: eyeballs would block the caustics), else true.
  bool castsShadow = true;
  // [SKIN] docs/skin.md: tangent-space bent normal map ("bent_normal_map"); tiled microstructure
  // xy strength ("microstructure_strength", default skin 0.5, else 0) and tiles per UV unit
  // ("microstructure_frequency", 48); cavity inside Fresnel ("cavity_strength", [0, 1], 1).
  std::filesystem::path bentNormalMap;
  float microstructureStrength = 0.0f;
  float microstructureFrequency = 48.0f;
  float cavityStrength = 1.0f;
  // [SKIN] Ambient SSS from SH (docs/skin.md, notes 3135-3163): "sh_transmittance" is "bake"
  // (bake::vertexShTransmittance per drawn mesh at load, against that mesh) or an `ira bake sh4`
  // CSV (one row per vertex of the one mesh drawn with this material); absent = none.
  // "ambient_sss_strength" >= 0 (Material::ambientSssStrength, default 1).
  bool bakeShTransmittance = false;
  std::filesystem::path shTransmittanceFile;
  float ambientSssStrength = 1.0f;
  // [STRESS] docs/stress.md: the folder `ira stress extract` wrote ("stress_maps"; its
  // {rest,compression,stretch}_{normal,albedo,displacement}.exr), the log units of edge-length
  // stress for the full compression / stretch sets ("stress_compression_range",
  // "stress_stretch_range", > 0, default 0.15), the blend switch ("stress_blend", true; false =
  // rest set only), the parallax scale ("stress_parallax_scale", >= 0, default 0 = no parallax:
  // parallax by the baked displacement sets measured worse than none on the ICT game rig,
  // docs/stress.md; 1 = the full displacement) and the
  // rest dead zone ("stress_dead_zone", >= 0, default 0: |stress| below it blends nothing; set it to
  // the rig's measured stress noise, stress_noise.h).
  std::filesystem::path stressMaps;
  float stressCompressionRange = 0.15f;
  float stressStretchRange = 0.15f;
  bool stressBlend = true;
  float stressParallaxScale = 0.0f;
  float stressDeadZone = 0.0f;

  bool operator==(const SceneMaterial&) const = default;
};

enum class LightType { kDirectional, kPoint, kSpot };
// Units the file gave the intensity in (directional: lux; point/spot: candela or lumen).
enum class LightUnit { kLux, kCandela, kLumen };

struct SceneLight {
  std::string name;  // default "light<i>"
  LightType type = LightType::kDirectional;
  Vec3f color = Vec3f::Ones();  // linear RGB filter, each >= 0
  // In `unit`; >= 0. Defaults: directional 1000 lux, point/spot 100 cd.
  float intensity = 1000.0f;
  LightUnit unit = LightUnit::kLux;  // must fit the type: lux for directional, cd or lm otherwise
  Vec3f positionCm = Vec3f(0.0f, 0.0f, 100.0f);  // point, spot
  // Unit direction the light travels (into the scene); directional, spot. JSON: "direction"
  // or "target_cm" (a point the light aims at, converted). Default (0, 0, -1): from +z (the face
  // looks along +z) towards the face.
  Vec3f direction = Vec3f(0.0f, 0.0f, -1.0f);
  // Spot cone half-angles in degrees: fully lit inside inner, dark outside outer;
  // 0 <= inner < outer <= 90. Defaults 20 and 30.
  float innerAngleDeg = 20.0f, outerAngleDeg = 30.0f;
  // Smooth cut-off distance in cm for point/spot (0 = pure inverse square); >= 0.
  float rangeCm = 0.0f;
  bool shadow = true;
  // Radius of the emitting disc/sphere in cm, sets the PCSS penumbra (notes 2335-2358); >= 0.
  float radiusCm = 2.0f;

  bool operator==(const SceneLight&) const = default;
};

// The intensity in the unit light_data.h's GpuLight takes: lux for directional, candela for
// point and spot. Lumen convert with the emitting solid angle: point I = Φ / 4π, spot
// I = Φ / (2π (1 - cos outer)).
float gpuLightIntensity(const SceneLight& light);

struct SceneCamera {
  // Look-at form (JSON "position_cm", "target_cm", "up"), or orbit form (JSON "orbit":
  // {"yaw_deg", "pitch_deg", "distance_cm"} around target_cm); position() resolves either.
  Vec3f positionCm = Vec3f(0.0f, 0.0f, 60.0f);  // with orbit: set by the loader to position()
  Vec3f targetCm = Vec3f(0.0f, 0.0f, 0.0f);
  Vec3f up = Vec3f::UnitY();
  bool orbit = false;
  // Orbit: yaw about +y from the +z axis (positive turns towards +x), pitch up from the
  // horizontal plane (-89..89), distance > 0.
  float yawDeg = 0.0f, pitchDeg = 0.0f, distanceCm = 60.0f;
  // Lens: focal length and sensor height in mm (JSON alternatively "fov_y_deg", converted to a
  // focal length on this sensor). Defaults 50 mm on a 24 mm (full-frame) sensor: 27 deg.
  float focalLengthMm = 50.0f;
  float sensorHeightMm = 24.0f;
  // Depth of field (used when settings.passes.dof): f-number > 0, focus distance in cm
  // (0 = the distance from position to target).
  float fStop = 5.6f;
  float focusDistanceCm = 0.0f;
  float nearCm = 1.0f, farCm = 1000.0f;  // 0 < near < far

  Vec3f position() const;                 // the eye position for either form
  float fovYDeg() const;                  // 2 atan(sensor / 2 focal)
  float focusDistance() const;            // focusDistanceCm, or |target - position| when 0
  bool operator==(const SceneCamera&) const = default;
};

enum class EnvironmentKind {
  kNone,       // no environment light (black background)
  kCubeFaces,  // a folder of six faces <prefix>{px,nx,py,ny,pz,nz}.hdr (render/shading/cube_map.h)
  kEquirect,   // one equirectangular .hdr or .exr panorama
};

struct SceneEnvironment {
  EnvironmentKind kind = EnvironmentKind::kNone;
  std::filesystem::path path;  // the folder (kCubeFaces) or the file (kEquirect)
  // kCubeFaces: prefix of the radiance faces (the Venice set: "m0_", its sharpest level). The
  // three prefixes are only read and written for kCubeFaces.
  std::string facePrefix = "m0_";
  // kCubeFaces, optional: prefix of a pre-convolved irradiance cube ("i_" in the Venice set) and
  // of pre-filtered specular levels "<prefix><level>_" ("m" in the Venice set: m0_..m9_); empty
  // means the renderer computes them from the radiance faces.
  std::string irradiancePrefix;
  std::string specularPrefix;
  // Luminance in cd/m^2 per unit texel value (light_data.h GpuLightSet::probe.x); >= 0.
  float intensity = 1.0f;
  float rotationDeg = 0.0f;  // about +y
  bool background = true;    // draw the environment behind the scene

  bool operator==(const SceneEnvironment&) const = default;
};

// Where tone mapping sits in the post chain (notes 4069-4144; the notes prefer option 3).
enum class ToneMapPlacement {
  kOption1 = 1,  // DoF, bloom, tone map, SMAA
  kOption2 = 2,  // SMAA, DoF, bloom, tone map
  kOption3 = 3,  // tone map, SMAA, DoF, bloom (notes 4136: "our final and preferred option")
};

// Passes of the notes' pipeline (notes 3981-3995), on or off. JSON names in parentheses.
struct RenderPasses {
  bool zPrepass = true;      // (z_prepass)
  bool ssao = true;          // (ssao)
  bool forward = true;       // (forward)
  bool sss = true;           // (sss) screen-space subsurface scattering
  bool transparency = true;  // (transparency)
  bool toneMap = true;       // (tone_map)
  bool smaa = true;          // (smaa)
  bool dof = false;          // (dof) off by default: needs a deliberate focus setting
  bool bloom = true;         // (bloom)
  bool grain = true;         // (grain) film grain

  bool operator==(const RenderPasses&) const = default;
};

struct RenderSettings {
  int width = 1280, height = 720;  // pixels, 1..16384
  // Camera exposure as EV100 (render/shading/tone_map.h exposureFromEv100). 10 suits a face lit
  // by ~1000 lux; finite.
  float exposureEv100 = 10.0f;
  ToneMapPlacement toneMapPlacement = ToneMapPlacement::kOption3;
  RenderPasses passes;
  SsaoParams ssao;   // [SKIN] ("ssao": the ssao pass parameters; on/off is passes.ssao)
  SkinSettings skin;  // [SKIN] ("skin": occlusion variants and switches, docs/skin.md)
  // [SKIN] "transmittance": {"mode": "off" | "single" | "multi", "samples": 1 | 2 | 4 | 8 | 16}:
  // the shadows pass's transmittance mode (docs/shadows.md), e.g. for the single vs multi-sample
  // comparison of `ira demo`; defaults = ShadowParams's.
  shading::TransmittanceMode transmittanceMode = shading::TransmittanceMode::kMulti;
  int transmittanceSamples = 4;
  SssParams sss;  // [SSS] ("sss": profile and pass parameters, docs/sss.md); on/off is passes.sss
  PostSettings post;  // [POST] ("post": AA mode, bloom, grain, DoF radius; docs/post.md)
  EyeSettings eyes;  // [EYES] ("eyes": refraction, wetness, redness, SSR, caustics; docs/eyes.md)
  float fps = 30.0f;  // playback rate of performances (> 0)

  bool operator==(const RenderSettings&) const = default;
};

struct Scene {
  int version = kSceneVersion;
  std::string description;  // free text ("description" in the file)
  std::vector<SceneMesh> meshes;
  // Always holds a material named "default" (added on load when the file has none).
  std::vector<SceneMaterial> materials;
  std::vector<SceneLight> lights;
  SceneCamera camera;
  SceneEnvironment environment;
  RenderSettings settings;

  // The material with this name, or nullptr.
  const SceneMaterial* material(std::string_view name) const;
  bool operator==(const Scene&) const = default;
};

struct SceneLoadOptions {
  // The shared data folder for "data:" paths. Empty: $IRA_DATA, else the first folder
  // <ancestor>/shared/data where <ancestor> is the scene file's folder or one above it
  // (docs/scenes/x.json in a checkout beside shared/ finds ../shared/data).
  std::filesystem::path dataDir;
  // Check that every referenced file and folder exists (errors name the key). The six faces of a
  // cube environment are checked too.
  bool checkFiles = true;
};

// Reads and validates a scene file. Errors: missing file, JSON syntax (line and column), wrong
// types, out-of-range values, unknown keys, duplicate names, unknown material references,
// version other than kSceneVersion, "data:" paths without a data folder, missing files (with
// checkFiles): each names the file, line and key.
Expected<Scene> loadScene(const std::filesystem::path& path, const SceneLoadOptions& options = {});

// As loadScene, from text; sourceName names it in errors and its folder is the base of relative
// paths (made absolute against the working folder).
Expected<Scene> parseScene(std::string_view text, const std::string& sourceName,
                           const SceneLoadOptions& options = {});

// Writes scene as JSON (every field, so the file documents the defaults) atomically
// (core/atomic_file.h). Paths are written relative to path's folder when inside it, as
// "data:<relative>" when inside dataDir (empty: resolved as for loading, from path's folder),
// else absolute. loadScene(path) of the result equals scene.
Status saveScene(const std::filesystem::path& path, const Scene& scene,
                 const std::filesystem::path& dataDir = {});

// The JSON text saveScene writes.
std::string sceneToJson(const Scene& scene, const std::filesystem::path& baseDir,
                        const std::filesystem::path& dataDir = {});

}  // namespace ira::render

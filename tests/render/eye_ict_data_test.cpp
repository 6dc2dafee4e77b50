// The eye pass on the ICT-FaceKit eyes (issue 6): close-ups of the left eye for docs/eyes.md —
// view refraction none / parallax / physical at a grazing view, caustics off / on under a grazing
// light, redness, dry / wet — with checks that each switch changes the eye as it should.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "ict_kit_no_identities.h"
#include "ira/bake/eye_caustics.h"
#include "ira/bake/ray_scene.h"
#include "ira/bake/reflection_occlusion.h"
#include "ira/face/eye_geometry.h"
#include "ira/face/eye_maps.h"
#include "ira/face/part_faces_mesh.h"
#include "ira/image/image_io.h"
#include "ira/render/environment_probe.h"
#include "ira/render/deform/tear_film_blend.h"
#include "ira/render/passes/eye_pass.h"
#include "ira/render/renderer.h"
#include "ira/render/shading/cube_map.h"
#include "ira/render/shading/light_evaluation.h"
#include "ira/render/shading/tone_map.h"
#include "ira/render/vk/transfer.h"
#include "test_data.h"
#include "vk_fixture.h"

namespace ira::render {
namespace {

using EyeIctData = test::VulkanTest;

constexpr std::uint32_t kWidth = 320, kHeight = 240;



struct EyeScene {
  std::unique_ptr<Renderer> renderer;
  EyePass* eyes = nullptr;
  face::EyeGeometry left;
  image::Image leftReflectionOcclusion;
};

EyeScene makeScene(VulkanContext& ctx) {
  const face::FaceModel& kit = ira::test::ictKitWithoutIdentities();
  EyeScene scene;
  auto renderer = Renderer::create(ctx, {kWidth, kHeight});
  EXPECT_TRUE(renderer);
  scene.renderer = std::move(*renderer);
  Material skin;
  skin.albedo = {0.62f, 0.45f, 0.38f};
  skin.gloss = 0.45f;
  for (const char* name : {"Face", "Head and Neck", "Eye socket left", "Eye socket right"}) {
    EXPECT_TRUE(scene.renderer->addMesh(face::partFacesMesh(kit, {name}), skin));
  }
  // The eyelashes are alpha-textured cards: drawn opaque (no transparency pass yet) they would
  // be black slabs, so the close-ups leave them out.
  scene.eyes = dynamic_cast<EyePass*>(scene.renderer->passes().find("eyes"));
  EXPECT_NE(scene.eyes, nullptr);
  for (int side = 0; side < 2; ++side) {
    const bool leftEye = side == 0;
    auto geometry = face::measureEyeGeometry(kit, kit.neutral.positions, leftEye);
    EXPECT_TRUE(geometry);
    Material eyeMaterial;
    eyeMaterial.eye = side;
    eyeMaterial.castsShadow = false;  // notes 3662-3676
    EXPECT_TRUE(scene.renderer->addMesh(
        face::partFacesMesh(kit, {leftEye ? "Sclera left" : "Sclera right"}), eyeMaterial));
    EyeParams& eye = scene.eyes->eye(side);
    eye.enabled = true;
    eye.centre = geometry->centre;
    eye.front = geometry->front;
    eye.up = Vec3f::UnitY();
    eye.limbusRadius = geometry->limbusRadius;
    eye.irisPlane = geometry->irisPlane;
    eye.eyeRadius = geometry->eyeRadius;
    if (leftEye) scene.left = *geometry;
  }
  face::IrisMapParams irisParams;
  face::ScleraMapParams scleraParams;
  EXPECT_TRUE(scene.eyes->setMaps(ctx, face::makeIrisMap(irisParams),
                                  face::makeScleraMap(scleraParams)));
  for (int side = 0; side < 2; ++side) {
    scene.eyes->eye(side).irisPupilFraction = irisParams.pupilFraction;
    scene.eyes->eye(side).scleraBlue = scleraParams.baseColor.z();
  }
  // Reflection occlusion of each shell by the lids and lashes, for a viewer on the optical axis.
  const mesh::Mesh occluderMesh =
      face::partFacesMesh(kit, {"Face", "Eye socket left", "Eye socket right", "Eyelashes left",
                                "Eyelashes right"});
  const bake::RayScene occluders(occluderMesh);
  for (int side = 0; side < 2; ++side) {
    const auto geometry = face::measureEyeGeometry(kit, kit.neutral.positions, side == 0);
    const mesh::Mesh shell = face::partFacesMesh(kit, {side == 0 ? "Sclera left" : "Sclera right"});
    bake::ReflectionOcclusionParams roParams;
    roParams.rayCount = 32;
    const auto ro = bake::texelReflectionOcclusion(shell, 128, 128, geometry->front, roParams, {},
                                                   &occluders);
    EXPECT_TRUE(scene.eyes->setReflectionOcclusion(ctx, side, ro.occlusion));
    if (side == 0) scene.leftReflectionOcclusion = ro.occlusion;
  }
  bake::EyeCausticsParams bakeParams;
  bakeParams.eye.corneaRadius = scene.left.corneaRadius;
  bakeParams.eye.limbusRadius = scene.left.limbusRadius;
  bakeParams.eye.irisDepth = std::max(scene.left.apex - scene.left.irisPlane,
                                      bakeParams.eye.capHeight());
  bakeParams.eye.pupilRadius = irisParams.pupilFraction * scene.left.limbusRadius;
  bakeParams.photonsPerSide = 240;
  const bake::EyeCausticsVolume volume = bake::bakeEyeCaustics(bakeParams);
  EXPECT_TRUE(scene.eyes->setCaustics(ctx, volume.slices, volume.ambient,
                                      bakeParams.maxInclination));
  // The Venice sunset probe, small, for the reflections.
  auto venice = shading::loadCubeMapFaces(ira::test::dataPath("hdr-venice-sunset-cubemap-ibl"), "m0_");
  EXPECT_TRUE(venice);
  EnvironmentProbeParams probe;
  probe.faceSize = 64;
  probe.sampleCount = 32;
  probe.lutSize = 16;
  probe.lutSamples = 32;
  EXPECT_TRUE(scene.renderer->setEnvironment(makeEnvironmentProbe(*venice, probe)));
  return scene;
}

FrameInput closeUp(const EyeScene& scene, float viewAngleDeg, const Vec3f& lightTravel,
                   float lux) {
  FrameInput input;
  const Vec3f target = scene.left.centre + 1.3f * scene.left.front;
  const float a = viewAngleDeg * float(kPi) / 180.0f;
  input.camera.position = target + 9.0f * Vec3f(std::sin(a), 0.05f, std::cos(a));
  input.camera.target = target;
  input.camera.verticalFovDegrees = 16.0f;
  input.camera.nearCm = 2.0f;
  input.camera.farCm = 40.0f;
  input.lights = {shading::makeDirectionalLight(lightTravel.normalized(), Vec3f::Ones(), lux)};
  input.probeScale = 1000.0f;  // the scene files' environment intensity
  input.exposure = shading::exposureFromEv100(9.5f);
  return input;
}

image::Image render(EyeScene& scene, const FrameInput& input) {
  EXPECT_TRUE(scene.renderer->render(input));
  auto out = scene.renderer->readOutput();
  EXPECT_TRUE(out);
  return *out;
}

// Mean absolute RGB difference over the pixels whose centre projects within `radius` (pixels) of
// the image centre (the eye).
double centreDifference(const image::Image& a, const image::Image& b, float radius) {
  double sum = 0.0;
  int count = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      if (std::hypot(x + 0.5f - a.width() / 2.0f, y + 0.5f - a.height() / 2.0f) > radius) continue;
      for (int c = 0; c < 3; ++c) sum += std::abs(a.at(x, y, c) - b.at(x, y, c));
      ++count;
    }
  }
  return sum / (3.0 * count);
}

void saveStrip(const std::vector<image::Image>& images, const std::string& name) {
  image::Image strip(int(images.size()) * (int(kWidth) + 4), int(kHeight), 3);
  for (std::size_t i = 0; i < images.size(); ++i) {
    for (int y = 0; y < int(kHeight); ++y) {
      for (int x = 0; x < int(kWidth); ++x) {
        for (int c = 0; c < 3; ++c) {
          strip.at(int(i) * (int(kWidth) + 4) + x, y, c) = images[i].at(x, y, c);
        }
      }
    }
  }
  ASSERT_TRUE(image::saveImage(ira::test::outputDir("render") / name, strip));
}

TEST_F(EyeIctData, CloseUpsShowEachEyeFeature) {
  EyeScene scene = makeScene(ctx());
  EyeParams& eye = scene.eyes->eye(0);
  const Vec3f keyLight(-0.4f, -0.3f, -1.0f);

  // View refraction at a grazing view (50 degrees): none, parallax, physical.
  std::vector<image::Image> refraction;
  for (EyeRefraction mode : {EyeRefraction::kNone, EyeRefraction::kParallax,
                             EyeRefraction::kPhysical}) {
    eye.refraction = mode;
    refraction.push_back(render(scene, closeUp(scene, 50.0f, keyLight, 1500.0f)));
  }
  saveStrip(refraction, "eye_refraction.png");
  const double parallaxChange = centreDifference(refraction[0], refraction[1], 40.0f);
  const double physicalChange = centreDifference(refraction[0], refraction[2], 40.0f);
  std::printf("refraction: none->parallax %.4f, none->physical %.4f (mean |RGB| near the eye)\n",
              parallaxChange, physicalChange);
  EXPECT_GT(parallaxChange, 0.005);
  EXPECT_GT(physicalChange, 0.005);

  // Caustics off / on, light from the side at a grazing 75 degrees to the optical axis.
  eye.refraction = EyeRefraction::kPhysical;
  const float g = 75.0f * float(kPi) / 180.0f;
  const Vec3f grazing(-std::sin(g), -0.1f, -std::cos(g));
  std::vector<image::Image> caustics;
  for (bool on : {false, true}) {
    eye.caustics = on;
    caustics.push_back(render(scene, closeUp(scene, 10.0f, grazing, 3000.0f)));
  }
  saveStrip(caustics, "eye_caustics.png");
  const double causticChange = centreDifference(caustics[0], caustics[1], 30.0f);
  std::printf("caustics off->on: %.4f\n", causticChange);
  EXPECT_GT(causticChange, 0.005);

  // Reflection occlusion off / on (frontal, the probe's reflections): the lids darken the
  // reflections near them.
  eye.caustics = true;
  std::vector<image::Image> occlusion;
  for (float strength : {0.0f, 1.0f}) {
    eye.reflectionOcclusion = strength;
    occlusion.push_back(render(scene, closeUp(scene, 10.0f, keyLight, 1500.0f)));
  }
  saveStrip(occlusion, "eye_reflection_occlusion.png");
  ASSERT_TRUE(image::saveImage(ira::test::outputDir("render") / "eye_reflection_occlusion_map.png",
                               scene.leftReflectionOcclusion));
  double roMean = 0.0;
  for (std::size_t i = 0; i < scene.leftReflectionOcclusion.pixelCount(); ++i) {
    roMean += scene.leftReflectionOcclusion.data()[i];
  }
  roMean /= double(scene.leftReflectionOcclusion.pixelCount());
  const double roChange = centreDifference(occlusion[0], occlusion[1], 60.0f);
  std::printf("reflection occlusion: map mean %.3f, image change %.4f\n", roMean, roChange);
  EXPECT_LT(roMean, 0.95);  // the lids block some reflections
  EXPECT_GT(roMean, 0.2);
  EXPECT_GT(roChange, 1e-4);

  // Screen-space reflections off / on (notes 3405-3500): a wider view from the nose's side under
  // a harsh key light and a dim sky, so the lit face shows in the eye; reflection occlusion off
  // so only SSR occludes the probe.
  {
    eye.reflectionOcclusion = 0.0f;
    FrameInput harsh = closeUp(scene, 35.0f, Vec3f(-0.5f, -0.3f, -1.0f), 8000.0f);
    harsh.camera.verticalFovDegrees = 34.0f;
    harsh.probeScale = 150.0f;
    std::vector<image::Image> ssr;
    std::vector<image::Image> ssrSpecular;
    for (bool on : {false, true}) {
      scene.eyes->ssr().enabled = on;
      ssr.push_back(render(scene, harsh));
      auto specular = readbackToImage(ctx(), scene.renderer->targets().specular);
      ASSERT_TRUE(specular);
      ssrSpecular.push_back(*specular);
    }
    scene.eyes->ssr().enabled = false;
    eye.reflectionOcclusion = 1.0f;
    image::Image change(int(kWidth), int(kHeight), 3);  // |specular on - off| x 1/4 cd/m^2
    for (int y = 0; y < int(kHeight); ++y) {
      for (int x = 0; x < int(kWidth); ++x) {
        for (int c = 0; c < 3; ++c) {
          change.at(x, y, c) = std::min(
              std::abs(ssrSpecular[1].at(x, y, c) - ssrSpecular[0].at(x, y, c)) / 4.0f, 1.0f);
        }
      }
    }
    ssr.push_back(change);
    saveStrip(ssr, "eye_ssr.png");
    const double ssrChange = centreDifference(ssrSpecular[0], ssrSpecular[1], 25.0f);
    std::printf("SSR off->on: specular mean |change| %.4f cd/m^2 near the eye, output %.4f\n",
                ssrChange, centreDifference(ssr[0], ssr[1], 25.0f));
    EXPECT_GT(ssrChange, 0.01);
  }

  // Wetness geometry (the lacrimal fluid as a tear film: soft, blurring, with specular lines):
  // none, then one film instance blended on the GPU (deform/tear_film_blend.h) at wetness 0
  // (drained onto the globe), 0.5 and 1, seen from below.
  {
    const face::FaceModel& kit = ira::test::ictKitWithoutIdentities();
    mesh::Mesh wetMesh = face::partFacesMesh(kit, {"Lacrimal fluid left"});
    // partFacesMesh keeps all of the kit's vertices, so the dry state is dryTearFilm's as is.
    auto dry = face::dryTearFilm(kit, kit.neutral.positions, scene.left, true);
    ASSERT_TRUE(dry);
    Material film;
    film.tearFilm = true;
    auto filmIndex = scene.renderer->addMesh(wetMesh, film);
    ASSERT_TRUE(filmIndex);
    auto blend = TearFilmBlend::create(ctx(), wetMesh, *dry,
                                       scene.renderer->gpuMesh(*filmIndex));
    ASSERT_TRUE(blend) << blend.error().message();
    TearFilmBlend* b = blend->get();
    scene.renderer->addComputeStep([b](VkCommandBuffer cmd) { b->record(cmd); });
    FrameInput below = closeUp(scene, 10.0f, keyLight, 1500.0f);
    below.camera.position += Vec3f(0.0f, -4.0f, 0.0f);
    std::vector<image::Image> wetness;
    scene.renderer->setVisible(*filmIndex, false);
    wetness.push_back(render(scene, below));
    scene.renderer->setVisible(*filmIndex, true);
    for (float w : {0.0f, 0.5f, 1.0f}) {
      b->setWetness(w);
      wetness.push_back(render(scene, below));
    }
    scene.renderer->clearComputeSteps();
    scene.renderer->setVisible(*filmIndex, false);
    saveStrip(wetness, "eye_wetness_geometry.png");
    wetness.erase(wetness.begin() + 2);  // none, dry, wet as before
    const double wetChange = centreDifference(wetness[0], wetness[2], 90.0f);
    const double dryChange = centreDifference(wetness[0], wetness[1], 90.0f);
    std::printf("tear film: none->dry %.5f, none->wet %.5f\n", dryChange, wetChange);
    EXPECT_GT(wetChange, 2.0 * dryChange);  // the drained film all but vanishes
    EXPECT_GT(wetChange, 1e-4);
  }

  // Shadows on the eye: a high key light with a shadow map; the upper lid and brow shade the
  // eyeball (which casts none itself).
  {
    FrameInput lit = closeUp(scene, 10.0f, Vec3f(0.0f, -0.85f, -0.5f), 6000.0f);
    lit.probeScale = 200.0f;  // a dim sky, so the key light and its shadow dominate
    const image::Image open = render(scene, lit);
    lit.lights[0].spotShadow.z = 0.0f;  // shadow map 0
    lit.lights[0].spotShadow.w = 0.5f;  // light radius, cm (PCSS)
    const image::Image shadowed = render(scene, lit);
    saveStrip({open, shadowed}, "eye_shadows.png");
    auto mean = [](const image::Image& im) {
      double sum = 0.0;
      int n = 0;
      for (int y = 0; y < im.height(); ++y) {
        for (int x = 0; x < im.width(); ++x) {
          if (std::hypot(x + 0.5f - im.width() / 2.0f, y + 0.5f - im.height() / 2.0f) > 50.0f) continue;
          sum += im.at(x, y, 0) + im.at(x, y, 1) + im.at(x, y, 2);
          ++n;
        }
      }
      return sum / n;
    };
    std::printf("eye region with / without shadow maps: %.4f / %.4f\n", mean(shadowed), mean(open));
    EXPECT_LT(mean(shadowed), 0.97 * mean(open));
  }

  // Redness and wetness, frontal.
  std::vector<image::Image> looks;
  looks.push_back(render(scene, closeUp(scene, 10.0f, keyLight, 1500.0f)));
  eye.scleraRedness = 0.6f;
  eye.veinRedness = 1.0f;
  looks.push_back(render(scene, closeUp(scene, 10.0f, keyLight, 1500.0f)));
  eye.scleraRedness = 0.0f;
  eye.veinRedness = 0.0f;
  eye.wetness = 0.0f;
  eye.tearStrength = 0.0f;
  looks.push_back(render(scene, closeUp(scene, 10.0f, keyLight, 1500.0f)));
  eye.wetness = 1.0f;
  eye.tearStrength = 0.06f;
  looks.push_back(render(scene, closeUp(scene, 10.0f, keyLight, 1500.0f)));
  saveStrip(looks, "eye_redness_wetness.png");
  // Redness raises red over green on the sclera (the ring around the iris).
  auto redOverGreen = [](const image::Image& im) {
    double r = 0.0, gsum = 0.0;
    for (int y = 0; y < im.height(); ++y) {
      for (int x = 0; x < im.width(); ++x) {
        const float d = std::hypot(x + 0.5f - im.width() / 2.0f, y + 0.5f - im.height() / 2.0f);
        if (d < 45.0f || d > 70.0f) continue;
        r += im.at(x, y, 0);
        gsum += im.at(x, y, 1);
      }
    }
    return r / gsum;
  };
  std::printf("sclera red/green: normal %.3f, red %.3f\n", redOverGreen(looks[0]),
              redOverGreen(looks[1]));
  EXPECT_GT(redOverGreen(looks[1]), redOverGreen(looks[0]) + 0.03);
  // Dry vs wet: the tear film and wetness bumps change the specular reflections on the sclera
  // (the specular MRT target), not the diffuse.
  eye.wetness = 0.0f;
  eye.tearStrength = 0.0f;
  render(scene, closeUp(scene, 10.0f, keyLight, 1500.0f));
  auto drySpecular = readbackToImage(ctx(), scene.renderer->targets().specular);
  eye.wetness = 1.0f;
  eye.tearStrength = 0.06f;
  render(scene, closeUp(scene, 10.0f, keyLight, 1500.0f));
  auto wetSpecular = readbackToImage(ctx(), scene.renderer->targets().specular);
  ASSERT_TRUE(drySpecular && wetSpecular);
  const double specularChange = centreDifference(*drySpecular, *wetSpecular, 60.0f);
  std::printf("specular dry->wet: %.4f cd/m^2 mean\n", specularChange);
  EXPECT_GT(specularChange, 0.05);
}

}  // namespace
}  // namespace ira::render

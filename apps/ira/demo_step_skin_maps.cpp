// Demo step 5: procedural skin maps in the rig's UV layout (melanin and hemoglobin through a
// spectral skin model, pores, fine lines, cavity, specular) and their expression variants, where
// compressed skin wrinkles and blood is pushed out.

#include <sstream>

#include "demo_format.h"
#include "demo_steps.h"
#include "ira/core/timer.h"
#include "ira/face/blendshape_rig.h"
#include "ira/face/skin_maps.h"
#include "ira/image/image_io.h"
#include "ira/image/resize.h"
#include "ira/mesh/normals.h"
#include "preview_render.h"
#include "subject.h"

namespace ira::cli {

Status runSkinMapsStep(const DemoContext& context, DemoStepRecord& record) {
  const std::string dir = record.id + "/";
  const std::filesystem::path ict = context.asset("ict-facekit/FaceXModel/generic_neutral_mesh.obj");
  IRA_TRY_ASSIGN(const Subject subject, loadSubject(ict.empty() ? std::filesystem::path() : ict.parent_path().parent_path()));
  face::SkinMapParams params;
  params.size = context.full ? 2048 : 1024;
  Timer timer;
  const face::SkinMaps neutral = face::makeSkinMaps(subject.skin, &subject.regions.weights, params);
  const double neutralSeconds = timer.seconds();

  struct Variant {
    const char* name;
    const char* expressions;
  };
  const Variant variants[] = {{"neutral", ""},
                              {"squint", "eyeSquint_L,eyeSquint_R,cheekSquint_L,cheekSquint_R"},
                              {"brow-raise", "browInnerUp_L,browInnerUp_R,browOuterUp_L,browOuterUp_R"}};
  const face::BlendshapeRig rig(subject.model);
  const int preview = context.previewSize();
  double variantSeconds = 0;
  for (const Variant& v : variants) {
    // The built-in subject lacks some shapes (cheekSquint): keep those it has.
    std::string present;
    std::stringstream list(v.expressions);
    std::string item;
    while (std::getline(list, item, ',')) {
      if (subject.model.expressionIndex(item) >= 0) present += (present.empty() ? "" : ",") + item;
    }
    IRA_TRY_ASSIGN(std::vector<float> weights, parseExpressionWeights(subject.model, present));
    face::RigPose pose;
    pose.expressionWeights = weights;
    std::vector<Vec3f> posed;
    rig.evaluate(pose, posed);
    timer.restart();
    const face::SkinMaps maps = std::string(v.name) == "neutral"
                                    ? neutral
                                    : face::makeExpressionSkinMaps(neutral, subject.skin, posed, params);
    if (std::string(v.name) != "neutral") variantSeconds += timer.seconds();
    const std::string sub = dir + v.name + "/";
    IRA_TRY(face::saveSkinMaps(context.out / sub, maps));
    for (const char* map : {"albedo", "normal", "height", "hemoglobin"}) {
      record.images.emplace_back(sub + map + ".png", std::string(v.name) + ": " + map);
    }
    mesh::Mesh posedSkin = subject.skin;
    posedSkin.positions = posed;
    const image::Image albedo = image::resize(maps.albedo, 1024, 1024);
    PreviewOptions options;
    options.width = options.height = preview;
    options.yawDegrees = 25.0f;
    options.albedo = &albedo;
    const std::string render = sub + "render.png";
    IRA_TRY(image::saveImage(context.out / render, renderPreview(posedSkin, mesh::vertexNormals(posedSkin), options)));
    record.images.emplace_back(render, std::string(v.name) + ": the posed face with this albedo (Lambert preview)");
    record.files.emplace_back(sub + "albedo.exr", std::string(v.name) + " maps (EXR: albedo, melanin, hemoglobin, specular, cavity, height, normal)");
  }
  record.summary = "Skin maps for " + subject.description + " at " + std::to_string(params.size) +
                   " px in its UV layout: melanin and hemoglobin concentration maps per facial region turned into "
                   "albedo by a two-layer spectral skin model (Donner & Jensen 2006; Jimenez et al. 2010), pores "
                   "with region-dependent size and density, forehead lines and crow's feet, cavity and specular. "
                   "Expression variants: where the pose compresses the skin, wrinkles form across the compression "
                   "and blood is pushed out (blanching) with a redder rim.";
  record.numbers = {{"neutral maps", fixed(neutralSeconds, 2, "s")},
                    {"expression variant", fixed(variantSeconds / 2.0, 2, "s") + " each"},
                    {"scale", fixed(neutral.mmPerTexel, 3, "mm per texel")}};
  return {};
}

}  // namespace ira::cli

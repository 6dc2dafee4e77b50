#include "subject.h"

#include <sstream>

#include "ira/face/ict_facekit.h"
#include "ira/face/synthetic_subject.h"

namespace ira::cli {

Expected<Subject> loadSubject(const std::filesystem::path& ictFolder) {
  Subject s;
  if (!ictFolder.empty()) {
    IRA_TRY_ASSIGN(s.model, face::loadIctFaceKit(ictFolder));
    s.description = "ICT-FaceKit (" + ictFolder.string() + ")";
  } else {
    s.model = face::makeSyntheticSubject();
    s.description = "the built-in procedural head";
  }
  s.face = s.model.part("Face");
  if (s.face == nullptr) return Error::invalidInput("the model has no 'Face' part").inFile(ictFolder);
  s.regions = face::computeFaceRegions(s.model.neutral, s.model.landmarks68, *s.face);
  const mesh::Mesh& all = s.model.neutral;
  s.skin.positions = all.positions;
  s.skin.uvs = all.uvs;
  s.skin.materials = all.materials;
  s.skin.materialLibrary = all.materialLibrary;
  for (std::size_t f = s.face->faceBegin; f < s.face->faceEnd; ++f) {
    const auto begin = all.faceStart[f];
    const auto end = all.faceStart[f + 1];
    s.skin.addFace({all.cornerPosition.begin() + begin, all.cornerPosition.begin() + end},
                   all.hasUvs() ? std::vector<std::uint32_t>(all.cornerUv.begin() + begin, all.cornerUv.begin() + end)
                                : std::vector<std::uint32_t>{},
                   {}, all.faceMaterial.empty() ? mesh::kNoIndex : all.faceMaterial[f]);
  }
  return s;
}

Expected<std::vector<float>> parseExpressionWeights(const face::FaceModel& model, const std::string& text) {
  std::vector<float> weights(model.expressions.size(), 0.0f);
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ',')) {
    if (item.empty() || item == "neutral") continue;
    const auto equals = item.find('=');
    const std::string name = item.substr(0, equals);
    float weight = 1.0f;
    if (equals != std::string::npos) {
      try {
        weight = std::stof(item.substr(equals + 1));
      } catch (const std::exception&) {
        return Error::invalidInput("expected name=weight, got '" + item + "'").atField("--expressions");
      }
    }
    const int k = model.expressionIndex(name);
    if (k < 0) {
      std::string known;
      for (const std::string& n : model.expressionNames) known += (known.empty() ? "" : " ") + n;
      return Error::notFound("no expression '" + name + "' in the model; it has: " + known).atField("--expressions");
    }
    weights[static_cast<std::size_t>(k)] = weight;
  }
  return weights;
}

}  // namespace ira::cli

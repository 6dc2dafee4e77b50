#pragma once
// The subject the CLI and the demo work on: the ICT-FaceKit model when its folder is given or
// found in the data, else the procedural built-in head. With its facial regions.

#include <filesystem>
#include <optional>
#include <string>

#include "ira/face/face_model.h"
#include "ira/face/face_regions.h"

namespace ira::cli {

struct Subject {
  face::FaceModel model;
  face::FaceRegions regions;       // on model.neutral's "Face" part
  const face::GeometryPart* face;  // the scanned skin part of model.parts
  // The neutral with only the Face part's faces (all vertices kept, so per-vertex data still
  // indexes it): ICT's other parts (teeth, eyes, lashes...) reuse the same UV square, so skin maps
  // are made on this.
  mesh::Mesh skin;
  std::string description;         // "ICT-FaceKit (path)" or "built-in procedural head"
};

// ictFolder empty -> the built-in subject. Errors come from loading the kit.
Expected<Subject> loadSubject(const std::filesystem::path& ictFolder);

// Expression weights from "name" (weight 1) or "name=w", comma-separated: "jawOpen=0.6,mouthSmile_L".
// Error names the unknown shape and lists what the model has.
Expected<std::vector<float>> parseExpressionWeights(const face::FaceModel& model, const std::string& text);

}  // namespace ira::cli

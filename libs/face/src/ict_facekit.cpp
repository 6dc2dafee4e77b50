#include "ira/face/ict_facekit.h"

#include <algorithm>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "ira/core/parallel.h"
#include "ira/core/progress.h"
#include "ira/mesh/obj_io.h"

namespace ira::face {
namespace {

namespace fs = std::filesystem;

constexpr const char* kNeutralName = "generic_neutral_mesh";
constexpr std::size_t kIctVertices = 26719;
constexpr std::size_t kIctFaces = 26384;

bool isIdentityName(const std::string& stem) {
  return stem.size() > 8 && stem.compare(0, 8, "identity") == 0 &&
         std::all_of(stem.begin() + 8, stem.end(), [](char c) { return c >= '0' && c <= '9'; });
}

Expected<std::vector<std::uint32_t>> readIndexArray(const nlohmann::json& json, const char* key,
                                                    const fs::path& file) {
  std::vector<std::uint32_t> out;
  auto it = json.find(key);
  if (it == json.end()) return out;
  if (!it->is_array())
    return std::move(Error::invalidInput("expected an array of vertex indices").inFile(file).atField(key));
  for (const auto& v : *it) {
    if (!v.is_number_unsigned())
      return std::move(Error::invalidInput("expected a non-negative integer").inFile(file).atField(key));
    out.push_back(v.get<std::uint32_t>());
  }
  return out;
}

struct Job {
  std::string name;
  bool identity = false;
};

}  // namespace

Expected<FaceModel> loadIctFaceKit(const fs::path& ictRoot, const IctLoadOptions& options) {
  const fs::path dir = ictRoot / "FaceXModel";
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    return std::move(Error::notFound("no FaceXModel folder in the ICT-FaceKit root").inFile(dir));

  FaceModel model;
  const fs::path neutralPath = dir / (std::string(kNeutralName) + ".obj");
  if (!fs::exists(neutralPath, ec))
    return std::move(Error::notFound("missing neutral mesh " + neutralPath.filename().string()).inFile(neutralPath));
  IRA_TRY_ASSIGN(model.neutral, mesh::readObj(neutralPath));
  if (model.neutral.vertexCount() != kIctVertices || model.neutral.faceCount() != kIctFaces)
    return std::move(Error::invalidInput("has " + std::to_string(model.neutral.vertexCount()) + " vertices and " +
                                         std::to_string(model.neutral.faceCount()) + " faces, expected " +
                                         std::to_string(kIctVertices) + " and " + std::to_string(kIctFaces) +
                                         " (ICT-FaceKit topology)")
                         .inFile(neutralPath));
  model.parts = ictGeometryParts();
  model.landmarks68 = ictLandmarks68();

  // The OBJs on disk.
  std::set<std::string> expressionFiles;
  std::vector<std::string> identityFiles;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.path().extension() != ".obj") continue;
    const std::string stem = entry.path().stem().string();
    if (stem == kNeutralName) continue;
    if (isIdentityName(stem)) identityFiles.push_back(stem);
    else expressionFiles.insert(stem);
  }
  std::sort(identityFiles.begin(), identityFiles.end());

  // Names and vertex sets from vertex_indices.json.
  const fs::path jsonPath = dir / "vertex_indices.json";
  if (fs::exists(jsonPath, ec)) {
    std::ifstream in(jsonPath);
    nlohmann::json json = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (json.is_discarded() || !json.is_object())
      return std::move(Error::invalidInput("not a JSON object").inFile(jsonPath));
    if (auto it = json.find("expressions"); it != json.end()) {
      if (!it->is_array())
        return std::move(Error::invalidInput("expected an array of names").inFile(jsonPath).atField("expressions"));
      for (const auto& n : *it) {
        if (!n.is_string())
          return std::move(Error::invalidInput("expected a string").inFile(jsonPath).atField("expressions"));
        model.expressionNames.push_back(n.get<std::string>());
      }
    }
    IRA_TRY_ASSIGN(model.rigidVertices, readIndexArray(json, "idx_to_rigid_verts", jsonPath));
    IRA_TRY_ASSIGN(model.rigidLandmarkIndices, readIndexArray(json, "idx_to_rigid_landmark_idx", jsonPath));
    for (std::uint32_t v : model.rigidVertices)
      if (v >= kIctVertices)
        return std::move(Error::invalidInput("vertex index " + std::to_string(v) + " out of range")
                             .inFile(jsonPath).atField("idx_to_rigid_verts"));
    for (std::uint32_t i : model.rigidLandmarkIndices)
      if (i >= model.landmarks68.size())
        return std::move(Error::invalidInput("landmark index " + std::to_string(i) + " out of range [0,68)")
                             .inFile(jsonPath).atField("idx_to_rigid_landmark_idx"));
  }
  {
    const std::set<std::string> listed(model.expressionNames.begin(), model.expressionNames.end());
    for (const std::string& name : expressionFiles)
      if (listed.count(name) == 0) model.expressionNames.push_back(name);
  }
  if (options.identities) model.identityNames = identityFiles;

  std::vector<Job> jobs;
  for (const std::string& n : model.expressionNames) jobs.push_back({n, false});
  for (const std::string& n : model.identityNames) jobs.push_back({n, true});
  model.expressions.resize(model.expressionNames.size());
  model.identities.resize(model.identityNames.size());

  std::unique_ptr<Progress> progress;
  if (options.showProgress) progress = std::make_unique<Progress>("Loading ICT-FaceKit", jobs.size(), "meshes");

  std::vector<std::optional<Error>> errors(jobs.size());
  const std::vector<Vec3f>& neutral = model.neutral.positions;
  const std::size_t expressionCount = model.expressionNames.size();
  parallelFor(0, jobs.size(), [&](std::size_t i) {
    const fs::path path = dir / (jobs[i].name + ".obj");
    std::error_code exists;
    if (!fs::exists(path, exists)) {
      errors[i] = std::move(Error::notFound("missing blendshape " + path.filename().string()).inFile(path));
      return;
    }
    Expected<mesh::Mesh> shape = mesh::readObj(path);
    if (!shape) {
      errors[i] = shape.error();
      return;
    }
    if (shape->vertexCount() != neutral.size()) {
      errors[i] = std::move(Error::invalidInput(path.filename().string() + ": has " +
                                                std::to_string(shape->vertexCount()) + " vertices, expected " +
                                                std::to_string(neutral.size()) + " like " + kNeutralName + ".obj")
                                .inFile(path));
      return;
    }
    SparseDelta delta = makeSparseDelta(neutral, shape->positions, options.deltaThreshold);
    if (jobs[i].identity) model.identities[i - expressionCount] = std::move(delta);
    else model.expressions[i] = std::move(delta);
    if (progress) progress->advance();
  });
  if (progress) progress->finish();
  for (auto& e : errors)
    if (e) return std::move(*e);
  return model;
}

}  // namespace ira::face

#include "ira/capture/ground_truth.h"

#include <bit>
#include <cstring>
#include <fstream>

#include "ira/core/atomic_file.h"
#include "ira/core/check.h"
#include "json_fields.h"

namespace ira::capture {
namespace fs = std::filesystem;
using detail::Fields;
using detail::Json;
using detail::parseJson;

static_assert(std::endian::native == std::endian::little, "the .f32 files are little-endian");

int GroundTruth::shapeIndex(const std::string& name) const {
  for (std::size_t i = 0; i < shapeNames.size(); ++i) {
    if (shapeNames[i] == name) return static_cast<int>(i);
  }
  return -1;
}

namespace {

Status writeFloats(const fs::path& path, const std::vector<float>& values) {
  return writeFileAtomic(path, [&](const fs::path& tmp) -> Status {
    std::ofstream out(tmp, std::ios::binary);
    out.write(reinterpret_cast<const char*>(values.data()), std::streamsize(values.size() * sizeof(float)));
    out.close();
    if (!out) return Error::io("write failed").inFile(path);
    return {};
  });
}

Json arrayInfo(const std::string& file, int rows, int vertices) {
  return {{"file", file}, {"dtype", "float32"}, {"byte_order", "little"}, {"shape", {rows, vertices, 3}}};
}

Expected<std::vector<Vec3f>> readRow(const fs::path& file, int row, int rows, int vertices) {
  if (row < 0 || row >= rows) {
    return Error::invalidInput("row " + std::to_string(row) + " outside 0.." + std::to_string(rows - 1)).inFile(file);
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error::notFound("cannot open").inFile(file);
  std::vector<Vec3f> out(static_cast<std::size_t>(vertices));
  std::vector<float> buffer(std::size_t(vertices) * 3);
  in.seekg(std::streamoff(row) * vertices * 3 * std::streamoff(sizeof(float)));
  in.read(reinterpret_cast<char*>(buffer.data()), std::streamsize(buffer.size() * sizeof(float)));
  if (!in) return Error::io("truncated file").inFile(file);
  for (std::size_t v = 0; v < out.size(); ++v) out[v] = Vec3f(buffer[3 * v], buffer[3 * v + 1], buffer[3 * v + 2]);
  return out;
}

}  // namespace

Status saveGroundTruth(const GroundTruth& truth, const std::vector<float>& positions,
                       const std::vector<float>& staticPositions) {
  const std::size_t perRow = std::size_t(truth.vertexCount) * 3;
  const std::size_t statics = truth.staticNames.size();
  IRA_CHECK(!truth.folder.empty(), "saveGroundTruth: folder must be set");
  IRA_CHECK(positions.size() == perRow * std::size_t(truth.frameCount), "saveGroundTruth: positions size");
  IRA_CHECK(staticPositions.size() == perRow * statics, "saveGroundTruth: static positions size");
  IRA_CHECK(truth.weights.rows() == truth.frameCount && truth.weights.cols() == Eigen::Index(truth.shapeNames.size()),
            "saveGroundTruth: weights size");
  IRA_CHECK(truth.head.size() == std::size_t(truth.frameCount), "saveGroundTruth: one head transform per frame");
  IRA_CHECK(truth.staticWeights.rows() == Eigen::Index(statics) &&
                truth.staticWeights.cols() == Eigen::Index(truth.shapeNames.size()),
            "saveGroundTruth: static weights size");
  IRA_TRY(writeFloats(truth.folder / "positions.f32", positions));
  IRA_TRY(writeFloats(truth.folder / "static_positions.f32", staticPositions));
  Json root;
  root["version"] = kGroundTruthVersion;
  root["fps"] = truth.fps;
  root["frame_count"] = truth.frameCount;
  root["vertex_count"] = truth.vertexCount;
  root["units"] = "cm";
  root["mesh"] = "neutral.obj";
  root["positions"] = arrayInfo("positions.f32", truth.frameCount, truth.vertexCount);
  root["static_positions"] = arrayInfo("static_positions.f32", int(statics), truth.vertexCount);
  root["shape_names"] = truth.shapeNames;
  Json weights = Json::array();
  for (int f = 0; f < truth.frameCount; ++f) {
    Json row = Json::array();
    for (Eigen::Index k = 0; k < truth.weights.cols(); ++k) row.push_back(truth.weights(f, k));
    weights.push_back(std::move(row));
  }
  root["weights"] = std::move(weights);
  Json heads = Json::array();
  for (const Affine3f& h : truth.head) {
    Json row = Json::array();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) row.push_back(h.matrix()(r, c));
    }
    heads.push_back(std::move(row));
  }
  root["head_transforms"] = std::move(heads);
  Json poses = Json::array();
  for (std::size_t s = 0; s < statics; ++s) {
    Json row = Json::array();
    for (Eigen::Index k = 0; k < truth.staticWeights.cols(); ++k) row.push_back(truth.staticWeights(Eigen::Index(s), k));
    poses.push_back({{"name", truth.staticNames[s]}, {"weights", std::move(row)}});
  }
  root["static_poses"] = std::move(poses);
  return writeTextAtomic(truth.folder / "truth.json", root.dump() + "\n");
}

Expected<GroundTruth> loadGroundTruth(const fs::path& truthJson) {
  IRA_TRY_ASSIGN(const std::string text, readTextFile(truthJson));
  IRA_TRY_ASSIGN(const Json root, parseJson(text, truthJson));
  Fields f{truthJson};
  IRA_TRY(f.checkKeys(root, "", {"version", "fps", "frame_count", "vertex_count", "units", "mesh", "positions",
                                 "static_positions", "shape_names", "weights", "head_transforms", "static_poses"}));
  GroundTruth t;
  t.folder = fs::absolute(truthJson).parent_path();
  IRA_TRY_ASSIGN(const Json* version, f.require(root, "", "version"));
  IRA_TRY_ASSIGN(const int v, f.integer(*version, "version", 0));
  if (v != kGroundTruthVersion) return f.bad("version", "expected " + std::to_string(kGroundTruthVersion));
  IRA_TRY_ASSIGN(const Json* fps, f.require(root, "", "fps"));
  IRA_TRY_ASSIGN(t.fps, f.positive(*fps, "fps"));
  IRA_TRY_ASSIGN(const Json* frames, f.require(root, "", "frame_count"));
  IRA_TRY_ASSIGN(t.frameCount, f.integer(*frames, "frame_count", 1));
  IRA_TRY_ASSIGN(const Json* vertices, f.require(root, "", "vertex_count"));
  IRA_TRY_ASSIGN(t.vertexCount, f.integer(*vertices, "vertex_count", 1));
  IRA_TRY_ASSIGN(const Json* names, f.require(root, "", "shape_names"));
  IRA_TRY(f.array(*names, "shape_names"));
  for (std::size_t i = 0; i < names->size(); ++i) {
    IRA_TRY_ASSIGN(std::string name, f.string((*names)[i], Fields::index("shape_names", i)));
    t.shapeNames.push_back(std::move(name));
  }
  const std::size_t k = t.shapeNames.size();
  IRA_TRY_ASSIGN(const Json* weights, f.require(root, "", "weights"));
  IRA_TRY(f.array(*weights, "weights", std::size_t(t.frameCount)));
  t.weights.resize(t.frameCount, Eigen::Index(k));
  for (int r = 0; r < t.frameCount; ++r) {
    const std::string field = Fields::index("weights", std::size_t(r));
    IRA_TRY(f.array((*weights)[std::size_t(r)], field, k));
    for (std::size_t c = 0; c < k; ++c) {
      IRA_TRY_ASSIGN(const double w, f.number((*weights)[std::size_t(r)][c], Fields::index(field, c)));
      t.weights(r, Eigen::Index(c)) = float(w);
    }
  }
  IRA_TRY_ASSIGN(const Json* heads, f.require(root, "", "head_transforms"));
  IRA_TRY(f.array(*heads, "head_transforms", std::size_t(t.frameCount)));
  for (int r = 0; r < t.frameCount; ++r) {
    const std::string field = Fields::index("head_transforms", std::size_t(r));
    IRA_TRY(f.array((*heads)[std::size_t(r)], field, 12));
    Affine3f h = Affine3f::Identity();
    for (int i = 0; i < 12; ++i) {
      IRA_TRY_ASSIGN(const double m, f.number((*heads)[std::size_t(r)][std::size_t(i)], Fields::index(field, std::size_t(i))));
      h.matrix()(i / 4, i % 4) = float(m);
    }
    t.head.push_back(h);
  }
  IRA_TRY_ASSIGN(const Json* poses, f.require(root, "", "static_poses"));
  IRA_TRY(f.array(*poses, "static_poses"));
  t.staticWeights.resize(Eigen::Index(poses->size()), Eigen::Index(k));
  for (std::size_t s = 0; s < poses->size(); ++s) {
    const std::string field = Fields::index("static_poses", s);
    IRA_TRY_ASSIGN(const Json* name, f.require((*poses)[s], field, "name"));
    IRA_TRY_ASSIGN(std::string poseName, f.string(*name, Fields::key(field, "name")));
    t.staticNames.push_back(std::move(poseName));
    IRA_TRY_ASSIGN(const Json* w, f.require((*poses)[s], field, "weights"));
    IRA_TRY(f.array(*w, Fields::key(field, "weights"), k));
    for (std::size_t c = 0; c < k; ++c) {
      IRA_TRY_ASSIGN(const double x, f.number((*w)[c], Fields::index(Fields::key(field, "weights"), c)));
      t.staticWeights(Eigen::Index(s), Eigen::Index(c)) = float(x);
    }
  }
  const std::uintmax_t rowBytes = std::uintmax_t(t.vertexCount) * 3 * sizeof(float);
  const std::pair<const char*, std::size_t> files[] = {{"positions.f32", std::size_t(t.frameCount)},
                                                       {"static_positions.f32", t.staticNames.size()}};
  for (const auto& [name, rows] : files) {
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(t.folder / name, ec);
    if (ec) return Error::notFound("missing ground-truth positions").inFile(t.folder / name);
    if (size != rowBytes * rows) {
      return Error::invalidInput("has " + std::to_string(size) + " bytes, expected " + std::to_string(rowBytes * rows) +
                                 " (" + std::to_string(rows) + " x " + std::to_string(t.vertexCount) + " x 3 float32)")
          .inFile(t.folder / name);
    }
  }
  return t;
}

Expected<std::vector<Vec3f>> readTruthPositions(const GroundTruth& truth, int frame) {
  return readRow(truth.folder / "positions.f32", frame, truth.frameCount, truth.vertexCount);
}

Expected<std::vector<Vec3f>> readStaticPositions(const GroundTruth& truth, int pose) {
  return readRow(truth.folder / "static_positions.f32", pose, int(truth.staticNames.size()), truth.vertexCount);
}

}  // namespace ira::capture

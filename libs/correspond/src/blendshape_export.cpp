// Blendshape export by UV lookup in corresponded position maps, and the affine-triangle warp into
// the artist layout. See blendshape_export.h.
#include "ira/correspond/blendshape_export.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "ira/core/check.h"
#include "ira/core/parallel.h"
#include "ira/face/morph_animation_gltf.h"
#include "ira/mesh/obj_io.h"
#include "ira/mesh/uv_raster.h"

namespace ira::correspond {
namespace {

// Per vertex, the distinct UV indices of its corners in faces [faceBegin, faceEnd), as a CSR list.
struct VertexUvs {
  std::vector<std::uint32_t> start;  // #V + 1
  std::vector<std::uint32_t> uvs;
};

VertexUvs collectVertexUvs(const mesh::Mesh& m, std::size_t faceBegin, std::size_t faceEnd) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;  // (vertex, uv)
  for (std::size_t f = faceBegin; f < faceEnd; ++f) {
    for (std::uint32_t c = m.faceStart[f]; c < m.faceStart[f + 1]; ++c) {
      IRA_CHECK(m.cornerUv[c] != mesh::kNoIndex,
                "exportBlendshape: face " + std::to_string(f) + " of the artist mesh has a corner without UV");
      pairs.emplace_back(m.cornerPosition[c], m.cornerUv[c]);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  VertexUvs out;
  out.start.assign(m.vertexCount() + 1, 0);
  out.uvs.reserve(pairs.size());
  for (const auto& [v, uv] : pairs) {
    ++out.start[v + 1];
    out.uvs.push_back(uv);
  }
  for (std::size_t v = 0; v < m.vertexCount(); ++v) out.start[v + 1] += out.start[v];
  return out;
}

Vec3f lookUp(const image::Image& map, const Vec2f& uv, image::Interpolation interpolation) {
  float value[16];
  std::vector<float> wide;
  float* out = value;
  if (map.channels() > 16) {
    wide.resize(static_cast<std::size_t>(map.channels()));
    out = wide.data();
  }
  image::sample(map, uv.x() * static_cast<float>(map.width()),
                (1.0f - uv.y()) * static_cast<float>(map.height()), out, interpolation,
                image::BorderMode::kClamp);
  return {out[0], out[1], out[2]};
}

bool validFileName(const std::string& name) {
  if (name.empty() || name == "." || name == ".." || name == "blendshapes") return false;
  return std::none_of(name.begin(), name.end(), [](char ch) {
    const auto u = static_cast<unsigned char>(ch);
    return ch == '/' || ch == '\\' || u < 0x20 || u == 0x7F;
  });
}

}  // namespace

Expected<ExportedShape> exportBlendshape(const mesh::Mesh& artistMesh,
                                         const image::Image& neutralPositionMap,
                                         const image::Image& shapePositionMap,
                                         const std::string& name, const ExportParams& params) {
  IRA_CHECK(artistMesh.validate().ok(), "exportBlendshape: artistMesh fails validate()");
  IRA_CHECK(artistMesh.hasUvs(), "exportBlendshape: artistMesh has no UVs");
  IRA_CHECK(!neutralPositionMap.empty() && neutralPositionMap.channels() >= 3,
            "exportBlendshape: neutralPositionMap must be non-empty with >= 3 channels");
  IRA_CHECK(neutralPositionMap.sameShape(shapePositionMap),
            "exportBlendshape: shapePositionMap must have the neutral map's size and channels");
  IRA_CHECK(params.faceBegin <= params.faceEnd, "exportBlendshape: faceBegin > faceEnd");
  const std::size_t faceEnd = std::min(params.faceEnd, artistMesh.faceCount());
  const std::size_t faceBegin = std::min(params.faceBegin, faceEnd);

  const VertexUvs vertexUvs = collectVertexUvs(artistMesh, faceBegin, faceEnd);
  const std::size_t n = artistMesh.vertexCount();

  ExportedShape shape;
  shape.name = name;
  shape.positions = artistMesh.positions;
  shape.lookedUp.assign(n, 0);
  std::vector<Vec3f> neutralLookup = artistMesh.positions;
  std::vector<std::uint8_t> bad(n, 0);  // 1: shape map not finite, 2: neutral map not finite

  parallelForRange(
      0, n,
      [&](std::size_t chunkBegin, std::size_t chunkEnd) {
        for (std::size_t v = chunkBegin; v < chunkEnd; ++v) {
          const std::uint32_t b = vertexUvs.start[v], e = vertexUvs.start[v + 1];
          if (b == e) continue;
          Vec3f sumShape = Vec3f::Zero(), sumNeutral = Vec3f::Zero();
          for (std::uint32_t k = b; k < e; ++k) {
            const Vec2f& uv = artistMesh.uvs[vertexUvs.uvs[k]];
            sumShape += lookUp(shapePositionMap, uv, params.interpolation);
            sumNeutral += lookUp(neutralPositionMap, uv, params.interpolation);
          }
          const float inv = 1.0f / static_cast<float>(e - b);
          shape.positions[v] = sumShape * inv;
          neutralLookup[v] = sumNeutral * inv;
          shape.lookedUp[v] = 1;
          if (!shape.positions[v].allFinite()) {
            bad[v] = 1;
          } else if (!neutralLookup[v].allFinite()) {
            bad[v] = 2;
          }
        }
      },
      256);

  for (std::size_t v = 0; v < n; ++v) {
    if (bad[v]) {
      return Error::invalidInput("vertex " + std::to_string(v) + " of the artist mesh: the " +
                                 (bad[v] == 1 ? "shape" : "neutral") +
                                 " position map holds a non-finite value at its UV")
          .atField(name);
    }
  }
  shape.delta = face::makeSparseDelta(neutralLookup, shape.positions, 1e-6f);
  return shape;
}

Status writeBlendshapes(const std::filesystem::path& dir, const mesh::Mesh& artistMesh,
                        const std::vector<ExportedShape>& shapes) {
  const std::size_t n = artistMesh.vertexCount();
  std::set<std::string> names;
  for (const ExportedShape& s : shapes) {
    if (!validFileName(s.name)) {
      return Error::invalidInput("shape name '" + s.name +
                                 "' is not usable as a file name (empty, '.', '..', 'blendshapes', "
                                 "or holds '/', '\\' or a control byte)")
          .inFile(dir);
    }
    if (!names.insert(s.name).second) {
      return Error::invalidInput("shape name '" + s.name + "' appears twice").inFile(dir);
    }
    if (s.positions.size() != n) {
      return Error::invalidInput("shape '" + s.name + "' has " + std::to_string(s.positions.size()) +
                                 " positions, expected " + std::to_string(n) + " like the artist mesh")
          .inFile(dir);
    }
    if (s.delta.offsets.size() != s.delta.vertices.size() ||
        std::any_of(s.delta.vertices.begin(), s.delta.vertices.end(),
                    [n](std::uint32_t v) { return v >= n; })) {
      return Error::invalidInput("shape '" + s.name +
                                 "': delta has a vertex index >= #V or offsets of another size")
          .inFile(dir);
    }
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error::io("cannot create the folder: " + ec.message()).inFile(dir);

  mesh::Mesh posed = artistMesh;
  for (const ExportedShape& s : shapes) {
    // The artist neutral plus the looked-up delta (shape lookup - neutral lookup), so the lookup's
    // own bias cancels, as in blendshapes.glb.
    posed.positions = artistMesh.positions;
    for (std::size_t k = 0; k < s.delta.vertices.size(); ++k) posed.positions[s.delta.vertices[k]] += s.delta.offsets[k];
    mesh::ObjWriteOptions options;
    options.header = "Ira blendshape '" + s.name + "' (cm): artist neutral + delta looked up in the corresponded maps";
    if (Status st = mesh::writeObj(dir / (s.name + ".obj"), posed, options); !st) return st;
  }

  face::MorphAnimation animation;
  animation.base = &artistMesh;
  for (const ExportedShape& s : shapes) animation.addTarget(s.name, s.delta);
  const auto count = static_cast<Eigen::Index>(shapes.size());
  animation.weights = Eigen::MatrixXf::Zero(count + 1, count);
  for (Eigen::Index k = 0; k < count; ++k) animation.weights(k + 1, k) = 1.0f;
  animation.fps = 1.0;
  face::MorphGltfOptions options;
  options.dropUnusedTargets = false;
  options.meshName = "blendshapes";
  return face::writeMorphAnimationGltf(dir / "blendshapes.glb", animation, options);
}

image::Image warpMapToArtistLayout(const image::Image& targetLayoutMap,
                                   const mesh::Mesh& artistMeshWithTargetUvs,
                                   const mesh::Mesh& artistMeshWithArtistUvs, int size,
                                   std::size_t faceBegin, std::size_t faceEnd) {
  const mesh::Mesh& target = artistMeshWithTargetUvs;
  const mesh::Mesh& artist = artistMeshWithArtistUvs;
  IRA_CHECK(!targetLayoutMap.empty(), "warpMapToArtistLayout: targetLayoutMap is empty");
  IRA_CHECK(size >= 1 && size <= 16384, "warpMapToArtistLayout: size must be in [1, 16384]");
  IRA_CHECK(target.faceStart == artist.faceStart && target.cornerPosition == artist.cornerPosition,
            "warpMapToArtistLayout: the two meshes must have the same faces and corners");
  IRA_CHECK(target.hasUvs() && artist.hasUvs(), "warpMapToArtistLayout: both meshes need UVs");
  for (std::size_t c = 0; c < target.cornerCount(); ++c) {
    IRA_CHECK(target.cornerUv[c] < target.uvs.size() && artist.cornerUv[c] < artist.uvs.size(),
              "warpMapToArtistLayout: corner " + std::to_string(c) + " has no valid UV");
  }

  mesh::UvRasterParams rasterParams;
  rasterParams.faceEnd = std::min(faceEnd, artist.faceCount());
  rasterParams.faceBegin = std::min(faceBegin, rasterParams.faceEnd);
  const mesh::UvRaster raster = mesh::rasterizeUvLayout(artist, size, size, rasterParams);
  const int channels = targetLayoutMap.channels();
  image::Image out(size, size, channels, 0.0f);
  out.setChannelNames(targetLayoutMap.channelNames());
  const auto w = static_cast<float>(targetLayoutMap.width());
  const auto h = static_cast<float>(targetLayoutMap.height());
  parallelFor(0, static_cast<std::size_t>(size), [&](std::size_t row) {
    const int y = static_cast<int>(row);
    for (int x = 0; x < size; ++x) {
      const std::size_t i = raster.index(x, y);
      if (raster.face[i] < 0) continue;
      const auto& c = raster.corners[i];
      const Vec3f& b = raster.barycentric[i];
      const Vec2f uv = target.uvs[target.cornerUv[c[0]]] * b[0] + target.uvs[target.cornerUv[c[1]]] * b[1] +
                       target.uvs[target.cornerUv[c[2]]] * b[2];
      image::sample(targetLayoutMap, uv.x() * w, (1.0f - uv.y()) * h, out.pixel(x, y),
                    image::Interpolation::kBilinear, image::BorderMode::kClamp);
    }
  });
  return out;
}

}  // namespace ira::correspond

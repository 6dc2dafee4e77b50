#include "ira/mesh/mesh.h"

#include <cmath>

#include "ira/core/check.h"

namespace ira::mesh {

void Mesh::addFace(const std::vector<std::uint32_t>& positionIndices,
                   const std::vector<std::uint32_t>& uvIndices,
                   const std::vector<std::uint32_t>& normalIndices, std::uint32_t material) {
  const std::size_t n = positionIndices.size();
  IRA_CHECK(n >= 3, "a face needs at least 3 corners");
  IRA_CHECK(uvIndices.empty() || uvIndices.size() == n, "one uv index per corner");
  IRA_CHECK(normalIndices.empty() || normalIndices.size() == n, "one normal index per corner");
  const std::size_t before = cornerPosition.size();
  cornerPosition.insert(cornerPosition.end(), positionIndices.begin(), positionIndices.end());
  const bool firstUvs = !uvIndices.empty() && cornerUv.empty();
  if (firstUvs) cornerUv.assign(before, kNoIndex);
  if (firstUvs || !cornerUv.empty()) {
    if (uvIndices.empty()) cornerUv.insert(cornerUv.end(), n, kNoIndex);
    else cornerUv.insert(cornerUv.end(), uvIndices.begin(), uvIndices.end());
  }
  const bool firstNormals = !normalIndices.empty() && cornerNormal.empty();
  if (firstNormals) cornerNormal.assign(before, kNoIndex);
  if (firstNormals || !cornerNormal.empty()) {
    if (normalIndices.empty()) cornerNormal.insert(cornerNormal.end(), n, kNoIndex);
    else cornerNormal.insert(cornerNormal.end(), normalIndices.begin(), normalIndices.end());
  }
  const bool firstMaterial = material != kNoIndex && faceMaterial.empty();
  if (firstMaterial) faceMaterial.assign(faceCount(), kNoIndex);
  if (firstMaterial || !faceMaterial.empty()) faceMaterial.push_back(material);
  faceStart.push_back(static_cast<std::uint32_t>(cornerPosition.size()));
}

std::size_t Mesh::countFacesOfSize(std::uint32_t n) const {
  std::size_t count = 0;
  for (std::size_t f = 0; f < faceCount(); ++f) count += faceSize(f) == n ? 1 : 0;
  return count;
}

AlignedBox3f Mesh::bounds() const {
  AlignedBox3f box;
  for (const Vec3f& p : positions) box.extend(p);
  return box;
}

Status Mesh::validate() const {
  if (faceStart.empty() || faceStart.front() != 0) {
    return Error::invalidInput("faceStart must start with 0").atField("faceStart");
  }
  if (faceStart.back() != cornerPosition.size()) {
    return Error::invalidInput("faceStart's last entry must equal the corner count").atField("faceStart");
  }
  if (!cornerUv.empty() && cornerUv.size() != cornerPosition.size()) {
    return Error::invalidInput("one uv index per corner expected").atField("cornerUv");
  }
  if (!cornerNormal.empty() && cornerNormal.size() != cornerPosition.size()) {
    return Error::invalidInput("one normal index per corner expected").atField("cornerNormal");
  }
  if (!faceMaterial.empty() && faceMaterial.size() != faceCount()) {
    return Error::invalidInput("one material per face expected").atField("faceMaterial");
  }
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (!positions[i].allFinite()) {
      return Error::invalidInput("non-finite coordinate").atField("positions[" + std::to_string(i) + "]");
    }
  }
  for (std::size_t f = 0; f < faceCount(); ++f) {
    if (faceStart[f + 1] < faceStart[f] + 3) {
      return Error::invalidInput("face has fewer than 3 corners").atField("face " + std::to_string(f));
    }
    for (std::uint32_t c = faceStart[f]; c < faceStart[f + 1]; ++c) {
      if (cornerPosition[c] >= positions.size()) {
        return Error::invalidInput("position index out of range").atField("face " + std::to_string(f));
      }
      if (!cornerUv.empty() && cornerUv[c] != kNoIndex && cornerUv[c] >= uvs.size()) {
        return Error::invalidInput("uv index out of range").atField("face " + std::to_string(f));
      }
      if (!cornerNormal.empty() && cornerNormal[c] != kNoIndex && cornerNormal[c] >= normals.size()) {
        return Error::invalidInput("normal index out of range").atField("face " + std::to_string(f));
      }
    }
    if (!faceMaterial.empty() && faceMaterial[f] != kNoIndex && faceMaterial[f] >= materials.size()) {
      return Error::invalidInput("material index out of range").atField("face " + std::to_string(f));
    }
  }
  return {};
}

}  // namespace ira::mesh

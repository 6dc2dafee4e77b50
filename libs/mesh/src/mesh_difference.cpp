#include "ira/mesh/mesh_difference.h"

#include <cstring>

namespace ira::mesh {
namespace {

template <class V>
std::string compareArrays(const char* name, const V& a, const V& b) {
  if (a.size() != b.size()) {
    return std::string(name) + " differ (" + std::to_string(a.size()) + " vs " + std::to_string(b.size()) + " entries)";
  }
  if (!a.empty() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) != 0) {
    return std::string(name) + " differ in value";
  }
  return {};
}

}  // namespace

std::string meshDifference(const Mesh& a, const Mesh& b) {
  for (const std::string& d : {compareArrays("positions", a.positions, b.positions),
                               compareArrays("uvs", a.uvs, b.uvs),
                               compareArrays("normals", a.normals, b.normals),
                               compareArrays("faceStart", a.faceStart, b.faceStart),
                               compareArrays("cornerPosition", a.cornerPosition, b.cornerPosition),
                               compareArrays("cornerUv", a.cornerUv, b.cornerUv),
                               compareArrays("cornerNormal", a.cornerNormal, b.cornerNormal),
                               compareArrays("faceMaterial", a.faceMaterial, b.faceMaterial)}) {
    if (!d.empty()) return d;
  }
  if (a.materials != b.materials) return "materials differ";
  if (a.materialLibrary != b.materialLibrary) {
    return "materialLibrary differs ('" + a.materialLibrary + "' vs '" + b.materialLibrary + "')";
  }
  return {};
}

}  // namespace ira::mesh

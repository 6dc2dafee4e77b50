#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "ira/core/atomic_file.h"
#include "ira/mesh/gltf_io.h"
#include "ira/mesh/normals.h"
#include "ira/mesh/tangents.h"
#include "ira/mesh/triangulate.h"

namespace ira::mesh {
namespace {

// Appends raw bytes to the buffer, 4-byte aligned; returns the bufferView index.
int addView(tinygltf::Model& model, const void* data, std::size_t bytes, int target, int stride) {
  std::vector<unsigned char>& buffer = model.buffers[0].data;
  while (buffer.size() % 4 != 0) buffer.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();
  view.byteLength = bytes;
  view.byteStride = static_cast<std::size_t>(stride);
  view.target = target;
  const auto* bytesPtr = static_cast<const unsigned char*>(data);
  buffer.insert(buffer.end(), bytesPtr, bytesPtr + bytes);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size() - 1);
}

int addAccessor(tinygltf::Model& model, int view, std::size_t byteOffset, int componentType, int type,
                std::size_t count) {
  tinygltf::Accessor accessor;
  accessor.bufferView = view;
  accessor.byteOffset = byteOffset;
  accessor.componentType = componentType;
  accessor.type = type;
  accessor.count = count;
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size() - 1);
}

template <class Vec>
int addFloatAttribute(tinygltf::Model& model, const std::vector<Vec>& values, int type) {
  constexpr int n = Vec::RowsAtCompileTime;
  std::vector<float> flat(values.size() * n);
  for (std::size_t i = 0; i < values.size(); ++i) {
    for (int k = 0; k < n; ++k) flat[n * i + static_cast<std::size_t>(k)] = values[i][k];
  }
  const int view = addView(model, flat.data(), flat.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER,
                           static_cast<int>(n * sizeof(float)));
  return addAccessor(model, view, 0, TINYGLTF_COMPONENT_TYPE_FLOAT, type, values.size());
}

Status serialise(const std::filesystem::path& path, tinygltf::Model& model, const GltfWriteOptions& options,
                 bool binary) {
  const std::filesystem::path binPath = std::filesystem::path(path).replace_extension(".bin");
  std::vector<unsigned char> payload;
  const bool external = !binary && !options.embedBuffers;
  if (external) {
    payload.swap(model.buffers[0].data);  // written separately; the JSON gets a uri instead
    IRA_TRY(writeTextAtomic(binPath, std::string_view(reinterpret_cast<const char*>(payload.data()), payload.size())));
  }
  tinygltf::TinyGLTF writer;
  std::ostringstream stream;
  if (!writer.WriteGltfSceneToStream(&model, stream, options.prettyPrint && !binary, binary)) {
    return Error::internal("tinygltf could not serialise the model").inFile(path);
  }
  std::string bytes = stream.str();
  if (external) {
    nlohmann::json json = nlohmann::json::parse(bytes, nullptr, false);
    if (json.is_discarded() || !json.contains("buffers")) {
      return Error::internal("tinygltf produced JSON without buffers").inFile(path);
    }
    json["buffers"][0] = {{"byteLength", payload.size()}, {"uri", binPath.filename().string()}};
    bytes = json.dump(options.prettyPrint ? 2 : -1) + "\n";
    payload.swap(model.buffers[0].data);
  }
  return writeTextAtomic(path, bytes);
}

}  // namespace

Status writeGltf(const std::filesystem::path& path, const Mesh& input, const GltfWriteOptions& options) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".gltf" && extension != ".glb") {
    return Error::unsupported("expected a .gltf or .glb file name").inFile(path);
  }
  if (Status valid = input.validate(); !valid) {
    Error error = valid.error();
    return error.inFile(path);
  }
  if (input.faceCount() == 0) return Error::invalidInput("mesh has no faces to write").inFile(path);

  Mesh mesh = input;
  bool everyCornerHasNormal = mesh.hasNormals() &&
      std::find(mesh.cornerNormal.begin(), mesh.cornerNormal.end(), kNoIndex) == mesh.cornerNormal.end();
  if (!everyCornerHasNormal) assignVertexNormals(mesh);
  const IndexedTriangles render = toIndexedTriangles(mesh);

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "Ira";
  model.buffers.resize(1);

  tinygltf::Primitive base;
  base.mode = TINYGLTF_MODE_TRIANGLES;
  base.attributes["POSITION"] = addFloatAttribute(model, render.positions, TINYGLTF_TYPE_VEC3);
  {
    tinygltf::Accessor& position = model.accessors[static_cast<std::size_t>(base.attributes["POSITION"])];
    Eigen::Vector3f lo = render.positions[0], hi = render.positions[0];
    for (const Vec3f& p : render.positions) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    position.minValues = {lo.x(), lo.y(), lo.z()};
    position.maxValues = {hi.x(), hi.y(), hi.z()};
  }
  std::vector<Vec3f> normals = render.normals;
  for (Vec3f& n : normals) {
    const float len = n.norm();
    n = len > 0.0f ? Vec3f(n / len) : Vec3f::UnitZ();  // glTF requires unit normals
  }
  base.attributes["NORMAL"] = addFloatAttribute(model, normals, TINYGLTF_TYPE_VEC3);
  if (mesh.hasUvs()) {
    std::vector<Vec2f> uvs = render.uvs;
    for (Vec2f& uv : uvs) uv.y() = 1.0f - uv.y();
    base.attributes["TEXCOORD_0"] = addFloatAttribute(model, uvs, TINYGLTF_TYPE_VEC2);
    if (options.writeTangents) {
      const std::vector<Vec4f> corner = cornerTangents(mesh);
      std::vector<Vec4f> tangents(render.vertexCount(), Vec4f(1, 0, 0, 1));
      for (std::size_t c = 0; c < corner.size(); ++c) tangents[render.cornerVertex[c]] = corner[c];
      base.attributes["TANGENT"] = addFloatAttribute(model, tangents, TINYGLTF_TYPE_VEC4);
    }
  }
  if (options.writeVertexIds && mesh.vertexCount() <= (1u << 24)) {
    std::vector<Eigen::Matrix<float, 1, 1>> ids(render.vertexCount());
    for (std::size_t w = 0; w < ids.size(); ++w) ids[w](0) = static_cast<float>(render.sourceVertex[w]);
    base.attributes["_IRA_VERTEX"] = addFloatAttribute(model, ids, TINYGLTF_TYPE_SCALAR);
  }

  // One primitive per material group, in order of first use (faces without material first).
  for (const std::string& name : mesh.materials) {
    tinygltf::Material material;
    material.name = name;
    model.materials.push_back(material);
  }
  std::map<std::uint32_t, std::vector<std::uint32_t>> groups;
  std::vector<std::uint32_t> order;
  for (std::size_t t = 0; t < render.triangleCount(); ++t) {
    const std::uint32_t material = mesh.faceMaterial.empty() ? kNoIndex : mesh.faceMaterial[render.triangleFace[t]];
    auto [it, inserted] = groups.try_emplace(material);
    if (inserted) order.push_back(material);
    it->second.insert(it->second.end(), render.indices.begin() + static_cast<std::ptrdiff_t>(3 * t),
                      render.indices.begin() + static_cast<std::ptrdiff_t>(3 * t + 3));
  }
  std::vector<std::uint32_t> allIndices;
  std::vector<std::pair<std::size_t, std::size_t>> ranges;  // byte offset, count per group
  for (std::uint32_t material : order) {
    const std::vector<std::uint32_t>& group = groups[material];
    ranges.emplace_back(allIndices.size() * sizeof(std::uint32_t), group.size());
    allIndices.insert(allIndices.end(), group.begin(), group.end());
  }
  const int indexView = addView(model, allIndices.data(), allIndices.size() * sizeof(std::uint32_t),
                                TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, 0);
  tinygltf::Mesh gltfMesh;
  gltfMesh.name = options.meshName;
  for (std::size_t g = 0; g < order.size(); ++g) {
    tinygltf::Primitive primitive = base;
    primitive.indices = addAccessor(model, indexView, ranges[g].first, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                                    TINYGLTF_TYPE_SCALAR, ranges[g].second);
    primitive.material = order[g] == kNoIndex ? -1 : static_cast<int>(order[g]);
    gltfMesh.primitives.push_back(primitive);
  }
  model.meshes.push_back(gltfMesh);
  tinygltf::Node node;
  node.mesh = 0;
  node.name = options.meshName;
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  return serialise(path, model, options, extension == ".glb");
}

}  // namespace ira::mesh

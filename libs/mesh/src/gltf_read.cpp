#include <tiny_gltf.h>

#include <array>
#include <bit>
#include <cstring>
#include <fstream>
#include <functional>
#include <unordered_map>

#include "ira/mesh/gltf_io.h"

namespace ira::mesh {
namespace {

using Path = std::filesystem::path;

bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;  // geometry only: textures are neither decoded nor required
}

int componentCount(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;
  }
}

// Reads accessor `index` as `components` floats per element (normalised integers are mapped to
// [0, 1] or [-1, 1] as glTF specifies).
Expected<std::vector<float>> readFloats(const tinygltf::Model& model, int index, int components,
                                        const Path& path, const std::string& field) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
    return Error::invalidInput("accessor index out of range").inFile(path).atField(field);
  }
  const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(index)];
  if (accessor.sparse.isSparse) return Error::unsupported("sparse accessors are not supported").inFile(path).atField(field);
  if (componentCount(accessor.type) != components) {
    return Error::invalidInput("expected " + std::to_string(components) + " components per element").inFile(path).atField(field);
  }
  std::size_t size = 0;
  bool normalizedInt = false;
  switch (accessor.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: size = 4; break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: case TINYGLTF_COMPONENT_TYPE_BYTE: size = 1; normalizedInt = true; break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: case TINYGLTF_COMPONENT_TYPE_SHORT: size = 2; normalizedInt = true; break;
    default: return Error::unsupported("unsupported component type " + std::to_string(accessor.componentType)).inFile(path).atField(field);
  }
  if (normalizedInt && !accessor.normalized) {
    return Error::unsupported("integer attributes must be normalized").inFile(path).atField(field);
  }
  std::vector<float> out(accessor.count * static_cast<std::size_t>(components), 0.0f);
  if (accessor.bufferView < 0) return out;  // all zeros per the specification
  if (static_cast<std::size_t>(accessor.bufferView) >= model.bufferViews.size()) {
    return Error::invalidInput("bufferView index out of range").inFile(path).atField(field);
  }
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
    return Error::invalidInput("buffer index out of range").inFile(path).atField(field);
  }
  const std::vector<unsigned char>& buffer = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  const std::size_t element = size * static_cast<std::size_t>(components);
  const std::size_t stride = view.byteStride ? view.byteStride : element;
  const std::size_t begin = view.byteOffset + accessor.byteOffset;
  if (accessor.count > 0 &&
      (begin + (accessor.count - 1) * stride + element > view.byteOffset + view.byteLength ||
       view.byteOffset + view.byteLength > buffer.size())) {
    return Error::invalidInput("accessor reads past the end of its buffer").inFile(path).atField(field);
  }
  for (std::size_t i = 0; i < accessor.count; ++i) {
    const unsigned char* src = buffer.data() + begin + i * stride;
    for (int k = 0; k < components; ++k) {
      float value = 0.0f;
      const unsigned char* p = src + static_cast<std::size_t>(k) * size;
      switch (accessor.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: std::memcpy(&value, p, 4); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: value = static_cast<float>(*p) / 255.0f; break;
        case TINYGLTF_COMPONENT_TYPE_BYTE: value = std::max(static_cast<float>(static_cast<std::int8_t>(*p)) / 127.0f, -1.0f); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { std::uint16_t s; std::memcpy(&s, p, 2); value = static_cast<float>(s) / 65535.0f; break; }
        default: { std::int16_t s; std::memcpy(&s, p, 2); value = std::max(static_cast<float>(s) / 32767.0f, -1.0f); break; }
      }
      out[i * static_cast<std::size_t>(components) + static_cast<std::size_t>(k)] = value;
    }
  }
  return out;
}

Expected<std::vector<std::uint32_t>> readIndices(const tinygltf::Model& model, int index, const Path& path,
                                                 const std::string& field) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
    return Error::invalidInput("accessor index out of range").inFile(path).atField(field);
  }
  const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(index)];
  if (accessor.sparse.isSparse) return Error::unsupported("sparse accessors are not supported").inFile(path).atField(field);
  if (accessor.type != TINYGLTF_TYPE_SCALAR) return Error::invalidInput("indices must be scalars").inFile(path).atField(field);
  std::size_t size = 0;
  switch (accessor.componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: size = 1; break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: size = 2; break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: size = 4; break;
    default: return Error::invalidInput("indices must be unsigned integers").inFile(path).atField(field);
  }
  if (accessor.bufferView < 0 || static_cast<std::size_t>(accessor.bufferView) >= model.bufferViews.size()) {
    return Error::invalidInput("indices need a valid bufferView").inFile(path).atField(field);
  }
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
    return Error::invalidInput("buffer index out of range").inFile(path).atField(field);
  }
  const std::vector<unsigned char>& buffer = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  const std::size_t stride = view.byteStride ? view.byteStride : size;
  const std::size_t begin = view.byteOffset + accessor.byteOffset;
  if (accessor.count > 0 && (begin + (accessor.count - 1) * stride + size > view.byteOffset + view.byteLength ||
                             view.byteOffset + view.byteLength > buffer.size())) {
    return Error::invalidInput("accessor reads past the end of its buffer").inFile(path).atField(field);
  }
  std::vector<std::uint32_t> out(accessor.count);
  for (std::size_t i = 0; i < accessor.count; ++i) {
    const unsigned char* p = buffer.data() + begin + i * stride;
    if (size == 1) out[i] = *p;
    else if (size == 2) { std::uint16_t s; std::memcpy(&s, p, 2); out[i] = s; }
    else std::memcpy(&out[i], p, 4);
  }
  return out;
}

Mat4f nodeTransform(const tinygltf::Node& node) {
  Mat4f m = Mat4f::Identity();
  if (node.matrix.size() == 16) {
    for (int i = 0; i < 16; ++i) m(i % 4, i / 4) = static_cast<float>(node.matrix[static_cast<std::size_t>(i)]);
    return m;
  }
  Affine3f a = Affine3f::Identity();
  if (node.translation.size() == 3) {
    a.translate(Vec3f(static_cast<float>(node.translation[0]), static_cast<float>(node.translation[1]),
                      static_cast<float>(node.translation[2])));
  }
  if (node.rotation.size() == 4) {
    a.rotate(Quatf(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                   static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2])).normalized());
  }
  if (node.scale.size() == 3) {
    a.scale(Vec3f(static_cast<float>(node.scale[0]), static_cast<float>(node.scale[1]), static_cast<float>(node.scale[2])));
  }
  return a.matrix();
}

struct KeyHash {
  std::size_t operator()(const std::array<std::uint32_t, 4>& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint32_t x : k) h = (h ^ x) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

std::uint32_t bits(float x) { return std::bit_cast<std::uint32_t>(x == 0.0f ? 0.0f : x); }

class Merger {
 public:
  Merger(const tinygltf::Model& model, const Path& path) : model_(model), path_(path) {
    // glTF material i is Mesh material i (unused ones included), so indices survive a round trip.
    for (std::size_t m = 0; m < model.materials.size(); ++m) {
      mesh_.materials.push_back(model.materials[m].name.empty() ? "material" + std::to_string(m)
                                                                : model.materials[m].name);
    }
  }

  Status addNode(int index, const Mat4f& parent, int depth) {
    if (index < 0 || static_cast<std::size_t>(index) >= model_.nodes.size()) {
      return Error::invalidInput("node index out of range").inFile(path_).atField("nodes");
    }
    if (depth > 64) return Error::invalidInput("node hierarchy deeper than 64 (a cycle?)").inFile(path_).atField("nodes");
    const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(index)];
    const Mat4f world = parent * nodeTransform(node);
    if (node.mesh >= 0) {
      if (static_cast<std::size_t>(node.mesh) >= model_.meshes.size()) {
        return Error::invalidInput("mesh index out of range").inFile(path_).atField("nodes[" + std::to_string(index) + "].mesh");
      }
      IRA_TRY(addMesh(node.mesh, world));
    }
    for (int child : node.children) IRA_TRY(addNode(child, world, depth + 1));
    return {};
  }

  Mesh take() { return std::move(mesh_); }

 private:
  Status addMesh(int meshIndex, const Mat4f& world) {
    const tinygltf::Mesh& gltfMesh = model_.meshes[static_cast<std::size_t>(meshIndex)];
    const Mat3f normalMatrix = world.topLeftCorner<3, 3>().inverse().transpose();
    for (std::size_t p = 0; p < gltfMesh.primitives.size(); ++p) {
      const tinygltf::Primitive& primitive = gltfMesh.primitives[p];
      const std::string field = "meshes[" + std::to_string(meshIndex) + "].primitives[" + std::to_string(p) + "]";
      if (primitive.mode != TINYGLTF_MODE_TRIANGLES && primitive.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
          primitive.mode != TINYGLTF_MODE_TRIANGLE_FAN && primitive.mode != -1) {
        continue;  // points and lines
      }
      auto position = primitive.attributes.find("POSITION");
      if (position == primitive.attributes.end()) return Error::invalidInput("primitive has no POSITION").inFile(path_).atField(field);
      IRA_TRY_ASSIGN(const std::vector<float> positions, readFloats(model_, position->second, 3, path_, field + ".POSITION"));
      const std::size_t count = positions.size() / 3;
      std::vector<float> uvs, normals, ids;
      if (auto it = primitive.attributes.find("TEXCOORD_0"); it != primitive.attributes.end()) {
        IRA_TRY_ASSIGN(uvs, readFloats(model_, it->second, 2, path_, field + ".TEXCOORD_0"));
      }
      if (auto it = primitive.attributes.find("NORMAL"); it != primitive.attributes.end()) {
        IRA_TRY_ASSIGN(normals, readFloats(model_, it->second, 3, path_, field + ".NORMAL"));
      }
      if (auto it = primitive.attributes.find("_IRA_VERTEX"); it != primitive.attributes.end()) {
        IRA_TRY_ASSIGN(ids, readFloats(model_, it->second, 1, path_, field + "._IRA_VERTEX"));
      }
      if ((!uvs.empty() && uvs.size() / 2 != count) || (!normals.empty() && normals.size() / 3 != count) ||
          (!ids.empty() && ids.size() != count)) {
        return Error::invalidInput("attribute counts differ from POSITION's").inFile(path_).atField(field);
      }
      std::vector<std::uint32_t> indices;
      if (primitive.indices >= 0) {
        IRA_TRY_ASSIGN(indices, readIndices(model_, primitive.indices, path_, field + ".indices"));
      } else {
        indices.resize(count);
        for (std::size_t i = 0; i < count; ++i) indices[i] = static_cast<std::uint32_t>(i);
      }
      for (std::uint32_t i : indices) {
        if (i >= count) return Error::invalidInput("index " + std::to_string(i) + " out of range").inFile(path_).atField(field + ".indices");
      }
      // Welded per-vertex indices.
      std::vector<std::uint32_t> pos(count), uv(uvs.empty() ? 0 : count), nrm(normals.empty() ? 0 : count);
      for (std::size_t v = 0; v < count; ++v) {
        const Vec4f h = world * Vec4f(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2], 1.0f);
        const Vec3f x = h.head<3>();
        const std::uint32_t id = ids.empty() ? kNoIndex : static_cast<std::uint32_t>(ids[v]);
        const std::array<std::uint32_t, 4> key{bits(x.x()), bits(x.y()), bits(x.z()), id};
        auto [it, inserted] = positionLookup_.try_emplace(key, static_cast<std::uint32_t>(mesh_.positions.size()));
        if (inserted) mesh_.positions.push_back(x);
        pos[v] = it->second;
        if (!uv.empty()) {
          const Vec2f t(uvs[2 * v], 1.0f - uvs[2 * v + 1]);
          auto [u, added] = uvLookup_.try_emplace(std::array<std::uint32_t, 4>{bits(t.x()), bits(t.y()), 0, 0},
                                                  static_cast<std::uint32_t>(mesh_.uvs.size()));
          if (added) mesh_.uvs.push_back(t);
          uv[v] = u->second;
        }
        if (!nrm.empty()) {
          Vec3f n = normalMatrix * Vec3f(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]);
          if (n.norm() > 0.0f) n.normalize();
          auto [u, added] = normalLookup_.try_emplace(std::array<std::uint32_t, 4>{bits(n.x()), bits(n.y()), bits(n.z()), 0},
                                                      static_cast<std::uint32_t>(mesh_.normals.size()));
          if (added) mesh_.normals.push_back(n);
          nrm[v] = u->second;
        }
      }
      std::uint32_t material = kNoIndex;
      if (primitive.material >= 0) {
        if (static_cast<std::size_t>(primitive.material) >= model_.materials.size()) {
          return Error::invalidInput("material index out of range").inFile(path_).atField(field + ".material");
        }
        material = static_cast<std::uint32_t>(primitive.material);
      }
      const bool mirrored = world.topLeftCorner<3, 3>().determinant() < 0.0f;
      auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        if (mirrored) std::swap(b, c);
        std::vector<std::uint32_t> p3{pos[a], pos[b], pos[c]}, t3, n3;
        if (!uv.empty()) t3 = {uv[a], uv[b], uv[c]};
        if (!nrm.empty()) n3 = {nrm[a], nrm[b], nrm[c]};
        mesh_.addFace(p3, t3, n3, material);
      };
      const int mode = primitive.mode == -1 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
      if (mode == TINYGLTF_MODE_TRIANGLES) {
        for (std::size_t t = 0; t + 2 < indices.size(); t += 3) emit(indices[t], indices[t + 1], indices[t + 2]);
      } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (std::size_t t = 0; t + 2 < indices.size(); ++t) {
          if (t % 2 == 0) emit(indices[t], indices[t + 1], indices[t + 2]);
          else emit(indices[t + 1], indices[t], indices[t + 2]);
        }
      } else {
        for (std::size_t t = 1; t + 1 < indices.size(); ++t) emit(indices[0], indices[t], indices[t + 1]);
      }
    }
    return {};
  }

  const tinygltf::Model& model_;
  const Path& path_;
  Mesh mesh_;
  std::unordered_map<std::array<std::uint32_t, 4>, std::uint32_t, KeyHash> positionLookup_, uvLookup_, normalLookup_;
};

}  // namespace

Expected<Mesh> readGltf(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return Error::notFound("no such glTF file").inFile(path);
  std::ifstream probe(path, std::ios::binary);
  char magic[4] = {};
  probe.read(magic, 4);
  const bool binary = probe.gcount() == 4 && std::memcmp(magic, "glTF", 4) == 0;
  probe.close();

  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skipImage, nullptr);
  tinygltf::Model model;
  std::string error, warning;
  const bool loaded = binary ? loader.LoadBinaryFromFile(&model, &error, &warning, path.string())
                             : loader.LoadASCIIFromFile(&model, &error, &warning, path.string());
  if (!loaded) {
    return Error::invalidInput("not a readable glTF 2.0 file: " + (error.empty() ? warning : error)).inFile(path);
  }
  Merger merger(model, path);
  std::vector<int> roots;
  if (!model.scenes.empty()) {
    const std::size_t scene = model.defaultScene >= 0 && static_cast<std::size_t>(model.defaultScene) < model.scenes.size()
                                  ? static_cast<std::size_t>(model.defaultScene) : 0;
    roots = model.scenes[scene].nodes;
  } else {
    std::vector<bool> isChild(model.nodes.size(), false);
    for (const tinygltf::Node& node : model.nodes) {
      for (int child : node.children) {
        if (child >= 0 && static_cast<std::size_t>(child) < isChild.size()) isChild[static_cast<std::size_t>(child)] = true;
      }
    }
    for (std::size_t n = 0; n < model.nodes.size(); ++n) {
      if (!isChild[n]) roots.push_back(static_cast<int>(n));
    }
  }
  for (int root : roots) IRA_TRY(merger.addNode(root, Mat4f::Identity(), 0));
  Mesh mesh = merger.take();
  if (mesh.faceCount() == 0) return Error::invalidInput("glTF file holds no triangles").inFile(path);
  return mesh;
}

}  // namespace ira::mesh

// glTF morph-target animation: written by Ira, read back by tinygltf (an independent reader), and
// every number compared with the input.
#include "ira/face/morph_animation_gltf.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cstring>

#include "test_data.h"

namespace ira::face {
namespace {

// A 3 x 3 vertex grid of 4 quads with UVs cut along x = 1 (a seam), so some positions split.
mesh::Mesh seamGrid() {
  mesh::Mesh m;
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) m.positions.emplace_back(static_cast<float>(i), static_cast<float>(j), 0.0f);
  }
  // UVs: left half 0..8 as (i/4, j/2), right half again with an offset (seam at i = 1).
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 2; ++i) m.uvs.emplace_back(0.25f * static_cast<float>(i), 0.5f * static_cast<float>(j));
  }
  for (int j = 0; j < 3; ++j) {
    for (int i = 1; i < 3; ++i) m.uvs.emplace_back(0.5f + 0.25f * static_cast<float>(i), 0.5f * static_cast<float>(j));
  }
  auto left = [](int i, int j) { return static_cast<std::uint32_t>(j * 2 + i); };
  auto right = [](int i, int j) { return static_cast<std::uint32_t>(6 + j * 2 + (i - 1)); };
  auto p = [](int i, int j) { return static_cast<std::uint32_t>(j * 3 + i); };
  for (int j = 0; j < 2; ++j) {
    m.addFace({p(0, j), p(1, j), p(1, j + 1), p(0, j + 1)}, {left(0, j), left(1, j), left(1, j + 1), left(0, j + 1)});
    m.addFace({p(1, j), p(2, j), p(2, j + 1), p(1, j + 1)},
              {right(1, j), right(2, j), right(2, j + 1), right(1, j + 1)});
  }
  return m;
}

struct Loaded {
  tinygltf::Model model;
  bool ok = false;
  std::string error;
};

Loaded load(const std::filesystem::path& path) {
  Loaded out;
  tinygltf::TinyGLTF loader;
  std::string warning;
  if (path.extension() == ".glb") {
    out.ok = loader.LoadBinaryFromFile(&out.model, &out.error, &warning, path.string());
  } else {
    out.ok = loader.LoadASCIIFromFile(&out.model, &out.error, &warning, path.string());
  }
  return out;
}

std::vector<float> floats(const tinygltf::Model& model, int accessorIndex) {
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(accessorIndex)];
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
  const tinygltf::Buffer& buffer = model.buffers[static_cast<std::size_t>(view.buffer)];
  const std::size_t stride = view.byteStride ? view.byteStride : sizeof(float) * static_cast<std::size_t>(components);
  std::vector<float> out(a.count * static_cast<std::size_t>(components));
  for (std::size_t i = 0; i < a.count; ++i) {
    std::memcpy(&out[i * static_cast<std::size_t>(components)], &buffer.data[view.byteOffset + a.byteOffset + i * stride],
                sizeof(float) * static_cast<std::size_t>(components));
  }
  return out;
}

struct Example {
  mesh::Mesh base = seamGrid();
  MorphAnimation animation;
};

// Targets: "up" moves vertex 4 by (0, 0, 1); "zero" has no offsets (skipped); "side" moves the
// seam column x = 1 by (0.5, 0, 0) (given as a SparseDelta). 5 frames at 24 fps.
std::unique_ptr<Example> makeExample() {
  auto e = std::make_unique<Example>();
  MorphAnimation& a = e->animation;
  a.base = &e->base;
  a.fps = 24.0;
  std::vector<Vec3f> up(9, Vec3f::Zero());
  up[4] = Vec3f(0, 0, 1);
  a.targetNames = {"up", "zero"};
  a.targetDeltas = {up, std::vector<Vec3f>(9, Vec3f::Zero())};
  SparseDelta side;
  side.vertices = {1, 4, 7};
  side.offsets = {Vec3f(0.5f, 0, 0), Vec3f(0.5f, 0, 0), Vec3f(0.5f, 0, 0)};
  a.addTarget("side", side);
  a.weights.resize(5, 3);
  for (int k = 0; k < 5; ++k) a.weights.row(k) << 0.25f * static_cast<float>(k), 0.3f, 1.0f - 0.1f * static_cast<float>(k);
  for (int k = 0; k < 5; ++k) {
    Affine3f t = Affine3f::Identity();
    t.rotate(Eigen::AngleAxisf(0.1f * static_cast<float>(k), Vec3f::UnitY()));
    t.pretranslate(Vec3f(0, 0, static_cast<float>(k)));
    a.nodeTransforms.push_back(t);
  }
  return e;
}

void checkFile(const std::filesystem::path& path) {
  const auto e = makeExample();
  const MorphAnimation& a = e->animation;
  ASSERT_TRUE(writeMorphAnimationGltf(path, a).ok());
  const Loaded f = load(path);
  ASSERT_TRUE(f.ok) << f.error;
  const tinygltf::Model& m = f.model;
  ASSERT_EQ(m.meshes.size(), 1u);
  ASSERT_EQ(m.meshes[0].primitives.size(), 1u);
  const tinygltf::Primitive& prim = m.meshes[0].primitives[0];

  // Seam split: 9 positions, 3 of them (x = 1) on the seam -> 12 glTF vertices.
  const tinygltf::Accessor& position = m.accessors[static_cast<std::size_t>(prim.attributes.at("POSITION"))];
  EXPECT_EQ(position.count, 12u);
  ASSERT_EQ(position.minValues.size(), 3u);
  EXPECT_EQ(m.accessors[static_cast<std::size_t>(prim.indices)].count, 8u * 3u);
  ASSERT_TRUE(prim.attributes.count("TEXCOORD_0"));
  ASSERT_TRUE(prim.attributes.count("NORMAL"));
  const std::vector<float> pos = floats(m, prim.attributes.at("POSITION"));
  const std::vector<float> uv = floats(m, prim.attributes.at("TEXCOORD_0"));

  // Two targets kept ("zero" skipped), named in mesh.extras.targetNames, default weights 0.
  ASSERT_EQ(prim.targets.size(), 2u);
  const tinygltf::Value& names = m.meshes[0].extras.Get("targetNames");
  ASSERT_TRUE(names.IsArray());
  ASSERT_EQ(names.ArrayLen(), 2u);
  EXPECT_EQ(names.Get(0).Get<std::string>(), "up");
  EXPECT_EQ(names.Get(1).Get<std::string>(), "side");
  EXPECT_EQ(m.meshes[0].weights, (std::vector<double>{0.0, 0.0}));

  // Base positions and per-vertex deltas: each glTF vertex is one source position (found by
  // value), and its delta equals that position's input delta.
  const std::vector<float> up = floats(m, prim.targets[0].at("POSITION"));
  const std::vector<float> side = floats(m, prim.targets[1].at("POSITION"));
  ASSERT_EQ(up.size(), 36u);
  std::size_t seamCopies = 0;
  for (std::size_t w = 0; w < 12; ++w) {
    const Vec3f p(pos[3 * w], pos[3 * w + 1], pos[3 * w + 2]);
    std::size_t source = 99;
    for (std::size_t v = 0; v < 9; ++v) {
      if (e->base.positions[v] == p) source = v;
    }
    ASSERT_LT(source, 9u) << "glTF vertex " << w << " is no base position";
    seamCopies += source % 3 == 1 ? 1 : 0;
    EXPECT_EQ(Vec3f(up[3 * w], up[3 * w + 1], up[3 * w + 2]), a.targetDeltas[0][source]) << w;
    EXPECT_EQ(Vec3f(side[3 * w], side[3 * w + 1], side[3 * w + 2]), a.targetDeltas[2][source]) << w;
    EXPECT_GE(uv[2 * w], 0.0f);
    EXPECT_LE(uv[2 * w], 1.0f);
  }
  EXPECT_EQ(seamCopies, 6u);  // the 3 seam positions appear twice each

  // The animation: times k / fps; weights = #frames x #kept, in order (up, side).
  ASSERT_EQ(m.animations.size(), 1u);
  const tinygltf::Animation& anim = m.animations[0];
  ASSERT_EQ(anim.channels.size(), 3u);
  const tinygltf::AnimationChannel* weightsChannel = nullptr;
  const tinygltf::AnimationChannel* rotationChannel = nullptr;
  const tinygltf::AnimationChannel* translationChannel = nullptr;
  for (const auto& c : anim.channels) {
    EXPECT_EQ(c.target_node, 0);
    if (c.target_path == "weights") weightsChannel = &c;
    if (c.target_path == "rotation") rotationChannel = &c;
    if (c.target_path == "translation") translationChannel = &c;
  }
  ASSERT_TRUE(weightsChannel && rotationChannel && translationChannel);
  const tinygltf::AnimationSampler& ws = anim.samplers[static_cast<std::size_t>(weightsChannel->sampler)];
  EXPECT_EQ(ws.interpolation, "LINEAR");
  const std::vector<float> times = floats(m, ws.input);
  ASSERT_EQ(times.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_FLOAT_EQ(times[k], static_cast<float>(k) / 24.0f);
  EXPECT_DOUBLE_EQ(m.accessors[static_cast<std::size_t>(ws.input)].maxValues.at(0), static_cast<float>(4.0 / 24.0));
  const std::vector<float> w = floats(m, ws.output);
  ASSERT_EQ(w.size(), 5u * 2u);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(w[2 * static_cast<std::size_t>(k)], a.weights(k, 0));
    EXPECT_EQ(w[2 * static_cast<std::size_t>(k) + 1], a.weights(k, 2));
  }
  const std::vector<float> rot = floats(m, anim.samplers[static_cast<std::size_t>(rotationChannel->sampler)].output);
  const std::vector<float> tr = floats(m, anim.samplers[static_cast<std::size_t>(translationChannel->sampler)].output);
  ASSERT_EQ(rot.size(), 20u);
  ASSERT_EQ(tr.size(), 15u);
  for (std::size_t k = 0; k < 5; ++k) {
    const Quatf q(rot[4 * k + 3], rot[4 * k], rot[4 * k + 1], rot[4 * k + 2]);
    EXPECT_NEAR(q.angularDistance(Quatf(a.nodeTransforms[k].rotation())), 0.0f, 1e-5f);
    EXPECT_NEAR(tr[3 * k + 2], static_cast<float>(k), 1e-6f);
  }
}

TEST(MorphAnimationGltf, GlbRoundTripsThroughTinygltf) { checkFile(test::scratchDir() / "anim.glb"); }

TEST(MorphAnimationGltf, GltfRoundTripsThroughTinygltf) { checkFile(test::scratchDir() / "anim.gltf"); }

TEST(MorphAnimationGltf, UnusedTargetsDroppedOnlyWhenAsked) {
  auto e = makeExample();
  e->animation.weights.col(2).setZero();  // "side" never used
  const std::filesystem::path path = test::scratchDir() / "unused.glb";
  ASSERT_TRUE(writeMorphAnimationGltf(path, e->animation).ok());
  EXPECT_EQ(load(path).model.meshes.at(0).primitives.at(0).targets.size(), 1u);
  MorphGltfOptions keep;
  keep.dropUnusedTargets = false;
  ASSERT_TRUE(writeMorphAnimationGltf(path, e->animation, keep).ok());
  EXPECT_EQ(load(path).model.meshes.at(0).primitives.at(0).targets.size(), 2u);
}

TEST(MorphAnimationGltf, InvalidInputIsAnErrorAndWritesNothing) {
  const std::filesystem::path dir = test::scratchDir();
  auto expectRejected = [&](const MorphAnimation& a, const std::string& field, const std::string& name) {
    const std::filesystem::path path = dir / name;
    const Status s = writeMorphAnimationGltf(path, a);
    ASSERT_FALSE(s.ok()) << name;
    EXPECT_EQ(s.error().field(), field) << s.error().message();
    EXPECT_NE(s.error().message().find(name), std::string::npos) << s.error().message();
    EXPECT_FALSE(std::filesystem::exists(path)) << name;
  };
  {
    auto e = makeExample();
    e->animation.weights.conservativeResize(Eigen::NoChange, 2);  // 2 columns for 3 targets
    expectRejected(e->animation, "weights", "columns.glb");
  }
  {
    auto e = makeExample();
    e->animation.targetDeltas[1].pop_back();
    expectRejected(e->animation, "targetDeltas[1]", "delta.glb");
  }
  {
    auto e = makeExample();
    e->animation.nodeTransforms.pop_back();
    expectRejected(e->animation, "nodeTransforms", "transforms.gltf");
  }
  {
    auto e = makeExample();
    e->animation.fps = 0.0;
    expectRejected(e->animation, "fps", "fps.glb");
  }
  {
    auto e = makeExample();
    e->animation.base = nullptr;
    expectRejected(e->animation, "base", "base.glb");
  }
  auto e = makeExample();
  const Status s = writeMorphAnimationGltf(dir / "anim.fbx", e->animation);
  EXPECT_FALSE(s.ok());
  EXPECT_FALSE(std::filesystem::exists(dir / "anim.fbx"));
}

}  // namespace
}  // namespace ira::face

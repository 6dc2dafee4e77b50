// Loads the real ICT-FaceKit (../shared/data/ict-facekit) and checks it against its README.
#include "ira/face/ict_facekit.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "ict_kit.h"
#include "test_data.h"

namespace ira::face {
namespace {

namespace fs = std::filesystem;

TEST(IctFaceKitData, CountsNamesAndParts) {
  const FaceModel& m = ictKit();
  EXPECT_EQ(m.vertexCount(), 26719u);
  EXPECT_EQ(m.neutral.faceCount(), 26384u);
  ASSERT_EQ(m.expressionNames.size(), 57u);
  ASSERT_EQ(m.expressions.size(), 57u);
  EXPECT_EQ(m.expressionNames.front(), "browDown_L");
  for (const char* name : {"browInnerUp_L", "jawOpen", "noseSneer_R", "PupilDilate_L", "PupilDilate_R",
                           "cheekRaiser_L", "cheekRaiser_R", "eyeBlink_L"})
    EXPECT_GE(m.expressionIndex(name), 0) << name;
  ASSERT_EQ(m.identities.size(), 10u);
  EXPECT_EQ(m.identityNames.front(), "identity000");
  EXPECT_EQ(m.identityNames.back(), "identity009");
  for (std::size_t j = 0; j < m.expressions.size(); ++j) {
    EXPECT_FALSE(m.expressions[j].empty()) << m.expressionNames[j];
    EXPECT_LT(m.expressions[j].size(), m.vertexCount()) << m.expressionNames[j] << " should be sparse";
  }
  for (const auto& d : m.identities) EXPECT_GT(d.size(), 1000u);

  // README table (inclusive ranges there, half-open here).
  struct Row { const char* name; std::uint32_t v0, v1, f0, f1; };
  for (const Row& r : {Row{"Face", 0, 9408, 0, 9229}, Row{"Head and Neck", 9409, 11247, 9230, 11143},
                       Row{"Teeth", 17039, 21450, 17006, 21495}, Row{"Eyeball left", 21451, 23020, 21496, 23093},
                       Row{"Eyeball right", 23021, 24590, 23094, 24691},
                       Row{"Eyelashes right", 26035, 26718, 25844, 26383},
                       Row{"Sclera left", 21451, 22220, 21496, 22295}, Row{"Iris right", 23791, 24590, 23894, 24691}}) {
    const GeometryPart* p = m.part(r.name);
    ASSERT_NE(p, nullptr) << r.name;
    EXPECT_EQ(p->vertexBegin, r.v0) << r.name;
    EXPECT_EQ(p->vertexEnd, r.v1 + 1) << r.name;
    EXPECT_EQ(p->faceBegin, r.f0) << r.name;
    EXPECT_EQ(p->faceEnd, r.f1 + 1) << r.name;
  }
  // Faces of each part are built on that part's vertices. Seam faces of "Head and Neck" (202),
  // "Mouth socket" (74) and the eye sockets (42 each) also reach into the neighbouring part.
  for (const GeometryPart& p : m.parts) {
    std::size_t seam = 0;
    for (std::uint32_t f = p.faceBegin; f < p.faceEnd; ++f) {
      std::size_t inside = 0;
      for (std::uint32_t c = m.neutral.faceStart[f]; c < m.neutral.faceStart[f + 1]; ++c)
        inside += p.containsVertex(m.neutral.cornerPosition[c]) ? 1 : 0;
      ASSERT_GT(inside, 0u) << p.name << " face " << f;
      seam += inside < m.neutral.faceSize(f) ? 1 : 0;
    }
    EXPECT_LT(seam, p.faceCount() / 8 + 1) << p.name;
    if (p.name == "Face" || p.name == "Teeth" || p.name.starts_with("Eyeball")) {
      EXPECT_EQ(seam, 0u) << p.name;
    }
  }
  // The eyeballs are mirror images across x = 0, left at +x.
  EXPECT_GT(m.neutral.positions[21451].x(), 2.0f);
  EXPECT_NEAR(m.neutral.positions[21451].x(), -m.neutral.positions[23021].x(), 1e-4f);
}

TEST(IctFaceKitData, LandmarksAndRigidVertices) {
  const FaceModel& m = ictKit();
  ASSERT_EQ(m.landmarks68.size(), 68u);
  EXPECT_EQ(m.landmarks68[0], 1225u);
  EXPECT_EQ(m.landmarks68[67], 5966u);
  for (std::uint32_t v : m.landmarks68) EXPECT_LT(v, m.part("Face")->vertexEnd);
  EXPECT_EQ(m.rigidVertices.size(), 1487u);
  EXPECT_EQ(m.rigidLandmarkIndices, (std::vector<std::uint32_t>{0, 36, 39, 42, 45, 16, 28, 31, 35}));
  // Rigid vertices barely move under jawOpen (they ride on the skull).
  const SparseDelta& jaw = m.expressions[static_cast<std::size_t>(m.expressionIndex("jawOpen"))];
  std::vector<float> moved(m.vertexCount(), 0.0f);
  for (std::size_t k = 0; k < jaw.size(); ++k) moved[jaw.vertices[k]] = jaw.offsets[k].norm();
  // The list holds 4 face vertices (876, 969, 2191, 2192) that do move with the jaw (~2.8 cm);
  // all others move less than 2.5 mm while the chin moves over a centimetre.
  float maxAll = 0.0f;
  for (float d : moved) maxAll = std::max(maxAll, d);
  std::size_t still = 0;
  for (std::uint32_t v : m.rigidVertices) still += moved[v] < 0.25f ? 1 : 0;
  EXPECT_GT(maxAll, 1.0f);
  EXPECT_GE(still + 4, m.rigidVertices.size());
}

// A copy of the neutral and the JSON plus one expression, for the corrupted-kit tests.
fs::path smallKit(const fs::path& scratch) {
  const fs::path src = test::dataPath("ict-facekit/FaceXModel");
  const fs::path dst = scratch / "FaceXModel";
  fs::create_directories(dst);
  fs::copy_file(src / "generic_neutral_mesh.obj", dst / "generic_neutral_mesh.obj");
  std::ofstream(dst / "vertex_indices.json") << R"({"expressions": ["browDown_L", "jawOpen"]})";
  return dst;
}

TEST(IctFaceKitData, ShapeWithWrongVertexCountNamesTheFile) {
  const fs::path dir = smallKit(test::scratchDir());
  fs::copy_file(test::dataPath("ict-facekit/FaceXModel/jawOpen.obj"), dir / "jawOpen.obj");
  // browDown_L.obj with its last vertex line removed.
  std::ifstream in(test::dataPath("ict-facekit/FaceXModel/browDown_L.obj"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::size_t last = lines.size();
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].rfind("v ", 0) == 0) last = i;
  ASSERT_LT(last, lines.size());
  lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(last));
  std::ofstream out(dir / "browDown_L.obj");
  // Faces that used the removed (last) vertex would be out of range; keep only the vertices.
  for (const std::string& line : lines)
    if (line.rfind("f ", 0) != 0) out << line << '\n';
  out.close();

  const auto result = loadIctFaceKit(dir.parent_path(), {.identities = false});
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code(), ErrorCode::kInvalidInput);
  EXPECT_NE(result.error().message().find("browDown_L.obj: has 26718 vertices, expected 26719 like "
                                          "generic_neutral_mesh.obj"),
            std::string::npos)
      << result.error().message();
}

TEST(IctFaceKitData, MissingShapeIsNotFoundNamingIt) {
  const fs::path dir = smallKit(test::scratchDir());
  fs::copy_file(test::dataPath("ict-facekit/FaceXModel/browDown_L.obj"), dir / "browDown_L.obj");
  const auto result = loadIctFaceKit(dir.parent_path());
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code(), ErrorCode::kNotFound);
  EXPECT_NE(result.error().message().find("jawOpen.obj"), std::string::npos) << result.error().message();

  // With the file back the small kit loads: 2 expressions, no identities.
  fs::copy_file(test::dataPath("ict-facekit/FaceXModel/jawOpen.obj"), dir / "jawOpen.obj");
  const auto ok = loadIctFaceKit(dir.parent_path());
  ASSERT_TRUE(ok.ok()) << ok.error().message();
  EXPECT_EQ(ok->expressionNames, (std::vector<std::string>{"browDown_L", "jawOpen"}));
  EXPECT_TRUE(ok->identities.empty());
}

}  // namespace
}  // namespace ira::face

#include "scene_ambient_sss.h"

#include <cstdio>
#include <fstream>
#include <string>

#include "ira/bake/sh_transmittance.h"
#include "ira/core/log.h"

namespace ira::cli {

Expected<std::vector<std::array<float, 4>>> readShTransmittanceCsv(
    const std::filesystem::path& path, std::size_t expectedRows) {
  std::ifstream in(path);
  if (!in) return Error::notFound("cannot open the SH4 transmittance file").inFile(path);
  std::string line;
  if (!std::getline(in, line) || line.rfind("vertex,sh0,sh1,sh2,sh3", 0) != 0) {
    return Error::invalidInput("expected the header 'vertex,sh0,sh1,sh2,sh3' (ira bake sh4)")
        .inFile(path)
        .atLine(1);
  }
  std::vector<std::array<float, 4>> out;
  int lineNumber = 1;
  while (std::getline(in, line)) {
    ++lineNumber;
    if (line.empty()) continue;
    unsigned long vertex = 0;
    std::array<float, 4> c{};
    if (std::sscanf(line.c_str(), "%lu,%f,%f,%f,%f", &vertex, &c[0], &c[1], &c[2], &c[3]) != 5 ||
        vertex != out.size()) {
      return Error::invalidInput("expected 'vertex,sh0,sh1,sh2,sh3' with vertex " +
                                 std::to_string(out.size()))
          .inFile(path)
          .atLine(lineNumber);
    }
    out.push_back(c);
  }
  if (out.size() != expectedRows) {
    return Error::invalidInput(std::to_string(out.size()) + " rows for a mesh of " +
                               std::to_string(expectedRows) + " vertices")
        .inFile(path);
  }
  return out;
}

Expected<std::vector<std::array<float, 4>>> sceneShTransmittance(
    const render::SceneMaterial& material, const mesh::Mesh& mesh) {
  if (!material.shTransmittanceFile.empty()) {
    return readShTransmittanceCsv(material.shTransmittanceFile, mesh.vertexCount());
  }
  if (!material.bakeShTransmittance) return std::vector<std::array<float, 4>>{};
  bake::ShTransmittanceParams params;
  params.directionCount = 128;
  const bake::ShTransmittanceResult r = bake::vertexShTransmittance(mesh, params);
  logInfo("baked SH4 transmittance of {} vertices ({} directions) in {:.2f} s for material '{}'",
          mesh.vertexCount(), params.directionCount, r.seconds, material.name);
  return r.coefficients;
}

}  // namespace ira::cli

// Demo step 2: a game-resolution mesh (~4k vertices, DESIGN.md section 1) simplified from the
// face mesh with meshoptimizer, keeping UV seams and the eye and mouth openings.

#include "demo_format.h"
#include "demo_steps.h"
#include "ira/image/image_io.h"
#include "ira/mesh/gltf_io.h"
#include "ira/mesh/normals.h"
#include "ira/mesh/obj_io.h"
#include "ira/mesh/simplify.h"
#include "preview_render.h"

namespace ira::cli {

Status runGameMeshStep(const DemoContext& context, DemoStepRecord& record) {
  // The face step wrote the mesh it used; the game mesh starts from the same one.
  const std::string faceObj = demoSteps().front().id + "/neutral.obj";
  IRA_TRY_ASSIGN(mesh::Mesh face, mesh::readObj(context.out / faceObj));

  mesh::SimplifyParams params;
  params.targetVertexCount = context.full ? 8000 : 4000;
  const mesh::SimplifyResult result = mesh::simplify(face, params);

  const std::string dir = record.id + "/";
  IRA_TRY(mesh::writeObj(context.out / (dir + "game.obj"), result.mesh));
  IRA_TRY(mesh::writeGltf(context.out / (dir + "game.glb"), result.mesh));

  const std::vector<Vec3f> normals = mesh::vertexNormals(result.mesh);
  for (float yaw : {0.0f, 35.0f}) {
    PreviewOptions options;
    options.width = options.height = context.previewSize();
    options.yawDegrees = yaw;
    const std::string file = dir + "preview_" + std::to_string(int(yaw)) + ".png";
    IRA_TRY(image::saveImage(context.out / file, renderPreview(result.mesh, normals, options)));
    record.images.emplace_back(file, "Game mesh, " + withThousands(result.vertexCount) + " vertices (yaw " +
                                         std::to_string(int(yaw)) + " deg)");
  }
  record.summary = "Simplified the face mesh from " + withThousands(face.vertexCount()) + " to " +
                   withThousands(result.vertexCount) +
                   " vertices with meshoptimizer's quadric collapse on the seam-split mesh, borders locked, so "
                   "UV seams and the eye and mouth openings survive. This is the mesh the game rig will skin.";
  record.numbers = {
      {"vertices", withThousands(face.vertexCount()) + " -> " + withThousands(result.vertexCount)},
      {"triangles", withThousands(result.triangleCount)},
      {"geometric error", fixed(result.absoluteError * 10.0, 3, "mm") + " (" + fixed(result.relativeError * 100.0, 3, "% of extent)")},
      {"meshopt runs", std::to_string(result.iterations)},
      {"time", fixed(result.seconds * 1e3, 1, "ms")},
  };
  record.files = {{dir + "game.obj", "game mesh, OBJ"}, {dir + "game.glb", "game mesh, glTF 2.0 binary"}};
  return {};
}

}  // namespace ira::cli

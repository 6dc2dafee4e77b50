// Demo step 1: the face mesh (ICT-FaceKit neutral, or the built-in head) through ira::mesh.

#include "demo_format.h"
#include "demo_steps.h"
#include "ira/core/timer.h"
#include "ira/face/synthetic_subject.h"
#include "ira/image/image_io.h"
#include "ira/mesh/gltf_io.h"
#include "ira/mesh/mesh_difference.h"
#include "ira/mesh/normals.h"
#include "ira/mesh/obj_io.h"
#include "ira/mesh/tangents.h"
#include "preview_render.h"

namespace ira::cli {

Status runFaceMeshStep(const DemoContext& context, DemoStepRecord& record) {
  const std::filesystem::path source = context.asset("ict-facekit/FaceXModel/generic_neutral_mesh.obj");
  mesh::Mesh faceMesh;
  Timer timer;
  if (!source.empty()) {
    IRA_TRY_ASSIGN(faceMesh, mesh::readObj(source));
    record.summary = "Read the ICT-FaceKit neutral head (" + source.filename().string() +
                     ") with Ira's OBJ reader, computed angle-weighted vertex normals and glTF-convention "
                     "tangents, wrote it as OBJ and glTF 2.0, and re-read the OBJ to check the round trip.";
  } else {
    faceMesh = face::makeSyntheticSubject().neutral;
    record.summary = "No ICT-FaceKit data: used the built-in procedural head (modelled in code: cranium, brow, "
                     "eye sockets with eyeballs, nose, lips, chin, ears). Computed normals and tangents, wrote OBJ "
                     "and glTF 2.0, and re-read the OBJ to check the round trip.";
  }
  const double loadSeconds = timer.seconds();

  timer.restart();
  const std::vector<Vec3f> normals = mesh::vertexNormals(faceMesh);
  const std::vector<Vec4f> tangents = mesh::cornerTangents(faceMesh);
  const double normalSeconds = timer.seconds();

  const std::string dir = record.id + "/";
  IRA_TRY(mesh::writeObj(context.out / (dir + "neutral.obj"), faceMesh));
  IRA_TRY(mesh::writeGltf(context.out / (dir + "neutral.glb"), faceMesh));
  IRA_TRY_ASSIGN(mesh::Mesh reread, mesh::readObj(context.out / (dir + "neutral.obj")));
  if (const std::string difference = mesh::meshDifference(reread, faceMesh); !difference.empty()) {
    return Error::internal("OBJ round trip changed the mesh: " + difference).inFile(context.out / (dir + "neutral.obj"));
  }

  const struct {
    const char* name;
    float yaw;
    const char* caption;
  } views[] = {{"front", 0.0f, "Front view, shaded with the computed vertex normals"},
               {"three-quarter", 35.0f, "Three-quarter view"},
               {"side", 90.0f, "Side view"}};
  for (const auto& view : views) {
    PreviewOptions options;
    options.width = options.height = context.previewSize();
    options.yawDegrees = view.yaw;
    const image::Image preview = renderPreview(faceMesh, normals, options);
    const std::string file = dir + "preview_" + view.name + ".png";
    IRA_TRY(image::saveImage(context.out / file, preview));
    record.images.emplace_back(file, view.caption);
  }

  const AlignedBox3f box = faceMesh.bounds();
  record.numbers = {
      {"vertices", withThousands(faceMesh.vertexCount())},
      {"UVs", withThousands(faceMesh.uvs.size())},
      {"quads / triangles", withThousands(faceMesh.countFacesOfSize(4)) + " / " + withThousands(faceMesh.countFacesOfSize(3))},
      {"materials", std::to_string(faceMesh.materials.size())},
      {"size", fixed(box.sizes().x(), 1) + " x " + fixed(box.sizes().y(), 1) + " x " + fixed(box.sizes().z(), 1) + " cm"},
      {"OBJ read", fixed(loadSeconds * 1e3, 1, "ms")},
      {"normals + tangents", fixed(normalSeconds * 1e3, 1, "ms") + " (" + withThousands(tangents.size()) + " corner tangents)"},
      {"OBJ round trip", "identical"},
  };
  record.files = {{dir + "neutral.obj", "OBJ written by Ira (exact float round trip)"},
                  {dir + "neutral.glb", "glTF 2.0 binary with normals and UVs"}};
  return {};
}

}  // namespace ira::cli

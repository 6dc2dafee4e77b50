#pragma once
// Loading ICT-FaceKit (github.com/ICT-VGL/ICT-FaceKit, "ICT Face Model Light") into a FaceModel.
//
// Based on: the ICT-FaceKit README (geometry part table, Multi-PIE landmarks) and its
// FaceXModel/vertex_indices.json; Li et al., "Learning Formation of Physically-Based Face
// Attributes", CVPR 2020.

#include <filesystem>

#include "ira/core/error.h"
#include "ira/face/face_model.h"

namespace ira::face {

struct IctLoadOptions {
  bool identities = true;        // also load identity000..identityNNN.obj (all present, in order)
  float deltaThreshold = 1e-6f;  // cm; offsets at or below this per coordinate are dropped
  bool showProgress = false;     // draw an ira::Progress line while the OBJs load
};

// Loads the kit from `ictRoot`, the ict-facekit folder (the one holding FaceXModel/).
//
// Expressions: the names of vertex_indices.json "expressions" in that order (53 in the light
// kit), then every other expression OBJ in FaceXModel/ in sorted name order (PupilDilate_L/R,
// cheekRaiser_L/R), 57 in all; without the JSON, all expression OBJs in sorted order. An OBJ is an
// expression unless it is generic_neutral_mesh.obj or identity*.obj.
// The neutral must have the README's 26,719 vertices and 26,384 faces (the part table is fixed).
//
// Errors: kNotFound naming the folder or the missing OBJ (e.g. a name listed in the JSON without
// its file); kInvalidInput "browDown_L.obj: has 26718 vertices, expected 26719 like
// generic_neutral_mesh.obj" with inFile set; readObj's errors for malformed OBJs; JSON errors
// name vertex_indices.json and the field.
// OBJs load in parallel (ira::parallelFor): ~0.7 s wall for the whole kit (68 OBJs) on 2 cores.
Expected<FaceModel> loadIctFaceKit(const std::filesystem::path& ictRoot,
                                   const IctLoadOptions& options = {});

}  // namespace ira::face

#pragma once
// The built-in subject: a procedural human head modelled in code, returned as a FaceModel, so that
// `ira demo` and every stage run when no ICT-FaceKit (or other) data is found.
//
// Frame and units as ICT-FaceKit (face_model.h): centimetres, +y up, the face looks along +z, the
// subject's left is +x. The head is about 15 cm wide (ears excluded) and 23 cm tall from the neck
// cut (y = -10) to the crown (y = 13.5); eyeball centres at (+-3.1, 3.6, 8.0), radius 1.2.
//
// What it holds:
//  - neutral: the skin, a deformed sphere-over-cylinder grid (columns around the head, rows from
//    the neck cut to the crown, a triangle fan at the crown, the neck cut left open) sculpted by
//    smooth analytic displacements (cranium, brow ridge, recessed eye sockets with upper and lower
//    lid bands, nose bridge/tip/alae, lips with a closed mouth seam, chin, jaw line, cheekbones,
//    ear bumps, neck); then two UV-sphere eyeballs. Quads except the crown fan, wound
//    counter-clockwise seen from outside (vertexNormals point outward). Per-corner UVs: the skin
//    fills [0,1]^2 with u across the face (front centre at u = 0.5, the seam at the back of the
//    head), v up (neck cut v = 0, crown v = 1); columns and rows are denser on the face, so the
//    face gets most of the texture. Each eyeball uses [0,1]^2 of its own material as an
//    azimuthal map from the front pole (iris disc in the centre, sclera around it; separate UV
//    islands). Materials: "skin", "eyeball".
//  - parts: "Face" (the skin), "Eyeball left", "Eyeball right", then the sub-parts "Sclera left",
//    "Iris left", "Sclera right", "Iris right" (the iris is the front cap, its own vertices; sclera
//    then iris inside each eyeball range, as in ICT-FaceKit).
//  - expressions (ICT names; sparse, zero away from their region): jawOpen, jawLeft, jawRight,
//    mouthSmile_L/R, mouthPucker, browInnerUp_L/R, browOuterUp_L/R, eyeBlink_L/R, eyeSquint_L/R.
//  - identities: identity000..identity003 (head width, nose size, lip fullness, chin
//    prominence), each the difference to the subject built with that proportion changed.
//  - landmarks68: Multi-PIE order, nearest skin vertices to analytically known feature points.
//  - rigidVertices: crown and back-of-head skin vertices (they move only with the skull).

#include <cstdint>

#include "ira/face/face_model.h"

namespace ira::face {

struct SyntheticSubjectParams {
  // Skin columns around the head (quads per ring). Contract: even, >= 16. The skin has
  // round(1.25 * resolution) rows; 96 gives 11,521 skin vertices and 13,317 in all (13,312 faces).
  int resolution = 96;
  // Varies the proportions (width, nose, lips, chin, ...) by a few per cent, deterministically;
  // every seed gives a valid, left-right symmetric head.
  std::uint32_t seed = 1;
};

// Builds the subject (skin, eyes, 4 identities, 14 expressions). Same params, same model, bit
// for bit.
FaceModel makeSyntheticSubject(const SyntheticSubjectParams& params = {});

}  // namespace ira::face

#pragma once
// Smooth fill of a field (a displacement) where it is not known, from where it is: how the
// correspondence replaces the flow in texture-less regions, where brightness constancy has no data
// and the flow only repeats its initialisation or matches noise (correspond_scans.h,
// CorrespondParams::textureFill). Ira's addition, not in the notes.
//
// Method: a pyramid of the known values (each coarser pixel: the mean of its known children, known
// when any child is), then from the coarsest level down every unknown pixel starts from the
// bilinear upsampling of the level above and is relaxed towards the membrane (Laplace) solution
// with the known pixels fixed (red-black Gauss-Seidel sweeps). Close to a harmonic fill, in O(W H).

#include "ira/image/image.h"

namespace ira::correspond {

// In place: every channel of `field` at pixels with known < 0.5 is replaced by the fill described
// above; pixels with known >= 0.5 are unchanged. No known pixel: the field is set to 0.
// sweepsPerLevel: relaxation sweeps at each pyramid level (>= 0).
// Contract (checked): known is W x H x 1 of the field's size; field non-empty.
void fillUnknown(image::Image& field, const image::Image& known, int sweepsPerLevel = 12);

}  // namespace ira::correspond

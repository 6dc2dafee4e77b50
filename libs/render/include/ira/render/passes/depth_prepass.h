#pragma once
// Z pre-pass (notes 3981-3994, first in the pipeline): clears and fills `depth` with every draw,
// so the forward pass shades each pixel once (depth test LESS_OR_EQUAL), and writes `velocity`
// (RG16F, pixels, current - previous, unjittered; mesh_velocity.{vert,frag}, issue 7) for
// camera motion, rigid per-instance motion (DrawItem::previousModel) and mesh deformation: at
// the end of each frame the pass copies every drawn mesh's vertex stream (after the "deform"
// pass wrote it) into a pass-owned buffer (two per mesh, ping-pong by frame parity), and the
// next frame's velocity reads the previous position of each vertex from it by gl_VertexIndex.
// The vertex stage computes gl_Position with mesh_forward.vert's expression on the same inputs,
// so the forward pass's LESS_OR_EQUAL test against this depth holds.

#include <memory>

#include "ira/render/pass.h"

namespace ira::render {

std::unique_ptr<Pass> makeDepthPrepass();

}  // namespace ira::render

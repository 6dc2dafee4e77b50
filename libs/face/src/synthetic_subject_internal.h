#pragma once
// Private to the synthetic subject (synthetic_subject*.cpp): the analytic anatomy and the pieces
// that build the skin, the eyes and the expressions from it. Units cm, ICT frame.

#include <cstdint>
#include <vector>

#include "ira/core/math.h"
#include "ira/face/synthetic_subject.h"
#include "ira/mesh/mesh.h"

namespace ira::face::synthetic {

// Proportions of the head. Defaults are the canonical subject; makeAnatomy varies them by seed.
struct Anatomy {
  // Cranium: upper half an ellipsoid-like cap over the equator y = centreY.
  float centreY = 3.0f;
  float crownHeight = 10.0f;    // crown at centreY + crownHeight
  float halfWidth = 7.2f;       // at the equator (x)
  float frontDepth = 9.6f;      // z of the front at the equator (before the face relief)
  float backDepth = 10.0f;      // -z of the back of the head
  // Lower head (jaw, chin) and neck.
  float jawReach = 9.6f;        // below centreY, where the head width would reach 0
  float frontReach = 11.0f;     // the same for the front depth (superelliptic, stays forward)
  float backReach = 9.0f;       // the same for the back (nape)
  float neckHalfWidth = 5.0f;
  float neckFront = 4.5f;       // z of the throat
  float neckBack = 6.5f;        // -z of the back of the neck
  float neckCutY = -10.0f;
  // Eyes.
  float eyeX = 3.1f, eyeY = 3.6f, eyeZ = 8.0f;
  float eyeballRadius = 1.2f;
  float irisAngle = 0.5f;       // half-angle of the iris cap, radians (iris radius ~0.58 cm)
  float lidClearance = 0.12f;   // lid skin in front of the eyeball
  float openingHalfWidth = 1.1f;
  float openingUpper = 0.48f;   // upper lid margin above the eye centre at the middle
  float openingLower = 0.36f;   // lower lid margin below it
  float socketDepth = 1.3f;
  // Nose, mouth, chin.
  float nasionY = 4.2f;
  float noseTipY = 0.3f;
  float noseProtrusion = 2.3f;  // tip above the face relief
  float alaX = 1.3f;
  float mouthY = -2.6f;
  float mouthHalfWidth = 2.5f;
  float lipFullness = 1.0f;
  float chinY = -5.4f;
  float chinProminence = 0.9f;
  float earY = 2.6f, earZ = -0.8f;

  Vec3f eyeCentre(int side) const { return {side * eyeX, eyeY, eyeZ}; }  // side +1 left, -1 right
};

Anatomy makeAnatomy(std::uint32_t seed);

// The eyelid opening of one eye moved from neutral: the upper margin down by closeUpper and the
// lower margin up by raiseLower, both as fractions of the neutral opening height at that x.
struct LidState {
  float closeUpper = 0.0f;
  float raiseLower = 0.0f;
};

struct FaceState {
  LidState left;   // +x eye
  LidState right;  // -x eye
};

// The skin grid: `columns` around (column j at s = -1 + 2j/columns, s = 0 the front), `rows`
// vertex rows from the neck cut (row 0) upward, then one crown vertex (the last).
struct SkinGrid {
  int columns = 0;
  int rows = 0;
  std::vector<Vec3f> base;  // unsculpted positions, rows * columns + 1
  std::uint32_t vertex(int row, int column) const {
    return static_cast<std::uint32_t>(row * columns + ((column % columns) + columns) % columns);
  }
  std::uint32_t crown() const { return static_cast<std::uint32_t>(rows * columns); }
};

SkinGrid makeSkinGrid(const Anatomy& a, int columns);

// Sculpts one base position into the skin (face relief, eye region with the given lids, ears).
Vec3f sculpt(const Anatomy& a, const Vec3f& base, const FaceState& state);

// How a vertex of the eye region slides in y when the lids move from neutral to `lids`
// (eye side +1/-1); zero outside the lid bands.
float lidSlide(const Anatomy& a, int side, const Vec3f& base, const LidState& lids);

// Neutral opening of one eye at x: upper and lower margin heights (y), and whether |x - eye|
// is inside the opening's width.
struct Opening {
  float upper = 0.0f;
  float lower = 0.0f;
  float height = 0.0f;  // upper - lower, >= 0, 0 outside the width
};
Opening eyeOpening(const Anatomy& a, int side, float x);

// Skin positions for a face state: sculpt(base + lid slides).
std::vector<Vec3f> sculptSkin(const Anatomy& a, const SkinGrid& grid, const FaceState& state);

// Appends the skin faces and UVs (material 0) to `mesh`, whose positions hold the skin first.
void addSkinTopology(const SkinGrid& grid, mesh::Mesh& mesh);

// Appends one eyeball (sclera vertices and faces, then iris vertices and faces) to `mesh` with
// material `material`; returns the sclera and iris parts named "Sclera <sideName>" / "Iris ...".
struct EyeParts {
  GeometryPart eyeball, sclera, iris;
};
EyeParts addEyeball(const Anatomy& a, int side, int segments, std::uint32_t material,
                    mesh::Mesh& mesh);

// The expressions (names and sparse deltas) over the whole mesh; only skin vertices move.
void addExpressions(const Anatomy& a, const SkinGrid& grid, FaceModel& model);

// Multi-PIE 68 feature points (x, y on the face) in order.
std::vector<Vec2f> landmarkTargets(const Anatomy& a);

// Smooth helpers.
float smoothstep(float edge0, float edge1, float x);  // edge0 > edge1 allowed (falling)
float bump(float dx, float dy);                       // (1 - dx^2 - dy^2)^3 inside the unit disc, else 0
float smoothMax(float a, float b, float k);           // polynomial smooth max, = max when |a-b| >= k

}  // namespace ira::face::synthetic

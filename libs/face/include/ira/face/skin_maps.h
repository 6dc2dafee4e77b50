#pragma once
// Procedural skin maps in a mesh's UV layout: chromophore maps (melanin, hemoglobin), the diffuse
// albedo they give through the spectral model (skin_spectral.h), specular reflectance scale, cavity,
// micro-height (pores, fine lines) and the tangent-space normal map from it; and expression variants
// in which compressed skin wrinkles and blanches.
//
// Texel convention: as mesh/uv_raster.h (row 0 at the top, v up). Physical sizes: the map's scale
// in mm per texel is measured per face from 3D area (mesh in cm) over UV area (texels), so pores and
// lines have the same physical size whatever the layout's texel density. Features narrower than a
// texel are prefiltered: a pore keeps its volume (depth x area) but is widened to at least half a
// texel of standard deviation, and groove families whose spacing approaches two texels fade out, so
// maps at 1K are a low-pass of the 4K ones rather than aliased noise.
//
// Based on:
//   Course notes (../shared/reference/digital-ira-course-notes.txt) lines 1961-2000 (diffuse
//     reflectance chart), 2000-2100 (pores occlude specular; the cavity map is applied inside the
//     Fresnel term: Specular(gloss) * Fresnel(cavity * reflectance)), lines 75 and 131-137 (skin
//     colour changes with expression because blood content shifts).
//   J. Jimenez et al., "A practical appearance model for dynamic facial color", SIGGRAPH Asia 2010:
//     skin colour from melanin and hemoglobin maps; hemoglobin distribution measured to change with
//     expression (their captures show blood leaving compressed/stretched areas).
//   A. Graham et al., "Measurement-based synthesis of facial microgeometry", Eurographics 2013:
//     region-dependent pore size and density (nose and cheeks largest), fine directional furrows.
//   S. Worley, "A cellular texture basis function", SIGGRAPH 1996: one jittered feature per cell.

#include <cstdint>
#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "ira/core/error.h"
#include "ira/core/math.h"
#include "ira/face/skin_spectral.h"
#include "ira/image/image.h"
#include "ira/mesh/mesh.h"

namespace ira::face {

struct SkinMapParams {
  int size = 1024;               // square maps, size x size texels; >= 8
  std::uint32_t seed = 7;        // all noise and pore placement derive from it (deterministic)
  float melanin = 0.025f;        // base epidermal melanin volume fraction (skin_spectral.h)
  float hemoglobin = 0.008f;     // base dermal blood volume fraction
  float mottling = 1.0f;         // scale of the low-frequency melanin/blood variation (0 = none)
  float poreDensity = 1.0f;      // multiplies every region's pore density; 1 = ~400 pores/cm² at
                                 // density-1 regions (0.5 mm spacing), 0 = no pores
  float poreDepth = 0.02f;       // mm, typical pore depth (each pore 0.5x-1.5x)
  float poreSize = 1.0f;         // multiplies every region's pore radius (0.03-0.09 mm)
  float fineLineDepth = 0.03f;   // mm, forehead lines and crow's feet at rest
  float microReliefDepth = 0.004f;  // mm, the cross-hatched furrows everywhere on skin
  float cavityStrength = 0.6f;   // cavity = 1 - cavityStrength * occlusion, occlusion in [0,1]
  float specularOcclusion = 0.5f;   // specular = region scale * (1 - specularOcclusion * occlusion)
  // Expression (makeExpressionSkinMaps):
  float wrinkleDepth = 0.12f;    // mm, wrinkle depth at full compression (expression wrinkles
                                 // are ~0.1-0.3 mm, several times deeper than pores)
  float wrinkleSpacing = 2.5f;   // mm, distance between compression wrinkles
  float fullCompression = 0.25f;  // 1 - smallest principal stretch at which wrinkles are full
  float blanching = 0.45f;       // fraction of blood pushed out at full compression
  float stretchBlanching = 0.15f;  // fraction of blood lost at full stretch (area ratio 1.3)
  float rednessRim = 0.25f;      // relative blood increase in a rim around compressed areas
  float rimWidth = 3.0f;         // mm, width (Gaussian sigma) of that rim
};

// All maps are size x size, linear float.
struct SkinMaps {
  image::Image melanin;     // 1 ch, epidermal melanin volume fraction
  image::Image hemoglobin;  // 1 ch, dermal blood volume fraction
  image::Image albedo;      // 3 ch, linear sRGB diffuse albedo (defaultSkinAlbedoLut), in (0,1)
  image::Image specular;    // 1 ch, specular reflectance scale: ~1 on skin (1.1 on the oily
                            // T-zone, 0.9 on lips), lower in pores and lines
  image::Image cavity;      // 1 ch, 1 = open surface, < 1 in pores and lines (course notes: used
                            // inside Fresnel, Fresnel(cavity * reflectance))
  image::Image height;      // 1 ch, mm relative to the mean surface; pores and lines negative
  image::Image normal;      // 3 ch, tangent-space unit normal (x along +u, y along +v, z out)
  float mmPerTexel = 0.0f;  // area-weighted mean scale of the layout
};

// Region weights: #V x kFaceRegionCount (12) in the order of face_regions.h ("forehead", "brow_L",
// "brow_R", "eye_L", "eye_R", "nose", "cheek_L", "cheek_R", "mouth", "chin", "jaw_L", "jaw_R"),
// rows need not sum to one (they are normalised per texel); null = uniform generic skin.
// Regional choices (multipliers of the params' base values):
//   melanin    x1.25 brows, x1.3 eyes (periorbital hyperpigmentation), x0.6 lips, else x1
//   hemoglobin x1.35 cheeks, x1.4 nose, x3 lips, x1.1 eyes/chin, else ~x1
//   pores      density/radius: nose 1.6/0.09 mm, cheeks 1.2/0.08, chin 1.0/0.07, forehead
//              0.8/0.06, jaw 0.7/0.06, brows 0.5/0.05, eyelids and lips none
//   lines      horizontal forehead lines (forehead weight); crow's feet radiating from the outer
//              side of each eye region's centroid
// There is no ear region among the 12, so ears get whatever region covers them (usually jaw); the
// extra redness of ears is not modelled.
// Texels outside every UV island: melanin/hemoglobin = params' base values, albedo of those,
// specular 1, cavity 1, height 0, normal (0,0,1).
// Contract: mesh has UVs; regionWeights (if given) has #V rows and 12 columns; params.size >= 8.
// Cost: O(size² * pores per neighbourhood), parallel over rows.
SkinMaps makeSkinMaps(const mesh::Mesh& mesh, const Eigen::MatrixXf* regionWeights,
                      const SkinMapParams& params = {});

// Expression variant of neutralMaps (made by makeSkinMaps with the same params and mesh) for the
// pose posedPositions (#V, cm; same topology as neutralMesh).
// Per vertex, the UV-space metric of the neutral and posed surface (area-weighted over incident
// triangles) is compared; per texel the principal stretches s1 <= s2 and the UV direction of s1
// follow. Compression c = 1 - s1 (> 0 when skin shortens), area ratio a = s1 * s2.
//   height    h_neutral * (1 + w / 2) + wrinkles, w = smoothstep(0.02, fullCompression, c): grooves
//             wrinkleSpacing apart running perpendicular to the compression direction, depth
//             wrinkleDepth * w; existing pores and lines deepen by up to 50%.
//   hemoglobin  x (1 - blanching * w) x (1 - stretchBlanching * smoothstep(0.02, 0.3, a - 1))
//             x (1 + rednessRim * rim), rim = the part of the compression field, blurred by
//             rimWidth, that lies outside the compressed area. Physiology: compression squeezes
//             blood out of the superficial capillaries (blanching) into the neighbouring tissue
//             (a redder rim); stretching thins the dermis and empties it a little. That colour
//             changes with expression through blood is the course notes' and Jimenez et al. 2010's
//             observation; the particular mapping from strain to blood is ours.
//   melanin   unchanged; albedo through defaultSkinAlbedoLut; cavity, specular, normal from the new
//             height (specular keeps its region scale).
// posedPositions == neutralMesh.positions gives maps identical to neutralMaps.
// Contract: posedPositions.size() == #V; neutralMaps are params.size square.
SkinMaps makeExpressionSkinMaps(const SkinMaps& neutralMaps, const mesh::Mesh& neutralMesh,
                                const std::vector<Vec3f>& posedPositions,
                                const SkinMapParams& params = {});

// Writes melanin.exr, hemoglobin.exr, albedo.exr, specular.exr, cavity.exr, height.exr,
// normal.exr (float, linear, values as in SkinMaps) and 8-bit previews: albedo.png (sRGB-encoded),
// normal.png (n * 0.5 + 0.5, linear) and linear previews scaled to be visible: melanin.png
// (melanin / 0.2), hemoglobin.png (hemoglobin / 0.1), specular.png (specular / 1.2), cavity.png,
// height.png (0.5 + height / 0.1 mm). All through image::saveImage (atomic); creates dir.
// Errors: those of image::saveImage, naming the file.
Status saveSkinMaps(const std::filesystem::path& dir, const SkinMaps& maps);

}  // namespace ira::face

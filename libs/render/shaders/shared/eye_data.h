// The eye pass's uniform data (notes 3164-3764), shared by C++ (ira::render::gpu::EyeFrameData,
// filled from ira/render/passes/eye_pass.h EyeParams) and GLSL (mesh_eye.frag). Lengths in cm,
// world space; vec4 members only.
#ifndef IRA_RENDER_EYE_DATA_H
#define IRA_RENDER_EYE_DATA_H

#include "glsl_cpp.h"

IRA_SHARED_BEGIN

IRA_CONST(uint, kMaxEyes, 2)
// GpuEye::params.x
IRA_CONST(uint, kEyeRefractionNone, 0)
IRA_CONST(uint, kEyeRefractionParallax, 1)
IRA_CONST(uint, kEyeRefractionPhysical, 2)
// Cornea index of refraction (issue 6 / notes) and its normal-incidence Fresnel reflectance
// ((n - 1) / (n + 1))^2.
IRA_CONST(float, kCorneaIndex, 1.376f)
IRA_CONST(float, kCorneaF0, 0.02500f)

struct GpuEye {
  vec4 centre;      // xyz eyeball centre; w limbus radius
  vec4 front;       // xyz optical axis (unit, out of the eye); w local z of the iris plane
  vec4 up;          // xyz unit, perpendicular to front; w limbus sigmoid width
  vec4 params;      // x refraction mode (kEyeRefraction*), y parallax scale, z wetness [0,1],
                    // w pupil scale (1 = the iris map's pupil)
  vec4 redness;     // x sclera redness, y veins redness, z clean sclera blue, w wrap
  vec4 scleraTint;  // rgb
  vec4 veinTint;    // rgb; w the iris map's pupil fraction (pupil radius / limbus radius)
  vec4 tear;        // x tear-film bump strength, y its frequency (cycles per eyeball radius),
                    // z cornea / tear gloss [0, 1], w 1 = caustics texture on
  vec4 maps;        // x eyeball radius (sclera map radius), y caustics max inclination (rad),
                    // z caustics slice count, w 1 = this eye is in use
  vec4 occlusion;   // x reflection-occlusion strength [0, 1] (0 = off), y its view parallax
                    // (UV per unit view vector, notes 3386: 0.14 for a unit-diameter eye UV),
                    // z its normal offset (notes: 0.01); w 0
};

struct EyeFrameData {
  GpuEye eyes[kMaxEyes];
  // Screen-space reflections (notes 3405-3500; passes/eye_pass.h EyeSsrParams), both eyes:
  vec4 ssr;      // x strength [0, 1] (0 = off), y max ray length (cm), z hit thickness (cm),
                 // w ray-march step count
  vec4 ssrFade;  // x screen-edge fade width (fraction of the screen), y fraction of the ray
                 // length where the distance fade starts, z binary-refinement steps, w 0
};

IRA_SHARED_END

#endif  // IRA_RENDER_EYE_DATA_H

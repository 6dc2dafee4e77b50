#pragma once
// A smooth random bijective distortion of UV space: the ground-truth difference between the UV
// layout of one expression scan and another's. A light stage unwraps every expression scan into a
// cylindrical UV space that "differs slightly for each expression" (Vuvuzela, course notes lines
// 397-483); synthetic scans (synthetic_scan.h) are written in a layout distorted by one of these so
// that a correspondence method is tested against a known answer.
//
// The map is   s = apply(c) = c + d(c),   c canonical UV, s scan UV, both in [0,1]^2 (v up, OBJ),
// with d a sum of K low-frequency separable sinusoids that vanish on the border of the unit square:
//
//   d_a(c) += amplitude_k * sin(pi * along_k * c_a) * cos(pi * across_k * c_b + phase_k)
//
// for component k acting on axis a = axis_k (0 = u, 1 = v), b the other axis; along_k >= 1 and
// across_k >= 0 count half-cycles across the unit square. Because d_u = 0 on u = 0 and u = 1 and
// d_v = 0 on v = 0 and v = 1, the unit square's edges map onto themselves.
//
// Bijectivity (checked at construction): every row of the Jacobian J = dd/dc has absolute sum
//   sum_{k on axis a} |amplitude_k| * pi * (along_k + across_k)  =: L_a,
// and lipschitzBound() = max_a L_a is kept <= kMaxLipschitz = 0.5. Then d is a contraction in the
// max-norm, so c -> c + d(c) is a bijection of R^2 (and of the unit square onto itself): for any s
// the equation c = s - d(c) has exactly one solution (Banach). The eigenvalues of J have modulus
// <= 0.5, so those of I + J have positive real part and det(I + J) >= 0.25 > 0 (real pair in
// [0.5, 1.5], or a conjugate pair with |lambda|^2 >= 0.25): the map preserves orientation.
//
// Based on: Vuvuzela (Ichikari, Alexander, Debevec), course notes lines 397-483.

#include <cstdint>
#include <string>
#include <vector>

#include "ira/core/math.h"

namespace ira::face {

// One separable sinusoid of a ScanDistortion (see the formula above).
struct DistortionComponent {
  int axis = 0;            // 0: displaces u, 1: displaces v
  double amplitude = 0.0;  // UV units (signed); |d| along that axis is at most |amplitude|
  int along = 1;           // half-cycles along the displaced axis, >= 1 (vanishes at 0 and 1)
  int across = 0;          // half-cycles along the other axis, >= 0
  double phase = 0.0;      // radians, of the `across` factor
};

struct ScanDistortion {
  // Largest allowed lipschitzBound(); random() scales amplitudes down to meet it.
  static constexpr double kMaxLipschitz = 0.5;

  // Empty = identity. Contract (checked by validate()): axis 0 or 1, along >= 1, across >= 0,
  // finite values, lipschitzBound() <= kMaxLipschitz.
  std::vector<DistortionComponent> components;

  // What random() was called with (0 for identity or hand-built distortions); recorded in
  // landmarks.json so a scan can be regenerated.
  std::uint32_t seed = 0;
  float requestedAmplitude = 0.0f;
  int maxFrequency = 0;

  // The identity map (no components): apply and invert return their argument exactly.
  static ScanDistortion identity() { return {}; }

  // K = 6 components (3 per axis) drawn from `seed` (deterministic on every platform: a
  // SplitMix64 generator, no std distributions). Per axis the |amplitude_k| are random weights
  // that sum to `amplitude`, so |d_u|, |d_v| <= amplitude (UV units; 0.01-0.03 is a realistic
  // layout change); along_k in [1, 2*maxFrequency], across_k in [0, 2*maxFrequency] half-cycles
  // (i.e. at most maxFrequency full cycles across the square); random signs and phases. When
  // the Lipschitz bound exceeds kMaxLipschitz all amplitudes are scaled down to meet it (for
  // amplitude 0.02 and maxFrequency 3 the cap binds only for the steepest draws).
  // Contract: amplitude >= 0 and finite, maxFrequency >= 1.
  static ScanDistortion random(std::uint32_t seed, float amplitude, int maxFrequency);

  bool isIdentity() const { return components.empty(); }

  // d(c), the displacement in UV units, evaluated in double.
  Vec2d displacement(const Vec2d& canonicalUv) const;
  // J = dd/dc (row a = gradient of d_a), in double.
  Eigen::Matrix2d displacementJacobian(const Vec2d& canonicalUv) const;
  // det(I + J) at c, the area scale of the map: > 0 everywhere (>= 0.25 when
  // lipschitzBound() <= 0.5, see the top of this header).
  double jacobianDeterminant(Vec2f canonicalUv) const;

  // s = c + d(c). Exact (returns the argument) for the identity.
  Vec2f apply(Vec2f canonicalUv) const;
  // c with c + d(c) = s: Newton's method from c0 = s - d(s) in double, falling back to the
  // fixed-point iteration c <- s - d(c) (a contraction, always converges) when a Newton step does
  // not reduce the residual; stops when the residual |c + d(c) - s|_inf < 1e-7 UV (worst case
  // ~40 iterations; typically 3). Exact for the identity.
  Vec2f invert(Vec2f scanUv) const;

  // max_a sum_{k on axis a} |amplitude_k| * pi * (along_k + across_k): bounds |J|_inf.
  double lipschitzBound() const;

  // Throws ContractViolation naming the offending component when the contract above fails.
  void validate() const;

  // The parameters as a JSON object (no trailing newline):
  // {"seed":s,"amplitude":a,"max_frequency":f,"lipschitz_bound":L,"components":[{"axis":0,
  //  "amplitude":..,"along":..,"across":..,"phase":..},...]}
  std::string toJson() const;
};

}  // namespace ira::face

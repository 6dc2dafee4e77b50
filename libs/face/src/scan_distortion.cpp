#include "ira/face/scan_distortion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "ira/core/check.h"

namespace ira::face {
namespace {

// SplitMix64: tiny, platform-independent (std:: distributions differ between standard libraries).
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform integer in [lo, hi].
  int integer(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1)); }

 private:
  std::uint64_t state_;
};

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

}  // namespace

ScanDistortion ScanDistortion::random(std::uint32_t seed, float amplitude, int maxFrequency) {
  IRA_CHECK(std::isfinite(amplitude) && amplitude >= 0.0f, "distortion amplitude must be finite and >= 0");
  IRA_CHECK(maxFrequency >= 1, "maxFrequency must be >= 1");
  ScanDistortion d;
  d.seed = seed;
  d.requestedAmplitude = amplitude;
  d.maxFrequency = maxFrequency;
  if (amplitude == 0.0f) return d;

  constexpr int kPerAxis = 3;
  SplitMix64 rng(0x5CA7D157ull ^ (static_cast<std::uint64_t>(seed) << 20));
  const int maxHalfCycles = 2 * maxFrequency;
  for (int axis = 0; axis < 2; ++axis) {
    double weights[kPerAxis];
    double total = 0.0;
    for (double& w : weights) total += (w = 0.25 + rng.uniform());
    for (int k = 0; k < kPerAxis; ++k) {
      DistortionComponent c;
      c.axis = axis;
      c.amplitude = amplitude * weights[k] / total * (rng.uniform() < 0.5 ? -1.0 : 1.0);
      c.along = rng.integer(1, maxHalfCycles);
      c.across = rng.integer(0, maxHalfCycles);
      c.phase = 2.0 * kPi * rng.uniform();
      d.components.push_back(c);
    }
  }
  const double lipschitz = d.lipschitzBound();
  if (lipschitz > kMaxLipschitz) {
    const double scale = kMaxLipschitz / lipschitz * (1.0 - 1e-12);
    for (DistortionComponent& c : d.components) c.amplitude *= scale;
  }
  d.validate();
  return d;
}

Vec2d ScanDistortion::displacement(const Vec2d& c) const {
  Vec2d d = Vec2d::Zero();
  for (const DistortionComponent& k : components) {
    const int a = k.axis, b = 1 - k.axis;
    d[a] += k.amplitude * std::sin(kPi * k.along * c[a]) * std::cos(kPi * k.across * c[b] + k.phase);
  }
  return d;
}

Eigen::Matrix2d ScanDistortion::displacementJacobian(const Vec2d& c) const {
  Eigen::Matrix2d j = Eigen::Matrix2d::Zero();
  for (const DistortionComponent& k : components) {
    const int a = k.axis, b = 1 - k.axis;
    const double sa = std::sin(kPi * k.along * c[a]), ca = std::cos(kPi * k.along * c[a]);
    const double sb = std::sin(kPi * k.across * c[b] + k.phase), cb = std::cos(kPi * k.across * c[b] + k.phase);
    j(a, a) += k.amplitude * kPi * k.along * ca * cb;
    j(a, b) -= k.amplitude * kPi * k.across * sa * sb;
  }
  return j;
}

double ScanDistortion::jacobianDeterminant(Vec2f canonicalUv) const {
  return (Eigen::Matrix2d::Identity() + displacementJacobian(canonicalUv.cast<double>())).determinant();
}

Vec2f ScanDistortion::apply(Vec2f canonicalUv) const {
  if (components.empty()) return canonicalUv;
  const Vec2d c = canonicalUv.cast<double>();
  return (c + displacement(c)).cast<float>();
}

Vec2f ScanDistortion::invert(Vec2f scanUv) const {
  if (components.empty()) return scanUv;
  constexpr double kTolerance = 1e-7;
  constexpr int kMaxIterations = 100;
  const Vec2d s = scanUv.cast<double>();
  Vec2d c = s - displacement(s);
  Vec2d residual = c + displacement(c) - s;
  for (int i = 0; i < kMaxIterations && residual.cwiseAbs().maxCoeff() >= kTolerance; ++i) {
    // Newton: (I + J) delta = -residual; I + J is invertible (|J|_inf <= 0.5).
    const Eigen::Matrix2d a = Eigen::Matrix2d::Identity() + displacementJacobian(c);
    const Vec2d newton = c - a.inverse() * residual;
    const Vec2d newtonResidual = newton + displacement(newton) - s;
    if (newtonResidual.cwiseAbs().maxCoeff() < residual.cwiseAbs().maxCoeff()) {
      c = newton;
      residual = newtonResidual;
    } else {
      c = s - displacement(c);  // fixed point: contracts the error by <= lipschitzBound()
      residual = c + displacement(c) - s;
    }
  }
  IRA_ASSERT(residual.cwiseAbs().maxCoeff() < kTolerance);
  return c.cast<float>();
}

double ScanDistortion::lipschitzBound() const {
  double row[2] = {0.0, 0.0};
  for (const DistortionComponent& k : components) {
    row[k.axis] += std::abs(k.amplitude) * kPi * (k.along + k.across);
  }
  return std::max(row[0], row[1]);
}

void ScanDistortion::validate() const {
  for (std::size_t i = 0; i < components.size(); ++i) {
    const DistortionComponent& k = components[i];
    const std::string name = "distortion component " + std::to_string(i);
    IRA_CHECK(k.axis == 0 || k.axis == 1, name + ": axis must be 0 or 1");
    IRA_CHECK(k.along >= 1, name + ": along must be >= 1 half-cycle");
    IRA_CHECK(k.across >= 0, name + ": across must be >= 0");
    IRA_CHECK(std::isfinite(k.amplitude) && std::isfinite(k.phase), name + ": non-finite amplitude or phase");
  }
  IRA_CHECK(lipschitzBound() <= kMaxLipschitz,
            "distortion Lipschitz bound " + std::to_string(lipschitzBound()) + " exceeds " +
                std::to_string(kMaxLipschitz) + ": the map might not be bijective");
}

std::string ScanDistortion::toJson() const {
  std::string s = "{\"seed\":" + std::to_string(seed) + ",\"amplitude\":" + number(requestedAmplitude) +
                  ",\"max_frequency\":" + std::to_string(maxFrequency) +
                  ",\"lipschitz_bound\":" + number(lipschitzBound()) + ",\"components\":[";
  for (std::size_t i = 0; i < components.size(); ++i) {
    const DistortionComponent& k = components[i];
    if (i) s += ",";
    s += "{\"axis\":" + std::to_string(k.axis) + ",\"amplitude\":" + number(k.amplitude) +
         ",\"along\":" + std::to_string(k.along) + ",\"across\":" + std::to_string(k.across) +
         ",\"phase\":" + number(k.phase) + "}";
  }
  return s + "]}";
}

}  // namespace ira::face

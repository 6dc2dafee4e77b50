#include "ira/render/shading/stress_blend.h"

#include <algorithm>

#include "ira/core/check.h"

namespace ira::render::shading {

Vec3f stressBlendWeights(float stress, float compressionGain, float stretchGain, float deadZone) {
  const float shrunk = stress < 0.0f ? std::min(stress + deadZone, 0.0f) : std::max(stress - deadZone, 0.0f);
  const float c = std::clamp(-shrunk * compressionGain, 0.0f, 1.0f);
  const float s = std::clamp(shrunk * stretchGain, 0.0f, 1.0f);
  return {1.0f - c - s, c, s};
}

gpu::StressHeader stressHeader(const StressMaterial& material) {
  IRA_CHECK(material.compressionRange > 0.0f && material.stretchRange > 0.0f,
            "stressHeader: stress ranges must be > 0");
  IRA_CHECK(material.deadZone >= 0.0f && material.deadZone < material.compressionRange &&
                material.deadZone < material.stretchRange,
            "stressHeader: the stress dead zone must be in [0, range)");
  gpu::StressHeader header;
  const bool maps = material.hasMaps();
  const bool on = maps && material.enabled;
  const float dz = material.deadZone;
  header.params = {on ? 1.0f / (material.compressionRange - dz) : 0.0f, on ? 1.0f / (material.stretchRange - dz) : 0.0f,
                   maps ? 1.0f : 0.0f,
                   maps && material.parallax && material.displacement[0] ? 1.0f : 0.0f};
  header.deadZone = {dz, dz, 0.0f, 0.0f};
  return header;
}

}  // namespace ira::render::shading

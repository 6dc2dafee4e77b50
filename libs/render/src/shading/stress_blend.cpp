#include "ira/render/shading/stress_blend.h"

#include <algorithm>

#include "ira/core/check.h"

namespace ira::render::shading {

Vec3f stressBlendWeights(float stress, float compressionGain, float stretchGain) {
  const float c = std::clamp(-stress * compressionGain, 0.0f, 1.0f);
  const float s = std::clamp(stress * stretchGain, 0.0f, 1.0f);
  return {1.0f - c - s, c, s};
}

gpu::StressHeader stressHeader(const StressMaterial& material) {
  IRA_CHECK(material.compressionRange > 0.0f && material.stretchRange > 0.0f,
            "stressHeader: stress ranges must be > 0");
  gpu::StressHeader header;
  const bool maps = material.hasMaps();
  const bool on = maps && material.enabled;
  header.params = {on ? 1.0f / material.compressionRange : 0.0f, on ? 1.0f / material.stretchRange : 0.0f,
                   maps ? 1.0f : 0.0f,
                   maps && material.parallax && material.displacement[0] ? 1.0f : 0.0f};
  return header;
}

}  // namespace ira::render::shading

#include "ira/render/skin_settings.h"

#include <algorithm>

namespace ira::render {

gpu::SkinFrameData packSkinFrame(const SkinSettings& settings) {
  gpu::SkinFrameData data;
  data.occlusion = {settings.ssao ? 1.0f : 0.0f, settings.bakedAo ? 1.0f : 0.0f,
                    settings.specularOcclusionPower, static_cast<float>(settings.aoMode)};
  data.colorBleed = {settings.colorBleedStrength.x(), settings.colorBleedStrength.y(),
                     settings.colorBleedStrength.z(), settings.aoSaturation};
  data.switches = {settings.varianceToGloss ? 1.0f : 0.0f, settings.bentNormals ? 1.0f : 0.0f,
                   settings.cavityInFresnel ? 1.0f : 0.0f, settings.twoLobes ? 0.0f : 1.0f};
  data.ambientSss = {settings.ambientSss ? 1.0f : 0.0f,
                     settings.ambientSssBands == 1 ? 1.0f : 2.0f,
                     std::max(settings.ambientSssStrength, 0.0f), 0.0f};
  return data;
}

}  // namespace ira::render

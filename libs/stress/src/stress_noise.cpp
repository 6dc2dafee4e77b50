#include "ira/stress/stress_noise.h"

#include <cmath>

#include "ira/core/check.h"

namespace ira::stress {

float stressNoiseRms(const StressSequence& rig, const StressSequence& reference) {
  IRA_CHECK(rig.vertexCount == reference.vertexCount && rig.frameCount() == reference.frameCount(),
            "stressNoiseRms: sequences differ in vertices or frames");
  IRA_CHECK(rig.frameCount() > 0, "stressNoiseRms: no frames");
  IRA_CHECK(rig.measure == reference.measure, "stressNoiseRms: different stress measures");
  double sum = 0.0;
  for (std::size_t i = 0; i < rig.value.size(); ++i) {
    const double d = static_cast<double>(rig.value[i]) - reference.value[i];
    sum += d * d;
  }
  return static_cast<float>(std::sqrt(sum / static_cast<double>(rig.value.size())));
}

}  // namespace ira::stress

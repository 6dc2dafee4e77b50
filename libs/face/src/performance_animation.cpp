#include "ira/face/performance_animation.h"

#include "ira/core/check.h"
#include "ira/face/performance_pose.h"

namespace ira::face {

MorphAnimation makePerformanceAnimation(const FaceModel& model, const Performance& performance,
                                        const MappedPerformance& mapped, int frameBegin, int frameEnd) {
  IRA_CHECK(0 <= frameBegin && frameBegin < frameEnd && frameEnd <= performance.frameCount(), "frame range");
  IRA_CHECK(mapped.weights.rows() == performance.frameCount() &&
                mapped.weights.cols() == static_cast<Eigen::Index>(model.expressions.size()),
            "mapped weights must be #frames x #model expressions");
  MorphAnimation animation;
  animation.base = &model.neutral;
  animation.fps = performance.fps;
  for (std::size_t k = 0; k < model.expressions.size(); ++k) animation.addTarget(model.expressionNames[k], model.expressions[k]);
  animation.weights = mapped.weights.middleRows(frameBegin, frameEnd - frameBegin);
  const Vec3f pivot = headPivot(model);
  for (int f = frameBegin; f < frameEnd; ++f) {
    animation.nodeTransforms.push_back(
        headTransform(performance.head(f, 0), performance.head(f, 1), performance.head(f, 2), pivot));
  }
  return animation;
}

}  // namespace ira::face

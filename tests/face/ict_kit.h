#pragma once
// The ICT-FaceKit model from ../shared/data, loaded once per test binary (data tests only).

#include <stdexcept>

#include "ira/face/ict_facekit.h"
#include "test_data.h"

namespace ira::face {

inline const FaceModel& ictKit() {
  static const FaceModel model = [] {
    auto loaded = loadIctFaceKit(test::dataPath("ict-facekit"));
    if (!loaded) throw std::runtime_error(loaded.error().message());
    return std::move(*loaded);
  }();
  return model;
}

}  // namespace ira::face

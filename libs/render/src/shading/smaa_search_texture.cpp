#include "ira/render/shading/smaa_search_texture.h"

#include <algorithm>
#include <cmath>

#include "ira/core/check.h"

namespace ira::render::shading {

float smaaSearchFetch(int a, int b) {
  IRA_CHECK((a == 0 || a == 1) && (b == 0 || b == 1), "smaaSearchFetch: edges are 0 or 1");
  return 0.75f * float(a) + 0.25f * float(b);
}

int smaaSearchLength(int a, int b) {
  IRA_CHECK((a == 0 || a == 1) && (b == 0 || b == 1), "smaaSearchLength: edges are 0 or 1");
  return a == 0 ? 0 : (b == 0 ? 1 : 2);
}

int SmaaSearchTexture::decode(float v) const {
  const int i = std::clamp(int(std::lround(v * float(kSmaaSearchEntries - 1))), 0,
                           kSmaaSearchEntries - 1);
  return int(texels[std::size_t(i)]);
}

SmaaSearchTexture makeSmaaSearchTexture() {
  SmaaSearchTexture texture;
  texture.texels.resize(kSmaaSearchEntries);
  for (int i = 0; i < kSmaaSearchEntries; ++i) {
    const float v = float(i) / float(kSmaaSearchEntries - 1);
    float best = 2.0f;
    int length = 0;
    for (int a = 0; a <= 1; ++a) {
      for (int b = 0; b <= 1; ++b) {
        const float distance = std::abs(v - smaaSearchFetch(a, b));
        if (distance < best) {
          best = distance;
          length = smaaSearchLength(a, b);
        }
      }
    }
    texture.texels[std::size_t(i)] = float(length);
  }
  return texture;
}

}  // namespace ira::render::shading

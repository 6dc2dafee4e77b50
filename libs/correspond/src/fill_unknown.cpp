#include "ira/correspond/fill_unknown.h"

#include <algorithm>
#include <vector>

#include "ira/core/check.h"
#include "ira/core/parallel.h"

namespace ira::correspond {
namespace {

struct Level {
  image::Image field;        // W x H x C
  std::vector<uint8_t> known;  // W x H
};

// One level up: the mean of the known children of each 2 x 2 block (odd sizes: the last row /
// column of blocks has fewer children).
Level coarser(const Level& l) {
  const int w = l.field.width(), h = l.field.height(), c = l.field.channels();
  const int cw = (w + 1) / 2, ch = (h + 1) / 2;
  Level out{image::Image(cw, ch, c, 0.0f), std::vector<uint8_t>(std::size_t(cw) * std::size_t(ch), 0)};
  parallelFor(0, std::size_t(ch), [&](std::size_t yy) {
    const int y = int(yy);
    std::vector<float> sum(static_cast<std::size_t>(c));
    for (int x = 0; x < cw; ++x) {
      std::fill(sum.begin(), sum.end(), 0.0f);
      int n = 0;
      for (int dy = 0; dy < 2; ++dy) {
        for (int dx = 0; dx < 2; ++dx) {
          const int sx = 2 * x + dx, sy = 2 * y + dy;
          if (sx >= w || sy >= h || !l.known[std::size_t(sy) * std::size_t(w) + std::size_t(sx)]) continue;
          ++n;
          for (int k = 0; k < c; ++k) sum[std::size_t(k)] += l.field.at(sx, sy, k);
        }
      }
      if (n == 0) continue;
      out.known[std::size_t(y) * std::size_t(cw) + std::size_t(x)] = 1;
      for (int k = 0; k < c; ++k) out.field.at(x, y, k) = sum[std::size_t(k)] / float(n);
    }
  });
  return out;
}

// Unknown pixels of `l` from the bilinear upsampling of the filled coarser level.
void initialiseFrom(Level& l, const image::Image& coarse) {
  const int w = l.field.width(), h = l.field.height(), c = l.field.channels();
  const int cw = coarse.width(), ch = coarse.height();
  parallelFor(0, std::size_t(h), [&](std::size_t yy) {
    const int y = int(yy);
    for (int x = 0; x < w; ++x) {
      if (l.known[std::size_t(y) * std::size_t(w) + std::size_t(x)]) continue;
      const float fx = std::clamp((float(x) + 0.5f) * 0.5f - 0.5f, 0.0f, float(cw - 1));
      const float fy = std::clamp((float(y) + 0.5f) * 0.5f - 0.5f, 0.0f, float(ch - 1));
      const int x0 = int(fx), y0 = int(fy), x1 = std::min(x0 + 1, cw - 1), y1 = std::min(y0 + 1, ch - 1);
      const float ax = fx - float(x0), ay = fy - float(y0);
      for (int k = 0; k < c; ++k) {
        l.field.at(x, y, k) = (1 - ay) * ((1 - ax) * coarse.at(x0, y0, k) + ax * coarse.at(x1, y0, k)) +
                              ay * ((1 - ax) * coarse.at(x0, y1, k) + ax * coarse.at(x1, y1, k));
      }
    }
  });
}

// Red-black Gauss-Seidel sweeps of Laplace's equation on the unknown pixels (clamped border:
// neighbours outside the image are left out).
void relax(Level& l, int sweeps) {
  const int w = l.field.width(), h = l.field.height(), c = l.field.channels();
  for (int s = 0; s < sweeps; ++s) {
    for (int colour = 0; colour < 2; ++colour) {
      parallelFor(0, std::size_t(h), [&](std::size_t yy) {
        const int y = int(yy);
        for (int x = (y + colour) & 1; x < w; x += 2) {
          if (l.known[std::size_t(y) * std::size_t(w) + std::size_t(x)]) continue;
          for (int k = 0; k < c; ++k) {
            float sum = 0.0f;
            int n = 0;
            if (x > 0) sum += l.field.at(x - 1, y, k), ++n;
            if (x + 1 < w) sum += l.field.at(x + 1, y, k), ++n;
            if (y > 0) sum += l.field.at(x, y - 1, k), ++n;
            if (y + 1 < h) sum += l.field.at(x, y + 1, k), ++n;
            if (n > 0) l.field.at(x, y, k) = sum / float(n);
          }
        }
      });
    }
  }
}

}  // namespace

void fillUnknown(image::Image& field, const image::Image& known, int sweepsPerLevel) {
  IRA_CHECK(!field.empty(), "fillUnknown: empty field");
  IRA_CHECK(known.width() == field.width() && known.height() == field.height() && known.channels() == 1,
            "fillUnknown: known must be W x H x 1 of the field's size");
  const int w = field.width(), h = field.height();
  Level base{field, std::vector<uint8_t>(std::size_t(w) * std::size_t(h), 0)};
  bool any = false, all = true;
  for (std::size_t i = 0; i < base.known.size(); ++i) {
    base.known[i] = known.data()[i] >= 0.5f ? 1 : 0;
    any = any || base.known[i];
    all = all && base.known[i];
  }
  if (all) return;
  if (!any) {
    std::fill(field.values().begin(), field.values().end(), 0.0f);
    return;
  }
  std::vector<Level> levels;
  levels.push_back(std::move(base));
  while (levels.back().field.width() > 1 || levels.back().field.height() > 1) {
    levels.push_back(coarser(levels.back()));
    const Level& top = levels.back();
    if (std::all_of(top.known.begin(), top.known.end(), [](uint8_t k) { return k != 0; })) break;
  }
  // The coarsest level: everything known (the loop stops there or at 1 x 1, which is known
  // because some pixel is).
  for (std::size_t i = levels.size() - 1; i-- > 0;) {
    initialiseFrom(levels[i], levels[i + 1].field);
    relax(levels[i], std::max(0, sweepsPerLevel));
  }
  field = std::move(levels[0].field);
}

}  // namespace ira::correspond

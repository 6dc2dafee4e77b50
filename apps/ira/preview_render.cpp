#include "preview_render.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ira/image/sampling.h"

namespace ira::cli {

namespace {

struct ProjectedVertex {
  Vec3f screen;  // x, y in pixels, z = depth (larger = nearer)
};

}  // namespace

image::Image renderPreview(const mesh::Mesh& m, const std::vector<Vec3f>& vertexNormals,
                           const PreviewOptions& o) {
  IRA_CHECK(vertexNormals.size() == m.vertexCount(), "one normal per position");
  IRA_CHECK(o.albedo == nullptr || (o.albedo->channels() >= 3 && o.albedo->channels() <= 4),
            "albedo texture must be RGB or RGBA");
  IRA_CHECK(o.vertexColors == nullptr || o.vertexColors->size() == m.vertexCount(), "one colour per position");
  image::Image out(o.width, o.height, 3, o.background);
  if (m.vertexCount() == 0) return out;

  const float yaw = o.yawDegrees * float(kPi) / 180.0f;
  const Mat3f rotation = Eigen::AngleAxisf(yaw, Vec3f::UnitY()).toRotationMatrix();
  AlignedBox3f box;
  std::vector<Vec3f> view(m.vertexCount());
  for (std::size_t i = 0; i < m.vertexCount(); ++i) {
    view[i] = rotation * m.positions[i];
    box.extend(view[i]);
  }
  const Vec3f size = box.sizes();
  const float scale = 0.92f * std::min(o.width / std::max(size.x(), 1e-6f), o.height / std::max(size.y(), 1e-6f));
  const Vec3f centre = box.center();
  std::vector<ProjectedVertex> projected(m.vertexCount());
  for (std::size_t i = 0; i < m.vertexCount(); ++i) {
    const Vec3f p = view[i] - centre;
    projected[i].screen = Vec3f(o.width * 0.5f + p.x() * scale, o.height * 0.5f - p.y() * scale, p.z());
  }

  const Vec3f key = Vec3f(0.4f, 0.5f, 0.75f).normalized();
  const Vec3f fill = Vec3f(-0.6f, -0.1f, 0.5f).normalized();
  std::vector<float> depth(static_cast<std::size_t>(o.width) * o.height, -std::numeric_limits<float>::infinity());

  // Serial raster over triangles of each face (fan); previews are small.
  for (std::size_t f = 0; f < m.faceCount(); ++f) {
    const std::uint32_t n = m.faceSize(f);
    for (std::uint32_t k = 1; k + 1 < n; ++k) {
      const std::uint32_t c[3] = {m.corner(f, 0), m.corner(f, k), m.corner(f, k + 1)};
      const Vec3f& a = projected[m.cornerPosition[c[0]]].screen;
      const Vec3f& b = projected[m.cornerPosition[c[1]]].screen;
      const Vec3f& d = projected[m.cornerPosition[c[2]]].screen;
      const float area = (b.x() - a.x()) * (d.y() - a.y()) - (b.y() - a.y()) * (d.x() - a.x());
      if (std::abs(area) < 1e-12f) continue;
      const int x0 = std::max(0, int(std::floor(std::min({a.x(), b.x(), d.x()}))));
      const int x1 = std::min(o.width - 1, int(std::ceil(std::max({a.x(), b.x(), d.x()}))));
      const int y0 = std::max(0, int(std::floor(std::min({a.y(), b.y(), d.y()}))));
      const int y1 = std::min(o.height - 1, int(std::ceil(std::max({a.y(), b.y(), d.y()}))));
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          const float px = x + 0.5f;
          const float py = y + 0.5f;
          const float w0 = ((b.x() - px) * (d.y() - py) - (b.y() - py) * (d.x() - px)) / area;
          const float w1 = ((d.x() - px) * (a.y() - py) - (d.y() - py) * (a.x() - px)) / area;
          const float w2 = 1.0f - w0 - w1;
          if (w0 < 0 || w1 < 0 || w2 < 0) continue;
          const float z = w0 * a.z() + w1 * b.z() + w2 * d.z();
          float& zbuf = depth[static_cast<std::size_t>(y) * o.width + x];
          if (z <= zbuf) continue;
          zbuf = z;
          Vec3f normal = rotation * (w0 * vertexNormals[m.cornerPosition[c[0]]] +
                                     w1 * vertexNormals[m.cornerPosition[c[1]]] +
                                     w2 * vertexNormals[m.cornerPosition[c[2]]]);
          if (normal.squaredNorm() > 0) normal.normalize();
          Vec3f color = o.baseColor;
          if (o.vertexColors != nullptr) {
            color = w0 * (*o.vertexColors)[m.cornerPosition[c[0]]] + w1 * (*o.vertexColors)[m.cornerPosition[c[1]]] +
                    w2 * (*o.vertexColors)[m.cornerPosition[c[2]]];
          }
          if (o.albedo != nullptr && m.hasUvs() && m.cornerUv[c[0]] != mesh::kNoIndex &&
              m.cornerUv[c[1]] != mesh::kNoIndex && m.cornerUv[c[2]] != mesh::kNoIndex) {
            const Vec2f uv = w0 * m.uvs[m.cornerUv[c[0]]] + w1 * m.uvs[m.cornerUv[c[1]]] +
                             w2 * m.uvs[m.cornerUv[c[2]]];
            float rgb[4] = {0, 0, 0, 0};
            image::sample(*o.albedo, uv.x() * o.albedo->width(), (1.0f - uv.y()) * o.albedo->height(), rgb,
                          image::Interpolation::kBilinear, image::BorderMode::kClamp);
            color = Vec3f(rgb[0], rgb[1], rgb[2]);
          }
          const float lit = 0.85f * std::max(0.0f, normal.dot(key)) + 0.25f * std::max(0.0f, normal.dot(fill)) + 0.06f;
          float* pixel = out.pixel(x, y);
          for (int ch = 0; ch < 3; ++ch) pixel[ch] = color[ch] * lit;
        }
      }
    }
  }
  return out;
}

}  // namespace ira::cli

#include "ira/stress/gpu/stress_comparison.h"

#include <algorithm>
#include <cmath>

#include "ira/render/shading/light_evaluation.h"
#include "ira/render/shading/srgb.h"
#include "ira/render/vk/transfer.h"
#include "ira/render/vk/vulkan_context.h"

namespace ira::stress {
namespace {

image::Image encodeNormal(const image::Image& unit) {
  image::Image out(unit.width(), unit.height(), 3);
  for (int y = 0; y < unit.height(); ++y) {
    for (int x = 0; x < unit.width(); ++x) {
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = unit.at(x, y, c) * 0.5f + 0.5f;
    }
  }
  return out;
}

render::Material skinMaterial() {
  render::Material m;
  m.albedo = Vec3f::Ones();
  m.specularScale = 0.5f;
  return m;
}

// sRGB-encoded luma and RGB of a linear output image.
float encoded(const image::Image& img, int x, int y, int c) {
  return render::shading::linearToSrgb(std::clamp(img.at(x, y, c), 0.0f, 1.0f));
}

}  // namespace

Expected<std::unique_ptr<StressComparison>> StressComparison::create(render::VulkanContext& ctx,
                                                                     const rig::MeshSequence& dense,
                                                                     const rig::SkinnedRig& rig, const StressMaps& maps,
                                                                     const face::SkinMaps& neutral,
                                                                     const face::SkinMapParams& skin, std::uint32_t size,
                                                                     const CompareBlend& blend) {
  std::unique_ptr<StressComparison> c(new StressComparison());
  c->ctx_ = &ctx;
  c->dense_ = &dense;
  c->rig_ = &rig;
  c->neutral_ = &neutral;
  c->skin_ = skin;
  IRA_TRY_ASSIGN(c->renderer_, render::Renderer::create(ctx, {size, size}));
  render::Material game = skinMaterial();
  const StressMapSet* sets[] = {&maps.rest, &maps.compression, &maps.stretch};
  for (int s = 0; s < 3; ++s) {
    game.stress.normal[s] = &sets[s]->normal;
    game.stress.albedo[s] = &sets[s]->albedo;
    game.stress.displacement[s] = &sets[s]->displacement;
  }
  game.stress.compressionRange = game.stress.stretchRange = blend.range;
  game.stress.deadZone = blend.deadZone;
  game.stress.parallax = blend.parallax;
  IRA_TRY_ASSIGN(c->game_, c->renderer_->addMesh(rig.mesh, game));
  IRA_TRY_ASSIGN(c->deformer_, render::GpuMeshDeformer::create(ctx, rig.mesh, c->renderer_->gpuMesh(c->game_)));
  IRA_TRY_ASSIGN(c->stress_, render::GpuStressDeformer::create(ctx, rig.mesh, c->renderer_->stressBuffer(c->game_)));
  IRA_TRY_ASSIGN(c->positions_, render::createBuffer(ctx, rig.vertexCount() * 3 * sizeof(float),
                                                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                     render::MemoryUsage::kGpuOnly));
  if (rig.influences == 4) {
    IRA_TRY_ASSIGN(c->skinning_, render::GpuSkinning::create(ctx, rig.mesh.positions, rig.joints, rig.weights,
                                                             rig.boneCount()));
  }
  StressComparison* self = c.get();
  c->renderer_->addComputeStep([self](VkCommandBuffer cmd) {
    const render::Buffer* positions = &self->positions_;
    if (self->skinning_) {
      self->skinning_->record(cmd);
      positions = &self->skinning_->output();
    }
    self->deformer_->record(cmd, *positions);
    self->stress_->record(cmd, *positions);
  });
  AlignedBox3f box;
  for (const Vec3f& p : dense.restMesh.positions) box.extend(p);
  // The face (the front of the region's box), lit from the upper left.
  c->input_.camera = render::Camera::framing(box, Vec3f::UnitZ(), 30.0f, 1.7f);
  c->input_.camera.target.y() += 0.1f * box.sizes().y();
  c->input_.camera.position.y() += 0.1f * box.sizes().y();
  c->input_.lights = {render::shading::makeDirectionalLight(Vec3f(0.4f, -0.35f, -1.0f).normalized(), Vec3f::Ones(), 6.0f)};
  c->input_.ambient = Vec3f::Constant(0.25f);
  return c;
}

StressComparison::~StressComparison() {
  if (!renderer_) return;
  ctx_->waitIdle();
  renderer_->clearComputeSteps();
  stress_.reset();
  deformer_.reset();
  skinning_.reset();
  render::destroyBuffer(*ctx_, positions_);
  renderer_.reset();
}

Expected<CompareFrame> StressComparison::render(std::size_t frame) {
  CompareFrame out;
  // The dense source with its own expression maps at this frame.
  mesh::Mesh posed = dense_->restMesh;
  posed.positions = dense_->frames[frame];
  posed.normals.clear();
  posed.cornerNormal.clear();
  const face::SkinMaps expression = face::makeExpressionSkinMaps(*neutral_, dense_->restMesh, posed.positions, skin_);
  const image::Image normal = encodeNormal(expression.normal);
  render::Material source = skinMaterial();
  source.albedoMap = &expression.albedo;
  source.normalMap = &normal;
  for (std::uint32_t i : sourceInstances_) renderer_->setVisible(i, false);
  IRA_TRY_ASSIGN(const std::uint32_t instance, renderer_->addMesh(posed, source));
  sourceInstances_.push_back(instance);
  renderer_->setVisible(game_, false);
  IRA_TRY(renderer_->render(input_));
  IRA_TRY_ASSIGN(out.source, renderer_->readOutput());
  IRA_TRY_ASSIGN(const image::Image sourceHdr, renderer_->readHdr());
  renderer_->setVisible(instance, false);
  renderer_->setVisible(game_, true);

  if (skinning_) {
    const std::size_t bones = rig_->boneCount();
    skinning_->setBones(std::span(rig_->boneTransforms).subspan(frame * bones, bones));
  } else {
    const std::vector<Vec3f> skinned = rig::skinFrame(*rig_, frame);
    std::vector<float> flat;
    flat.reserve(3 * skinned.size());
    for (const Vec3f& p : skinned) flat.insert(flat.end(), {p.x(), p.y(), p.z()});
    IRA_TRY(render::uploadBuffer(*ctx_, positions_, std::as_bytes(std::span(flat))));
  }
  IRA_TRY(renderer_->setStressEnabled(game_, true));
  IRA_TRY(renderer_->render(input_));
  IRA_TRY_ASSIGN(out.stressed, renderer_->readOutput());
  IRA_TRY_ASSIGN(const image::Image gameHdr, renderer_->readHdr());
  IRA_TRY(renderer_->setStressEnabled(game_, false));
  IRA_TRY(renderer_->render(input_));
  IRA_TRY_ASSIGN(out.restOnly, renderer_->readOutput());
  const int w = out.source.width(), h = out.source.height();
  out.mask.assign(static_cast<std::size_t>(w) * h, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      out.mask[static_cast<std::size_t>(y) * w + x] = sourceHdr.at(x, y, 3) > 0.0f && gameHdr.at(x, y, 3) > 0.0f;
    }
  }
  return out;
}

CompareScores StressComparison::score(const CompareFrame& f) {
  const int w = f.source.width(), h = f.source.height();
  auto psnr = [&](const image::Image& img) {
    double sum = 0.0;
    std::size_t n = 0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        if (!f.mask[static_cast<std::size_t>(y) * w + x]) continue;
        for (int c = 0; c < 3; ++c) {
          const double d = encoded(img, x, y, c) - encoded(f.source, x, y, c);
          sum += d * d;
          ++n;
        }
      }
    }
    return n ? 10.0 * std::log10(1.0 / std::max(sum / double(n), 1e-12)) : 0.0;
  };
  auto luma = [&](const image::Image& img, int x, int y) {
    return 0.299 * encoded(img, x, y, 0) + 0.587 * encoded(img, x, y, 1) + 0.114 * encoded(img, x, y, 2);
  };
  // SSIM (Wang et al. 2004) with 7x7 windows over masked pixels, C1 = (0.01)^2, C2 = (0.03)^2.
  auto ssim = [&](const image::Image& img) {
    constexpr int r = 3;
    constexpr double c1 = 1e-4, c2 = 9e-4;
    double total = 0.0;
    std::size_t count = 0;
    for (int y = r; y < h - r; ++y) {
      for (int x = r; x < w - r; ++x) {
        if (!f.mask[static_cast<std::size_t>(y) * w + x]) continue;
        double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
        int n = 0;
        for (int dy = -r; dy <= r; ++dy) {
          for (int dx = -r; dx <= r; ++dx) {
            if (!f.mask[static_cast<std::size_t>(y + dy) * w + x + dx]) continue;
            const double a = luma(f.source, x + dx, y + dy), b = luma(img, x + dx, y + dy);
            sa += a;
            sb += b;
            saa += a * a;
            sbb += b * b;
            sab += a * b;
            ++n;
          }
        }
        const double ma = sa / n, mb = sb / n;
        const double va = saa / n - ma * ma, vb = sbb / n - mb * mb, cov = sab / n - ma * mb;
        total += ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
        ++count;
      }
    }
    return count ? total / double(count) : 0.0;
  };
  return {psnr(f.stressed), psnr(f.restOnly), ssim(f.stressed), ssim(f.restOnly)};
}

image::Image sideBySide(const std::vector<const image::Image*>& images) {
  const int w = images[0]->width(), h = images[0]->height(), gap = 4;
  image::Image out(static_cast<int>(images.size()) * (w + gap) - gap, h, 3, 1.0f);
  for (std::size_t i = 0; i < images.size(); ++i) {
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        for (int c = 0; c < 3; ++c) out.at(static_cast<int>(i) * (w + gap) + x, y, c) = images[i]->at(x, y, c);
      }
    }
  }
  return out;
}

}  // namespace ira::stress

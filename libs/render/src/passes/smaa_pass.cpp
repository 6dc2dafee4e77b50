#include "ira/render/passes/smaa_pass.h"

#include <algorithm>
#include <cstring>
#include <utility>
#include <vector>

#include "ira/render/shading/smaa_area_texture.h"
#include "ira/render/shading/smaa_search_texture.h"
#include "ira/render/vk/barriers.h"
#include "ira/render/vk/sampler.h"
#include "ira/render/vk/transfer.h"
#include "ira/render/vk/vulkan_context.h"
#include "post_pipeline.h"
#include "temporal_data.h"

namespace ira::render {
namespace {

constexpr VkFormat kEdgesFormat = VK_FORMAT_R16G16_SFLOAT;
constexpr VkFormat kWeightsFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kAreaFormat = VK_FORMAT_R32G32_SFLOAT;

struct Push {
  gpu::vec4 params;
  gpu::vec4 params2;  // smaa_weights.frag: corner rounding; smaa_resolve.frag: history filter
  gpu::vec4 params3;  // smaa_weights.frag: diagonal patterns
};

class SmaaPassImpl final : public SmaaPass {
 public:
  std::string_view name() const override { return "smaa"; }
  PassResources resources() const override { return {{"ldr", "velocity"}, {"ldr"}}; }
  SmaaParams& params() override { return params_; }
  GpuImage& edgesImage() override { return edges_; }
  GpuImage& weightsImage() override { return weights_; }
  void resetHistory() override { historyValid_ = false; }

  Status prepare(VulkanContext& ctx, const FrameTargets& targets) override {
    if (!edgesPipeline_.pipeline) {
      edgesPipeline_ = detail::createPostPipeline(ctx, "smaa_edges.frag", {kEdgesFormat}, 1,
                                                  sizeof(Push));
      weightsPipeline_ = detail::createPostPipeline(ctx, "smaa_weights.frag", {kWeightsFormat},
                                                    4, sizeof(Push));
      blendPipeline_ =
          detail::createPostPipeline(ctx, "smaa_blend.frag", {kLdrFormat}, 2, sizeof(Push));
      resolvePipeline_ = detail::createPostPipeline(
          ctx, "smaa_resolve.frag", {kLdrFormat, kLdrFormat, kVelocityFormat}, 5, sizeof(Push));
      SamplerDesc linear;
      linear.mipmap = VK_SAMPLER_MIPMAP_MODE_NEAREST;
      linear.address = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
      linearClamp_ = createSampler(ctx, linear);
      const shading::SmaaAreaTexture area = shading::makeSmaaAreaTexture();
      ImageDesc desc;
      desc.width = std::uint32_t(area.width);
      desc.height = std::uint32_t(area.size * area.layers);
      desc.format = kAreaFormat;
      IRA_TRY_ASSIGN(area_, createImage(ctx, desc));
      std::vector<std::byte> bytes(area.texels.size() * 2 * sizeof(float));
      for (std::size_t i = 0; i < area.texels.size(); ++i) {
        const float pair[2] = {area.texels[i].x(), area.texels[i].y()};
        std::memcpy(bytes.data() + i * sizeof(pair), pair, sizeof(pair));
      }
      IRA_TRY(uploadImage(ctx, area_, bytes));
      const shading::SmaaSearchTexture search = shading::makeSmaaSearchTexture();
      ImageDesc searchDesc;
      searchDesc.width = std::uint32_t(search.texels.size());
      searchDesc.height = 1;
      searchDesc.format = VK_FORMAT_R32_SFLOAT;
      IRA_TRY_ASSIGN(search_, createImage(ctx, searchDesc));
      std::vector<std::byte> searchBytes(search.texels.size() * sizeof(float));
      std::memcpy(searchBytes.data(), search.texels.data(), searchBytes.size());
      IRA_TRY(uploadImage(ctx, search_, searchBytes));
    }
    releaseImages(ctx);
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    auto make = [&](GpuImage& image, VkFormat format) -> Status {
      ImageDesc desc;
      desc.width = targets.width;
      desc.height = targets.height;
      desc.format = format;
      desc.usage = usage;
      IRA_TRY_ASSIGN(image, createImage(ctx, desc));
      return {};
    };
    IRA_TRY(make(edges_, kEdgesFormat));
    IRA_TRY(make(weights_, kWeightsFormat));
    for (int i = 0; i < 2; ++i) {
      IRA_TRY(make(historyColor_[i], kLdrFormat));
      IRA_TRY(make(historyVelocity_[i], kVelocityFormat));
    }
    historyValid_ = false;
    return {};
  }

  void record(FrameContext& frame) override {
    if (order() != ToneMapOrder::kOption1) recordNow(frame);
  }

  void recordNow(FrameContext& frame) override {
    FrameTargets& t = frame.targets;
    const float linear = order() == ToneMapOrder::kOption2 ? 1.0f : 0.0f;
    Push edges;
    edges.params = {params_.threshold,
                    params_.edges == SmaaEdgeMode::kLuma    ? 0.0f
                    : params_.edges == SmaaEdgeMode::kColor ? 1.0f
                                                            : 2.0f,
                    params_.localContrast, params_.depthThreshold};
    edges.params2 = {params_.predication ? 1.0f : 0.0f, params_.predicationThreshold,
                     params_.predicationScale, params_.predicationStrength};
    detail::drawPost(frame, edgesPipeline_, {{&t.ldr, frame.pointSampler}}, {&edges_}, &edges);
    Push weights;
    const int steps = std::clamp(params_.searchSteps, 2, shading::kSmaaMaxDistance);
    // T2x: the subsample offsets of this frame's jitter (heights towards the pixel above / on
    // the left, i.e. -y / -x: offset = +jitter, see smaa_area_texture.h).
    const float jx = frame.frame.temporal.jitter.x, jy = frame.frame.temporal.jitter.y;
    const bool jittered = params_.mode == SmaaMode::kT2x && frame.frame.temporal.params.y > 0.5f;
    weights.params = {float(steps), float(shading::kSmaaMaxDistance),
                      float(jittered ? shading::smaaSubsampleLayer(jy) : 0),
                      float(jittered ? shading::smaaSubsampleLayer(jx) : 0)};
    // > 1: corner detection off (smaa_weights.frag).
    weights.params2 = {
        params_.cornerDetection ? std::clamp(params_.cornerRounding, 0.0f, 1.0f) : 2.0f,
        params_.searchTexture ? 1.0f : 0.0f, float(shading::kSmaaSearchEntries - 1), 0.0f};
    // Diagonal patterns: steps (0 = off), the diagonal layer of this frame's jitter (o, -o),
    // the minimum run length and Dd (smaa_area_texture.h).
    const bool antiDiagonalJitter = jittered && jx == -jy;
    weights.params3 = {
        params_.diagonalDetection
            ? float(std::clamp(params_.diagonalSteps, 1, shading::kSmaaMaxDiagonalDistance - 2))
            : 0.0f,
        float(antiDiagonalJitter ? shading::smaaSubsampleLayer(jx) : 0),
        float(std::max(params_.diagonalMinLength, 2)), float(shading::kSmaaMaxDiagonalDistance)};
    detail::drawPost(frame, weightsPipeline_,
                     {{&edges_, frame.pointSampler},
                      {&area_, frame.pointSampler},
                      {&search_, frame.pointSampler},
                      {&edges_, linearClamp_}},
                     {&weights_},
                     &weights);
    const float data = params_.antialiasData ? 1.0f : 0.0f;
    if (params_.mode == SmaaMode::k1x) {
      Push blend;
      blend.params = {data, linear, 0.0f, 0.0f};
      detail::drawPost(frame, blendPipeline_,
                       {{&t.ldr, frame.pointSampler}, {&weights_, frame.pointSampler}},
                       {&t.ldrScratch}, &blend);
      historyValid_ = false;
    } else {
      const int current = int(frame.frameIndex & 1u);
      const int previous = 1 - current;
      Push resolve;
      resolve.params = {params_.reprojectionWeight,
                        params_.enhancedReprojection ? params_.enhancedWeight : -1.0f,
                        historyValid_ ? 1.0f : 0.0f, data + 2.0f * linear};
      resolve.params2 = {params_.historyFilter == SmaaHistoryFilter::kCatmullRom ? 1.0f : 0.0f,
                         0.0f, 0.0f, 0.0f};
      detail::drawPost(frame, resolvePipeline_,
                       {{&t.ldr, frame.pointSampler},
                        {&weights_, frame.pointSampler},
                        {&t.velocity, frame.pointSampler},
                        {&historyColor_[previous], linearClamp_},
                        {&historyVelocity_[previous], linearClamp_}},
                       {&t.ldrScratch, &historyColor_[current], &historyVelocity_[current]},
                       &resolve);
      historyValid_ = true;
    }
    std::swap(t.ldr, t.ldrScratch);
  }

  void release(VulkanContext& ctx) override {
    detail::destroyPostPipeline(ctx, edgesPipeline_);
    detail::destroyPostPipeline(ctx, weightsPipeline_);
    detail::destroyPostPipeline(ctx, blendPipeline_);
    detail::destroyPostPipeline(ctx, resolvePipeline_);
    destroySampler(ctx, linearClamp_);
    destroyImage(ctx, area_);
    destroyImage(ctx, search_);
    releaseImages(ctx);
  }

 private:
  void releaseImages(VulkanContext& ctx) {
    destroyImage(ctx, edges_);
    destroyImage(ctx, weights_);
    for (int i = 0; i < 2; ++i) {
      destroyImage(ctx, historyColor_[i]);
      destroyImage(ctx, historyVelocity_[i]);
    }
  }

  SmaaParams params_;
  detail::PostPipeline edgesPipeline_, weightsPipeline_, blendPipeline_, resolvePipeline_;
  VkSampler linearClamp_ = VK_NULL_HANDLE;
  GpuImage area_, search_, edges_, weights_;
  GpuImage historyColor_[2], historyVelocity_[2];
  bool historyValid_ = false;
};

}  // namespace

std::unique_ptr<SmaaPass> makeSmaaPass() { return std::make_unique<SmaaPassImpl>(); }

bool wantsTemporalJitter(const PassGraph& graph) {
  auto* smaa = dynamic_cast<SmaaPass*>(graph.find("smaa"));
  return smaa && smaa->enabled() && smaa->params().mode == SmaaMode::kT2x;
}

Vec2f t2xJitter(std::uint64_t frameIndex) {
  return (frameIndex & 1u) ? Vec2f(gpu::kT2xJitterX1, gpu::kT2xJitterY1)
                           : Vec2f(gpu::kT2xJitterX0, gpu::kT2xJitterY0);
}

}  // namespace ira::render

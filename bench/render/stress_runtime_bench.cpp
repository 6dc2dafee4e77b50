// ira_bench_stress_runtime: the run-time cost of stress-driven detail (issue 10: "the run-time
// stress pass cost on lavapipe at 1280x720"). The ICT-FaceKit head (26,719 vertices) deformed
// every frame by uploaded positions (a breathing scale about the head centre), drawn at 1280x720
// (a) without stress maps: GpuMeshDeformer only, and (b) with 1024^2 rest / compression /
// stretch map sets: GpuMeshDeformer + GpuStressDeformer (edge-length stress + scatter to the
// render vertices) and the per-pixel blend of the three sets in the forward pass (normal, albedo,
// parallax). Reports median per-pass GPU ms (timestamps), the frame's fence wait, and the stress
// dispatch alone as wall time over repeated submits (lavapipe's timestamps do not enclose compute
// work, see docs/render.md). Prints JSON, and writes it to the optional file argument.
//   build/release/bench/render/ira_bench_stress_runtime [out.json]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ira/core/atomic_file.h"
#include "ira/face/ict_facekit.h"
#include "ira/render/deform/gpu_mesh_deformer.h"
#include "ira/render/deform/gpu_stress_deformer.h"
#include "ira/render/renderer.h"
#include "ira/render/shading/light_evaluation.h"
#include "ira/render/vk/transfer.h"
#include "ira/render/vk/vulkan_context.h"

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

int fail(const std::string& message) {
  std::cerr << "ira_bench_stress_runtime: " << message << "\n";
  return 1;
}

constexpr int kWarmup = 2;
constexpr int kFrames = 6;
constexpr int kMapSize = 1024;
constexpr int kDispatches = 50;

// A map with fine stripes (content does not change the cost; it keeps the sampler honest).
ira::image::Image stripes(float a, float b, int channels, float period) {
  ira::image::Image img(kMapSize, kMapSize, channels);
  for (int y = 0; y < kMapSize; ++y) {
    for (int x = 0; x < kMapSize; ++x) {
      const float t = 0.5f + 0.5f * std::sin(float(y) * 6.2831853f / period);
      for (int c = 0; c < channels; ++c) img.at(x, y, c) = a + (b - a) * t;
    }
  }
  return img;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ira;
  const char* env = std::getenv("IRA_DATA");
  const std::filesystem::path data = env && *env ? env : IRA_BENCH_DATA_DIR;
  face::IctLoadOptions load;
  load.identities = false;
  auto kit = face::loadIctFaceKit(data / "ict-facekit", load);
  if (!kit) return fail(kit.error().message());
  const mesh::Mesh& head = kit->neutral;

  render::ContextParams params;
  params.validation = false;
  auto ctx = render::VulkanContext::create(params);
  if (!ctx) return fail(ctx.error().message());
  const image::Image normal = stripes(0.45f, 0.55f, 3, 9.0f), flat(kMapSize, kMapSize, 3, 0.5f);
  const image::Image albedo = stripes(0.5f, 0.7f, 3, 13.0f), height = stripes(-0.02f, 0.02f, 1, 7.0f);
  image::Image flatNormal = flat;
  for (int y = 0; y < kMapSize; ++y) {
    for (int x = 0; x < kMapSize; ++x) flatNormal.at(x, y, 2) = 1.0f;
  }
  const Vec3f centre = head.bounds().center();
  std::vector<float> flatPositions(head.positions.size() * 3);

  nlohmann::ordered_json report = {{"device", (*ctx)->deviceName()},
                                   {"statistic", "median"},
                                   {"mesh", "ICT-FaceKit generic neutral"},
                                   {"vertices", head.positions.size()},
                                   {"size", "1280x720"},
                                   {"maps", kMapSize},
                                   {"frames", kFrames}};
  for (const bool withStress : {false, true}) {
    auto renderer = render::Renderer::create(**ctx, {1280, 720});
    if (!renderer) return fail(renderer.error().message());
    render::Material skin;
    skin.albedo = {0.72f, 0.52f, 0.42f};
    if (withStress) {
      skin.stress.normal = {&flatNormal, &normal, &normal};
      skin.stress.albedo = {&albedo, &albedo, &albedo};
      skin.stress.displacement = {&height, &height, &height};
    }
    auto instance = (*renderer)->addMesh(head, skin);
    if (!instance) return fail(instance.error().message());
    auto deformer = render::GpuMeshDeformer::create(**ctx, head, (*renderer)->gpuMesh(*instance));
    if (!deformer) return fail(deformer.error().message());
    std::unique_ptr<render::GpuStressDeformer> stress;
    if (withStress) {
      auto created = render::GpuStressDeformer::create(**ctx, head, (*renderer)->stressBuffer(*instance));
      if (!created) return fail(created.error().message());
      stress = std::move(*created);
    }
    auto positions = render::createBuffer(**ctx, flatPositions.size() * sizeof(float),
                                          VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                          render::MemoryUsage::kGpuOnly);
    if (!positions) return fail(positions.error().message());
    render::Buffer* buffer = &*positions;
    render::GpuMeshDeformer* scatter = deformer->get();
    render::GpuStressDeformer* stressStep = stress.get();
    (*renderer)->addComputeStep([buffer, scatter, stressStep](VkCommandBuffer cmd) {
      scatter->record(cmd, *buffer);
      if (stressStep) stressStep->record(cmd, *buffer);
    });
    render::FrameInput input;
    input.camera = render::Camera::framing(head.bounds(), Vec3f::UnitZ(), 25.0f, 0.95f);
    input.lights = {render::shading::makeDirectionalLight(Vec3f(-0.5f, -0.6f, -0.8f).normalized(), Vec3f::Ones(), 4.0f)};
    std::vector<double> waitMs, gpuTotal;
    std::vector<std::pair<std::string, std::vector<double>>> passes;
    for (int f = 0; f < kWarmup + kFrames; ++f) {
      const float s = 1.0f + 0.03f * std::sin(0.7f * float(f));
      for (std::size_t v = 0; v < head.positions.size(); ++v) {
        const Vec3f p = centre + s * (head.positions[v] - centre);
        for (int c = 0; c < 3; ++c) flatPositions[3 * v + std::size_t(c)] = p[c];
      }
      if (auto st = render::uploadBuffer(**ctx, *buffer, std::as_bytes(std::span(flatPositions))); !st) {
        return fail(st.error().message());
      }
      if (auto st = (*renderer)->render(input); !st) return fail(st.error().message());
      if (f < kWarmup) continue;
      const render::FrameStats& stats = (*renderer)->lastFrame();
      waitMs.push_back(stats.waitMs);
      gpuTotal.push_back(stats.gpu.totalMs());
      for (const auto& [name, ms] : stats.gpu.passes) {
        auto it = std::find_if(passes.begin(), passes.end(), [&](const auto& e) { return e.first == name; });
        if (it == passes.end()) it = passes.insert(passes.end(), {name, {}});
        it->second.push_back(ms);
      }
    }
    nlohmann::ordered_json passJson = nlohmann::ordered_json::object();
    for (const auto& [name, values] : passes) passJson[name] = median(values);
    nlohmann::ordered_json entry = {{"frame_wait_ms", median(waitMs)}, {"gpu_total_ms", median(gpuTotal)},
                                    {"gpu_pass_ms", passJson}};
    if (withStress) {
      entry["render_vertices"] = stress->renderVertexCount();
      const auto start = Clock::now();
      for (int i = 0; i < kDispatches; ++i) {
        (*ctx)->submitAndWait([&](VkCommandBuffer cmd) { stress->record(cmd, *buffer); });
      }
      entry["stress_dispatch_wall_ms"] = msSince(start) / kDispatches;
      const auto emptyStart = Clock::now();
      for (int i = 0; i < kDispatches; ++i) (*ctx)->submitAndWait([](VkCommandBuffer) {});
      entry["empty_submit_wall_ms"] = msSince(emptyStart) / kDispatches;
    }
    report[withStress ? "with_stress" : "without_stress"] = entry;
    (*ctx)->waitIdle();
    (*renderer)->clearComputeSteps();
    stress.reset();
    deformer->reset();
    render::destroyBuffer(**ctx, *buffer);
  }
  const std::string text = report.dump(2) + "\n";
  std::cout << text;
  if (argc > 1) {
    if (auto status = writeTextAtomic(argv[1], text); !status) return fail(status.error().message());
  }
  return 0;
}

// ira_bench_post: GPU cost of each post pass (smaa, dof, bloom, grain; issue 7) on the
// ICT-FaceKit head at 1280x720, and the post chain's share of the frame, for SMAA 1x and T2x;
// and SMAA 1x alone with its diagonal patterns on and off.
// Prints JSON and writes it to the optional file argument. Timestamps per pass (GpuTimer).
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ira/core/atomic_file.h"
#include "ira/face/ict_facekit.h"
#include "ira/render/passes/smaa_pass.h"
#include "ira/render/renderer.h"
#include "ira/render/shading/light_evaluation.h"
#include "ira/render/vk/vulkan_context.h"

namespace {

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

constexpr int kWarmup = 2;
constexpr int kFrames = 6;

}  // namespace

int main(int argc, char** argv) {
  using namespace ira;
  const char* env = std::getenv("IRA_DATA");
  const std::filesystem::path data = env && *env ? env : IRA_BENCH_DATA_DIR;
  face::IctLoadOptions load;
  load.identities = false;
  auto kit = face::loadIctFaceKit(data / "ict-facekit", load);
  if (!kit) {
    std::cerr << "ira_bench_post: " << kit.error().message() << "\n";
    return 1;
  }
  render::ContextParams params;
  params.validation = false;
  auto ctx = render::VulkanContext::create(params);
  if (!ctx) {
    std::cerr << "ira_bench_post: " << ctx.error().message() << "\n";
    return 1;
  }
  auto renderer = render::Renderer::create(**ctx, {1280, 720});
  if (!renderer) {
    std::cerr << "ira_bench_post: " << renderer.error().message() << "\n";
    return 1;
  }
  render::Material skin;
  skin.albedo = {0.72f, 0.52f, 0.42f};
  if (auto added = (*renderer)->addMesh(kit->neutral, skin); !added) {
    std::cerr << "ira_bench_post: " << added.error().message() << "\n";
    return 1;
  }
  render::FrameInput input;
  input.camera = render::Camera::framing(kit->neutral.bounds(), Vec3f::UnitZ(), 25.0f, 0.95f);
  input.lights = {render::shading::makeDirectionalLight(Vec3f(-0.5f, -0.6f, -0.8f).normalized(),
                                                        Vec3f::Ones(), 4.0f)};
  nlohmann::ordered_json report = {{"device", (*ctx)->deviceName()},
                                   {"size", "1280x720"},
                                   {"frames", kFrames},
                                   {"warmup_frames", kWarmup},
                                   {"mesh", "ICT-FaceKit generic neutral"},
                                   {"statistic", "median"}};
  auto& graph = (*renderer)->passes();
  auto* smaa = dynamic_cast<render::SmaaPass*>(graph.find("smaa"));
  const char* post[] = {"smaa", "dof", "bloom", "grain"};
  // The last two: SMAA 1x alone with its diagonal patterns on / off (the edges and blending
  // sub-passes are the same, so the difference is the weights pass's diagonal search).
  for (const char* config : {"post_off", "smaa1x_dof_bloom_grain", "t2x_dof_bloom_grain",
                             "smaa1x_only_diagonals_on", "smaa1x_only_diagonals_off"}) {
    const std::string c(config);
    const bool on = c != "post_off";
    const bool smaaOnly = c.starts_with("smaa1x_only");
    for (const char* name : post) graph.setEnabled(name, on && !smaaOnly);
    if (smaaOnly) graph.setEnabled("smaa", true);
    smaa->params().mode = c.starts_with("t2x") ? render::SmaaMode::kT2x : render::SmaaMode::k1x;
    smaa->params().diagonalDetection = c != "smaa1x_only_diagonals_off";
    std::vector<std::pair<std::string, std::vector<double>>> gpu;
    std::vector<double> total, postTotal;
    for (int f = 0; f < kWarmup + kFrames; ++f) {
      if (auto status = (*renderer)->render(input); !status) {
        std::cerr << "ira_bench_post: " << status.error().message() << "\n";
        return 1;
      }
      if (f < kWarmup) continue;
      const render::FrameStats& stats = (*renderer)->lastFrame();
      double postMs = 0.0;
      for (const auto& [name, ms] : stats.gpu.passes) {
        auto it = std::find_if(gpu.begin(), gpu.end(), [&](const auto& e) { return e.first == name; });
        if (it == gpu.end()) it = gpu.insert(gpu.end(), {name, {}});
        it->second.push_back(ms);
        if (std::find_if(std::begin(post), std::end(post), [&](const char* p) { return name == p; }) !=
            std::end(post)) {
          postMs += ms;
        }
      }
      total.push_back(stats.gpu.totalMs());
      postTotal.push_back(postMs);
    }
    nlohmann::ordered_json passes = nlohmann::ordered_json::object();
    for (const auto& [name, values] : gpu) passes[name] = median(values);
    report["configs"][config] = {{"gpu_pass_ms", passes},
                                 {"gpu_total_ms", median(total)},
                                 {"post_ms", median(postTotal)},
                                 {"post_fraction", median(total) > 0 ? median(postTotal) / median(total) : 0.0}};
  }
  const std::string text = report.dump(2) + "\n";
  std::cout << text;
  if (argc > 1) {
    if (auto status = writeTextAtomic(argv[1], text); !status) {
      std::cerr << "ira_bench_post: " << status.error().message() << "\n";
      return 1;
    }
  }
  return 0;
}

// Blendshape rig speed on the full ICT-FaceKit head (26,719 vertices, 57 expressions):
//  - BM_RigEvaluateSpeech/T: evaluate() over the 240 frames of performances/speech_8s.csv (read,
//    mapped by the shipped ARKit table, eye and head rotations applied), T worker threads.
//  - BM_RigEvaluateRandom/T: 20 random active expressions per frame plus gaze and head motion.
//  - BM_LoadIctFaceKit: loadIctFaceKit() of the whole kit (57 expressions + 10 identities).
// Each reports wall-clock ms per frame (ms_per_frame) or per load (ms_per_load).
//
// Run:  cmake --build build/release --target ira_bench_face_rig
//       build/release/bench/ira_bench_face_rig [--benchmark_out=rig.json --benchmark_out_format=json]
//       IRA_DATA=/path/to/shared/data build/release/bench/ira_bench_face_rig

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "ira/core/parallel.h"
#include "ira/face/blendshape_rig.h"
#include "ira/face/arkit_mapping.h"
#include "ira/face/ict_facekit.h"
#include "ira/face/performance_csv.h"
#include "ira/face/performance_pose.h"

namespace {

namespace fs = std::filesystem;
using ira::face::FaceModel;
using ira::face::RigPose;

fs::path dataDir() {
  const char* env = std::getenv("IRA_DATA");
  return env != nullptr && *env != '\0' ? fs::path(env) : fs::path(IRA_BENCH_DATA_DIR);
}

const FaceModel& kit() {
  static const FaceModel model = [] {
    auto loaded = ira::face::loadIctFaceKit(dataDir() / "ict-facekit");
    if (!loaded) {
      std::fprintf(stderr, "ira_bench_face_rig: %s\n", loaded.error().message().c_str());
      std::exit(1);
    }
    return std::move(*loaded);
  }();
  return model;
}

// The 240 frames of speech_8s.csv through the real pipeline: CSV reader, the shipped ARKit table,
// and the per-frame pose (weights, gaze, head turn).
std::vector<RigPose> speechFrames(const FaceModel& m) {
  std::vector<RigPose> frames;
  auto performance = ira::face::readPerformanceCsv(dataDir() / "performances/speech_8s.csv");
  if (!performance) return frames;
  auto mapped = ira::face::mapToRig(*performance, ira::face::defaultIctMapping(), m.expressionNames);
  if (!mapped) return frames;
  const ira::Vec3f pivot = ira::face::headPivot(m);
  frames.resize(static_cast<std::size_t>(performance->frameCount()));
  for (int f = 0; f < performance->frameCount(); ++f) {
    ira::face::poseFromPerformance(*performance, *mapped, f, pivot, frames[static_cast<std::size_t>(f)]);
  }
  return frames;
}

std::vector<RigPose> randomFrames(const FaceModel& m, int count, int active) {
  std::mt19937 rng(42);
  std::uniform_int_distribution<std::size_t> pick(0, m.expressions.size() - 1);
  std::uniform_real_distribution<float> weight(0.0f, 1.0f), angle(-0.3f, 0.3f);
  std::vector<RigPose> frames(static_cast<std::size_t>(count));
  for (RigPose& pose : frames) {
    pose.expressionWeights.assign(m.expressions.size(), 0.0f);
    for (int k = 0; k < active; ++k) pose.expressionWeights[pick(rng)] = weight(rng);
    pose.leftEyeYaw = pose.rightEyeYaw = angle(rng);
    pose.leftEyePitch = pose.rightEyePitch = angle(rng);
    pose.head = Eigen::Translation3f(0, 0, angle(rng)) * Eigen::AngleAxisf(angle(rng), ira::Vec3f::UnitY());
  }
  return frames;
}

void runFrames(benchmark::State& state, const std::vector<RigPose>& frames) {
  ira::setWorkerLimit(static_cast<int>(state.range(0)));
  const ira::face::BlendshapeRig rig(kit());
  std::vector<ira::Vec3f> out;
  std::size_t i = 0, active = 0;
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    const RigPose& pose = frames[i++ % frames.size()];
    rig.evaluate(pose, out);
    benchmark::DoNotOptimize(out.data());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const RigPose& pose : frames)
    for (float w : pose.expressionWeights) active += w != 0.0f ? 1 : 0;
  state.counters["ms_per_frame"] = 1e3 * seconds / static_cast<double>(state.iterations());
  state.counters["active_shapes"] = static_cast<double>(active) / static_cast<double>(frames.size());
  state.counters["vertices"] = static_cast<double>(rig.vertexCount());
  ira::setWorkerLimit(0);
}

void BM_RigEvaluateSpeech(benchmark::State& state) {
  static const std::vector<RigPose> frames = speechFrames(kit());
  if (frames.empty()) {
    state.SkipWithError("performances/speech_8s.csv not found or empty");
    return;
  }
  runFrames(state, frames);
}
BENCHMARK(BM_RigEvaluateSpeech)->Arg(1)->Arg(2)->Arg(0)->ArgName("threads")->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_RigEvaluateRandom(benchmark::State& state) {
  static const std::vector<RigPose> frames = randomFrames(kit(), 256, 20);
  runFrames(state, frames);
}
BENCHMARK(BM_RigEvaluateRandom)->Arg(1)->Arg(2)->Arg(0)->ArgName("threads")->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_LoadIctFaceKit(benchmark::State& state) {
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    auto model = ira::face::loadIctFaceKit(dataDir() / "ict-facekit");
    if (!model) {
      state.SkipWithError(model.error().message().c_str());
      return;
    }
    benchmark::DoNotOptimize(model->expressions.data());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  state.counters["ms_per_load"] = 1e3 * seconds / static_cast<double>(state.iterations());
}
BENCHMARK(BM_LoadIctFaceKit)->Iterations(5)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

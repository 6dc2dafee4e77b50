// Blendshape rig speed on the full ICT-FaceKit head (26,719 vertices, 57 expressions):
//  - BM_RigEvaluateSpeech/T: evaluate() over the 240 frames of performances/speech_8s.csv (ARKit
//    weights mapped crudely to ICT names, eye and head rotations applied), T worker threads.
//  - BM_RigEvaluateRandom/T: 20 random active expressions per frame plus gaze and head motion.
//  - BM_LoadIctFaceKit: loadIctFaceKit() of the whole kit (57 expressions + 10 identities).
// Each reports wall-clock ms per frame (ms_per_frame) or per load (ms_per_load).
//
// Run:  cmake --build build/release --target ira_bench_face_rig
//       build/release/bench/ira_bench_face_rig [--benchmark_out=rig.json --benchmark_out_format=json]
//       IRA_DATA=/path/to/shared/data build/release/bench/ira_bench_face_rig

#include <benchmark/benchmark.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "ira/core/parallel.h"
#include "ira/face/blendshape_rig.h"
#include "ira/face/ict_facekit.h"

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

// "EyeBlinkLeft" -> "eyeBlink_L"; names without a side ("BrowInnerUp") -> both "_L" and "_R"
// when the ICT kit splits them, else the plain name. Crude on purpose: the real mapping table is
// the performance module's.
std::vector<int> ictIndices(const FaceModel& m, std::string name) {
  name[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(name[0])));
  auto endsWith = [&](const std::string& s) {
    return name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
  };
  std::vector<int> out;
  if (endsWith("Left")) out.push_back(m.expressionIndex(name.substr(0, name.size() - 4) + "_L"));
  else if (endsWith("Right")) out.push_back(m.expressionIndex(name.substr(0, name.size() - 5) + "_R"));
  else {
    out.push_back(m.expressionIndex(name));
    out.push_back(m.expressionIndex(name + "_L"));
    out.push_back(m.expressionIndex(name + "_R"));
  }
  std::erase(out, -1);
  return out;
}

std::vector<RigPose> speechFrames(const FaceModel& m) {
  std::ifstream in(dataDir() / "performances/speech_8s.csv");
  std::vector<RigPose> frames;
  std::string line;
  if (!std::getline(in, line)) return frames;
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) header.push_back(cell);
  }
  while (std::getline(in, line)) {
    RigPose pose;
    pose.expressionWeights.assign(m.expressions.size(), 0.0f);
    std::stringstream ss(line);
    std::string cell;
    float headYaw = 0, headPitch = 0, headRoll = 0;
    for (std::size_t c = 0; std::getline(ss, cell, ',') && c < header.size(); ++c) {
      if (c < 2) continue;
      const float v = std::strtof(cell.c_str(), nullptr);
      const std::string& h = header[c];
      if (h == "HeadYaw") headYaw = v;
      else if (h == "HeadPitch") headPitch = v;
      else if (h == "HeadRoll") headRoll = v;
      else if (h == "LeftEyeYaw") pose.leftEyeYaw = v;
      else if (h == "LeftEyePitch") pose.leftEyePitch = v;
      else if (h == "RightEyeYaw") pose.rightEyeYaw = v;
      else if (h == "RightEyePitch") pose.rightEyePitch = v;
      else
        for (int j : ictIndices(m, h)) pose.expressionWeights[static_cast<std::size_t>(j)] = v;
    }
    pose.head = Eigen::AngleAxisf(headYaw, ira::Vec3f::UnitY()) * Eigen::AngleAxisf(headPitch, ira::Vec3f::UnitX()) *
                Eigen::AngleAxisf(headRoll, ira::Vec3f::UnitZ());
    frames.push_back(std::move(pose));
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

// OBJ I/O speed: Ira's readObj / readObjFromMemory against tinyobjloader (ObjReader, triangulate
// off, vertex colours off) on the ICT-FaceKit neutral head (2.5 MB, 26,719 vertices, 26,384
// quads and triangles), plus Ira's writer. Reports MB/s of OBJ text and, after the runs, the ratio
// of Ira's time to tinyobjloader's (below 1: Ira is faster).
//
// Run:  cmake --build build/release --target ira_bench_obj
//       build/release/bench/ira_bench_obj [--benchmark_out=obj.json --benchmark_out_format=json]
//       IRA_DATA=/path/to/shared/data build/release/bench/ira_bench_obj   (other data folder)
//       build/release/bench/ira_bench_obj --obj=/path/to/other.obj        (other mesh)

#include <benchmark/benchmark.h>
#include <tiny_obj_loader.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include <unistd.h>

#include "ira/mesh/obj_io.h"

namespace {

namespace fs = std::filesystem;

fs::path defaultMeshPath() {
  const char* env = std::getenv("IRA_DATA");
  const fs::path data = env != nullptr && *env != '\0' ? fs::path(env) : fs::path(IRA_BENCH_DATA_DIR);
  return data / "ict-facekit/FaceXModel/generic_neutral_mesh.obj";
}

std::string readWhole(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

tinyobj::ObjReaderConfig tinyConfig() {
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;
  config.vertex_color = false;
  return config;
}

void setThroughput(benchmark::State& state, std::size_t bytes) {
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(bytes));
}

void readFileIra(benchmark::State& state, const fs::path& path, std::size_t bytes) {
  for (auto _ : state) {
    ira::Expected<ira::mesh::Mesh> mesh = ira::mesh::readObj(path);
    if (!mesh.ok()) {
      state.SkipWithError(mesh.error().message().c_str());
      return;
    }
    benchmark::DoNotOptimize(mesh->positions.data());
  }
  setThroughput(state, bytes);
}

void readFileTiny(benchmark::State& state, const fs::path& path, std::size_t bytes) {
  for (auto _ : state) {
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(path.string(), tinyConfig())) {
      state.SkipWithError(reader.Error().c_str());
      return;
    }
    benchmark::DoNotOptimize(reader.GetAttrib().vertices.data());
  }
  setThroughput(state, bytes);
}

void parseMemoryIra(benchmark::State& state, const std::string& text) {
  for (auto _ : state) {
    ira::Expected<ira::mesh::Mesh> mesh = ira::mesh::readObjFromMemory(text, "bench.obj");
    if (!mesh.ok()) {
      state.SkipWithError(mesh.error().message().c_str());
      return;
    }
    benchmark::DoNotOptimize(mesh->positions.data());
  }
  setThroughput(state, text.size());
}

void parseMemoryTiny(benchmark::State& state, const std::string& text) {
  for (auto _ : state) {
    tinyobj::ObjReader reader;
    if (!reader.ParseFromString(text, "", tinyConfig())) {
      state.SkipWithError(reader.Error().c_str());
      return;
    }
    benchmark::DoNotOptimize(reader.GetAttrib().vertices.data());
  }
  setThroughput(state, text.size());
}

void writeFileIra(benchmark::State& state, const ira::mesh::Mesh& mesh, const fs::path& out) {
  std::size_t bytes = 0;
  for (auto _ : state) {
    if (ira::Status status = ira::mesh::writeObj(out, mesh); !status.ok()) {
      state.SkipWithError(status.error().message().c_str());
      return;
    }
  }
  std::error_code ec;
  bytes = static_cast<std::size_t>(fs::file_size(out, ec));
  fs::remove(out, ec);
  setThroughput(state, bytes);
}

void writeStringIra(benchmark::State& state, const ira::mesh::Mesh& mesh) {
  std::size_t bytes = 0;
  for (auto _ : state) {
    ira::Expected<std::string> text = ira::mesh::writeObjToString(mesh);
    if (!text.ok()) {
      state.SkipWithError(text.error().message().c_str());
      return;
    }
    bytes = text->size();
    benchmark::DoNotOptimize(text->data());
  }
  setThroughput(state, bytes);
}

// Console output as usual, plus each benchmark's real time per iteration (ms) for the ratios.
// With --benchmark_repetitions the median is used, else the (last) measured run.
class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  using ConsoleReporter::ConsoleReporter;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      const std::string name = run.run_name.str();
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      if (!median && (run.run_type != Run::RT_Iteration || medians_.count(name) != 0)) continue;
      if (median) medians_.insert(name);
      const double seconds = run.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(run.time_unit);
      milliseconds[name] = seconds * 1e3;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> milliseconds;

 private:
  std::set<std::string> medians_;
};

void printRatio(const RecordingReporter& reporter, const char* what, const std::string& ira,
                const std::string& tiny) {
  const auto a = reporter.milliseconds.find(ira);
  const auto b = reporter.milliseconds.find(tiny);
  if (a == reporter.milliseconds.end() || b == reporter.milliseconds.end()) return;
  std::printf("%-28s Ira %8.3f ms   tinyobjloader %8.3f ms   Ira/tinyobjloader = %.3f (%s)\n", what,
              a->second, b->second, a->second / b->second,
              a->second <= b->second ? "Ira at least as fast" : "Ira SLOWER");
}

}  // namespace

int main(int argc, char** argv) {
  fs::path path = defaultMeshPath();
  bool colour = ::isatty(STDOUT_FILENO) != 0;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--benchmark_color=false") == 0) colour = false;
    if (std::strncmp(argv[i], "--obj=", 6) == 0) {
      path = argv[i] + 6;
      for (int j = i; j + 1 < argc; ++j) argv[j] = argv[j + 1];
      --argc;
      --i;
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  ira::Expected<ira::mesh::Mesh> mesh = ira::mesh::readObj(path);
  if (!mesh.ok()) {
    std::fprintf(stderr, "ira_bench_obj: cannot load the benchmark mesh: %s\n", mesh.error().message().c_str());
    return 1;
  }
  const std::string text = readWhole(path);
  std::printf("mesh: %s (%.2f MB): %zu vertices, %zu uvs, %zu normals, %zu faces, %zu corners\n",
              path.string().c_str(), double(text.size()) / 1e6, mesh->vertexCount(), mesh->uvs.size(),
              mesh->normals.size(), mesh->faceCount(), mesh->cornerCount());
  {
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(path.string(), tinyConfig())) {
      std::fprintf(stderr, "ira_bench_obj: tinyobjloader failed: %s\n", reader.Error().c_str());
      return 1;
    }
    std::size_t faces = 0;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) faces += shape.mesh.num_face_vertices.size();
    std::printf("tinyobjloader reads %zu vertices, %zu uvs, %zu faces\n",
                reader.GetAttrib().vertices.size() / 3, reader.GetAttrib().texcoords.size() / 2, faces);
  }

  const fs::path out = fs::temp_directory_path() / ("ira_bench_obj_" + std::to_string(::getpid()) + ".obj");
  benchmark::RegisterBenchmark("ReadFile/Ira", readFileIra, path, text.size())->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("ReadFile/TinyObjLoader", readFileTiny, path, text.size())->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("ParseMemory/Ira", parseMemoryIra, text)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("ParseMemory/TinyObjLoader", parseMemoryTiny, text)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("WriteFile/Ira", writeFileIra, *mesh, out)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("WriteString/Ira", writeStringIra, *mesh)->Unit(benchmark::kMillisecond);

  RecordingReporter reporter(colour ? benchmark::ConsoleReporter::OO_ColorTabular
                                    : benchmark::ConsoleReporter::OO_Tabular);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  std::printf("\n");
  printRatio(reporter, "read file (readObj):", "ReadFile/Ira", "ReadFile/TinyObjLoader");
  printRatio(reporter, "parse memory:", "ParseMemory/Ira", "ParseMemory/TinyObjLoader");
  return 0;
}

#include "ira/capture/flow_graph.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>

#include "ira/capture/capture_frames.h"
#include "ira/capture/project_regions.h"
#include "ira/capture/relit_statics.h"
#include "ira/core/atomic_file.h"
#include "ira/core/cancel.h"
#include "ira/core/parallel.h"
#include "ira/core/timer.h"
#include "ira/face/face_regions.h"
#include "ira/flow/flo_io.h"
#include "ira/flow/flow_method.h"
#include "ira/image/image_io.h"
#include "ira/image/resize.h"
#include "ira/image/warp.h"
#include "json_fields.h"

namespace ira::capture {
namespace fs = std::filesystem;
using detail::Fields;
using detail::Json;
using detail::parseJson;

namespace {

// Reads a cached flow of the expected size, or computes and stores it.
Expected<image::Image> cachedFlow(const fs::path& file, const image::Image& a, const image::Image& b,
                                  const flow::ComputeFlowParams& params, std::atomic<std::size_t>& computed,
                                  std::atomic<std::size_t>& cached) {
  std::error_code ec;
  if (!file.empty() && fs::exists(file, ec)) {
    auto f = flow::readFlo(file);
    if (f && f->width() == a.width() && f->height() == a.height()) {
      ++cached;
      return std::move(*f);
    }
  }
  IRA_TRY_ASSIGN(image::Image flow, flow::computeFlow(a, b, params));
  if (!file.empty()) IRA_TRY(flow::writeFlo(file, flow));
  ++computed;
  return flow;
}

std::string frameName(int frame) {
  char buffer[16];
  std::snprintf(buffer, sizeof(buffer), "%05d", frame);
  return buffer;
}

}  // namespace

Expected<std::vector<image::Image>> staticRegionMaps(const Capture& capture, int view, int width, int height,
                                                     const std::vector<image::Image>& statics,
                                                     const flow::ComputeFlowParams& flowParams) {
  IRA_TRY_ASSIGN(const image::Image neutralFull, loadRegionMap(capture, view));
  const image::Image neutral = image::resize(neutralFull, width, height);
  std::vector<image::Image> maps(statics.size());
  maps[0] = neutral;
  std::vector<Error> errors;
  std::mutex mutex;
  parallelFor(1, statics.size(), [&](std::size_t s) {
    auto flow = flow::computeFlow(statics[s], statics[0], flowParams);
    if (!flow) {
      std::lock_guard lock(mutex);
      errors.push_back(flow.error());
      return;
    }
    maps[s] = image::warpImage(neutral, *flow).image;
    maps[s].setChannelNames(neutral.channelNames());
  });
  if (!errors.empty()) return errors.front();
  return maps;
}

Expected<FlowGraph> buildFlowGraph(const Capture& capture, const GraphBuildParams& params, GraphBuildStats* stats) {
  const Timer timer;
  const int view = params.view < 0 ? capture.primaryCamera : params.view;
  if (view >= capture.viewCount()) {
    return Error::invalidInput("view " + std::to_string(view) + " outside the capture's " +
                               std::to_string(capture.viewCount()) + " cameras");
  }
  if (!(params.scale > 0 && params.scale <= 1)) return Error::invalidInput("scale must be in (0, 1]").atField("scale");
  const CaptureCamera& camera = capture.views[std::size_t(view)].camera;
  const float scale = std::min(1.0f, std::max(params.scale, float(params.minHeight) / float(camera.height)));
  const int w = std::max(8, int(std::lround(camera.width * scale)));
  const int h = std::max(8, int(std::lround(camera.height * scale)));
  const int poses = int(capture.statics.size());
  const int frames = capture.frameCount;

  std::vector<image::Image> statics(static_cast<std::size_t>(poses));
  for (int s = 0; s < poses; ++s) {
    IRA_TRY_ASSIGN(const image::Image full, loadStaticImage(capture, s, view));
    statics[std::size_t(s)] = image::resize(full, w, h);
  }
  IRA_TRY_ASSIGN(const std::vector<image::Image> regions,
                 staticRegionMaps(capture, view, w, h, statics, params.flow));
  // Dynamic frames needed by some pose.
  std::vector<bool> needed(static_cast<std::size_t>(frames), false);
  for (const StaticPose& pose : capture.statics) {
    for (int f = 0; f < frames; f += std::max(1, pose.frameStride)) needed[std::size_t(f)] = true;
  }
  std::vector<image::Image> dynamic(static_cast<std::size_t>(frames));
  {
    IRA_TRY_ASSIGN(CaptureFrames reader, CaptureFrames::open(capture, view));
    for (int f = 0; f < frames; ++f) {
      if (!needed[std::size_t(f)]) continue;
      if (cancelRequested()) return Error::cancelled();
      IRA_TRY_ASSIGN(const image::Image full, reader.frame(f));
      dynamic[std::size_t(f)] = image::resize(full, w, h);
    }
  }

  struct Job {
    int pose, frame;
  };
  std::vector<Job> jobs;
  for (int s = 0; s < poses; ++s) {
    for (int f = 0; f < frames; f += std::max(1, capture.statics[std::size_t(s)].frameStride)) jobs.push_back({s, f});
  }
  FlowGraph graph;
  graph.capture = capture.folder;
  graph.fps = capture.fps;
  graph.frameCount = frames;
  graph.graphView = view;
  graph.graphWidth = w;
  graph.graphHeight = h;
  graph.flowMethod = params.flow.backend.method == flow::FlowMethod::kIra ? "ira"
                                                                          : flow::flowMethodName(params.flow.backend.method);
  for (const StaticPose& pose : capture.statics) {
    graph.poseNames.push_back(pose.name);
    graph.frameStrides.push_back(std::max(1, pose.frameStride));
  }
  graph.curves = ConfidenceCurves(poses, frames);
  graph.voting = params.voting;
  std::atomic<std::size_t> computed{0}, cached{0}, done{0};
  std::atomic<bool> cancelled{false};
  std::vector<Error> errors;
  std::mutex mutex;
  auto fail = [&](const Error& e) {
    std::lock_guard lock(mutex);
    errors.push_back(e);
  };
  auto quarterFile = [&](const std::string& name) {
    return params.cacheDir.empty() ? fs::path() : params.cacheDir / "quarter" / (name + ".flo");
  };
  // One construction flow: static image a (with its region map) to dynamic frame `frame`.
  auto runJob = [&](int pose, int frame, const image::Image& a, const image::Image& regionMap, const std::string& name) {
    const image::Image& b = dynamic[std::size_t(frame)];
    auto flow = cachedFlow(quarterFile(name), a, b, params.flow, computed, cached);
    if (!flow) return fail(flow.error());
    image::Image confidence = flow::nccConfidence(a, b, *flow, params.confidence);
    if (params.confidencePower != 1.0f) {
      for (float& c : confidence.values()) c = std::pow(std::max(c, 0.0f), params.confidencePower);
    }
    const std::vector<float> means = regionMeans(confidence, regionMap);
    for (int r = 0; r < face::kFaceRegionCount; ++r) graph.curves.at(pose, r, frame) = means[std::size_t(r)];
    const std::size_t n = ++done;
    if (params.onFlow) params.onFlow(n, jobs.size());
  };
  if (params.relitStatics.empty()) {
    parallelFor(0, jobs.size(), [&](std::size_t j) {
      if (cancelled || cancelRequested()) {
        cancelled = true;
        return;
      }
      const Job job = jobs[j];
      runJob(job.pose, job.frame, statics[std::size_t(job.pose)], regions[std::size_t(job.pose)],
             capture.statics[std::size_t(job.pose)].name + "_" + frameName(job.frame));
    });
  } else {
    // Relit statics (notes 683-689): frame f flows from the static relit for its key frame. The
    // regions of a relit static: its pose's region map warped by the flow relit -> static at rest.
    IRA_TRY_ASSIGN(const RelitStatics relit, loadRelitStatics(params.relitStatics));
    if (relit.poseNames.size() != capture.statics.size() || int(relit.viewNames.size()) != capture.viewCount() ||
        relit.frameCount != frames ||
        std::find(relit.renderedViews.begin(), relit.renderedViews.end(), view) == relit.renderedViews.end()) {
      return Error::invalidInput("relit statics do not match the capture (poses, views or frames) or lack the graph view")
          .inFile(relit.folder / "relit.json");
    }
    if (!relit.renderedPairs.empty()) {
      return Error::invalidInput("relit statics were drawn only for a graph's static edges (rendered_pairs); building a "
                                 "graph needs every pose at every key frame (render without --graph)")
          .inFile(relit.folder / "relit.json");
    }
    struct Group {
      int pose, key;
      std::vector<int> frames;
    };
    std::vector<Group> groups;
    for (const Job& job : jobs) {
      const int key = relit.keyFrame(job.frame);
      if (groups.empty() || groups.back().pose != job.pose || groups.back().key != key) groups.push_back({job.pose, key, {}});
      groups.back().frames.push_back(job.frame);
    }
    parallelFor(0, groups.size(), [&](std::size_t g) {
      if (cancelled || cancelRequested()) {
        cancelled = true;
        return;
      }
      const Group& group = groups[g];
      // Cache names carry relit.json's hash: a re-render (other heads, stride) gets fresh flows.
      const std::string poseName = capture.statics[std::size_t(group.pose)].name + "_" + relit.contentHash;
      auto full = image::loadImage(relit.image(group.pose, view, group.key));
      if (!full) return fail(full.error());
      const image::Image a = image::resize(*full, w, h);
      auto toRest = cachedFlow(quarterFile(poseName + "_relit_" + frameName(group.key) + "_to_rest"), a,
                               statics[std::size_t(group.pose)], params.flow, computed, cached);
      if (!toRest) return fail(toRest.error());
      const image::Image& restRegions = regions[std::size_t(group.pose)];
      image::Image regionMap = image::warpImage(restRegions, *toRest).image;
      regionMap.setChannelNames(restRegions.channelNames());
      for (int frame : group.frames) runJob(group.pose, frame, a, regionMap, poseName + "_relit_" + frameName(frame));
    });
  }
  if (cancelled) return Error::cancelled();
  if (!errors.empty()) return errors.front();

  const VotingResult vote = voteStaticEdges(graph.curves, params.voting);
  graph.initialMaximum = vote.initialMaximum;
  graph.threshold = vote.threshold;
  for (const VotedEdge& e : vote.edges) {
    StaticEdge edge{e.pose, e.frame, e.region, e.score, e.iteration, {}};
    for (int r = 0; r < face::kFaceRegionCount; ++r) edge.confidence.push_back(graph.curves.at(e.pose, r, e.frame));
    graph.staticEdges.push_back(std::move(edge));
  }
  if (stats != nullptr) {
    stats->flowsComputed = computed;
    stats->flowsCached = cached;
    stats->seconds = timer.seconds();
  }
  return graph;
}

namespace {

Json numberOrNull(float v) { return std::isnan(v) ? Json(nullptr) : Json(v); }

int regionIndex(const std::string& name) {
  const auto& names = face::faceRegionNames();
  for (int r = 0; r < face::kFaceRegionCount; ++r) {
    if (name == names[std::size_t(r)]) return r;
  }
  return -1;
}

}  // namespace

Status saveFlowGraph(const fs::path& path, const FlowGraph& g) {
  Json root;
  root["version"] = kFlowGraphVersion;
  root["capture"] = g.capture.generic_string();
  root["fps"] = g.fps;
  root["frame_count"] = g.frameCount;
  root["graph_view"] = g.graphView;
  root["graph_size"] = {g.graphWidth, g.graphHeight};
  root["flow_method"] = g.flowMethod;
  root["voting"] = {{"hat_slope", g.voting.hatSlope},
                    {"stop_fraction", g.voting.stopFraction},
                    {"floor", voteFloorName(g.voting.floor)},
                    {"initial_maximum", g.initialMaximum},
                    {"threshold", g.threshold}};
  Json regions = Json::array();
  for (const char* r : face::faceRegionNames()) regions.push_back(r);
  root["regions"] = regions;
  Json poses = Json::array();
  for (int s = 0; s < g.curves.poses; ++s) {
    Json frames = Json::array();
    std::vector<int> list;
    for (int f = 0; f < g.frameCount; ++f) {
      if (g.curves.computed(s, f)) list.push_back(f);
    }
    Json curves = Json::array();
    for (int r = 0; r < face::kFaceRegionCount; ++r) {
      Json c = Json::array();
      for (int f : list) c.push_back(numberOrNull(g.curves.at(s, r, f)));
      curves.push_back(std::move(c));
    }
    poses.push_back({{"name", g.poseNames[std::size_t(s)]},
                     {"frame_stride", g.frameStrides[std::size_t(s)]},
                     {"frames", list},
                     {"curves", std::move(curves)}});
  }
  root["static_poses"] = std::move(poses);
  root["temporal_edges"] = g.temporalEdgeCount();
  Json edges = Json::array();
  for (const StaticEdge& e : g.staticEdges) {
    Json c = Json::array();
    for (float v : e.confidence) c.push_back(numberOrNull(v));
    edges.push_back({{"pose", g.poseNames[std::size_t(e.pose)]},
                     {"pose_index", e.pose},
                     {"frame", e.frame},
                     {"region", face::faceRegionNames()[std::size_t(e.region)]},
                     {"score", e.score},
                     {"iteration", e.iteration},
                     {"confidence", std::move(c)}});
  }
  root["static_edges"] = std::move(edges);
  return writeTextAtomic(path, root.dump(1) + "\n");
}

Expected<FlowGraph> loadFlowGraph(const fs::path& path) {
  IRA_TRY_ASSIGN(const std::string text, readTextFile(path));
  IRA_TRY_ASSIGN(const Json root, parseJson(text, path));
  Fields f{path};
  IRA_TRY(f.checkKeys(root, "", {"version", "capture", "fps", "frame_count", "graph_view", "graph_size", "flow_method",
                                 "voting", "regions", "static_poses", "temporal_edges", "static_edges"}));
  FlowGraph g;
  IRA_TRY_ASSIGN(const Json* version, f.require(root, "", "version"));
  IRA_TRY_ASSIGN(const int v, f.integer(*version, "version", 0));
  if (v != kFlowGraphVersion) return f.bad("version", "expected " + std::to_string(kFlowGraphVersion));
  IRA_TRY_ASSIGN(const Json* capture, f.require(root, "", "capture"));
  IRA_TRY_ASSIGN(const std::string captureFolder, f.string(*capture, "capture"));
  g.capture = captureFolder;
  IRA_TRY_ASSIGN(const Json* fps, f.require(root, "", "fps"));
  IRA_TRY_ASSIGN(g.fps, f.positive(*fps, "fps"));
  IRA_TRY_ASSIGN(const Json* frames, f.require(root, "", "frame_count"));
  IRA_TRY_ASSIGN(g.frameCount, f.integer(*frames, "frame_count", 1));
  IRA_TRY_ASSIGN(const Json* view, f.require(root, "", "graph_view"));
  IRA_TRY_ASSIGN(g.graphView, f.integer(*view, "graph_view", 0));
  IRA_TRY_ASSIGN(const Json* size, f.require(root, "", "graph_size"));
  IRA_TRY(f.array(*size, "graph_size", 2));
  IRA_TRY_ASSIGN(g.graphWidth, f.integer((*size)[0], "graph_size[0]", 1));
  IRA_TRY_ASSIGN(g.graphHeight, f.integer((*size)[1], "graph_size[1]", 1));
  if (auto it = root.find("flow_method"); it != root.end()) {
    IRA_TRY_ASSIGN(g.flowMethod, f.string(*it, "flow_method"));
  }
  if (auto it = root.find("voting"); it != root.end()) {
    IRA_TRY(f.checkKeys(*it, "voting", {"hat_slope", "stop_fraction", "floor", "initial_maximum", "threshold"}));
    g.voting.floor = VoteFloor::kNone;  // files of the first pass
    if (auto fl = it->find("floor"); fl != it->end()) {
      IRA_TRY_ASSIGN(const std::string floorName, f.string(*fl, "voting.floor"));
      if (!parseVoteFloor(floorName, g.voting.floor)) {
        return f.bad("voting.floor", "expected \"none\" or \"median\", got \"" + floorName + "\"");
      }
    }
    IRA_TRY_ASSIGN(const Json* slope, f.require(*it, "voting", "hat_slope"));
    IRA_TRY_ASSIGN(const double hatSlope, f.positive(*slope, "voting.hat_slope"));
    IRA_TRY_ASSIGN(const Json* stop, f.require(*it, "voting", "stop_fraction"));
    IRA_TRY_ASSIGN(const double stopFraction, f.positive(*stop, "voting.stop_fraction"));
    IRA_TRY_ASSIGN(const Json* initial, f.require(*it, "voting", "initial_maximum"));
    IRA_TRY_ASSIGN(const double initialMaximum, f.number(*initial, "voting.initial_maximum"));
    IRA_TRY_ASSIGN(const Json* threshold, f.require(*it, "voting", "threshold"));
    IRA_TRY_ASSIGN(const double thresholdValue, f.number(*threshold, "voting.threshold"));
    g.voting.hatSlope = float(hatSlope);
    g.voting.stopFraction = float(stopFraction);
    g.initialMaximum = float(initialMaximum);
    g.threshold = float(thresholdValue);
  }
  IRA_TRY_ASSIGN(const Json* poses, f.require(root, "", "static_poses"));
  IRA_TRY(f.array(*poses, "static_poses"));
  g.curves = ConfidenceCurves(int(poses->size()), g.frameCount);
  for (std::size_t s = 0; s < poses->size(); ++s) {
    const std::string field = Fields::index("static_poses", s);
    const Json& p = (*poses)[s];
    IRA_TRY(f.checkKeys(p, field, {"name", "frame_stride", "frames", "curves"}));
    IRA_TRY_ASSIGN(const Json* name, f.require(p, field, "name"));
    IRA_TRY_ASSIGN(std::string poseName, f.string(*name, Fields::key(field, "name")));
    g.poseNames.push_back(std::move(poseName));
    IRA_TRY_ASSIGN(const Json* stride, f.require(p, field, "frame_stride"));
    IRA_TRY_ASSIGN(const int strideValue, f.integer(*stride, Fields::key(field, "frame_stride"), 1));
    g.frameStrides.push_back(strideValue);
    IRA_TRY_ASSIGN(const Json* list, f.require(p, field, "frames"));
    IRA_TRY(f.array(*list, Fields::key(field, "frames")));
    std::vector<int> frameList;
    for (std::size_t i = 0; i < list->size(); ++i) {
      IRA_TRY_ASSIGN(const int fr, f.integer((*list)[i], Fields::index(Fields::key(field, "frames"), i), 0));
      if (fr >= g.frameCount) return f.bad(Fields::index(Fields::key(field, "frames"), i), "frame past frame_count");
      frameList.push_back(fr);
    }
    IRA_TRY_ASSIGN(const Json* curves, f.require(p, field, "curves"));
    const std::string cf = Fields::key(field, "curves");
    IRA_TRY(f.array(*curves, cf, face::kFaceRegionCount));
    for (int r = 0; r < face::kFaceRegionCount; ++r) {
      const Json& c = (*curves)[std::size_t(r)];
      IRA_TRY(f.array(c, Fields::index(cf, std::size_t(r)), frameList.size()));
      for (std::size_t i = 0; i < frameList.size(); ++i) {
        if (c[i].is_null()) continue;
        IRA_TRY_ASSIGN(const double x, f.number(c[i], Fields::index(Fields::index(cf, std::size_t(r)), i)));
        g.curves.at(int(s), r, frameList[i]) = float(x);
      }
    }
  }
  IRA_TRY_ASSIGN(const Json* edges, f.require(root, "", "static_edges"));
  IRA_TRY(f.array(*edges, "static_edges"));
  for (std::size_t i = 0; i < edges->size(); ++i) {
    const std::string field = Fields::index("static_edges", i);
    const Json& e = (*edges)[i];
    IRA_TRY(f.checkKeys(e, field, {"pose", "pose_index", "frame", "region", "score", "iteration", "confidence"}));
    StaticEdge edge;
    IRA_TRY_ASSIGN(const Json* pose, f.require(e, field, "pose_index"));
    IRA_TRY_ASSIGN(edge.pose, f.integer(*pose, Fields::key(field, "pose_index"), 0));
    if (edge.pose >= int(g.poseNames.size())) return f.bad(Fields::key(field, "pose_index"), "no such static pose");
    IRA_TRY_ASSIGN(const Json* frame, f.require(e, field, "frame"));
    IRA_TRY_ASSIGN(edge.frame, f.integer(*frame, Fields::key(field, "frame"), 0));
    if (edge.frame >= g.frameCount) return f.bad(Fields::key(field, "frame"), "frame past frame_count");
    IRA_TRY_ASSIGN(const Json* region, f.require(e, field, "region"));
    IRA_TRY_ASSIGN(const std::string regionName, f.string(*region, Fields::key(field, "region")));
    edge.region = regionIndex(regionName);
    if (edge.region < 0) return f.bad(Fields::key(field, "region"), "unknown region '" + regionName + "'");
    if (auto it = e.find("score"); it != e.end()) {
      IRA_TRY_ASSIGN(const double score, f.number(*it, Fields::key(field, "score")));
      edge.score = float(score);
    }
    if (auto it = e.find("iteration"); it != e.end()) {
      IRA_TRY_ASSIGN(edge.iteration, f.integer(*it, Fields::key(field, "iteration"), 0));
    }
    if (auto it = e.find("confidence"); it != e.end()) {
      IRA_TRY(f.array(*it, Fields::key(field, "confidence"), face::kFaceRegionCount));
      for (const Json& c : *it) edge.confidence.push_back(c.is_null() ? std::numeric_limits<float>::quiet_NaN() : c.get<float>());
    }
    g.staticEdges.push_back(std::move(edge));
  }
  return g;
}

}  // namespace ira::capture

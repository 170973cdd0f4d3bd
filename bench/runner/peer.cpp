// igacast bench-peer (peer.h). A result of the peer group has the fields of an
// `igacast bench` result that the report and the CSV read: timings_ms (total = VTK's
// filter time + the BVH build + the cast at the job's size; vtk, build, cast, and the
// triangulation for the caster, not counted), stats (front_end "vtk", threads, the
// triangle counts as counters), error (at the error size, against the same cached
// truth, by the same functions), and `args`, the pipeline in words.
#include "peer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <fmt/format.h>

#include "matrix.h"
#include "model/error.h"
#include "model/io/json_field.h"
#include "model/io/model_io.h"
#include "peer_mesh.h"
#include "results_doc.h"
#include "setup/input.h"
#include "setup/settings.h"
#include "truth_cache.h"

namespace igacast::bench {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double medianOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

template <class T>
T field(const json& j, const char* key, const std::string& file) {
  if (!j.contains(key))
    throw ModelError(file, -1, key, "is missing (the manifest of scripts/bench_peer.py)");
  try {
    return j[key].get<T>();
  } catch (const json::exception& e) {
    throw ModelError(file, -1, key, e.what());
  }
}

}  // namespace

void mergePeerResults(json& doc, const std::string& sceneFile, const std::string& view,
                      const json& fresh, const json& skipped) {
  auto ofView = [&](const json& r) {
    return r.value("scene_file", "") == sceneFile && r.value("view", "") == view;
  };
  json kept = json::array();
  for (const json& r : doc["results"])
    if (!(r.value("group", "") == kPeerGroup && ofView(r))) kept.push_back(r);
  for (const json& r : fresh) kept.push_back(r);
  doc["results"] = std::move(kept);
  json skips = json::array();
  if (doc.contains("peer_skipped"))
    for (const json& s : doc["peer_skipped"])
      if (!ofView(s)) skips.push_back(s);
  for (json s : skipped) {
    s["scene_file"] = sceneFile;
    s["view"] = view;
    skips.push_back(std::move(s));
  }
  doc["peer_skipped"] = std::move(skips);
}

int runBenchPeer(const PeerOptions& o) {
  const json man = parseJsonFile<json>(readTextFile(o.manifest), o.manifest);
  const auto sceneFile = field<std::string>(man, "scene_file", o.manifest);
  const auto viewName = field<std::string>(man, "view", o.manifest);
  Job job;
  job.group = kPeerGroup;
  job.scene = (fs::path(o.root) / sceneFile).string();
  job.view = viewName;
  job.label = "peer";
  job.size = field<std::string>(man, "size", o.manifest);
  job.errorSize = field<std::string>(man, "error_size", o.manifest);
  const int repeat = std::max(1, man.value("repeat", 1));

  setup::InputOptions io;
  io.path = job.scene;
  io.quiet = true;
  setup::Input in = setup::readInput(io);
  const std::string sceneText = readTextFile(job.scene);
  const std::string sceneName = in.name;
  Model m = preprocess(std::move(in.nurbs));
  const Scene* scene = in.scene ? &*in.scene : nullptr;
  const JobSettings js = parseJob(job, job.size, o.manifest);
  const JobSettings es = parseJob(job, job.errorSize, o.manifest);
  const setup::ResolvedRender view = setup::resolveRender(scene, m, js.view, js.kernel);
  const setup::ResolvedRender ev = setup::resolveRender(scene, m, es.view, es.kernel);
  const fs::path out(o.out);
  fs::create_directories(out);
  const fs::path cache = o.cache.empty() ? out / "truth-cache" : fs::path(o.cache);
  const TruthResult truth = truthFor(sceneName, m, ev, sceneText, job.scene, cache);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

  json fresh = json::array();
  for (const json& c : field<json>(man, "configs", o.manifest)) {
    const auto label = field<std::string>(c, "label", o.manifest);
    const auto triFile = field<std::string>(c, "triangles", o.manifest);
    const auto vtkMs = field<double>(c, "vtk_ms", o.manifest);
    if (!o.quiet)
      std::fprintf(stderr, "bench-peer: %s %s %s\n", sceneName.c_str(), viewName.c_str(),
                   label.c_str());
    const PeerMesh mesh = readPeerMesh(triFile);
    std::vector<double> build, cast;
    for (int r = 0; r < repeat; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      const PeerCaster caster(mesh, view.camera.eye);
      build.push_back(msSince(t0));
      const auto t1 = std::chrono::steady_clock::now();
      const Framebuffer fb = caster.cast(view.camera, view.settings.kernel);
      cast.push_back(msSince(t1));
    }
    const PeerCaster caster(mesh, ev.camera.eye);
    const Framebuffer efb = caster.cast(ev.camera, view.settings.kernel);
    json r;
    r["id"] = fmt::format("peer_{}_{}_{}", safe(sceneName), safe(viewName), safe(label));
    r["group"] = kPeerGroup;
    r["scene"] = sceneName;
    r["scene_file"] = sceneFile;
    r["view"] = viewName;
    r["label"] = label;
    r["args"] = c.value("pipeline", "");
    r["size"] = job.size;
    r["warmup"] = 0;
    r["repeat"] = repeat;
    r["preprocess_ms"] = c.value("input_ms", 0.0);
    const double b = medianOf(build), k = medianOf(cast);
    r["timings_ms"] = {{"total", vtkMs + b + k},
                       {"vtk", vtkMs},
                       {"build", b},
                       {"cast", k},
                       {"triangulate", c.value("triangulate_ms", 0.0)}};
    r["timings_ms_reps"] = {
        {"build", build}, {"cast", cast}, {"vtk", c.value("vtk_ms_reps", json())}};
    r["stats"] = {{"front_end", "vtk"},
                  {"threads", cores},
                  {"vtk_version", man.value("vtk_version", "")},
                  {"vtk_filters_ms", c.value("filters_ms", json::object())},
                  {"vtk_peak_rss_mb", c.value("peak_rss_mb", 0.0)},
                  {"counters",
                   {{"point_evaluations", 0},
                    {"triangles", mesh.triangles.size()},
                    {"boundary_triangles", mesh.count(1)},
                    {"iso_triangles", mesh.count(2)}}}};
    r["error_size"] = job.errorSize;
    r["error"] = errorAgainstTruth(efb, truth, ev.camera);
    fresh.push_back(std::move(r));
  }

  json doc;
  doc["matrix"] = "peer";
  doc["machine"] = machine(cores);
  doc["date"] = utcNow();
  doc["commit"] = o.commit.empty() ? "unknown" : o.commit;
  doc = mergeBase(out / "results.json", doc);
  mergePeerResults(doc, sceneFile, viewName, fresh, man.value("skipped", json::array()));
  doc["peer_runs"].push_back({{"scene_file", sceneFile},
                              {"view", viewName},
                              {"date", utcNow()},
                              {"commit", o.commit.empty() ? "unknown" : o.commit},
                              {"vtk_version", man.value("vtk_version", "")}});
  writeResults(out, doc);
  if (!o.quiet)
    std::fprintf(stderr, "bench-peer: %zu configurations of %s %s into %s\n", fresh.size(),
                 sceneName.c_str(), viewName.c_str(), (out / "results.json").string().c_str());
  return 0;
}

}  // namespace igacast::bench

// igacast bench MATRIX --out DIR: the comparison runner. Every job of the matrix
// (matrix.h) is rendered `warmup` + `repeat` times at its size with the options of
// its configuration, exactly as `igacast render` would (the same option parser, the
// same renderFrame, the same stats JSON); medians of every pass are recorded with
// the counters and memory. Then the job is rendered once more at its error size and
// compared with the brute-force truth (igacast truth), which is cached on disk by
// scene file content, view, size, attribute, isovalues and boundary mode, so a
// second run does not redo it. Writes DIR/results.json and DIR/results.csv. With
// --group, only the named groups run, and their results take the place of the same
// groups' in DIR/results.json (the rest is kept; `reruns` records when and at which
// commit), so that one group can be measured again without the whole matrix.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

#include <fmt/format.h>

#include "matrix.h"
#include "model/error.h"
#include "model/io/model_io.h"
#include "render/camera.h"
#include "render/progress.h"
#include "render/stats.h"
#include "results_doc.h"
#include "runner.h"
#include "setup/input.h"
#include "setup/render.h"
#include "setup/settings.h"
#include "truth_cache.h"

namespace igacast::bench {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using setup::Input;
using setup::KernelCliOptions;
using setup::ResolvedRender;
using setup::ViewOptions;

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void writeRaw(const fs::path& path, const std::vector<float>& v) {
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * 4));
  if (!f) throw ModelError(path.string(), -1, "", "cannot be written");
}

}  // namespace

int runBench(const BenchOptions& o) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const bench::Matrix matrix = bench::readMatrix(o.matrix, o.root, cores);
  const fs::path out(o.out);
  const fs::path cache = o.cache.empty() ? out / "truth-cache" : fs::path(o.cache);
  fs::create_directories(out);
  if (!fs::is_directory(out)) throw ModelError(o.out, -1, "--out", "is not a directory");
  const fs::path images = out / "images";

  const std::string commit = o.commit.empty() ? "unknown" : o.commit;
  json doc;
  doc["matrix"] = matrix.name;
  doc["matrix_file"] = o.matrix;
  doc["machine"] = machine(cores);
  doc["date"] = utcNow();
  doc["commit"] = commit;
  json results = json::array();
  std::vector<size_t> selected;  // indices into matrix.jobs (ids keep the full index)
  if (o.groups.empty()) {
    for (size_t k = 0; k < matrix.jobs.size(); ++k) selected.push_back(k);
  } else {
    for (const std::string& g : o.groups) {
      const bool known = std::any_of(matrix.jobs.begin(), matrix.jobs.end(),
                                     [&](const Job& j) { return j.group == g; });
      if (!known)
        throw ModelError("command line", -1, "--group",
                         fmt::format("'{}': the matrix {} has no such group", g, o.matrix));
    }
    for (size_t k = 0; k < matrix.jobs.size(); ++k)
      if (std::count(o.groups.begin(), o.groups.end(), matrix.jobs[k].group)) selected.push_back(k);
    doc = mergeBase(out / "results.json", doc);
    json kept = json::array();
    for (json& r : doc["results"])
      if (!std::count(o.groups.begin(), o.groups.end(), r["group"].get<std::string>()))
        kept.push_back(std::move(r));
    results = std::move(kept);
    doc["reruns"].push_back({{"groups", o.groups}, {"date", utcNow()}, {"commit", commit}});
  }

  ProgressBar bar("bench", !o.quiet);
  std::string loaded;
  std::optional<Input> in;
  std::optional<Model> model;
  std::string sceneText, sceneName;
  const size_t n = selected.size();
  for (size_t q = 0; q < n; ++q) {
    const size_t k = selected[q];
    const Job& j = matrix.jobs[k];
    bar.update(double(q) / double(n), fmt::format("bench {} {} {}", j.group, j.view, j.label));
    if (j.scene != loaded) {
      model.reset();
      in.reset();
      setup::InputOptions io;
      io.path = j.scene;
      io.quiet = true;
      in = setup::readInput(io);
      sceneText = readTextFile(j.scene);
      sceneName = in->name;  // as `igacast render`
      model.emplace(preprocess(std::move(in->nurbs)));
      loaded = j.scene;
    }
    Model& m = *model;
    const JobSettings js = parseJob(j, j.size, o.matrix);
    setup::ThreadLimit threads(js.kernel.threads);
    ResolvedRender view;
    try {
      view = setup::resolveRender(in->scene ? &*in->scene : nullptr, m, js.view, js.kernel);
    } catch (const ModelError& e) {
      // The option's own message, under the matrix's file and configuration.
      throw ModelError(o.matrix, -1, fmt::format("configs.{}", j.label),
                       fmt::format("'{}': {}", j.args, e.what()));
    }

    std::map<std::string, std::vector<double>> reps;
    std::optional<RenderOutput> last;
    for (int r = 0; r < j.warmup + j.repeat; ++r) {
      RenderOutput ro = setup::renderOn(m, view.camera, view.settings);
      if (r >= j.warmup) {
        reps["total"].push_back(ro.totalMs);
        reps["build"].push_back(ro.report.buildMs);
        reps["generate"].push_back(ro.report.generateMs);
        reps["sort"].push_back(ro.report.sortMs);
        reps["cast"].push_back(ro.report.castMs);
        for (const auto& [what, ms] : ro.hostTimingsMs) reps[what].push_back(ms);
      }
      last = std::move(ro);
    }
    const StatsContext ctx =
        setup::statsContext(sceneName, j.scene, view, js.kernel, m, threads.threads());
    json r;
    r["id"] = fmt::format("{:04d}_{}_{}_{}_{}", k, safe(j.group), safe(ctx.scene), safe(j.view),
                          safe(j.label));
    r["group"] = j.group;
    r["scene"] = ctx.scene;
    r["scene_file"] = j.scene;
    r["view"] = j.view;
    r["label"] = j.label;
    r["args"] = j.args;
    r["size"] = j.size;
    r["warmup"] = j.warmup;
    r["repeat"] = j.repeat;
    r["preprocess_ms"] = m.preprocessMs();
    r["timings_ms"] = json::object();
    for (const auto& [pass, v] : reps) r["timings_ms"][pass] = median(v);
    r["timings_ms_reps"] = reps;
    r["stats"] = renderStats(ctx, m, view.camera, view.settings, *last);
    if (j.images) {
      fs::create_directories(images);
      const std::string id = r["id"];
      writeRaw(images / (id + "_evals.f32"), last->fb.plane[kEvals]);
      r["images"] = {{"width", last->fb.width},
                     {"height", last->fb.height},
                     {"evals", (fs::path("images") / (id + "_evals.f32")).string()}};
    }
    last.reset();

    if (!j.errorSize.empty()) {
      bar.update(double(q) / double(n),
                 fmt::format("bench {} {} {} (error)", j.group, j.view, j.label));
      const JobSettings es = parseJob(j, j.errorSize, o.matrix);
      const ResolvedRender ev =
          setup::resolveRender(in->scene ? &*in->scene : nullptr, m, es.view, es.kernel);
      const RenderOutput eo = setup::renderOn(m, ev.camera, ev.settings);
      const TruthResult truth = truthFor(sceneName, m, ev, sceneText, j.scene, cache);
      r["error_size"] = j.errorSize;
      r["error"] = errorAgainstTruth(eo.fb, truth, ev.camera);
      r["error"]["point_evaluations"] = eo.counters.pointEvaluations;
      if (j.images) {
        const std::string id = r["id"];
        writeRaw(images / (id + "_kind.f32"), eo.fb.plane[kKind]);
        writeRaw(images / (id + "_truth_kind.f32"), *truth.image.channel("kind"));
        // Per pixel: |Z - Z_truth| in footprints where both hit (Fig. 13 shows hits on
        // the wrong sheet of a face, which keep their kind), else 0.
        const std::vector<float>& za = eo.fb.plane[kZ];
        const std::vector<float>& zb = *truth.image.channel("Z");
        const CameraFrame<double> cf = cameraFrame(ev.camera);
        std::vector<float> dz(za.size(), 0.0f);
        for (size_t p = 0; p < za.size(); ++p)
          if (std::isfinite(za[p]) && std::isfinite(zb[p]))
            dz[p] = float(std::abs(double(za[p]) - zb[p]) / pixelFootprint(cf, double(zb[p])));
        writeRaw(images / (id + "_depth_err_px.f32"), dz);
        r["images"]["depth_err_px"] = (fs::path("images") / (id + "_depth_err_px.f32")).string();
        r["images"]["error_width"] = eo.fb.width;
        r["images"]["error_height"] = eo.fb.height;
        r["images"]["kind"] = (fs::path("images") / (id + "_kind.f32")).string();
        r["images"]["truth_kind"] = (fs::path("images") / (id + "_truth_kind.f32")).string();
      }
    }
    results.push_back(std::move(r));
  }
  bar.finish();
  doc["results"] = results;
  writeResults(out, doc);
  if (!o.quiet)
    std::fprintf(stderr, "bench: %zu jobs, wrote %s and %s\n", n,
                 (out / "results.json").string().c_str(), (out / "results.csv").string().c_str());
  return 0;
}

}  // namespace igacast::bench

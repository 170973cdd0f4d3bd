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
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

#include <fmt/format.h>

#include "matrix.h"
#include "model/error.h"
#include "model/io/json_field.h"
#include "model/io/model_io.h"
#include "render/camera.h"
#include "render/compare.h"
#include "render/image_io.h"
#include "render/names.h"
#include "render/progress.h"
#include "render/stats.h"
#include "runner.h"
#include "setup/input.h"
#include "setup/render.h"
#include "setup/settings.h"
#include "truth/truth.h"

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

// A file-name-safe rendering of any string.
std::string safe(const std::string& s) {
  std::string r;
  for (char c : s)
    r += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
  return r;
}

std::string cpuModel() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("model name", 0) == 0) {
      const size_t c = line.find(':');
      return c == std::string::npos ? line : line.substr(c + 2);
    }
  return "unknown";
}

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

// The options of one job, parsed by the same parser as `igacast render`.
struct JobSettings {
  ViewOptions view;
  KernelCliOptions kernel;
};

JobSettings parseJob(const Job& j, const std::string& size, const std::string& matrixFile) {
  JobSettings s;
  CLI::App app;
  setup::addViewOptions(&app, s.view);
  setup::addKernelOptions(&app, s.kernel);
  try {
    app.parse(fmt::format("{} --view {} --size {}", j.args, j.view, size), false);
  } catch (const CLI::ParseError& e) {
    throw ModelError(matrixFile, -1, fmt::format("configs.{}", j.label),
                     fmt::format("'{}': {}", j.args, e.what()));
  }
  return s;
}

void writeRaw(const fs::path& path, const std::vector<float>& v) {
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * 4));
  if (!f) throw ModelError(path.string(), -1, "", "cannot be written");
}

struct TruthResult {
  ExrImage image;
  std::vector<double> depth, depthIso;  // in double, from the .f64 file beside the EXR
  bool cached = false;
  double ms = 0;
  std::string file;
};

TruthResult truthFor(const std::string& sceneName, const Model& m, const ResolvedRender& view,
                     const std::string& sceneText, const std::string& sceneFile,
                     const fs::path& cache) {
  const std::string key = fmt::format(
      "truth_{}_{:016x}_{}_{}x{}_{}_{}_{}_{}.exr", safe(fs::path(sceneFile).stem().string()),
      std::hash<std::string>{}(sceneText), safe(view.viewName), view.camera.width,
      view.camera.height, safe(view.attributeName), safe(setup::isoValuesText(view.settings)),
      boundaryName(view.settings.kernel.boundary), view.settings.kernel.boundaryOpacity);
  TruthResult r;
  r.file = (cache / key).string();
  const std::string f64 = r.file + ".depth.f64";  // Z then Ziso, little-endian doubles
  const size_t n = static_cast<size_t>(view.camera.width) * view.camera.height;
  if (fs::exists(r.file) && fs::exists(f64) && fs::file_size(f64) == 2 * n * sizeof(double)) {
    r.image = readExr(r.file);
    std::ifstream f(f64, std::ios::binary);
    r.depth.resize(n);
    r.depthIso.resize(n);
    f.read(reinterpret_cast<char*>(r.depth.data()), std::streamsize(n * sizeof(double)));
    f.read(reinterpret_cast<char*>(r.depthIso.data()), std::streamsize(n * sizeof(double)));
    if (!f) throw ModelError(f64, -1, "", "cannot be read");
    r.cached = true;
    return r;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const TruthRenderer truth(m.nurbs, setup::truthSettings(view.settings));
  const Framebuffer fb = truth.render(view.camera);
  r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  fs::create_directories(cache);
  const std::string tmp = r.file + ".part";
  writeExr(tmp, fb, view.camera, setup::exrInfo(sceneName, view, "truth"));
  {
    std::ofstream f(f64 + ".part", std::ios::binary);
    f.write(reinterpret_cast<const char*>(fb.depth.data()), std::streamsize(n * sizeof(double)));
    f.write(reinterpret_cast<const char*>(fb.depthIso.data()), std::streamsize(n * sizeof(double)));
    if (!f) throw ModelError(f64, -1, "", "cannot be written");
  }
  fs::rename(f64 + ".part", f64);
  fs::rename(tmp, r.file);
  r.image = readExr(r.file);
  r.depth = fb.depth;
  r.depthIso = fb.depthIso;
  return r;
}

json errorJson(const DiffReport& d) {
  const double px = double(d.pixels);
  return {{"pixels", d.pixels},
          {"kind_mismatch", d.kindMismatch},
          {"kind_mismatch_fraction", px > 0 ? double(d.kindMismatch) / px : 0.0},
          {"kind_mismatch_interior", d.kindMismatchInterior},
          {"kind_mismatch_silhouette", d.kindMismatchSilhouette},
          {"depth_median_px", d.depthPx.median},
          {"depth_p99_px", d.depthPx.p99},
          {"depth_max_px", d.depthPx.max},
          {"depth_interior_max_px", d.depthInteriorPx.max},
          {"iso_p99_px", d.isoPx.p99},
          {"iso_max_px", d.isoPx.max},
          {"iso_only_render", d.isoOnlyA},
          {"iso_only_truth", d.isoOnlyB},
          {"silhouette_depth_outliers", d.silhouetteDepthOutliers}};
}

// Depth errors in double (the EXR's float32 depths resolve about 1e-5 footprints at
// 128x128, below which every configuration looks exact): |t - t_truth| / footprint for
// the first hit where both images have the same kind, and for the first isosurface hit
// where both have one; p99 and max.
void addDoubleErrors(json& e, const Framebuffer& fb, const TruthResult& t, const Camera& camera) {
  const CameraFrame<double> k = cameraFrame(camera);
  const std::vector<float>& ka = fb.plane[kKind];
  const std::vector<float>& kb = *t.image.channel("kind");
  std::vector<double> dz, di;
  for (size_t p = 0; p < fb.depth.size(); ++p) {
    if (ka[p] == kb[p] && std::isfinite(fb.depth[p]) && std::isfinite(t.depth[p]))
      dz.push_back(std::abs(fb.depth[p] - t.depth[p]) / pixelFootprint(k, t.depth[p]));
    if (std::isfinite(fb.depthIso[p]) && std::isfinite(t.depthIso[p]))
      di.push_back(std::abs(fb.depthIso[p] - t.depthIso[p]) / pixelFootprint(k, t.depthIso[p]));
  }
  auto put = [&](std::vector<double>& v, const char* p99, const char* max) {
    std::sort(v.begin(), v.end());
    e[p99] = v.empty() ? 0.0 : v[std::min(v.size() - 1, size_t(0.99 * double(v.size())))];
    e[max] = v.empty() ? 0.0 : v.back();
  };
  put(dz, "depth_p99_px_f64", "depth_max_px_f64");
  put(di, "iso_p99_px_f64", "iso_max_px_f64");
}

// The CSV: one row per job, the fields a spreadsheet needs.
void writeCsv(const fs::path& path, const json& results) {
  std::ofstream f(path);
  const char* cols[] = {"group",
                        "scene",
                        "view",
                        "label",
                        "args",
                        "size",
                        "threads",
                        "total_ms",
                        "build_ms",
                        "generate_ms",
                        "sort_ms",
                        "cast_ms",
                        "preprocess_ms",
                        "point_evaluations",
                        "fragments",
                        "intervals",
                        "error_size",
                        "kind_mismatch",
                        "kind_mismatch_interior",
                        "depth_p99_px",
                        "depth_max_px",
                        "iso_p99_px",
                        "depth_p99_px_f64",
                        "iso_p99_px_f64",
                        "iso_only_render",
                        "iso_only_truth"};
  for (size_t i = 0; i < std::size(cols); ++i) f << (i ? "," : "") << cols[i];
  f << "\n";
  auto num = [](const json& j, const char* k) -> std::string {
    if (!j.is_object() || !j.contains(k)) return "";
    return j[k].dump();
  };
  for (const json& r : results) {
    const json& t = r["timings_ms"];
    const json& c = r["stats"]["counters"];
    const json e = r.contains("error") ? r["error"] : json::object();
    std::string args = r["args"].get<std::string>();
    std::replace(args.begin(), args.end(), ',', ';');
    f << r["group"].get<std::string>() << "," << r["scene"].get<std::string>() << ","
      << r["view"].get<std::string>() << "," << r["label"].get<std::string>() << "," << args << ","
      << r["size"].get<std::string>() << "," << r["stats"]["threads"].dump() << ","
      << num(t, "total") << "," << num(t, "build") << "," << num(t, "generate") << ","
      << num(t, "sort") << "," << num(t, "cast") << "," << r["preprocess_ms"].dump() << ","
      << num(c, "point_evaluations") << "," << num(c, "fragments") << "," << num(c, "intervals")
      << "," << r.value("error_size", "") << "," << num(e, "kind_mismatch") << ","
      << num(e, "kind_mismatch_interior") << "," << num(e, "depth_p99_px") << ","
      << num(e, "depth_max_px") << "," << num(e, "iso_p99_px") << "," << num(e, "depth_p99_px_f64")
      << "," << num(e, "iso_p99_px_f64") << "," << num(e, "iso_only_render") << ","
      << num(e, "iso_only_truth") << "\n";
  }
  if (!f) throw ModelError(path.string(), -1, "", "cannot be written");
}

// The document a --group run merges into: DIR/results.json as it is (a fresh one if
// there is none). Results measured on another machine are not mixed with this one's.
json mergeBase(const fs::path& path, const json& fresh) {
  json base = fresh;
  base["results"] = json::array();
  if (!fs::exists(path)) return base;
  const json old = parseJsonFile<json>(readTextFile(path.string()), path.string());
  if (!old.is_object() || !old.contains("results") || !old["results"].is_array())
    throw ModelError(path.string(), -1, "results", "is not a list of results");
  if (old.value("machine", json()) != fresh["machine"])
    throw ModelError(path.string(), -1, "machine",
                     fmt::format("is {}, this machine is {}: run the whole matrix here",
                                 old.value("machine", json()).dump(), fresh["machine"].dump()));
  return old;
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
  doc["machine"] = {{"cpu", cpuModel()}, {"cores", cores}};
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
      if (std::count(o.groups.begin(), o.groups.end(), matrix.jobs[k].group))
        selected.push_back(k);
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
      const DiffReport d = compareImages(toImage(eo.fb), truth.image, ev.camera);
      r["error_size"] = j.errorSize;
      r["error"] = errorJson(d);
      addDoubleErrors(r["error"], eo.fb, truth, ev.camera);
      r["error"]["point_evaluations"] = eo.counters.pointEvaluations;
      r["error"]["truth_file"] = truth.file;
      r["error"]["truth_cached"] = truth.cached;
      r["error"]["truth_ms"] = truth.ms;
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
  {
    std::ofstream f(out / "results.json");
    f << doc.dump(1) << "\n";
    if (!f) throw ModelError((out / "results.json").string(), -1, "", "cannot be written");
  }
  writeCsv(out / "results.csv", results);
  if (!o.quiet)
    std::fprintf(stderr, "bench: %zu jobs, wrote %s and %s\n", n,
                 (out / "results.json").string().c_str(), (out / "results.csv").string().c_str());
  return 0;
}

}  // namespace igacast::bench

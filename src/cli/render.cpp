// igacast render SCENE|MODEL [options] -o out.exr [--png out.png] [--stats out.json]
#include <cstdio>
#include <fstream>

#include <fmt/format.h>

#include "cli/commands.h"
#include "model/error.h"
#include "render/image_io.h"
#include "render/progress.h"
#include "render/stats.h"

namespace igacast::cli {

nlohmann::json optionsJson(const ResolvedView& v, const KernelCliOptions& k) {
  nlohmann::json iso = nlohmann::json::array();
  for (const auto& i : v.iso) iso.push_back(i.value);
  return {{"accel", k.accel},
          {"faces", k.faces},
          {"cubic_check", !k.noCubic},
          {"sampling", k.sampling},
          {"tmax_scale", k.tmaxScale},
          {"step_px", k.stepPx},
          {"eps_px", k.epsPx},
          {"bisect_px", k.bisectPx},
          {"max_newton", k.maxNewton},
          {"precision", k.precision},
          {"boundary", boundaryName(v.boundary)},
          {"boundary_opacity", v.boundaryOpacity},
          {"attribute", v.attributeName},
          {"iso", iso},
          {"tile_size", k.frontEnd.tileSize},
          {"page_size", k.frontEnd.pageSize},
          {"alloc_grid", k.frontEnd.allocGrid},
          {"list_budget_mb", k.frontEnd.listBudgetMb},
          {"cull", k.frontEnd.cull},
          {"sort", k.frontEnd.sort},
          {"grid_res", k.frontEnd.gridRes},
          {"octree_depth", k.frontEnd.octreeDepth},
          {"octree_leaf", k.frontEnd.octreeLeaf}};
}

std::map<std::string, std::string> exrInfo(const Input& in, const ResolvedView& v,
                                           const KernelCliOptions& k, const std::string& kind) {
  return {{"producer", kind},
          {"scene", in.scene ? in.scene->name : in.nurbs.name},
          {"view", v.viewName},
          {"accel", kind == "truth" ? "truth" : k.accel},
          {"attribute", v.attributeName},
          {"isovalues", isoValuesText(v)},
          {"precision", kind == "truth" ? "double" : k.precision}};
}

StatsContext statsContext(const std::string& scene, const std::string& input, const ResolvedView& v,
                          const KernelCliOptions& k, const Model& m, int threads) {
  StatsContext ctx;
  ctx.scene = scene;
  ctx.input = input;
  ctx.view = v.viewName;
  ctx.threads = threads;
  ctx.preprocessMs = m.preprocessMs();
  ctx.options = optionsJson(v, k);
  return ctx;
}

int runRender(const RenderOptions& o) {
  ThreadLimit threads(o.kernel.threads);
  Input in = readInput(o.input);
  const std::string sceneName = in.scene ? in.scene->name : in.nurbs.name;
  Model m = preprocessWithProgress(std::move(in.nurbs), o.input.quiet);
  printWarnings(m.warnings);
  const ResolvedView view = resolveView(in, m, o.view);
  RenderSettings s = makeSettings(view, m, o.kernel);
  ProgressBar bar("render", !o.input.quiet);
  s.progress = [&](double f) { bar.update(f); };
  const RenderOutput out = renderFrame(m, view.camera, s);
  bar.finish();
  writeExr(o.output, out.fb, view.camera, exrInfo(in, view, o.kernel, "render"));
  if (!o.png.empty()) writePng(o.png, out.fb);
  if (!o.stats.empty()) {
    const StatsContext ctx =
        statsContext(sceneName, o.input.path, view, o.kernel, m, threads.threads());
    std::ofstream f(o.stats);
    if (!f) throw ModelError(o.stats, -1, "--stats", "cannot be opened for writing");
    f << renderStats(ctx, m, view.camera, s, out).dump(2) << "\n";
  }
  if (!o.input.quiet) {
    const FrontEndReport& r = out.report;
    std::fprintf(
        stderr,
        "%s %s %dx%d (%s, %s): build %.1f ms | generate %.1f ms, sort %.1f ms, cast %.1f ms, "
        "total %.1f ms | %.0f fragments, %u point evaluations\n",
        sceneName.c_str(), view.viewName.c_str(), view.camera.width, view.camera.height,
        o.kernel.accel.c_str(), o.kernel.precision.c_str(), r.buildMs, r.generateMs, r.sortMs,
        r.castMs, out.totalMs, r.counters.count("fragments") ? r.counters.at("fragments") : 0.0,
        out.counters.pointEvaluations);
    std::fprintf(stderr, "wrote %s%s%s\n", o.output.c_str(),
                 o.png.empty() ? "" : (", " + o.png).c_str(),
                 o.stats.empty() ? "" : (", " + o.stats).c_str());
  }
  return 0;
}

}  // namespace igacast::cli

// igacast render SCENE|MODEL [options] -o out.exr [--png out.png] [--stats out.json]
#include <cstdio>
#include <fstream>

#include <fmt/format.h>

#include "cli/commands.h"
#include "model/error.h"
#include "render/image_io.h"
#include "render/names.h"
#include "render/progress.h"
#include "render/stats.h"
#include "setup/render.h"

namespace igacast::cli {

int runRender(const RenderOptions& o) {
  ThreadLimit threads(o.kernel.threads);
  Input in = setup::readInput(o.input);
  const std::string sceneName = in.name;
  Model m = setup::preprocessWithProgress(std::move(in.nurbs), o.input.quiet);
  setup::printWarnings(m.warnings);
  const ResolvedRender view =
      setup::resolveRender(in.scene ? &*in.scene : nullptr, m, o.view, o.kernel);
  RenderSettings s = view.settings;
  ProgressBar bar("render", !o.input.quiet);
  s.progress = [&](double f) { bar.update(f); };
  const RenderOutput out = setup::renderOn(m, view.camera, s);
  bar.finish();
  writeExr(o.output, out.fb, view.camera, setup::exrInfo(sceneName, view, "render"));
  if (!o.png.empty()) writePng(o.png, out.fb);
  if (!o.stats.empty()) {
    const StatsContext ctx =
        setup::statsContext(sceneName, o.input.path, view, o.kernel, m, threads.threads());
    std::ofstream f(o.stats);
    if (!f) throw ModelError(o.stats, -1, "--stats", "cannot be opened for writing");
    f << renderStats(ctx, m, view.camera, s, out).dump(2) << "\n";
  }
  const auto limited = out.report.counters.find("loop_limited_pixels");
  if (limited != out.report.counters.end() && limited->second > 0)
    std::fprintf(stderr,
                 "warning: %.0f pixels ran past lavapipe's loop limit (65535 loop iterations "
                 "per shader invocation) even when cast alone: their values are cut short, "
                 "not the kernel's (docs/gpu.md)\n",
                 limited->second);
  if (!o.input.quiet) {
    const FrontEndReport& r = out.report;
    // lavapipe's timestamps miss compute dispatches (docs/gpu.md): the host's clock too.
    const auto wall = out.hostTimingsMs.find("cast_wall");
    const std::string castWall =
        wall == out.hostTimingsMs.end() ? "" : fmt::format(" (wall {:.1f} ms)", wall->second);
    std::fprintf(
        stderr,
        "%s %s %dx%d (%s, %s, %s): build %.1f ms | generate %.1f ms, sort %.1f ms, cast %.1f ms%s, "
        "total %.1f ms | %.0f fragments, %u point evaluations\n",
        sceneName.c_str(), view.viewName.c_str(), view.camera.width, view.camera.height,
        s.frontEnd.c_str(), precisionName(s.precision),
        out.deviceName.empty() ? out.device.c_str() : out.deviceName.c_str(), r.buildMs,
        r.generateMs, r.sortMs, r.castMs, castWall.c_str(), out.totalMs,
        r.counters.count("fragments") ? r.counters.at("fragments") : 0.0,
        out.counters.pointEvaluations);
    std::fprintf(stderr, "wrote %s%s%s\n", o.output.c_str(),
                 o.png.empty() ? "" : (", " + o.png).c_str(),
                 o.stats.empty() ? "" : (", " + o.stats).c_str());
  }
  return 0;
}

}  // namespace igacast::cli

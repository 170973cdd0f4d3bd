// igacast truth SCENE|MODEL [camera/iso options] -o truth.exr: the brute-force reference.
#include <cstdio>

#include "cli/commands.h"
#include "render/image_io.h"
#include "render/progress.h"
#include "truth/truth.h"

namespace igacast::cli {

TruthSettings truthSettings(const ResolvedView& view, const Model& m, double stepPx) {
  TruthSettings t;
  t.attribute = view.attribute;
  for (const IsoSetting& i : view.iso) t.iso.push_back({i.value, i.color, i.opacity});
  t.boundary = view.boundary;
  t.boundaryOpacity = view.boundaryOpacity;
  if (view.attribute >= 0) {
    t.legendLo = m.attributeRange[view.attribute].x;
    t.legendHi = m.attributeRange[view.attribute].y;
  }
  t.stepPx = stepPx;
  return t;
}

int runTruth(const TruthOptions& o) {
  ThreadLimit threads(o.threads);
  Input in = readInput(o.input);
  Model m = preprocessWithProgress(std::move(in.nurbs), o.input.quiet);
  printWarnings(m.warnings);
  const ResolvedView view = resolveView(in, m, o.view);
  TruthSettings t = truthSettings(view, m, o.stepPx);
  ProgressBar bar("truth", !o.input.quiet);
  t.progress = [&](double f) { bar.update(f); };
  const TruthRenderer truth(m.nurbs, t);
  const Framebuffer fb = truth.render(view.camera);
  bar.finish();
  writeExr(o.output, fb, view.camera, exrInfo(in, view, KernelCliOptions{}, "truth"));
  if (!o.png.empty()) writePng(o.png, fb);
  if (!o.input.quiet) std::fprintf(stderr, "wrote %s\n", o.output.c_str());
  return 0;
}

}  // namespace igacast::cli

// igacast truth SCENE|MODEL [camera/iso options] -o truth.exr: the brute-force reference.
#include <cstdio>

#include "cli/commands.h"
#include "render/image_io.h"
#include "render/progress.h"
#include "truth/truth.h"

namespace igacast::cli {

int runTruth(const TruthOptions& o) {
  ThreadLimit threads(o.threads);
  Input in = setup::readInput(o.input);
  Model m = setup::preprocessWithProgress(std::move(in.nurbs), o.input.quiet);
  setup::printWarnings(m.warnings);
  const KernelCliOptions defaults;  // (a named object: GCC 12 warns of the temporary)
  const ResolvedRender view =
      setup::resolveRender(in.scene ? &*in.scene : nullptr, m, o.view, defaults);
  TruthSettings t = setup::truthSettings(view.settings, o.stepPx);
  ProgressBar bar("truth", !o.input.quiet);
  t.progress = [&](double f) { bar.update(f); };
  const TruthRenderer truth(m.nurbs, t);
  const Framebuffer fb = truth.render(view.camera);
  bar.finish();
  writeExr(o.output, fb, view.camera, setup::exrInfo(in.name, view, "truth"));
  if (!o.png.empty()) writePng(o.png, fb);
  if (!o.input.quiet) std::fprintf(stderr, "wrote %s\n", o.output.c_str());
  return 0;
}

}  // namespace igacast::cli

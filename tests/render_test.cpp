// Renders against the brute-force truth (issue "The cell kernel, the lists front end
// and the renderer"): every scene's hard view and every shared data model with an
// isosurface, at 96x96, with lists, rootiso, adaptive sampling, double precision.
#include <tbb/global_control.h>

#include "model/model.h"
#include "render/compare.h"
#include "render/renderer.h"
#include "scene.h"
#include "test_util.h"
#include "truth/truth.h"

namespace igacast {
namespace {

struct Case {
  std::string scene;  // relative to the project root
  std::string view;   // empty: the default view
  double truthStepPx = TruthSettings().stepPx;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.scene << " " << c.view;
}

class RenderVsTruth : public ::testing::TestWithParam<Case> {};

// Tolerances (the issue's): no kind mismatch away from silhouettes, at most 0.1% of
// the pixels at them; depth error (Z and Ziso) p99 <= 0.1 pixel footprint and max <= 1
// footprint away from silhouettes; at silhouettes (kind changes and depth jumps, where
// a corner sliver thinner than the truth's sampling is a matter of sampling) pixels
// with more than 1 footprint count against the same 0.1% as kind mismatches. No NaN.
TEST_P(RenderVsTruth, LowResolutionRenderMatchesTheTruth) {
  const Case& c = GetParam();
  const Scene s = loadScene(test::sourcePath(c.scene));
  Model m = preprocess(loadSceneModel(s));
  const setup::ResolvedRender r = test::sceneRender(s, m, c.view, 96, 96);
  const Camera& cam = r.camera;
  const RenderSettings& settings = r.settings;
  const RenderOutput out = renderFrame(m, cam, settings);
  const TruthRenderer truth(m.nurbs, setup::truthSettings(settings, c.truthStepPx));
  const Framebuffer ref = truth.render(cam);
  const DiffReport d = compareImages(toImage(out.fb), toImage(ref), cam);
  test::expectMatchesTheTruth(d, settings);
  RecordProperty("report", d.json().dump());
}

const Case kCases[] = {
    {"scenes/ring.json", "side"},
    {"scenes/bridge.json", "closeup"},
    {"scenes/bridge.json", "pier"},
    {"scenes/turbine.json", "wake"},
    {"scenes/tricubic.json", "grazing"},
    {"scenes/twisted.json", "closeup"},
    {"scenes/degenerate.json", "apex"},
    // 96 pixels make the thin scene's sheets 0.08 footprints apart: the truth samples finer.
    {"scenes/thin.json", "", 0.02},
    {"scenes/quarter_ring.json", ""},
    {"scenes/data/ball.json", ""},
    {"scenes/data/pipe.json", ""},
    {"scenes/data/beam.json", ""},
    {"scenes/data/cube.json", ""},
    {"scenes/data/nc_nurbs.json", ""},
    {"scenes/data/cylinder.json", ""},
    {"scenes/data/gshaped.json", ""},
    {"scenes/data/gismo_cube.json", ""},
    {"scenes/data/fichera.json", ""},
    {"scenes/data/twisted_fichera.json", ""},
    {"scenes/data/linear_elasticity.json", ""},
};

INSTANTIATE_TEST_SUITE_P(Scenes, RenderVsTruth, ::testing::ValuesIn(kCases), [](const auto& p) {
  std::string n = p.param.scene.substr(p.param.scene.rfind('/') + 1);
  n = n.substr(0, n.size() - 5) + (p.param.view.empty() ? "" : "_" + p.param.view);
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
});

}  // namespace
}  // namespace igacast

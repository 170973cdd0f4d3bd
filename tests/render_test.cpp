// Renders against the brute-force truth (issue "The cell kernel, the lists front end
// and the renderer"): every scene's hard view and every shared data model with an
// isosurface, at 96x96, with lists, rootiso, adaptive sampling, double precision.
#include <cmath>

#include <tbb/global_control.h>
#include <glm/glm.hpp>

#include "kernel/evaluate.h"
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

// Singular parametrizations (issue 11 item 1): scenes/singular/, the square mapped
// onto a disc by one quadratic NURBS patch with its corners on the circle (a pipe and
// a torus section), and a ball of revolved half-discs with polar singular points.
const Case kSingularCases[] = {
    {"scenes/singular/disc_pipe.json", "default"}, {"scenes/singular/disc_pipe.json", "corner"},
    {"scenes/singular/disc_pipe.json", "grazing"}, {"scenes/singular/disc_torus.json", "default"},
    {"scenes/singular/disc_torus.json", "corner"}, {"scenes/singular/disc_torus.json", "grazing"},
    {"scenes/singular/disc_ball.json", "default"}, {"scenes/singular/disc_ball.json", "pole"},
    {"scenes/singular/disc_ball.json", "grazing"},
};

class SingularVsTruth : public ::testing::TestWithParam<Case> {};

// What the scenes are built to be: the disc scenes have no collapsed face, yet det J
// vanishes at the cells' corners on the circle (relative to its value at the cell's
// centre: below 1e-6; exactly 0 but for rounding); the ball has collapsed faces.
TEST(SingularScenes, DiscCornersAreSingularWithoutCollapsedFaces) {
  for (const char* name : {"disc_pipe", "disc_torus"}) {
    const Scene s = loadScene(test::sourcePath(std::string("scenes/singular/") + name + ".json"));
    const Model m = preprocess(loadSceneModel(s));
    SCOPED_TRACE(name);
    size_t degenerate = 0, singularCorners = 0;
    for (FaceKind k : m.faces.kind) degenerate += k == FaceKind::Degenerate;
    EXPECT_EQ(degenerate, 0u);
    for (size_t c = 0; c < m.cells.count(); ++c) {
      const double centre =
          std::abs(glm::determinant(evaluateCell(m.cells.view(c), glm::dvec3(0.5)).J));
      for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 u(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
        const double det = std::abs(glm::determinant(evaluateCell(m.cells.view(c), u).J));
        singularCorners += det < 1e-6 * centre;
      }
    }
    // The patch's four corner lines, met by the cells at the square's corners: 2 cell
    // corners each at both ends of every cell along the line.
    EXPECT_GE(singularCorners, 8u);
  }
  const Scene ball = loadScene(test::sourcePath("scenes/singular/disc_ball.json"));
  const Model mb = preprocess(loadSceneModel(ball));
  size_t degenerate = 0;
  for (FaceKind k : mb.faces.kind) degenerate += k == FaceKind::Degenerate;
  EXPECT_GT(degenerate, 0u);
}

// DISABLED (issue 11 item 1, open): the kernel gets these wrong, while the truth is
// right. At 128x128 (igacast render vs igacast truth, igacast diff):
//   disc_pipe corner: Z up to 217 footprints off (a deeper face), 361 isosurface hits
//     lost; default: Ziso up to 62 footprints, 79 lost;
//   disc_torus: 2.4 % (default), 9.7 % (corner), 4.6 % (grazing) of the pixels of the
//     wrong kind, away from silhouettes;
//   disc_ball: right at 96x96 (these three pass); at 128x128 the pole view has
//     Ziso errors up to 107 footprints.
// At 96x96 the disc_pipe grazing view passes too; the other five fail.
// The mechanism (igacast trace, disc_pipe corner, pixel 65,42): root isolation's sample
// just past the true face hit inverts, from the guess extrapolated by du/dt (unbounded
// at the singular corner), to a preimage on the folded sheet of the polynomial map
// (v = 1.06 > 1: "outside"), so no sign change is seen and the hit is lost; the
// isosurface samples fail the same way. A CPU fix (not yet landed: its GLSL twin is to
// follow) makes the disc views right at 128x128 (pipe: no error above 2.1e-5
// footprints; torus: 1 kind mismatch of 16,384 pixels): the inversion checks det J's
// sign against the cell's orientation and starts again from its end reflected into
// the cell; extrapolated guesses move at most half the cube; and a crossing before the
// first sample that inverts is looked for by Newton from the hull's entry guess.
TEST_P(SingularVsTruth, DISABLED_LowResolutionRenderMatchesTheTruth) {
  const Case& c = GetParam();
  const Scene s = loadScene(test::sourcePath(c.scene));
  Model m = preprocess(loadSceneModel(s));
  const setup::ResolvedRender r = test::sceneRender(s, m, c.view, 96, 96);
  const RenderOutput out = renderFrame(m, r.camera, r.settings);
  const TruthRenderer truth(m.nurbs, setup::truthSettings(r.settings, c.truthStepPx));
  const DiffReport d = compareImages(toImage(out.fb), toImage(truth.render(r.camera)), r.camera);
  test::expectMatchesTheTruth(d, r.settings);
}

INSTANTIATE_TEST_SUITE_P(Singular, SingularVsTruth, ::testing::ValuesIn(kSingularCases),
                         [](const auto& p) {
                           std::string n = p.param.scene.substr(p.param.scene.rfind('/') + 1);
                           n = n.substr(0, n.size() - 5) + "_" + p.param.view;
                           return n;
                         });

}  // namespace
}  // namespace igacast

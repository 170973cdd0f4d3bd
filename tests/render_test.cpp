// Renders against the brute-force truth (issue "The cell kernel, the lists front end
// and the renderer"): every scene's hard view and every shared data model with an
// isosurface, at 96x96, with lists, rootiso, adaptive sampling, double precision.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include <tbb/global_control.h>
#include <glm/glm.hpp>

#include "kernel/evaluate.h"
#include "kernel/face_hits.h"
#include "model/model.h"
#include "render/compare.h"
#include "render/names.h"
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
  const TruthRenderer truth(m.nurbs, setup::truthSettings(r.settings, c.truthStepPx));
  const Framebuffer ref = truth.render(cam);
  // Both CPU kernels against the same truth.
  for (CpuKernel k : {CpuKernel::Scalar, CpuKernel::Simd}) {
    SCOPED_TRACE(cpuKernelName(k));
    RenderSettings settings = r.settings;
    settings.cpuKernel = k;
    const RenderOutput out = renderFrame(m, cam, settings);
    const DiffReport d = compareImages(toImage(out.fb), toImage(ref), cam);
    test::expectMatchesTheTruth(d, settings);
    RecordProperty(std::string("report_") + cpuKernelName(k), d.json().dump());
  }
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

// The kernel against the truth on the singular views (issue 11 item 1). Before the fix
// below, at 96x96 (igacast render vs igacast truth, igacast diff), five views failed:
//   disc_pipe default, corner: 52, 184 isosurface hits lost, Ziso up to 47, 133
//     footprints off;
//   disc_torus default, corner, grazing: 200, 888, 422 pixels of the wrong kind away from
//     silhouettes, Z up to 39, 136, 265 footprints off;
// disc_pipe grazing and the three disc_ball views were right. The mechanism (igacast
// trace, disc_pipe corner at 128x128, pixel 65,42): root isolation's sample just past
// the true face hit inverted, from the guess extrapolated by du/dt (unbounded at the
// singular corner), to a preimage on the folded sheet of the polynomial map (v = 1.06:
// "outside"), so no sign change was seen and the hit was lost; the isosurface samples
// failed the same way. The fix: the inversion checks det J's sign against the cell's
// orientation and, converged on the other sheet, starts again from its end reflected
// into the cell (kernel/invert.h); extrapolated guesses move at most half the cube; a
// crossing where a run of samples that fail to invert begins or ends is looked for by
// Newton from the good sample's parameters (kernel/face_hits.h). Now at 96x96 and at 64x64 all nine
// views match: no kind mismatch away from silhouettes (2 at them in disc_pipe default at 96x96), no
// isosurface hit in one image only, every depth error 0 as igacast diff reports it (disc_pipe
// default at 64x64: Ziso 7.8e-6 footprints). CI runs the five views that failed (at 64x64 as at
// 96x96) at 64x64: the truth's sampling takes most of the time, about 110 s together on 2 busy
// cores. The ball's views and disc_pipe grazing were right before the fix too.
const Case kSingularCheckedCases[] = {
    {"scenes/singular/disc_pipe.json", "default"},  {"scenes/singular/disc_pipe.json", "corner"},
    {"scenes/singular/disc_torus.json", "default"}, {"scenes/singular/disc_torus.json", "corner"},
    {"scenes/singular/disc_torus.json", "grazing"},
};

TEST_P(SingularVsTruth, LowResolutionRenderMatchesTheTruth) {
  const Case& c = GetParam();
  const Scene s = loadScene(test::sourcePath(c.scene));
  Model m = preprocess(loadSceneModel(s));
  const setup::ResolvedRender r = test::sceneRender(s, m, c.view, 64, 64);
  const TruthRenderer truth(m.nurbs, setup::truthSettings(r.settings, c.truthStepPx));
  const Framebuffer ref = truth.render(r.camera);
  for (CpuKernel k : {CpuKernel::Scalar, CpuKernel::Simd}) {
    SCOPED_TRACE(cpuKernelName(k));
    RenderSettings settings = r.settings;
    settings.cpuKernel = k;
    const RenderOutput out = renderFrame(m, r.camera, settings);
    const DiffReport d = compareImages(toImage(out.fb), toImage(ref), r.camera);
    test::expectMatchesTheTruth(d, settings);
    RecordProperty(std::string("report_") + cpuKernelName(k), d.json().dump());
  }
}

// Rays that pass the disc torus's singular corners outside the cells meet points with
// no preimage in the cell, whose inversions fail. Before the inversion stopped at its
// second uphill stall (kernel/invert.h) and root isolation stepped a quarter of the
// limit from a failed sample instead of one footprint (kernel/face_hits.h), each failed
// inversion ran to the iteration cap and such a pixel spent up to 3,369 point
// evaluations at 128x128 (136 to 195 pixels per view above 1,000; on lavapipe, past its
// loop limiter); now at most 663. The bound, 1,000, holds with a margin of 1.5x.
TEST(SingularScenes, RaysPastTheSingularCornersStayCheap) {
  const Scene s = loadScene(test::sourcePath("scenes/singular/disc_torus.json"));
  Model m = preprocess(loadSceneModel(s));
  for (const char* view : {"default", "corner", "grazing"}) {
    SCOPED_TRACE(view);
    const setup::ResolvedRender r = test::sceneRender(s, m, view, 128, 128);
    const RenderOutput out = renderFrame(m, r.camera, r.settings);
    float most = 0;
    for (float e : out.fb.plane[kEvals]) most = std::max(most, e);
    EXPECT_LE(most, 1000.0f);
    EXPECT_GT(most, 100.0f);  // the views do reach the corners
  }
}

// The kernel's anomalies (a segment whose end the walk had to resolve by adjacency) on
// every singular view at 128x128: none, but for these pixels, each a face crossing lost
// to rounding at a near-tangential or near-singular hit (igacast trace names them):
//   disc_torus default, pixel 86,97 (double and float): the ray grazes face 1 of cell 5,
//     entering and leaving 6e-3 apart; Newton from the entry's sign change converges to
//     the exit every time (a tangential pair);
//   disc_torus grazing, float: pixels 84,51 and 41,65 (twice), Newton's residual near
//     the singular corner line stalls at 1e-7, above float's tolerance there;
//   disc_ball pole, float: pixel 41,122, the ray enters cell 45 at its pole, where two
//     of its faces meet, and finds both entries 5e-6 apart: entered twice, the later
//     entry kept (the trace names each anomaly's kind, kernel/trace.h).
TEST(SingularScenes, AnomaliesAreTheKnownOnes) {
  const std::map<std::string, int> known = {{"disc_torus/default/double", 1},
                                            {"disc_torus/default/float", 1},
                                            {"disc_torus/grazing/float", 3},
                                            {"disc_ball/pole/float", 1}};
  for (const char* name : {"disc_pipe", "disc_torus", "disc_ball"}) {
    const Scene s = loadScene(test::sourcePath(std::string("scenes/singular/") + name + ".json"));
    Model m = preprocess(loadSceneModel(s));
    for (const auto& v : s.views)
      for (Precision p : {Precision::Double, Precision::Float}) {
        const std::string what = std::string(name) + "/" + v.first + "/" + precisionName(p);
        setup::ResolvedRender r = test::sceneRender(s, m, v.first, 128, 128);
        r.settings.precision = p;
        const RenderOutput out = renderFrame(m, r.camera, r.settings);
        const auto k = known.find(what);
        EXPECT_EQ(int(out.counters.anomalies), k == known.end() ? 0 : k->second) << what;
      }
  }
}

// The kernel's arrays kept with the model (model/kernel_arrays.h): made once, equal to
// what they are derived from (float: the cells' values rounded to float; w a: the product
// rounded once, as weightAttribute), handed out again to every later frame, and made
// anew for a copy of the model; two frames of one model (float, simd) give the same image.
TEST(KernelArrays, AreMadeOnceAndEqualTheCells) {
  const Scene s = loadScene(test::sourcePath("scenes/bridge.json"));
  Model m = preprocess(loadSceneModel(s));
  const CellSet& c = m.cells;
  ASSERT_FALSE(c.attr.empty());
  const int a = static_cast<int>(c.attr.size()) - 1;
  const KernelArrays<float>& f = m.kernelArrays.get<float>(c, a, true);
  ASSERT_EQ(f.ctrl.size(), c.ctrl.size());
  for (size_t i = 0; i < c.ctrl.size(); ++i) ASSERT_EQ(f.ctrl[i], float(c.ctrl[i])) << i;
  const AttributeArrays<float>& fa = f.attributes[a];
  ASSERT_EQ(fa.attr.size(), c.attr[a].size());
  ASSERT_EQ(fa.attrW.size(), c.pointCount() + kAttrWPadding);
  for (size_t i = 0; i < c.pointCount(); ++i) {
    ASSERT_EQ(fa.attr[i], float(c.attr[a][i])) << i;
    ASSERT_EQ(fa.attrW[i], f.ctrl[4 * i + 3] * fa.attr[i]) << i;
  }
  for (size_t i = 0; i < c.count(); ++i) {
    ASSERT_EQ(fa.bounds[2 * i], float(c.bounds[a][i].x)) << i;
    ASSERT_EQ(fa.bounds[2 * i + 1], float(c.bounds[a][i].y)) << i;
    for (int d = 0; d < 3; ++d) {
      ASSERT_EQ(f.lo[3 * i + d], float(c.lo[i][d])) << i;
      ASSERT_EQ(f.hi[3 * i + d], float(c.hi[i][d])) << i;
    }
  }
  for (int k = 0; k < kAttrWPadding; ++k) EXPECT_EQ(fa.attrW[c.pointCount() + k], 0.0f);
  // Double: no copies, w a of the cells' own values.
  const KernelArrays<double>& d = m.kernelArrays.get<double>(c, a, true);
  EXPECT_TRUE(d.ctrl.empty());
  EXPECT_TRUE(d.attributes[a].attr.empty());
  for (size_t i = 0; i < c.pointCount(); ++i)
    ASSERT_EQ(d.attributes[a].attrW[i], c.ctrl[4 * i + 3] * c.attr[a][i]) << i;
  // The face boxes, in float from the float copies and in double from the cells: each
  // faceControlBox's, bit for bit (rayFaceBounds reads them in its place).
  ASSERT_EQ(f.faceBoxes.size(), size_t(kFaceBoxValues) * c.count());
  ASSERT_EQ(d.faceBoxes.size(), size_t(kFaceBoxValues) * c.count());
  for (size_t i = 0; i < c.count(); ++i) {
    const CellView<float> vf = c.viewIn(f.ctrl.data(), i);
    const CellView<double> vd = c.view(i);
    for (int face = 0; face < kFacesPerCell; ++face) {
      glm::vec3 lo, hi;
      glm::dvec3 dlo, dhi;
      faceControlBox(vf, face, lo, hi);
      faceControlBox(vd, face, dlo, dhi);
      const size_t at = size_t(kFaceBoxValues) * i + 6 * face;
      for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(f.faceBoxes[at + k], lo[k]) << i << " " << face;
        ASSERT_EQ(f.faceBoxes[at + 3 + k], hi[k]) << i << " " << face;
        ASSERT_EQ(d.faceBoxes[at + k], dlo[k]) << i << " " << face;
        ASSERT_EQ(d.faceBoxes[at + 3 + k], dhi[k]) << i << " " << face;
      }
      ASSERT_LE(dlo.x, dhi.x);  // a box, not the initial +-max
    }
  }
  // Asked again: the same arrays, not remade.
  const float* ctrl = f.ctrl.data();
  const float* attrW = fa.attrW.data();
  const double* attrWd = d.attributes[a].attrW.data();
  EXPECT_EQ(m.kernelArrays.get<float>(c, a, true).ctrl.data(), ctrl);
  EXPECT_EQ(m.kernelArrays.get<float>(c, a, true).attributes[a].attrW.data(), attrW);
  EXPECT_EQ(m.kernelArrays.get<double>(c, a, true).attributes[a].attrW.data(), attrWd);
  EXPECT_EQ(m.kernelArrays.get<double>(c, a, true).faceBoxes.data(), d.faceBoxes.data());
  // A copy starts empty and makes its own.
  const Model copy = m;
  const KernelArrays<float>& fc = copy.kernelArrays.get<float>(copy.cells, a, false);
  EXPECT_NE(fc.ctrl.data(), ctrl);
  EXPECT_TRUE(fc.attributes[a].attrW.empty());
  EXPECT_TRUE(fc.faceBoxes.empty());
  // Two frames (float, simd, the attribute shown): the same image, the second making
  // nothing (its arrays were there; the counter is the time the frame spent on them).
  setup::ResolvedRender r = test::sceneRender(s, m, "", 48, 48);
  r.settings.precision = Precision::Float;
  r.settings.cpuKernel = CpuKernel::Simd;
  Model fresh = preprocess(loadSceneModel(s));
  const RenderOutput first = renderFrame(fresh, r.camera, r.settings);
  const float* made =
      fresh.kernelArrays.get<float>(fresh.cells, r.settings.attribute, true).ctrl.data();
  const RenderOutput second = renderFrame(fresh, r.camera, r.settings);
  EXPECT_EQ(fresh.kernelArrays.get<float>(fresh.cells, r.settings.attribute, true).ctrl.data(),
            made);
  EXPECT_GT(first.report.counters.at("kernel_arrays_ms"), 0.0);
  for (int ch = 0; ch < kChannelCount; ++ch)
    EXPECT_TRUE(first.fb.plane[ch] == second.fb.plane[ch]) << kChannelNames[ch];
}

INSTANTIATE_TEST_SUITE_P(Singular, SingularVsTruth, ::testing::ValuesIn(kSingularCheckedCases),
                         [](const auto& p) {
                           std::string n = p.param.scene.substr(p.param.scene.rfind('/') + 1);
                           n = n.substr(0, n.size() - 5) + "_" + p.param.view;
                           return n;
                         });

}  // namespace
}  // namespace igacast

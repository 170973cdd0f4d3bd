// The brute-force truth against the shared reference render of the quarter ring.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <nlohmann/json.hpp>

#include "generators/builder.h"
#include "model/deboor.h"
#include "model/io/model_io.h"
#include "model/model.h"
#include "render/camera.h"
#include "render/framebuffer.h"
#include "render/renderer.h"
#include "scene.h"
#include "setup/settings.h"
#include "test_util.h"
#include "truth/truth.h"

namespace igacast {
namespace {

using nlohmann::json;

// quarter_ring_truth.json: first boundary hit and first isosurface hit (u = 0.5) per
// pixel, null for none, made by an independent brute-force tracer. Ours must agree on
// hit/miss everywhere and on both depths within 1e-9 x model size. Depths are compared
// in double through the library (the EXR holds float32).
TEST(Truth, MatchesTheSharedQuarterRingReference) {
  const json ref = json::parse(readTextFile(test::dataPath("examples/quarter_ring_truth.json")));
  NurbsModel nm = loadModel(test::dataPath("examples/quarter_ring.json"));
  const Model m = preprocess(nm);
  Camera cam;
  const json& c = ref["camera"];
  cam.eye = glm::dvec3(c["eye"][0], c["eye"][1], c["eye"][2]);
  cam.target = glm::dvec3(c["target"][0], c["target"][1], c["target"][2]);
  cam.up = glm::dvec3(c["up"][0], c["up"][1], c["up"][2]);
  cam.fovYDeg = c["fov_y_deg"];
  cam.width = c["width"];
  cam.height = c["height"];
  const CameraFrame<double> k = cameraFrame(cam);
  TruthSettings s;
  s.attribute = m.nurbs.attributeIndex(ref["attribute"].get<std::string>());
  s.iso.push_back({ref["isovalue"].get<double>(), glm::dvec3(1.0), 1.0});
  s.boundary = BoundaryMode::Transparent;
  // The reference sampled every 0.0043 world units; 0.05 footprints is 0.003 here.
  s.stepPx = 0.05;
  const TruthRenderer truth(m.nurbs, s);
  const double tol = 1e-9 * m.size;
  int boundaryHits = 0, isoHits = 0;
  double worst = 0.0;
  for (int row = 0; row < cam.height; ++row)
    for (int col = 0; col < cam.width; ++col) {
      const auto ev = truth.traceRay(k.eye, rayDirection(k, row, col), pixelPerT(k), false);
      double tb = NAN, ti = NAN;
      for (const TruthEvent& e : ev) {
        if (!e.iso && e.entering && std::isnan(tb)) tb = e.t;
        if (e.iso && std::isnan(ti)) ti = e.t;
      }
      const json& rb = ref["t_boundary"][row][col];
      const json& ri = ref["t_iso"][row][col];
      ASSERT_EQ(rb.is_null(), std::isnan(tb))
          << "boundary hit/miss at row " << row << " col " << col;
      ASSERT_EQ(ri.is_null(), std::isnan(ti))
          << "isosurface hit/miss at row " << row << " col " << col;
      if (!rb.is_null()) {
        EXPECT_NEAR(tb, rb.get<double>(), tol) << "row " << row << " col " << col;
        worst = std::max(worst, std::abs(tb - rb.get<double>()));
        ++boundaryHits;
      }
      if (!ri.is_null()) {
        EXPECT_NEAR(ti, ri.get<double>(), tol) << "row " << row << " col " << col;
        worst = std::max(worst, std::abs(ti - ri.get<double>()));
        ++isoHits;
      }
    }
  EXPECT_EQ(boundaryHits, ref["boundary_hits"].get<int>());
  EXPECT_EQ(isoHits, ref["iso_hits"].get<int>());
  RecordProperty("max_depth_error", std::to_string(worst));
}

// The truth's pieces are Bezier curves made by blossoms (truth/spans.h): on random
// clamped knot vectors with interior knots of every multiplicity below the degree, the
// Bernstein sum of the blossom matrix's control points equals de Boor's evaluation of
// the spline at the same parameter, to 1e-13 (values of order 1; a wrong level
// argument or knot index is off by 1e-2 and more).
TEST(Truth, BlossomPiecesAreTheSplinesPieces) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int p = 1; p <= 4; ++p)
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> U(p + 1, 0.0);
      for (double k : {0.2, 0.45, 0.7}) {
        const int mult = 1 + static_cast<int>(unit(rng) * p);  // 1 .. p
        for (int m = 0; m < mult; ++m) U.push_back(k + 0.1 * unit(rng) * (m == 0));
      }
      std::sort(U.begin(), U.end());
      for (int m = 0; m <= p; ++m) U.push_back(1.0);
      const int n = static_cast<int>(U.size()) - p - 1;
      std::vector<double> c(n);
      for (double& v : c) v = unit(rng) - 0.5;
      for (int s = p; s < n; ++s) {
        if (!(U[s + 1] > U[s])) continue;
        const double a = U[s] + (U[s + 1] - U[s]) * 0.3 * unit(rng);
        const double b = U[s + 1] - (U[s + 1] - U[s]) * 0.3 * unit(rng);
        std::vector<double> M((p + 1) * (p + 1));
        blossomMatrix(U, p, s, a, b, M.data());
        for (double x : {0.0, 0.25, 0.6, 1.0}) {
          double bez = 0.0;
          for (int i = 0; i <= p; ++i) {
            double ci = 0.0;
            for (int j = 0; j <= p; ++j) ci += M[i * (p + 1) + j] * c[s - p + j];
            bez += ci * std::tgamma(p + 1) / (std::tgamma(i + 1) * std::tgamma(p - i + 1)) *
                   std::pow(x, i) * std::pow(1 - x, p - i);
          }
          const double u = a + (b - a) * x;
          double N[8], dN[8];
          basisFunctionsWithDerivative(U, p, s, u, N, dN);
          double ref = 0.0;
          for (int j = 0; j <= p; ++j) ref += N[j] * c[s - p + j];
          ASSERT_NEAR(bez, ref, 1e-13) << "degree " << p << " span " << s << " x " << x;
        }
      }
    }
}

// The pieces' bounds (truth/spans.h), which let the truth skip a point's inversion and
// clip its rays, are sound: every point of a piece (random parameters in its range, a
// quarter of them at its corner) is in its own bound (gap exactly 0; the bounds carry a
// pad of 1e-9 x the model size, far above rounding); a point moved off a patch point is
// no farther from the model by the bound than that move. And the hulls' planes are not
// vacuous: of points moved by 5% of the model's size in a random direction (half of
// them into the model), the bound puts 20% to 30% outside every piece on these scenes,
// the boxes alone 8% to 17%, 6 to 13 points fewer; the test asks the planes for 3.
TEST(Truth, PieceBoundsHoldTheirPiecesAndTheHullsTighten) {
  for (const char* name : {"scenes/twisted.json", "scenes/degenerate.json", "scenes/tricubic.json",
                           "scenes/singular/disc_torus.json"}) {
    SCOPED_TRACE(name);
    const Model m = preprocess(loadSceneModel(loadScene(test::sourcePath(name))));
    const TruthSpans ts = buildTruthSpans(m.nurbs, kTruthPieces);
    std::vector<TruthSpan> boxes = ts.spans;
    for (TruthSpan& b : boxes) b.planes.clear();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (const TruthSpan& sp : ts.spans)
      for (int i = 0; i < 4; ++i) {
        glm::dvec3 u = sp.plo;
        if (i > 0)
          for (int d = 0; d < 3; ++d) u[d] += (sp.phi[d] - sp.plo[d]) * unit(rng);
        const glm::dvec3 x = evaluatePatchPoint(m.nurbs.patches[sp.patch], u, -1).x;
        ASSERT_EQ(spanGap(sp, x), 0.0) << "a point of a piece outside its bound";
      }
    auto bound = [](const std::vector<TruthSpan>& spans, const glm::dvec3& p) {
      double g = std::numeric_limits<double>::infinity();
      for (const TruthSpan& sp : spans) g = std::min(g, spanGap(sp, p));
      return g;
    };
    int full = 0, boxOnly = 0, tries = 0;
    for (const NurbsPatch& P : m.nurbs.patches)
      for (int i = 0; i < 200; ++i) {
        glm::dvec3 u;
        for (int d = 0; d < 3; ++d) {
          const double lo = P.knots[d][P.degree[d]], hi = P.knots[d][P.size[d]];
          u[d] = lo + (hi - lo) * unit(rng);
        }
        const glm::dvec3 x = evaluatePatchPoint(P, u, -1).x;
        const glm::dvec3 dir = glm::normalize(glm::dvec3(unit(rng), unit(rng), unit(rng)) - 0.5);
        const glm::dvec3 off = x + 0.05 * m.size * dir;
        const double g = bound(ts.spans, off);
        ASSERT_LE(g, 0.05 * m.size * (1 + 1e-12)) << "the bound exceeds a distance";
        full += g > 0.0;
        boxOnly += bound(boxes, off) > 0.0;
        ++tries;
      }
    EXPECT_GE(full - boxOnly, 0.03 * tries) << "the hulls' planes exclude hardly more than boxes";
  }
}

// Edge slivers: rays that cross a corner of the model for a few thousandths of a pixel
// footprint. The truth's sphere tracing steps at least TruthSettings::sliverStep of its
// sample spacing (default kSliverStep: 0.0002 footprints at the default 0.2); at 0.01
// of it (truth revision 3) it stepped over both slivers below, which the test shows
// too. The render finds them by face roots (residuals of 1e-15), so both must give the
// same kind, and the same first depth to 1e-3 footprints (the two polish the same face
// root by Newton; the skipped sliver of the tricubic put the truth's depth 46
// footprints behind, on the face behind the edge).
TEST(Truth, SeesEdgeSliversOfThousandthsOfAPixel) {
  struct Sliver {
    const char* scene;
    const char* view;
    int size, col, row;
    int cell;  // the cell whose edge the ray crosses (the render's EXR channel `cell`)
  };
  // bridge closeup: the ray crosses cell 3039 by faces 5 and 3 for 2e-4 world units
  // (0.0016 footprints), 1.8e-4 inside their common edge in parameters.
  const Sliver cases[] = {{"scenes/bridge.json", "closeup", 128, 18, 52, 3039},
                          {"scenes/tricubic.json", "grazing", 96, 23, 62, -1}};
  for (const Sliver& c : cases) {
    SCOPED_TRACE(std::string(c.scene) + " " + c.view);
    const Scene s = loadScene(test::sourcePath(c.scene));
    Model m = preprocess(loadSceneModel(s));
    setup::ResolvedRender r = test::sceneRender(s, m, c.view, c.size, c.size);
    r.settings.window = PixelWindow::pixel(c.row, c.col);
    const RenderOutput out = renderFrame(m, r.camera, r.settings);
    const size_t i = static_cast<size_t>(c.row) * out.fb.width + c.col;
    const float kind = out.fb.at(kKind, c.row, c.col);
    ASSERT_NE(kind, 0.0f) << "the render sees nothing: not a sliver case any more";
    if (c.cell >= 0) {
      ASSERT_EQ(out.fb.at(kCell, c.row, c.col), static_cast<float>(c.cell));
    }
    const double footprint = pixelPerT(cameraFrame(r.camera)) * out.fb.depth[i];
    // The truth as it is, and with revision 3's shortest step, which skips the sliver.
    for (double sliverStep : {TruthSettings().sliverStep, 0.01}) {
      TruthSettings ts = setup::truthSettings(r.settings);
      ts.sliverStep = sliverStep;
      const Framebuffer ref = TruthRenderer(m.nurbs, ts).render(r.camera);
      const bool same = ref.at(kKind, c.row, c.col) == kind &&
                        std::abs(ref.depth[i] - out.fb.depth[i]) <= 1e-3 * footprint;
      EXPECT_EQ(same, sliverStep == TruthSettings().sliverStep)
          << "sliver step " << sliverStep << ": truth kind " << ref.at(kKind, c.row, c.col)
          << " depth " << ref.depth[i] << ", render kind " << kind << " depth " << out.fb.depth[i];
    }
  }
}

// The bridge's closeup at 128x128 crosses non-conforming patch interfaces where the
// attribute jumps: pixel (120, 87) leaves cell 6163 (patch 8's side) with Psi - rho =
// -2.5e-7 and enters cell 3857 with +3.5e-5, an isovalue jumped over, which neither
// patch's isosurface crosses; pixel (65, 93) crosses into cell 3044 with Psi - rho
// -1.0e-7 on cell 5948's side of the interface, after +1.3e-6 at the sample before: a
// crossing 0.03 footprints before the interface, which the search over both patches at
// once (revision 4) missed, as the next patch is back above rho; pixel (62, 103) is
// another jump over the isovalue like the first. The truth searches each patch up to
// the interface: (120, 87) and (62, 103) have no isosurface hit, (65, 93) the render's.
// (CrossingsNearAPatchInterfaceAreEachPatchsOwn has the cases on both sides.)
TEST(Truth, SearchesEachPatchUpToAnInterfaceForCrossings) {
  const Scene s = loadScene(test::sourcePath("scenes/bridge.json"));
  Model m = preprocess(loadSceneModel(s));
  struct Case {
    int col, row;
    bool iso;  // the render's pixel has an isosurface hit
  };
  for (const Case& c : {Case{120, 87, false}, Case{62, 103, false}, Case{65, 93, true}}) {
    SCOPED_TRACE("pixel " + std::to_string(c.col) + "," + std::to_string(c.row));
    setup::ResolvedRender r = test::sceneRender(s, m, "closeup", 128, 128);
    r.settings.window = PixelWindow::pixel(c.row, c.col);
    const RenderOutput out = renderFrame(m, r.camera, r.settings);
    const size_t i = static_cast<size_t>(c.row) * out.fb.width + c.col;
    ASSERT_EQ(std::isfinite(out.fb.depthIso[i]), c.iso) << "render Ziso " << out.fb.depthIso[i];
    const Framebuffer ref =
        TruthRenderer(m.nurbs, setup::truthSettings(r.settings)).render(r.camera);
    ASSERT_EQ(std::isfinite(ref.depthIso[i]), c.iso) << "truth Ziso " << ref.depthIso[i];
    if (c.iso) {
      const double footprint = pixelPerT(cameraFrame(r.camera)) * ref.depthIso[i];
      EXPECT_NEAR(ref.depthIso[i], out.fb.depthIso[i], 1e-3 * footprint);
    }
  }
}

// The isovalues and expected crossing depths of the interface tests below (an
// attribute x on the first side of x = 1.5 and x + jump on the second, a ray along +x
// from (-1, 0.3, 0.6): t = x + 1), for jumps 0.5, 0 and 1e-12.
struct InterfaceCase {
  double iso;
  std::vector<double> t;  // the crossings' depths
};
std::vector<InterfaceCase> interfaceCases(double jump) {
  using V = std::vector<InterfaceCase>;
  return jump == 0.5   ? V{{1.75, {}}, {1.45, {2.45}}, {2.1, {2.6}}, {0.5, {1.5}}}
         : jump == 0.0 ? V{{1.5, {2.5}}, {1.45, {2.45}}, {1.6, {2.6}}}
                       : V{{1.5 + 0.5e-12, {2.5}}};
}

// The truth's isosurface events on that ray, at two sample spacings, are the cases'.
void expectInterfaceCrossings(const NurbsModel& m, double jump,
                              const std::vector<InterfaceCase>& cases) {
  for (const InterfaceCase& c : cases)
    for (double pixelPerT : {1.0, 12.0}) {
      SCOPED_TRACE("jump " + std::to_string(jump) + " iso " + std::to_string(c.iso) +
                   " pixelPerT " + std::to_string(pixelPerT));
      TruthSettings ts;
      ts.attribute = 0;
      ts.iso = {IsoStyle<double>{c.iso}};
      ts.boundary = BoundaryMode::Transparent;
      const std::vector<TruthEvent> ev = TruthRenderer(m, ts).traceRay(
          glm::dvec3(-1, 0.3, 0.6), glm::dvec3(1, 0, 0), pixelPerT, false);
      std::vector<double> got;
      for (const TruthEvent& e : ev)
        if (e.iso) got.push_back(e.t);
      ASSERT_EQ(got.size(), c.t.size());
      // The bisection stops at 1e-12 model sizes; the interface's at 1e-13.
      for (size_t k = 0; k < got.size(); ++k) EXPECT_NEAR(got[k], c.t[k], 1e-10);
    }
}

// Two unit-cube-like trilinear patches side by side, x in [0, 1.5] and [1.5, 3], with
// the attribute x on the first and x + jump on the second (linear: the control values
// are the corners'), one ray along +x through both (t = x + 1). The truth's events
// must be the crossings of each patch's own isosurface: none where the attribute jumps
// over the isovalue at the interface, one just before and one just after it, one at
// the interface itself where the attribute is continuous (jump 0, isovalue 1.5) or
// continuous to rounding (jump 1e-12, the isovalue between the sides: neither side's
// search has a sign change, the interface has one). The
// sample spacing (0.2 footprints at pixelPerT 1, 0.5 world units around t = 2.5; at
// pixelPerT 12, the whole of each patch in one step, so that the exit's call site
// searches across the interface) puts the interface and each crossing within one step.
TEST(Truth, CrossingsNearAPatchInterfaceAreEachPatchsOwn) {
  for (double jump : {0.5, 0.0, 1e-12}) {
    NurbsModel m;
    m.name = "two_patches";
    m.attributeNames = {"f"};
    for (int q = 0; q < 2; ++q) {
      const double x0 = 1.5 * q, x1 = 1.5 * (q + 1);
      NurbsPatch P = gen::patchFromMap({1, 1, 1}, {1, 1, 1}, [&](double u, double v, double w) {
        return glm::dvec3(x0 + (x1 - x0) * u, v, w);
      });
      std::vector<double> f;
      for (const glm::dvec4& c : P.control) f.push_back(c.x + (q == 1 ? jump : 0.0));
      P.attributes = {f};
      m.patches.push_back(P);
    }
    validateModel(m);
    const std::vector<InterfaceCase> cases = interfaceCases(jump);
    expectInterfaceCrossings(m, jump, cases);
  }
}

// One trilinear patch, x in [0, 3], with a knot of full multiplicity (2, its degree
// + 1) at x = 1.5: two cells whose control points meet there (the geometry is
// continuous) and whose attributes need not (x, and x + jump on the second cell, jumps
// 0.5, 0 and 1e-12). The render searches each cell on its own, so a jump over the
// isovalue is no crossing; the truth must read the patch's two pieces as two patches
// do (CrossingsNearAPatchInterfaceAreEachPatchsOwn, the same ray and cases): an
// attribute that is discontinuous inside one patch has interfaces of its own.
TEST(Truth, AJumpAtAKnotOfFullMultiplicityIsNoCrossing) {
  for (double jump : {0.5, 0.0, 1e-12}) {
    NurbsModel m;
    m.name = "torn_patch";
    m.attributeNames = {"f"};
    NurbsPatch P;
    P.degree = {1, 1, 1};
    P.knots = {std::vector<double>{0, 0, 0.5, 0.5, 1, 1}, std::vector<double>{0, 0, 1, 1},
               std::vector<double>{0, 0, 1, 1}};
    P.size = {4, 2, 2};
    const double xs[4] = {0.0, 1.5, 1.5, 3.0};
    std::vector<double> f;
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 4; ++i) {
          P.control.push_back(glm::dvec4(xs[i], j, k, 1.0));
          f.push_back(xs[i] + (i >= 2 ? jump : 0.0));
        }
    P.attributes = {f};
    m.patches.push_back(P);
    validateModel(m);
    const std::vector<InterfaceCase> cases = interfaceCases(jump);
    expectInterfaceCrossings(m, jump, cases);
    // The render's first isosurface hit on the same ray (the one pixel of a 1x1 image
    // looks along the camera's axis): the truth's first crossing, or none. (Not for the
    // jump of 1e-12: the truth's crossing at an interface continuous to rounding is
    // its own rule; neither of the render's cells holds the isovalue.)
    if (jump == 1e-12) continue;
    Model model = preprocess(m);
    Camera cam;
    cam.eye = glm::dvec3(-1, 0.3, 0.6);
    cam.target = glm::dvec3(0, 0.3, 0.6);
    cam.up = glm::dvec3(0, 0, 1);
    cam.width = cam.height = 1;
    for (const InterfaceCase& c : cases) {
      SCOPED_TRACE("render: jump " + std::to_string(jump) + " iso " + std::to_string(c.iso));
      RenderSettings rs;
      rs.attribute = 0;
      rs.kernel.isoCount = 1;
      rs.kernel.iso[0] = IsoStyle<double>{c.iso};
      rs.kernel.boundary = BoundaryMode::Transparent;
      const RenderOutput out = renderFrame(model, cam, rs);
      if (c.t.empty())
        EXPECT_FALSE(std::isfinite(out.fb.depthIso[0])) << "render Ziso " << out.fb.depthIso[0];
      else  // a millionth of the model: the attribute is linear along the ray, and the
            // render's interpolation and Newton polish of its bracket (kernel/iso.h)
            // land far closer than that
        EXPECT_NEAR(out.fb.depthIso[0], c.t[0], 1e-6);
    }
  }
}

// The patch of AJumpAtAKnotOfFullMultiplicityIsNoCrossing torn at its double knot: the
// first piece ends at x = 1.4, the second starts at 1.6. The render matches the pieces'
// faces as a patch's own, so the gap's sides are boundary; the truth's boundary events
// must be on those faces (direction u: face 1 of the first piece, 0 of the second) at
// the right depths, and its normal there along x as the render's (the nearest of the
// patch's own faces, v = 0, gave a normal along y).
TEST(Truth, ATornKnotOfFullMultiplicityHasBoundaryFacesOfItsOwn) {
  NurbsModel m;
  m.name = "torn_geometry";
  NurbsPatch P;
  P.degree = {1, 1, 1};
  P.knots = {std::vector<double>{0, 0, 0.5, 0.5, 1, 1}, std::vector<double>{0, 0, 1, 1},
             std::vector<double>{0, 0, 1, 1}};
  P.size = {4, 2, 2};
  const double xs[4] = {0.0, 1.4, 1.6, 3.0};
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 4; ++i) P.control.push_back(glm::dvec4(xs[i], j, k, 1.0));
  m.patches.push_back(P);
  validateModel(m);
  TruthSettings ts;
  ts.boundary = BoundaryMode::Transparent;
  const std::vector<TruthEvent> ev =
      TruthRenderer(m, ts).traceRay(glm::dvec3(-1, 0.3, 0.6), glm::dvec3(1, 0, 0), 1.0, false);
  struct Expected {
    double t;
    bool entering;
    int face;
  };
  const Expected want[4] = {{1.0, true, 0}, {2.4, false, 1}, {2.6, true, 0}, {4.0, false, 1}};
  ASSERT_EQ(ev.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    SCOPED_TRACE("event " + std::to_string(k));
    EXPECT_FALSE(ev[k].iso);
    EXPECT_NEAR(ev[k].t, want[k].t, 1e-10);  // polished on the face to 1e-13 model sizes
    EXPECT_EQ(ev[k].entering, want[k].entering);
    EXPECT_EQ(ev[k].face, want[k].face);
  }
  // From inside the gap, the first hit is the second piece's face at x = 1.6: the
  // truth's normal and the render's, facing the viewer (-x).
  Model model = preprocess(m);
  Camera cam;
  cam.eye = glm::dvec3(1.5, 0.3, 0.6);
  cam.target = glm::dvec3(2, 0.3, 0.6);
  cam.up = glm::dvec3(0, 0, 1);
  cam.width = cam.height = 1;
  RenderSettings rs;
  rs.kernel.boundary = BoundaryMode::Opaque;
  const RenderOutput out = renderFrame(model, cam, rs);
  TruthSettings to;
  to.boundary = BoundaryMode::Opaque;
  const Framebuffer ref = TruthRenderer(m, to).render(cam);
  for (Channel c : {kNX, kNY, kNZ}) EXPECT_NEAR(ref.at(c, 0, 0), out.fb.at(c, 0, 0), 1e-6) << c;
  EXPECT_NEAR(ref.at(kNX, 0, 0), -1.0, 1e-6);
  EXPECT_NEAR(ref.depth[0], 0.1, 1e-10);
  EXPECT_NEAR(out.fb.depth[0], 0.1, 1e-9);
}

}  // namespace
}  // namespace igacast

// The vectorised kernel (--kernel simd, kernel/simd/) against the scalar reference:
// point evaluation at random points of random cells, and whole frames of every scene
// view in both precisions. The accuracy tests against the truth (render_test.cpp) run
// both kernels too.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <vector>

#include "kernel/evaluate.h"
#include "kernel/simd/simd.h"
#include "model/model.h"
#include "render/compare.h"
#include "render/names.h"
#include "render/renderer.h"
#include "scene.h"
#include "test_util.h"

namespace igacast {
namespace {

// A random rational cell of degrees n inside a larger net (strides past the row, as a
// cell of a patch's Bezier net has), weights in [0.5, 2], attribute in [-1, 1].
template <class T>
struct RandomCell {
  std::vector<T> ctrl, attr, attrW;
  CellView<T> view;
  RandomCell(int n0, int n1, int n2, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> J(-0.2, 0.2), W(0.5, 2.0), A(-1.0, 1.0);
    const int s0 = n0 + 3, s1 = s0 * (n1 + 2);  // the net's strides: room around the cell
    const int count = s1 * (n2 + 1);
    ctrl.assign(4 * count, T(0));
    attr.assign(count, T(0));
    for (int k = 0; k <= n2; ++k)
      for (int j = 0; j <= n1; ++j)
        for (int i = 0; i <= n0; ++i) {
          const int idx = i + j * s0 + k * s1;
          const double w = W(rng);
          const double p[3] = {double(i) / std::max(n0, 1) + J(rng),
                               double(j) / std::max(n1, 1) + J(rng),
                               double(k) / std::max(n2, 1) + J(rng)};
          for (int c = 0; c < 3; ++c) ctrl[4 * idx + c] = T(w * p[c]);
          ctrl[4 * idx + 3] = T(w);
          attr[idx] = T(A(rng));
        }
    attrW.resize(count + kAttrWPadding);
    weightAttribute(ctrl.data(), attr.data(), count, attrW.data());
    view.degree[0] = n0;
    view.degree[1] = n1;
    view.degree[2] = n2;
    view.stride[0] = s0;
    view.stride[1] = s1;
    view.ctrl = ctrl.data();
    view.attr = attr.data();
    view.orientation = 0;
  }
};

// sum_I |B_I(u)| w_I (1 + |P_I| + |a_I|) / |sum_I B_I(u) w_I|: what the rounding of
// the contraction's sums is relative to (1 inside the cell for a convex net).
template <class T>
double conditionOf(const RandomCell<T>& c, const int n[3], const Vec3<T>& u) {
  double b[3][kMaxOrder];
  for (int d = 0; d < 3; ++d) bernsteinValues(n[d], double(u[d]), b[d]);
  double terms = 0, w = 0;
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i) {
        const int idx = i + j * c.view.stride[0] + k * c.view.stride[1];
        const double B = b[0][i] * b[1][j] * b[2][k], wi = c.ctrl[4 * idx + 3];
        const double p =
            glm::length(Vec3<double>(c.ctrl[4 * idx], c.ctrl[4 * idx + 1], c.ctrl[4 * idx + 2])) /
            wi;
        terms += std::abs(B) * wi * (1 + p + std::abs(double(c.attr[idx])));
        w += B * wi;
      }
  return terms / std::abs(w);
}

double maxAbs(const Mat3<double>& a, const Mat3<double>& b) {
  double m = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m = std::max(m, std::abs(a[c][r] - b[c][r]));
  return m;
}

// Position, Jacobian, weight, attribute and its gradient of the simd evaluation (and a
// face's point and tangents) equal
// the scalar reference's to 1e-13 in double and 2e-5 in float, relative to the cell
// (size about 1, values about 1; derivatives up to degree x 1): the two differ only in
// fused rounding and the order of the attribute's sums, a few ulps per multiply-add over
// at most (n+1)^3 terms. Points in [-0.25, 1.25]^3: extrapolation too. Where the CPU
// has vectors, some result must differ in its bits (the fused path ran, not a copy of
// the scalar one).
template <class T>
void checkEvaluation(double tol, bool withAttrW) {
  const int degrees[][3] = {{1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {4, 4, 4}, {2, 3, 1},
                            {3, 1, 2}, {0, 2, 1}, {7, 7, 7}, {5, 2, 3}};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-0.25, 1.25);
  size_t differing = 0, total = 0;
  for (const auto& n : degrees) {
    RandomCell<T> c(n[0], n[1], n[2], 100 + n[0] * 64 + n[1] * 8 + n[2]);
    c.view.attrW = withAttrW ? c.attrW.data() : nullptr;
    CellView<T> s = c.view;
    s.simd = true;
    for (int q = 0; q < 200; ++q) {
      const Vec3<T> u(T(U(rng)), T(U(rng)), T(U(rng)));
      const CellSample<T> a = evaluateCellWithAttribute(c.view, u);
      const CellSample<T> b = evaluateCellWithAttribute(s, u);
      SCOPED_TRACE(::testing::Message() << "degrees " << n[0] << n[1] << n[2] << " at " << u.x
                                        << " " << u.y << " " << u.z);
      // Relative to the condition of the sums: the terms' magnitudes over the weight
      // sum (large where an extrapolated weight sum nears 0), times the values'
      // magnitudes, and the degree for derivatives.
      const double k = conditionOf(c, n, u);
      const double scale = k * (1.0 + double(std::abs(a.a)) + double(glm::length(a.x)));
      const double dscale =
          k * (1 + std::max({n[0], n[1], n[2]})) *
          (scale + maxAbs(Mat3<double>(a.J), Mat3<double>(0.0)) + double(glm::length(a.da)));
      ASSERT_LE(double(glm::length(a.x - b.x)), tol * scale);
      ASSERT_LE(maxAbs(Mat3<double>(a.J), Mat3<double>(b.J)), tol * dscale);
      ASSERT_LE(std::abs(double(a.w - b.w)), tol * scale);
      ASSERT_LE(std::abs(double(a.a - b.a)), tol * scale);
      ASSERT_LE(double(glm::length(a.da - b.da)), tol * dscale);
      const CellPoint<T> p = evaluateCell(c.view, u), r = evaluateCell(s, u);
      ASSERT_LE(double(glm::length(p.x - r.x)), tol * scale);
      ASSERT_LE(maxAbs(Mat3<double>(p.J), Mat3<double>(r.J)), tol * dscale);
      // The position part is the same contraction with or without the attribute.
      ASSERT_EQ(b.x, r.x);
      // A face's point and tangents (the face's net only, O(n^2)).
      const int f = q % 6;
      const Vec2<T> st(u.x, u.y);
      const FacePoint<T> g = evaluateFace(c.view, f, st), h = evaluateFace(s, f, st);
      const double fk = conditionOf(c, n, faceToCell(f, st));
      ASSERT_LE(double(glm::length(g.x - h.x)), tol * fk * (1 + double(glm::length(g.x))));
      ASSERT_LE(double(glm::length(g.Cs - h.Cs) + glm::length(g.Ct - h.Ct)),
                tol * fk * 8 * (1 + double(glm::length(g.Cs) + glm::length(g.Ct))));
      differing += g.x != h.x;
      differing += a.x != b.x || a.a != b.a || a.J != b.J;
      ++total;
    }
  }
  if (simd::vectorised(std::is_same_v<T, double>)) {
    EXPECT_GT(differing, total / 10) << "the simd evaluation gave the scalar bits at "
                                     << total - differing << " of " << total << " points";
  }
}

TEST(SimdKernel, EvaluationMatchesTheScalarReferenceInDouble) {
  checkEvaluation<double>(1e-13, true);
  checkEvaluation<double>(1e-13, false);
}

TEST(SimdKernel, EvaluationMatchesTheScalarReferenceInFloat) {
  checkEvaluation<float>(2e-5, true);
  checkEvaluation<float>(2e-5, false);
}

// A CPU with AVX2 and FMA runs the vectorised kernel by default; the target named is one
// of Highway's x86 vector targets.
TEST(SimdKernel, RunsVectorisedWhereTheCpuHasIt) {
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  EXPECT_EQ(simd::vectorised(true), avx2);
  EXPECT_EQ(defaultCpuKernel(), avx2 ? CpuKernel::Simd : CpuKernel::Scalar);
  const std::string t = simd::targetName();
  if (avx2) {
    EXPECT_TRUE(t == "AVX2" || t.rfind("AVX3", 0) == 0) << t;
  }
}

struct FrameDifference {
  size_t pixels = 0, kindDiffers = 0, beyond = 0;  // beyond: |dZ| > 1e-9 x model size
  double maxRel = 0;                               // max |dZ| / model size, same kind
};

// Z and Ziso of a simd frame against the scalar frame, relative to the model's size.
FrameDifference frameDifference(const Framebuffer& a, const Framebuffer& b, double size) {
  FrameDifference d;
  for (size_t i = 0; i < a.depth.size(); ++i) {
    ++d.pixels;
    if (a.plane[kKind][i] != b.plane[kKind][i]) {
      ++d.kindDiffers;
      continue;
    }
    for (auto z : {&Framebuffer::depth, &Framebuffer::depthIso}) {
      const double za = (a.*z)[i], zb = (b.*z)[i];
      if (std::isinf(za) && std::isinf(zb)) continue;
      const double rel = std::abs(za - zb) / size;
      d.maxRel = std::max(d.maxRel, std::isnan(rel) ? 1.0 : rel);
      d.beyond += !(rel <= 1e-9);
    }
  }
  return d;
}

std::vector<std::pair<std::string, std::string>> everySceneView() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const char* dir : {"", "data/", "singular/"})
    for (const std::string& n : test::sceneNames(dir))
      for (const auto& v : loadScene(test::scenePath(n)).views) out.push_back({n, v.first});
  return out;
}

// Every scene view at 64x64 (turbine_full aside: the turbine's views cover it), both
// precisions. Double: the same kind at every pixel and Z, Ziso within 1e-9 x the model
// size (measured: at most 4.9e-14 over 143,360 pixels: the converged roots agree to
// rounding, no Newton stop moved by an iteration). Float: the float kernel's own
// tolerances against double (test::expectFloatMatchesDouble), which the two float
// kernels meet by far (measured: no kind differs, at most 2.6e-5 x the model size).
TEST(SimdKernel, EverySceneViewMatchesTheScalarKernel) {
  size_t pixels = 0;
  double worst = 0;
  for (const auto& [name, view] : everySceneView()) {
    const Scene scene = loadScene(test::scenePath(name));
    Model m = preprocess(loadSceneModel(scene));
    for (Precision p : {Precision::Double, Precision::Float}) {
      SCOPED_TRACE(name + "/" + view + " " + precisionName(p));
      setup::ResolvedRender r = test::sceneRender(scene, m, view, 64, 64);
      r.settings.precision = p;
      r.settings.cpuKernel = CpuKernel::Scalar;
      const RenderOutput a = renderFrame(m, r.camera, r.settings);
      r.settings.cpuKernel = CpuKernel::Simd;
      const RenderOutput b = renderFrame(m, r.camera, r.settings);
      if (p == Precision::Double) {
        const FrameDifference d = frameDifference(b.fb, a.fb, m.size);
        EXPECT_EQ(d.kindDiffers, 0u);
        EXPECT_EQ(d.beyond, 0u) << "max " << d.maxRel;
        pixels += d.pixels;
        worst = std::max(worst, d.maxRel);
      } else {
        test::expectFloatMatchesDouble(compareImages(toImage(b.fb), toImage(a.fb), r.camera));
      }
    }
  }
  std::printf("double: %zu pixels, max |dZ| %.3g x the model size\n", pixels, worst);
  EXPECT_GT(pixels, 100000u);
}

}  // namespace
}  // namespace igacast

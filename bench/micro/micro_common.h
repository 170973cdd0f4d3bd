// Shared set-up of the micro benchmarks: synthetic Bezier cells of any degree, the
// scenes' preprocessed models, and the FLOP estimates reported as counters.
#pragma once

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "kernel/cell.h"
#include "model/model.h"

namespace igacast::micro {

// A random rational Bezier cell of degree n in every direction: a jittered grid of
// control points in [0,1]^3 with weights in [0.8, 1.2] and attribute values in [0,1],
// in both precisions.
template <class T>
struct SyntheticCell {
  int n;
  std::vector<T> ctrl, attr, attrW;  // attrW: w a (for --kernel simd)
  CellView<T> view() const {
    CellView<T> v;
    v.degree[0] = v.degree[1] = v.degree[2] = n;
    v.stride[0] = n + 1;
    v.stride[1] = (n + 1) * (n + 1);
    v.ctrl = ctrl.data();
    v.attr = attr.data();
    v.attrW = attrW.data();
    v.orientation = 1;  // a jittered identity grid: det J > 0
    return v;
  }
};

template <class T>
SyntheticCell<T> syntheticCell(int n, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> J(-0.1, 0.1), W(0.8, 1.2), A(0.0, 1.0);
  SyntheticCell<T> c;
  c.n = n;
  const int m = n + 1;
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        const double w = W(rng);
        const double x = (n ? double(i) / n : 0.5) + J(rng) / m;
        const double y = (n ? double(j) / n : 0.5) + J(rng) / m;
        const double z = (n ? double(k) / n : 0.5) + J(rng) / m;
        c.ctrl.insert(c.ctrl.end(), {T(w * x), T(w * y), T(w * z), T(w)});
        c.attr.push_back(T(A(rng)));
      }
  c.attrW.resize(c.attr.size() + kAttrWPadding);
  weightAttribute(c.ctrl.data(), c.attr.data(), c.attr.size(), c.attrW.data());
  return c;
}

// Multiply-adds of one evaluateCellWithAttribute of degree n (evaluate.h), counted
// as 2 FLOP each: per control point 8 (position and its u-derivative) + 2 (attribute
// and its u-derivative) + 1 multiply (w a); per row 15, per slab 20; the three
// Bernstein triangles ~ 3 (n^2 + 2n); the quotient rule ~ 40 FLOP.
inline double evaluateFlops(int n, bool withAttr) {
  const double m = n + 1;
  const double perPoint = withAttr ? 2 * 10 + 1 : 2 * 8;
  const double perRow = withAttr ? 2 * 15 : 2 * 12;
  const double perSlab = withAttr ? 2 * 20 : 2 * 16;
  return perPoint * m * m * m + perRow * m * m + perSlab * m + 3.0 * (n * n + 2 * n) * 2 + 40;
}

// A scene's model, preprocessed once per process.
const Model& sceneModel(const std::string& scene);

std::string sourceDir();

}  // namespace igacast::micro

// Helpers of the .vtu tests (vtu_test.cpp, vtk_test.cpp): export, read back, and the
// comparison of a model's cells with the cells of a model read from a .vtu.
#pragma once

#include <algorithm>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "kernel/evaluate.h"
#include "model/cells.h"
#include "model/io/model_io.h"
#include "model/io/vtu.h"

namespace igacast::test {

// The model's cells and the cells of the model read back (one patch per cell): the
// same cell c at the same local parameters gives the same point and attributes, to
// 1e-12 of the model size (positions) and of each attribute's largest coefficient.
// Returns the largest position error relative to the model size.
inline double expectSameCells(const NurbsModel& a, const NurbsModel& b, int samplesPerCell = 2) {
  CellSet ca, cb;
  std::vector<PatchCells> pa, pb;
  extractCells(a, ca, pa);
  extractCells(b, cb, pb);
  EXPECT_EQ(cb.count(), ca.count());
  EXPECT_EQ(b.patches.size(), ca.count());
  if (cb.count() != ca.count()) return 1;
  glm::dvec3 lo(1e300), hi(-1e300);
  for (size_t i = 0; i < ca.pointCount(); ++i)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], ca.ctrl[4 * i + d] / ca.ctrl[4 * i + 3]);
      hi[d] = std::max(hi[d], ca.ctrl[4 * i + d] / ca.ctrl[4 * i + 3]);
    }
  const double size = glm::length(hi - lo);
  std::vector<int> attrOf;  // b's attribute of each of a's
  for (const std::string& n : a.attributeNames) {
    attrOf.push_back(b.attributeIndex(n));
    EXPECT_GE(attrOf.back(), 0) << "attribute " << n << " is not read back";
  }
  EXPECT_EQ(a.attributeNames.size(), b.attributeNames.size());
  std::vector<double> scale(a.attributeNames.size(), 1e-300);
  for (size_t k = 0; k < scale.size(); ++k)
    for (double v : ca.attr[k]) scale[k] = std::max(scale[k], std::abs(v));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0, 1);
  const size_t step = std::max<size_t>(1, ca.count() / 1500);
  double worst = 0;
  int failures = 0;
  for (size_t c = 0; c < ca.count() && failures < 5; c += step) {
    EXPECT_EQ(cb.degree[c], ca.degree[c]);
    for (int s = 0; s < samplesPerCell; ++s) {
      const glm::dvec3 u(U(rng), U(rng), U(rng));
      const CellPoint<double> xa = evaluateCell(ca.view(c), u), xb = evaluateCell(cb.view(c), u);
      const double e = glm::length(xa.x - xb.x) / size;
      worst = std::max(worst, e);
      if (e > 1e-12 && ++failures)
        ADD_FAILURE() << "cell " << c << ": position off by " << e << " x size";
      for (size_t k = 0; k < attrOf.size(); ++k) {
        if (attrOf[k] < 0) continue;
        const double va = evaluateCellWithAttribute(ca.view(c, int(k)), u).a;
        const double vb = evaluateCellWithAttribute(cb.view(c, attrOf[k]), u).a;
        if (std::abs(va - vb) > 1e-12 * scale[k] && ++failures)
          ADD_FAILURE() << "cell " << c << ": attribute " << a.attributeNames[k] << " " << va
                        << " read back as " << vb;
      }
    }
  }
  return worst;
}

inline NurbsModel readBack(const std::string& vtu, const std::string& path = "roundtrip.vtu") {
  NurbsModel m = readVtuModel(vtu, path);
  validateModel(m);
  addCoordinateAttributes(m);
  return m;
}

inline std::string exportVtu(const NurbsModel& m, const VtuWriteOptions& o = {}) {
  CellSet cells;
  std::vector<PatchCells> patches;
  extractCells(m, cells, patches);
  return writeVtuModel(m, cells, o);
}

}  // namespace igacast::test

// Faces and adjacency: closed-form counts, multipatch matching, seams, non-conforming
// interfaces, degenerate faces.
#include "generators/generators.h"
#include "kernel/evaluate.h"
#include "model/io/model_io.h"
#include "model/model.h"
#include "test_util.h"

namespace igacast {
namespace {

Model generated(const std::string& name, const nlohmann::json& params) {
  NurbsModel m = generateModel(name, params);
  validateModel(m);
  addCoordinateAttributes(m);
  return preprocess(std::move(m));
}

// A k x l x m block of cells: 2(kl + lm + km) outer faces, (k-1)lm + k(l-1)m + kl(m-1)
// inner ones, in one patch or split into conforming patches along x.
TEST(Adjacency, BlockCountsAreClosedForm) {
  for (int deg : {1, 2, 3})
    for (int parts : {1, 2, 4}) {
      const int k = 4, l = 3, mz = 2;
      const Model m = generated(
          "block",
          {{"cells_x", k}, {"cells_y", l}, {"cells_z", mz}, {"degree", deg}, {"patches_x", parts}});
      SCOPED_TRACE(testing::Message() << "degree " << deg << " patches " << parts);
      EXPECT_EQ(m.cells.count(), size_t(k * l * mz));
      EXPECT_EQ(m.faces.outer, size_t(2 * (k * l + l * mz + k * mz)));
      EXPECT_EQ(m.faces.inner, size_t((k - 1) * l * mz + k * (l - 1) * mz + k * l * (mz - 1)));
      EXPECT_EQ(m.faces.degenerate, 0u);
      EXPECT_EQ(m.faces.nonConforming, 0u);
      EXPECT_TRUE(m.warnings.empty());
      // Twins are symmetric, belong to different cells and have the same surface.
      for (size_t f = 0; f < m.faces.count(); ++f) {
        if (m.faces.kind[f] != FaceKind::Inner) continue;
        const int32_t t = m.faces.twin[f];
        ASSERT_GE(t, 0);
        EXPECT_EQ(m.faces.twin[t], static_cast<int32_t>(f));
        EXPECT_NE(f / kFacesPerCell, static_cast<size_t>(t) / kFacesPerCell);
        EXPECT_EQ(m.faces.surfaceOf[f], m.faces.surfaceOf[t]);
      }
    }
}

// The twin orientation maps our face parameters to the twin's: the same point.
TEST(Adjacency, TwinOrientationMapsToTheSamePoint) {
  const Model m = preprocess(loadModel(test::dataPath("mfem/ball-nurbs.mesh")));
  int checked = 0;
  for (size_t f = 0; f < m.faces.count(); ++f) {
    if (m.faces.kind[f] != FaceKind::Inner) continue;
    const int32_t t = m.faces.twin[f];
    const int o = m.faces.twinOrientation[f];
    for (const glm::dvec2 st : {glm::dvec2(0.2, 0.7), glm::dvec2(0.9, 0.1)}) {
      glm::dvec2 q = (o & 1) ? glm::dvec2(st.y, st.x) : st;
      if (o & 2) q.x = 1 - q.x;
      if (o & 4) q.y = 1 - q.y;
      const glm::dvec3 a = evaluateCell(m.cells.view(f / 6), faceToCell(int(f % 6), st)).x;
      const glm::dvec3 b = evaluateCell(m.cells.view(t / 6), faceToCell(int(t % 6), q)).x;
      EXPECT_LT(glm::length(a - b), 1e-12 * m.size) << "face " << f;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2 * 2 * 18);
}

// A closed tube in one patch (G+Smo cylinder.xml): the faces at u = 0 and u = 4 are one
// surface, found by the matcher.
TEST(Adjacency, PeriodicSeamInsideOnePatchIsJoined) {
  const Model m = preprocess(loadModel(test::dataPath("gismo/cylinder.xml")));
  EXPECT_EQ(m.cells.count(), 4u);
  EXPECT_EQ(m.faces.outer, 16u);  // inner wall, outer wall, two rings
  EXPECT_EQ(m.faces.inner, 4u);   // 3 across C0 knots + the seam
  const uint32_t first = m.patches[0].cell(0, 0, 0), last = m.patches[0].cell(3, 0, 0);
  EXPECT_EQ(m.faces.twin[first * 6 + 0], static_cast<int32_t>(last * 6 + 1));
}

TEST(Adjacency, GismoMultipatchCounts) {
  const Model f = preprocess(loadModel(test::dataPath("gismo/fichera.xml")));
  EXPECT_EQ(f.faces.outer, 24u);  // 7 cubes of a 2x2x2 block minus one
  EXPECT_EQ(f.faces.inner, 9u);   // 12 neighbour pairs of the block minus 3
  const Model e = preprocess(loadModel(test::dataPath("gismo/linear_elasticity_example.xml")));
  EXPECT_EQ(e.faces.outer, 24u);
  EXPECT_EQ(e.faces.inner, 12u);  // the file's 12 interfaces
  const Model t = preprocess(loadModel(test::dataPath("gismo/twisted_fichera.xml")));
  EXPECT_EQ(t.faces.outer, 24u);
  EXPECT_EQ(t.faces.inner, 9u);
}

TEST(Adjacency, NonConformingInterfaceIsFoundAndReported) {
  const Model m = generated(
      "block",
      {{"cells_x", 4}, {"cells_y", 2}, {"cells_z", 2}, {"patches_x", 2}, {"nonconforming", true}});
  // Patch 0 meets patch 1 with 2x2 faces against 3x2: none matches, all overlap.
  EXPECT_EQ(m.faces.nonConforming, 4u + 6u);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("non-conforming"), std::string::npos);
  EXPECT_NE(m.warnings[0].find("generator:block"), std::string::npos);
  // They are inner transitions, not outer boundary: patch 0 (2x2x2 cells) keeps 4 + 8 + 8
  // outer faces, patch 1 (2x3x2) keeps 6 + 8 + 12.
  EXPECT_EQ(m.faces.outer, 20u + 26u);
}

// Section 8: wedges meeting at an axis have faces collapsed to an edge; the cone's
// apex cells have faces collapsed to a point. Every degenerate face lies on the axis.
TEST(Degenerate, AxisAndApexFacesAreExcluded) {
  const Model m = generated("degenerate", nlohmann::json::object());
  EXPECT_GT(m.faces.degenerate, 0u);
  size_t apex = 0;
  for (size_t f = 0; f < m.faces.count(); ++f) {
    if (m.faces.kind[f] != FaceKind::Degenerate) continue;
    EXPECT_EQ(m.faces.surfaceOf[f], -1);
    const FaceNet n = faceNet(m.cells, static_cast<uint32_t>(f / 6), static_cast<int>(f % 6));
    bool allApex = true;
    for (int q = 0; q < n.count(); ++q) {
      EXPECT_LT(std::hypot(n.p[q].x, n.p[q].y), 1e-12) << "face " << f << " is off the axis";
      if (std::abs(n.p[q].z - 3.0) > 1e-12) allApex = false;
    }
    apex += allApex;
  }
  // 4 cone wedges x spans_r (3) x spans_theta (3) cells touch the apex with their top
  // face; the axis faces: 4 wedges x spans_z of cylinder (4) and cone (3), per theta span.
  EXPECT_EQ(apex, 4u * 3u * 3u);
  EXPECT_EQ(m.faces.degenerate, apex + 4u * 3u * (4u + 3u));
}

TEST(Degenerate, TurbineAxisFacesAreExcluded) {
  const Model m = generated("turbine", {{"cells", 3000}});
  EXPECT_GT(m.faces.degenerate, 0u);
  for (size_t f = 0; f < m.faces.count(); ++f) {
    if (m.faces.kind[f] != FaceKind::Degenerate) continue;
    const FaceNet n = faceNet(m.cells, static_cast<uint32_t>(f / 6), static_cast<int>(f % 6));
    for (int q = 0; q < n.count(); ++q) EXPECT_LT(std::hypot(n.p[q].x, n.p[q].y), 1e-9);
  }
  EXPECT_TRUE(m.warnings.empty());
}

}  // namespace
}  // namespace igacast

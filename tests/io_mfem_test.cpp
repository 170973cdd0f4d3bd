// MFEM NURBS meshes against MFEM itself (PyMFEM 4.10 reference points in
// tests/data/mfem/), and the MFEM form of the quarter ring against the JSON example.
#include <algorithm>
#include <array>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "kernel/evaluate.h"
#include "model/error.h"
#include "model/faces.h"
#include "model/io/model_io.h"
#include "model/model.h"
#include "test_util.h"

namespace igacast {
namespace {

using nlohmann::json;

std::string meshPath(const std::string& name) {
  if (name.rfind("c2", 0) == 0 || name.rfind("s0", 0) == 0 || name.rfind("var-", 0) == 0)
    return test::sourcePath("tests/data/mfem/" + name);
  return test::dataPath("mfem/" + name);
}

// MFEM's element e is our cell e (patch-major, span i fastest): both orders are
// NURBSExtension's. Tolerance 1e-12 x model size: MFEM and we evaluate the same
// rational polynomials with different algorithms (de Boor vs Bezier extraction).
TEST(MfemMesh, MatchesPyMfemReferencePoints) {
  const json ref =
      json::parse(readTextFile(test::sourcePath("tests/data/mfem/mfem_reference_points.json")));
  int meshes = 0;
  for (auto it = ref["meshes"].begin(); it != ref["meshes"].end(); ++it) {
    SCOPED_TRACE(it.key());
    const Model m = preprocess(loadModel(meshPath(it.key())));
    ASSERT_EQ(m.cells.count(), it.value()["elements"].get<size_t>());
    const double tol = 1e-12 * m.size;
    for (const json& p : it.value()["points"]) {
      const uint32_t c = p["cell"].get<uint32_t>();
      const glm::dvec3 local(p["local"][0].get<double>(), p["local"][1].get<double>(),
                             p["local"][2].get<double>());
      const glm::dvec3 x = evaluateCell(m.cells.view(c), local).x;
      for (int r = 0; r < 3; ++r) EXPECT_NEAR(x[r], p["xyz"][r].get<double>(), tol) << "cell " << c;
    }
    ++meshes;
  }
  EXPECT_EQ(meshes, 10);  // 8, and var-223 and var-123 (scripts/make_mfem_testdata.py)
}

// These random meshes share dofs but list a knot vector on parallel edges whose vertex
// ids ascend in opposite directions, so MFEM 4.10 (and we, matching it above) place
// the knot breaks of two neighbouring patches at mirrored positions: with the control
// points shared, the two sides' surfaces are slightly different (up to 8e-6 of the
// model size apart in c200, 6e-4 in c204) and their cell faces do not match. The file declares these
// interfaces (the elements share the face), so every face on them is joined as an
// inner transition without a twin (none stays outer, none is left partly in contact),
// and a warning names the patches and the gap.
TEST(MfemMesh, MirroredKnotInterfacesAreJoinedAsTheFileDeclares) {
  for (const char* name : {"c200.mesh", "c204.mesh", "s01.mesh"}) {
    SCOPED_TRACE(name);
    const Model m = preprocess(loadModel(meshPath(name)));
    ASSERT_FALSE(m.nurbs.interfaces.empty());
    std::set<std::pair<int, int>> declared;  // (patch, cell face)
    for (const PatchInterface& pi : m.nurbs.interfaces)
      for (int s = 0; s < 2; ++s) declared.insert({pi.patch[s], pi.face[s]});
    size_t onDeclared = 0, joined = 0;
    for (size_t c = 0; c < m.cells.count(); ++c) {
      const int p = static_cast<int>(m.cells.patch[c]);
      for (int f = 0; f < kFacesPerCell; ++f) {
        const int d = faceDirection(f), s = m.cells.span[c][d];
        const bool onPatchFace = faceSide(f) ? s == m.patches[p].spans[d] - 1 : s == 0;
        if (!onPatchFace || !declared.count({p, f})) continue;
        const size_t id = c * kFacesPerCell + f;
        ++onDeclared;
        EXPECT_EQ(m.faces.kind[id], FaceKind::Inner) << "cell " << c << " face " << f;
        EXPECT_EQ(m.faces.flags[id] & kFacePartialContact, 0) << "cell " << c << " face " << f;
        joined += (m.faces.flags[id] & kFaceNonConforming) != 0;
      }
    }
    EXPECT_GT(onDeclared, 0u);
    EXPECT_GT(joined, 0u);  // some do not match (else this mesh tests nothing here)
    bool reported = false;
    for (const std::string& w : m.warnings) {
      EXPECT_EQ(w.find("partly in contact"), std::string::npos) << w;
      const size_t at = w.find("faces on interfaces the file declares");
      if (at == std::string::npos) continue;
      reported = true;
      EXPECT_NE(w.find(name), std::string::npos) << w;
      // "... ({:.2g} of the model size)": c200 7.8e-6, s01 3.2e-5, c204 6.4e-4 (MFEM's
      // own surfaces, measured by projection), below the 1e-2 that joins, above rounding.
      const size_t of = w.rfind(" of the model size");
      ASSERT_NE(of, std::string::npos) << w;
      const double rel = std::stod(w.substr(w.rfind('(', of) + 1));
      EXPECT_LT(rel, 1e-3) << w;
      EXPECT_GT(rel, 1e-12) << w;
    }
    EXPECT_TRUE(reported);
  }
}

TEST(MfemMesh, PipeAndBallPatchesJoinAlongSharedFaces) {
  const Model pipe = preprocess(loadModel(test::dataPath("mfem/pipe-nurbs.mesh")));
  // 4 patches x 2 cells: inner and outer wall 8 + 8, end caps 4 + 4.
  EXPECT_EQ(pipe.faces.outer, 24u);
  EXPECT_EQ(pipe.faces.inner, 12u);  // 8 across patches + 4 across the C0 knot
  EXPECT_EQ(pipe.faces.degenerate, 0u);
  const Model ball = preprocess(loadModel(test::dataPath("mfem/ball-nurbs.mesh")));
  EXPECT_EQ(ball.faces.outer, 6u);   // the sphere, one face per outer patch
  EXPECT_EQ(ball.faces.inner, 18u);  // centre cube 6 + 12 between the outer patches
  EXPECT_EQ(ball.faces.nonConforming, 0u);
}

TEST(MfemMesh, QuarterRingMeshAndGridFunctionEqualTheJsonExample) {
  const NurbsModel a = loadModel(test::dataPath("examples/quarter_ring_mfem.mesh"),
                                 {{"u", test::dataPath("examples/quarter_ring_u.gf")}});
  const NurbsModel b = loadModel(test::dataPath("examples/quarter_ring.json"));
  ASSERT_EQ(a.patches.size(), b.patches.size());
  const int ua = a.attributeIndex("u"), ub = b.attributeIndex("u");
  ASSERT_GE(ua, 0);
  ASSERT_GE(ub, 0);
  for (size_t p = 0; p < a.patches.size(); ++p) {
    const NurbsPatch& A = a.patches[p];
    const NurbsPatch& B = b.patches[p];
    EXPECT_EQ(A.degree, B.degree);
    EXPECT_EQ(A.size, B.size);
    for (int d = 0; d < 3; ++d) {
      ASSERT_EQ(A.knots[d].size(), B.knots[d].size());
      for (size_t i = 0; i < A.knots[d].size(); ++i)
        EXPECT_NEAR(A.knots[d][i], B.knots[d][i], 1e-15);
    }
    ASSERT_EQ(A.control.size(), B.control.size());
    // Both files were written from one model; 2e-15 covers their decimal printing.
    for (size_t i = 0; i < A.control.size(); ++i) {
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(A.control[i][c], B.control[i][c], 2e-15) << i;
      EXPECT_NEAR(A.attributes[ua][i], B.attributes[ub][i], 2e-15) << i;
    }
  }
}

// MFEM 4.x writes the nodes of a mesh whose knot vectors have different degrees as a
// "MFEM FiniteElementSpace v1.0" of collection "NURBS"; GridFunctions on that space the
// same. A v1.0 space of other orders or weights than the mesh's is refused by name.
TEST(MfemMesh, VariableOrderV10SpacesAreRead) {
  const std::string mesh = test::sourcePath("tests/data/mfem/var-123-nurbs.mesh");
  const NurbsModel m = loadModel(mesh);
  ASSERT_EQ(m.patches.size(), 1u);
  EXPECT_EQ(m.patches[0].degree, (std::array<int, 3>{1, 2, 3}));
  bool weighted = false;
  for (const auto& c : m.patches[0].control) weighted = weighted || c.w != 1.0;
  EXPECT_TRUE(weighted);
  const size_t n = m.patches[0].control.size();
  const std::string gf = test::tempPath("v10.gf");
  {
    std::ofstream f(gf);
    f << "MFEM FiniteElementSpace v1.0\nFiniteElementCollection: NURBS\nVDim: 1\nOrdering: 0\n"
         "End: MFEM FiniteElementSpace v1.0\n\n";
    for (size_t i = 0; i < n; ++i) f << i << "\n";
  }
  const NurbsModel a = loadModel(mesh, {{"t", gf}});
  const int t = a.attributeIndex("t");
  ASSERT_GE(t, 0);
  std::vector<double> values = a.patches[0].attributes[t];
  std::sort(values.begin(), values.end());
  for (size_t i = 0; i < n; ++i) EXPECT_EQ(values[i], double(i));
  const std::string other = test::tempPath("v10_order.gf");
  {
    std::ofstream f(other);
    f << "MFEM FiniteElementSpace v1.0\nFiniteElementCollection: NURBS\nVDim: 1\nOrdering: 0\n"
         "NURBS_order\n4\nEnd: MFEM FiniteElementSpace v1.0\n\n1\n";
  }
  try {
    loadModel(mesh, {{"t", other}});
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(other + ":5: NURBS_order: ", 0), 0u) << e.what();
  }
}

TEST(MfemMesh, GridFunctionOfTheWrongSizeIsAClearError) {
  const std::string gf = test::tempPath("short.gf");
  {
    std::ofstream f(gf);
    f << "FiniteElementSpace\nFiniteElementCollection: NURBS2\nVDim: 1\nOrdering: 0\n\n1\n2\n3\n";
  }
  try {
    loadModel(test::dataPath("examples/quarter_ring_mfem.mesh"), {{"u", gf}});
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("short.gf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("3 values"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("120 dofs"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace igacast

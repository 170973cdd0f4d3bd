// MFEM NURBS meshes against MFEM itself (PyMFEM 4.10 reference points in
// tests/data/mfem/), and the MFEM form of the quarter ring against the JSON example.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "kernel/evaluate.h"
#include "model/deboor.h"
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

// Runs f, which must throw a ModelError whose text starts with `start` (file:line: field: ...).
template <class F>
void expectModelError(F f, const std::string& start) {
  try {
    f();
    ADD_FAILURE() << "no error, expected " << start;
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(start, 0), 0u) << e.what() << "\nexpected: " << start;
  }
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
// model size apart in c200, 6e-4 in c204) and their cell faces do not match. The file declares
// these interfaces (the elements share the face), so every face on them is joined as an inner
// transition without a twin (none stays outer, none is left partly in contact), and a warning names
// the patches and the gap.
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
  // NURBS_order 4 is another space (6 x 5 x 6 dofs): one value is too few, named there.
  const std::string other = test::tempPath("v10_order.gf");
  {
    std::ofstream f(other);
    f << "MFEM FiniteElementSpace v1.0\nFiniteElementCollection: NURBS4\nVDim: 1\nOrdering: 0\n"
         "NURBS_order\n4\nEnd: MFEM FiniteElementSpace v1.0\n\n1\n";
  }
  expectModelError(
      [&] {
        loadModel(mesh, {{"t", other}});
      },
      other + ":9: values: has 1 values, but the space has 180 dofs x VDim 1");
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

// ---- GridFunctions on other NURBS spaces of the mesh (mfem_space.cpp) ----

std::string repoPath(const std::string& rel) {
  return rel.rfind("data/", 0) == 0 ? test::dataPath(rel.substr(5)) : test::sourcePath(rel);
}

std::string gfPath(const std::string& name) {
  return test::sourcePath("tests/data/mfem/" + name);
}

// The file with line `line` (1-based) replaced (an empty `with`: removed).
std::string editedGf(const std::string& name, const std::string& out, int line,
                     const std::string& with) {
  std::istringstream in(readTextFile(gfPath(name)));
  const std::string path = test::tempPath(out);
  std::ofstream f(path);
  int n = 0;
  for (std::string l; std::getline(in, l);) {
    if (++n != line)
      f << l << "\n";
    else if (!with.empty())
      f << with << "\n";
  }
  return path;
}

std::vector<std::string> attributeNamesOf(const std::string& name, int vdim) {
  std::vector<std::string> n;
  for (int c = 0; c < vdim; ++c) n.push_back(vdim == 1 ? name : name + "_" + std::to_string(c));
  return n;
}

// Max relative error of our cells against PyMFEM's GridFunction::GetValue / GetVectorValue
// at its reference points; positions checked too (1e-12 x model size).
double maxErrorAgainstPyMfem(const Model& m, const json& gf, const std::string& name) {
  double scale = 0.0;
  for (const json& p : gf["points"])
    for (const json& v : p["values"]) scale = std::max(scale, std::abs(v.get<double>()));
  const int vdim = gf["vdim"].get<int>();
  const std::vector<std::string> names = attributeNamesOf(name, vdim);
  double worst = 0.0;
  for (const json& p : gf["points"]) {
    const uint32_t c = p["cell"].get<uint32_t>();
    const glm::dvec3 local(p["local"][0].get<double>(), p["local"][1].get<double>(),
                           p["local"][2].get<double>());
    for (int k = 0; k < vdim; ++k) {
      const int a = m.nurbs.attributeIndex(names[k]);
      EXPECT_GE(a, 0) << names[k];
      if (a < 0) return 1.0;
      const CellSample<double> s = evaluateCellWithAttribute(m.cells.view(c, a), local);
      worst = std::max(worst, std::abs(s.a - p["values"][k].get<double>()) / scale);
      if (k != 0) continue;
      for (int r = 0; r < 3; ++r)
        EXPECT_NEAR(s.x[r], p["xyz"][r].get<double>(), 1e-12 * m.size) << "cell " << c;
    }
  }
  return worst;
}

// Each GridFunction of scripts/make_mfem_gf_testdata.py alone on its mesh: order-elevated
// spaces (v0.9 "NURBS3", v1.0 NURBS_orders per knot vector, NURBS_weights of its own),
// over rational meshes of one and four patches and a unit-weight one. Tolerance 1e-12 of
// the field's size: MFEM evaluates the space's rational basis by Cox-de Boor; we insert
// knots, elevate and multiply Bernstein nets (convex combinations and binomial ratios,
// well conditioned) and evaluate Bezier cells, all exact but for rounding (measured up to
// a few 1e-15); a wrong dof, orientation or weight is off by 1e-3 or more.
TEST(MfemGridFunction, MatchesPyMfemOnElevatedSpaces) {
  const json ref =
      json::parse(readTextFile(test::sourcePath("tests/data/mfem/mfem_reference_points.json")));
  int count = 0;
  for (auto it = ref["gridfunctions"].begin(); it != ref["gridfunctions"].end(); ++it) {
    SCOPED_TRACE(it.key());
    const Model m = preprocess(
        loadModel(repoPath(it.value()["mesh"].get<std::string>()), {{"f", gfPath(it.key())}}));
    const double err = maxErrorAgainstPyMfem(m, it.value(), "f");
    std::printf("%-16s max relative error vs PyMFEM %.2e\n", it.key().c_str(), err);
    EXPECT_LT(err, 1e-12);
    ++count;
  }
  EXPECT_EQ(count, 6);
}

// Constant weights of the space's own (NURBS_weights after NURBS_orders) cancel: the same
// field as with unit weights (the proportional case, lambda = 3).
TEST(MfemGridFunction, ConstantSpaceWeightsCancel) {
  const json ref =
      json::parse(readTextFile(test::sourcePath("tests/data/mfem/mfem_reference_points.json")));
  std::istringstream in(readTextFile(gfPath("cube-o234.gf")));
  const std::string gf = test::tempPath("cube_w3.gf");
  {
    std::ofstream f(gf);
    for (std::string l; std::getline(in, l);) {
      if (l == "End: MFEM FiniteElementSpace v1.0") {
        f << "NURBS_weights\n";
        for (int i = 0; i < 60; ++i) f << "3\n";
      }
      f << l << "\n";
    }
  }
  const Model m = preprocess(loadModel(test::dataPath("mfem/cube-nurbs.mesh"), {{"f", gf}}));
  EXPECT_EQ(m.nurbs.patches[0].degree, (std::array<int, 3>{2, 3, 4}));
  EXPECT_LT(maxErrorAgainstPyMfem(m, ref["gridfunctions"]["cube-o234.gf"], "f"), 1e-12);
}

// Several GridFunctions on one mesh meet on a common space: a mesh-space one (attached
// first, then re-expressed with the geometry), order 3, orders 3, 4, 3, then the mesh's
// space again (its weights are the geometry's: no product).
TEST(MfemGridFunction, SeveralSpacesMeetOnACommonSpace) {
  const json ref =
      json::parse(readTextFile(test::sourcePath("tests/data/mfem/mfem_reference_points.json")));
  const std::string mesh = test::sourcePath("tests/data/mfem/var-223-nurbs.mesh");
  const NurbsModel plain = loadModel(mesh);
  const std::string t = test::tempPath("var223_mesh_space.gf");
  {
    std::ofstream f(t);
    f << "MFEM FiniteElementSpace v1.0\nFiniteElementCollection: NURBS\nVDim: 1\nOrdering: 0\n"
         "End: MFEM FiniteElementSpace v1.0\n\n";
    for (int i = 0; i < 48; ++i) f << std::sin(0.7 * i) << "\n";  // 4 x 3 x 4 dofs
  }
  const NurbsModel a = loadModel(
      mesh,
      {{"t", t}, {"o3", gfPath("var-223-o3.gf")}, {"o343", gfPath("var-223-o343.gf")}, {"t2", t}});
  // Rational geometry (degrees 2, 2, 3), unit-weight spaces: numerators times its weights.
  EXPECT_EQ(a.patches[0].degree, (std::array<int, 3>{5, 6, 6}));
  const Model m = preprocess(NurbsModel(a));
  for (const char* name : {"o3", "o343"}) {
    SCOPED_TRACE(name);
    const std::string file = std::string("var-223-") + name + ".gf";
    EXPECT_LT(maxErrorAgainstPyMfem(m, ref["gridfunctions"][file], name), 1e-12);
  }
  const NurbsModel only = loadModel(mesh, {{"t", t}});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const int ta = a.attributeIndex("t"), t2 = a.attributeIndex("t2"), to = only.attributeIndex("t");
  for (int s = 0; s < 200; ++s) {
    const glm::dvec3 uvw(u01(rng), u01(rng), u01(rng));
    const PatchSample x = evaluatePatch(a.patches[0], uvw), y = evaluatePatch(only.patches[0], uvw);
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(x.x[r], y.x[r], 1e-13 * m.size);
    EXPECT_NEAR(x.a[ta], y.a[to], 1e-13);  // |t| <= 1
    EXPECT_NEAR(x.a[t2], y.a[to], 1e-13);
  }
}

// The elevation leaves the geometry and the attributes read before it as they were: at
// random points the patches evaluate the same (de Boor on both) to 1e-13 x model size.
TEST(MfemGridFunction, ElevationLeavesPositionsUnchanged) {
  const json ref =
      json::parse(readTextFile(test::sourcePath("tests/data/mfem/mfem_reference_points.json")));
  for (auto it = ref["gridfunctions"].begin(); it != ref["gridfunctions"].end(); ++it) {
    SCOPED_TRACE(it.key());
    const std::string mesh = repoPath(it.value()["mesh"].get<std::string>());
    const NurbsModel a = loadModel(mesh), b = loadModel(mesh, {{"f", gfPath(it.key())}});
    ASSERT_EQ(a.patches.size(), b.patches.size());
    glm::dvec3 lo(1e300), hi(-1e300);
    for (const NurbsPatch& p : a.patches)
      for (const glm::dvec4& c : p.control)
        lo = glm::min(lo, glm::dvec3(c)), hi = glm::max(hi, glm::dvec3(c));
    const double size = glm::length(hi - lo);
    std::mt19937 rng(3);
    double worst = 0.0;
    for (size_t pi = 0; pi < a.patches.size(); ++pi) {
      EXPECT_GT(b.patches[pi].controlCount(), a.patches[pi].controlCount());
      for (int s = 0; s < 100; ++s) {
        glm::dvec3 uvw;
        for (int d = 0; d < 3; ++d) {
          const auto r = knotRange(a.patches[pi], d);
          uvw[d] = std::uniform_real_distribution<double>(r[0], r[1])(rng);
        }
        const glm::dvec3 d =
            evaluatePatch(a.patches[pi], uvw).x - evaluatePatch(b.patches[pi], uvw).x;
        worst = std::max(worst, glm::length(d) / size);
      }
    }
    std::printf("%-16s max position change / model size %.2e\n", it.key().c_str(), worst);
    EXPECT_LT(worst, 1e-13);
  }
}

// Knot vectors whose patch interior has more dofs than 32-bit dof numbers hold (1,300^3,
// from a 20 kB file) are refused, naming the knotvectors line, instead of overflowing.
TEST(MfemMesh, KnotVectorsPastThe32BitDofNumbersAreRefused) {
  std::string kv = "2 1302 0 0 0";
  for (int i = 1; i < 1300; ++i) kv += fmt::format(" {}", i / 1300.0);
  kv += " 1 1 1";
  std::istringstream in(readTextFile(test::sourcePath("data/examples/quarter_ring_mfem.mesh")));
  const std::string path = test::tempPath("long_knots.mesh");
  std::ofstream f(path);
  int n = 0;
  for (std::string l; std::getline(in, l);) f << (++n >= 47 && n <= 49 ? kv : l) << "\n";
  f.close();
  expectModelError([&] { loadModel(path); },
                   path + ":46: knotvectors: the knot vectors give more than 2147483647 dofs");
}

// Bad spaces: the file, the line and the field of the first bad thing, one message each.
TEST(MfemGridFunction, BadSpacesNameFileLineAndField) {
  const std::string var = test::sourcePath("tests/data/mfem/var-223-nurbs.mesh");
  // One value too few (the values start at line 6 of a v0.9 file).
  const std::string shortGf = editedGf("var-223-o3.gf", "o3_short.gf", 85, "");
  expectModelError(
      [&] {
        loadModel(var, {{"f", shortGf}});
      },
      shortGf + ":6: values: has 79 values, but the space has 80 dofs x VDim 1");
  // One weight too few (NURBS_weights at line 7), a weight that is not positive (line 9).
  const std::string fewW = editedGf("var-223-o3w.gf", "o3w_few.gf", 20, "");
  expectModelError(
      [&] {
        loadModel(var, {{"f", fewW}});
      },
      fewW + ":7: NURBS_weights: has 79 weights, but the space has 80 dofs");
  const std::string negW = editedGf("var-223-o3w.gf", "o3w_neg.gf", 9, "-1.5");
  expectModelError(
      [&] {
        loadModel(var, {{"f", negW}});
      },
      negW + ":9: NURBS_weights: weight -1.5 of dof 1 is not positive");
  // Orders for 2 of the 3 knot vectors.
  const std::string orders = editedGf("var-223-o343.gf", "o343_two.gf", 8, "");
  expectModelError(
      [&] {
        loadModel(var, {{"f", orders}});
      },
      orders + ":5: NURBS_orders: has 2 orders, but the mesh has 3 knot vectors");
  // Periodic spaces stay refused.
  const std::string periodic =
      editedGf("var-223-o343.gf", "o343_periodic.gf", 9,
               "NURBS_periodic\n1 0\n1 1\nEnd: MFEM FiniteElementSpace v1.0");
  expectModelError(
      [&] {
        loadModel(var, {{"f", periodic}});
      },
      periodic + ":9: NURBS_periodic: periodic NURBS spaces are not supported");
  // Not an H1 NURBS collection.
  const std::string hdiv =
      editedGf("var-223-o3.gf", "hdiv.gf", 2, "FiniteElementCollection: NURBS_HDiv3");
  expectModelError(
      [&] {
        loadModel(var, {{"f", hdiv}});
      },
      hdiv + ":2: FiniteElementCollection: 'NURBS_HDiv3' is not an H1 NURBS collection");
  // An order above the highest supported degree, and one no allocation may be sized by
  // (the fuzzer's find: "NURBS1775961102" elevated the knot vectors by 1.8e9).
  const std::string o9 = editedGf("var-223-o3.gf", "o9.gf", 2, "FiniteElementCollection: NURBS9");
  expectModelError(
      [&] {
        loadModel(var, {{"f", o9}});
      },
      o9 + ":2: FiniteElementCollection: order 9 is above 7, the highest degree supported");
  const std::string huge =
      editedGf("var-223-o3.gf", "ohuge.gf", 2, "FiniteElementCollection: NURBS1775961102");
  expectModelError(
      [&] {
        loadModel(var, {{"f", huge}});
      },
      huge + ":2: FiniteElementCollection: order 1775961102 of 'NURBS1775961102' is out of range");
  // The mesh's nodes on another space than the mesh's.
  {
    std::istringstream in(readTextFile(var));
    const std::string mesh = test::tempPath("nodes_order.mesh");
    std::ofstream f(mesh);
    int n = 0, at = 0;
    for (std::string l; std::getline(in, l);) {
      ++n;
      if (l == "End: MFEM FiniteElementSpace v1.0") f << "NURBS_order\n3\n", at = n;
      f << l << "\n";
    }
    f.close();
    ASSERT_GT(at, 0);
    expectModelError([&] { loadModel(mesh); },
                     mesh + ":" + std::to_string(at) + ": NURBS_order: the nodes must be on");
  }
  // Two different rational denominators after one another: degree 8 and more, refused.
  expectModelError(
      [&] {
        loadModel(var, {{"w", gfPath("var-223-o3w.gf")}, {"f", gfPath("var-223-o3.gf")}});
      },
      gfPath("var-223-o3.gf") + ":1: patch 0: FiniteElementSpace: the common basis");
}

}  // namespace
}  // namespace igacast

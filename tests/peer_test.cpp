// The benchmark's peer (bench/runner/peer*.h): the caster of VTK's triangles on quads
// at known depths (exact at every pixel centre, what each boundary mode shows), the
// triangle file, the error of a peer image against a truth equal to what the shift of
// the quad gives, the merge into results.json, and `igacast bench-peer` end to end.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "kernel/shade.h"
#include "model/error.h"
#include "render/camera.h"
#include "runner/peer.h"
#include "runner/peer_mesh.h"
#include "runner/truth_cache.h"
#include "test_util.h"

namespace igacast::bench {
namespace {

using nlohmann::json;

Camera frontCamera(int w, int h) {
  Camera c;
  c.eye = {0.0, 0.0, 5.0};
  c.target = {0.0, 0.0, 0.0};
  c.up = {0.0, 1.0, 0.0};
  c.fovYDeg = 40.0;
  c.width = w;
  c.height = h;
  return c;
}

// A square in the plane z = zPlane covering the whole view, two triangles of `kind`.
void addQuad(PeerMesh& m, double zPlane, uint8_t kind) {
  const uint32_t b = uint32_t(m.vertices.size());
  for (double x : {-20.0, 20.0})
    for (double y : {-20.0, 20.0}) m.vertices.push_back({x, y, zPlane});
  m.triangles.push_back({b, b + 1, b + 3});
  m.triangles.push_back({b, b + 3, b + 2});
  m.kind.push_back(kind);
  m.kind.push_back(kind);
}

// The kernel's default options with this boundary mode.
KernelOptions<double> boundaryOptions(BoundaryMode b) {
  KernelOptions<double> o;
  o.boundary = b;
  return o;
}

// Depth along the pixel's ray of the plane z = zPlane seen from z = 5 down -z.
double planeDepth(const CameraFrame<double>& k, int row, int col, double zPlane) {
  return (5.0 - zPlane) / -rayDirection(k, row, col).z;
}

TEST(PeerCaster, AQuadFacingTheCameraGivesItsExactDepthAtEveryPixelCentre) {
  PeerMesh m;
  addQuad(m, 0.25, 1);
  addQuad(m, -1.0, 2);
  const Camera cam = frontCamera(37, 23);
  const CameraFrame<double> k = cameraFrame(cam);
  const PeerCaster caster(m, cam.eye);
  const Framebuffer t = caster.cast(cam, boundaryOptions(BoundaryMode::Transparent));
  const Framebuffer o = caster.cast(cam, boundaryOptions(BoundaryMode::Opaque));
  const Framebuffer f = caster.cast(cam, boundaryOptions(BoundaryMode::Off));
  for (int row = 0; row < cam.height; ++row)
    for (int col = 0; col < cam.width; ++col) {
      const size_t p = size_t(row) * cam.width + col;
      const double zb = planeDepth(k, row, col, 0.25), zi = planeDepth(k, row, col, -1.0);
      ASSERT_NEAR(t.depth[p], zb, 1e-13 * zb) << row << "," << col;
      EXPECT_EQ(t.plane[kKind][p], 1.0f);
      EXPECT_NEAR(t.depthIso[p], zi, 1e-13 * zi);  // behind a transparent boundary
      EXPECT_FLOAT_EQ(t.plane[kZ][p], float(zb));
      EXPECT_NEAR(t.plane[kNZ][p], 1.0f, 1e-6f);  // towards the viewer
      EXPECT_EQ(t.plane[kCell][p], -1.0f);
      EXPECT_NEAR(o.depth[p], zb, 1e-13 * zb);
      EXPECT_TRUE(std::isinf(o.depthIso[p]));  // an opaque boundary hides it
      EXPECT_EQ(f.plane[kKind][p], 2.0f);      // no boundary: the isosurface first
      EXPECT_NEAR(f.depth[p], zi, 1e-13 * zi);
      EXPECT_NEAR(f.depthIso[p], zi, 1e-13 * zi);
    }
  // Nothing there: every pixel a miss.
  PeerMesh empty;
  const Framebuffer e =
      PeerCaster(empty, cam.eye).cast(cam, boundaryOptions(BoundaryMode::Transparent));
  for (float kind : e.plane[kKind]) EXPECT_EQ(kind, 0.0f);
}

// Behind a stack of transparent boundary layers the isosurface shows while the layers'
// opacity, composited as the kernel composites it (compositeFrontToBack), stays below
// the cutoff where the render stops: at the default 0.35 and 0.995, 12 layers leave
// 0.9943 and the isosurface shows, 13 give 0.9963 and it does not. The layers are 0.01
// apart, far more than the one part in 1e6 the caster steps past each.
TEST(PeerCaster, TheIsosurfaceBehindTransparentLayersStopsAtTheOpacityCutoff) {
  const KernelOptions<double> opt = boundaryOptions(BoundaryMode::Transparent);
  int layersToCutoff = 0;
  for (Vec4<double> acc(0.0); acc.a < opt.opacityCutoff; ++layersToCutoff)
    compositeFrontToBack(acc, Vec3<double>(0.5), opt.boundaryOpacity);
  ASSERT_EQ(layersToCutoff, 13);
  const Camera cam = frontCamera(9, 7);
  const CameraFrame<double> k = cameraFrame(cam);
  for (int layers : {layersToCutoff - 1, layersToCutoff}) {
    PeerMesh m;
    for (int i = 0; i < layers; ++i) addQuad(m, 0.5 - 0.01 * i, 1);
    addQuad(m, -1.0, 2);
    const Framebuffer fb = PeerCaster(m, cam.eye).cast(cam, opt);
    for (int row = 0; row < cam.height; ++row)
      for (int col = 0; col < cam.width; ++col) {
        const size_t p = size_t(row) * cam.width + col;
        const double zi = planeDepth(k, row, col, -1.0);
        EXPECT_EQ(fb.plane[kKind][p], 1.0f);
        if (layers < layersToCutoff)
          ASSERT_NEAR(fb.depthIso[p], zi, 1e-13 * zi) << layers << " layers, " << row << "," << col;
        else
          ASSERT_TRUE(std::isinf(fb.depthIso[p])) << layers << " layers, " << row << "," << col;
      }
  }
}

TEST(PeerCaster, TheTriangleFileRoundTripsAndBadFilesAreNamed) {
  PeerMesh m;
  addQuad(m, 0.5, 1);
  addQuad(m, -0.5, 2);
  const std::string path = test::tempPath("peer_quads.tri");
  writePeerMesh(path, m);
  const PeerMesh r = readPeerMesh(path);
  EXPECT_EQ(r.vertices, m.vertices);
  EXPECT_EQ(r.triangles, m.triangles);
  EXPECT_EQ(r.kind, m.kind);
  EXPECT_EQ(r.count(1), 2u);
  EXPECT_EQ(r.count(2), 2u);
  m.kind[1] = 3;
  writePeerMesh(path, m);
  EXPECT_THROW(readPeerMesh(path), ModelError);
  m.kind[1] = 1;
  m.triangles[0][2] = 99;
  writePeerMesh(path, m);
  EXPECT_THROW(readPeerMesh(path), ModelError);
  std::filesystem::resize_file(path, 30);
  EXPECT_THROW(readPeerMesh(path), ModelError);
}

// The truth: the boundary quad at z = 0 and the isosurface at z = -1, in double; the
// peer's boundary shifted towards the camera by delta: its depth error is
// delta / |d.z| / (pixelPerT (5 / |d.z|)) = delta / (5 pixelPerT) footprints at every
// pixel, its isosurface exact.
TEST(Peer, APeersErrorIsWhatTheComparisonGivesForAShiftedQuad) {
  const Camera cam = frontCamera(48, 40);
  const CameraFrame<double> k = cameraFrame(cam);
  PeerMesh exact, shifted;
  const double delta = 0.01;
  addQuad(exact, 0.0, 1);
  addQuad(exact, -1.0, 2);
  addQuad(shifted, delta, 1);
  addQuad(shifted, -1.0, 2);
  const Framebuffer tf =
      PeerCaster(exact, cam.eye).cast(cam, boundaryOptions(BoundaryMode::Transparent));
  TruthResult truth;
  truth.image = toImage(tf);
  truth.depth = tf.depth;
  truth.depthIso = tf.depthIso;
  const Framebuffer pf =
      PeerCaster(shifted, cam.eye).cast(cam, boundaryOptions(BoundaryMode::Transparent));
  const json e = errorAgainstTruth(pf, truth, cam);
  const double px = delta / (5.0 * pixelPerT(k));
  EXPECT_NEAR(e["depth_p99_px_f64"].get<double>(), px, 1e-9 * px);
  EXPECT_NEAR(e["depth_max_px_f64"].get<double>(), px, 1e-9 * px);
  EXPECT_NEAR(e["depth_p99_px"].get<double>(), px, 1e-4 * px);  // float Z
  EXPECT_LT(e["iso_max_px_f64"].get<double>(), 1e-12);
  EXPECT_EQ(e["kind_mismatch"].get<size_t>(), 0u);
  EXPECT_EQ(e["pixels"].get<size_t>(), size_t(48 * 40));
}

TEST(Peer, AMergeReplacesOnlyThePeerResultsOfItsView) {
  auto result = [](const char* group, const char* scene, const char* view, const char* label) {
    return json{{"group", group}, {"scene_file", scene}, {"view", view}, {"label", label}};
  };
  json doc;
  doc["results"] = {
      result("pareto", "a.json", "v", "default"), result("peer", "a.json", "v", "vtk-contour"),
      result("peer", "a.json", "w", "vtk-contour"), result("peer", "b.json", "v", "vtk-contour"),
      result("pareto", "a.json", "v", "eps-1")};
  doc["peer_skipped"] = {{{"label", "vtk-tess4-contour"}, {"scene_file", "a.json"}, {"view", "v"}},
                         {{"label", "vtk-tess4-contour"}, {"scene_file", "b.json"}, {"view", "v"}}};
  const json fresh = {result("peer", "a.json", "v", "vtk-tess1-contour"),
                      result("peer", "a.json", "v", "vtk-surface-sub2")};
  const json skipped = {{{"label", "vtk-tess3-contour"}, {"reason", "too big"}}};
  mergePeerResults(doc, "a.json", "v", fresh, skipped);
  std::vector<std::string> got;
  for (const json& r : doc["results"])
    got.push_back(r["group"].get<std::string>() + " " + r["scene_file"].get<std::string>() + " " +
                  r["view"].get<std::string>() + " " + r["label"].get<std::string>());
  EXPECT_EQ(got, (std::vector<std::string>{"pareto a.json v default", "peer a.json w vtk-contour",
                                           "peer b.json v vtk-contour", "pareto a.json v eps-1",
                                           "peer a.json v vtk-tess1-contour",
                                           "peer a.json v vtk-surface-sub2"}));
  ASSERT_EQ(doc["peer_skipped"].size(), 2u);
  EXPECT_EQ(doc["peer_skipped"][0]["scene_file"], "b.json");
  EXPECT_EQ(doc["peer_skipped"][1]["label"], "vtk-tess3-contour");
  EXPECT_EQ(doc["peer_skipped"][1]["scene_file"], "a.json");
  EXPECT_EQ(doc["peer_skipped"][1]["view"], "v");
}

// igacast bench-peer on a tiny frame of the one-cell tricubic scene: a result of the
// peer group with the runner's fields, merged beside a result of another group.
TEST(Peer, BenchPeerWritesAPeerResultBesideTheOtherGroups) {
  namespace fs = std::filesystem;
  const fs::path dir = test::tempPath("peer_bench");
  fs::remove_all(dir);
  fs::create_directories(dir);
  PeerMesh m;
  addQuad(m, 0.0, 1);
  writePeerMesh((dir / "q.tri").string(), m);
  const json manifest = {{"scene_file", "scenes/tricubic.json"},
                         {"view", "grazing"},
                         {"size", "16x16"},
                         {"error_size", "8x8"},
                         {"repeat", 1},
                         {"vtk_version", "test"},
                         {"configs",
                          {{{"label", "vtk-quad"},
                            {"pipeline", "a quad"},
                            {"triangles", (dir / "q.tri").string()},
                            {"vtk_ms", 5.0}}}},
                         {"skipped", {{{"label", "vtk-tess9"}, {"reason", "too big"}}}}};
  std::ofstream((dir / "m.json").string()) << manifest.dump();
  const std::string cmd = std::string(IGACAST_BINARY) + " bench-peer " + (dir / "m.json").string() +
                          " --quiet --root " + test::sourcePath("") + " --out " + dir.string() +
                          " --cache " + (dir / "cache").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  auto read = [&] {
    std::ifstream f(dir / "results.json");
    return json::parse(f);
  };
  json doc = read();
  ASSERT_EQ(doc["results"].size(), 1u);
  const json r = doc["results"][0];
  EXPECT_EQ(r["group"], "peer");
  EXPECT_EQ(r["label"], "vtk-quad");
  EXPECT_GE(r["timings_ms"]["total"].get<double>(), 5.0);
  EXPECT_EQ(r["timings_ms"]["vtk"].get<double>(), 5.0);
  EXPECT_TRUE(r["error"].contains("depth_p99_px_f64"));
  EXPECT_EQ(r["error"]["pixels"].get<int>(), 64);
  EXPECT_EQ(doc["peer_skipped"][0]["label"], "vtk-tess9");
  EXPECT_TRUE(fs::exists(dir / "results.csv"));
  // Another group's result stays; the peer's of this view is replaced, not doubled.
  json other = r;
  other["group"] = "pareto";
  doc["results"].push_back(other);
  std::ofstream(dir / "results.json") << doc.dump();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  doc = read();
  ASSERT_EQ(doc["results"].size(), 2u);
  EXPECT_EQ(doc["results"][0]["group"], "pareto");
  EXPECT_EQ(doc["results"][1]["group"], "peer");
}

}  // namespace
}  // namespace igacast::bench

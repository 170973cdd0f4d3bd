// igacast trace SCENE|MODEL --pixel COL,ROW [options]: one ray, single thread, every
// step of the kernel printed: the same front end and kernel code path as render.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "cli/commands.h"
#include "kernel/face_hits.h"
#include "kernel/trace.h"
#include "kernel/walk.h"
#include "model/error.h"
#include "render/camera.h"
#include "render/names.h"
#include "setup/render.h"

namespace igacast::cli {

std::string formatTraceRecord(const TraceRecord& r) {
  const double a = r.a, b = r.b;
  const int i = r.i, j = r.j;
  const glm::dvec3& v = r.v;
  switch (r.event) {
    case TraceEvent::Interval:
      return fmt::format("interval     surface {:<8} t [{:.9g}, {:.9g}]  st in ({:.4f}, {:.4f})", i,
                         a, b, v.x, v.y);
    case TraceEvent::RootSample:
      return fmt::format("  root-sample  t {:.9g}  g {:+.3e}  uvw ({:.6f}, {:.6f}, {:.6f}){}", a, b,
                         v.x, v.y, v.z, j ? "" : "  (inversion failed)");
    case TraceEvent::IsoSample:
      return fmt::format("  iso-sample   t {:.9g}  psi-rho {:+.3e}  uvw ({:.6f}, {:.6f}, {:.6f}){}",
                         a, b, v.x, v.y, v.z, j ? "" : "  (inversion failed)");
    case TraceEvent::Newton:
      return fmt::format("    newton     it {:2}  residual {:.3e}  t {:.9g}  st ({:.6f}, {:.6f})",
                         i, a, b, v.x, v.y);
    case TraceEvent::FaceRoot:
      return fmt::format(
          "  face-root    surface {}  t {:.12g}  st ({:.6f}, {:.6f})  residual {:.2e}", i, a, v.x,
          v.y, b);
    case TraceEvent::FaceReject:
      return fmt::format(
          "  face-reject  surface {}  t {:.9g}  st ({:.6f}, {:.6f})  residual {:.2e}{}", i, a, v.x,
          v.y, b, j ? "  (bracket refined)" : "");
    case TraceEvent::Classify:
      return fmt::format("classify     t {:.12g}  cell {}  {}", a, i, j ? "entering" : "leaving");
    case TraceEvent::Segment:
      return fmt::format("segment      cell {}  t [{:.12g}, {:.12g}]", i, a, b);
    case TraceEvent::Bisection:
      return fmt::format("    bisection  [{:.12g}, {:.12g}]  isovalue {}", a, b, j);
    case TraceEvent::IsoHit:
      return fmt::format(
          "iso-hit      t {:.12g}  cell {}  isovalue {}  uvw ({:.6f}, {:.6f}, {:.6f})", a, i, j,
          v.x, v.y, v.z);
    case TraceEvent::BoundaryHit:
      return fmt::format("boundary-hit t {:.12g}  cell {} face {}  alpha {:.3f}", a, i, j, b);
    case TraceEvent::Anomaly:
      switch (j) {
        case kAnomalyMissedEntry:
        case kAnomalyLeftUnnoticed:
          return fmt::format(
              "anomaly      cell {}  t {:.12g} (segment from {:.12g}) resolved by adjacency", i, a,
              b);
        case kAnomalyEnteredTwice:
          return fmt::format(
              "anomaly      cell {}  t {:.12g} entered again (first entry {:.12g}): the later kept",
              i, a, b);
        case kAnomalyOpenCellsFull:
          return fmt::format("anomaly      cell {}  t {:.12g} entered with {} cells open: dropped",
                             i, a, kMaxOpenCells);
        case kAnomalyPendingHitsFull:
          return fmt::format(
              "anomaly      surface {}  t {:.12g} with {} hits pending: the nearest finalized", i,
              a, kMaxPendingHits);
        case kAnomalyFaceHitsFull:
          return fmt::format("anomaly      surface {}  t {:.12g} past {} hits on the face: dropped",
                             i, a, kMaxFaceHits);
        case kAnomalyRootSampleCap:
          return fmt::format(
              "anomaly      surface {}  t {:.12g} root isolation at its sample cap (interval to "
              "{:.12g}): ends",
              i, a, b);
        case kAnomalyIsoSampleCap:
          return fmt::format(
              "anomaly      cell {}  t {:.12g} isosurface search at its sample cap (segment to "
              "{:.12g}): ends",
              i, a, b);
      }
      return fmt::format("anomaly      kind {}  t {:.12g}", j, a);
    case TraceEvent::Terminate:
      return fmt::format("terminate    opacity {:.4f}", a);
    case TraceEvent::FaceMiss:
      return fmt::format(
          "  face-miss    surface {}  t [{:.9g}, {:.9g}]  (the face's net shows the ray misses it)",
          i, a, b);
    case TraceEvent::FaceStop:
      return fmt::format(
          "  face-stop    surface {}  sampled to t {:.9g}, past where the ray ends ({:.12g})", i, a,
          b);
  }
  return "?";
}

namespace {

bool sameBits(double x, double y) {
  return std::memcmp(&x, &y, sizeof x) == 0;
}

bool sameRecord(const TraceRecord& a, const TraceRecord& b) {
  return a.event == b.event && a.i == b.i && a.j == b.j && sameBits(a.a, b.a) &&
         sameBits(a.b, b.b) && sameBits(a.v.x, b.v.x) && sameBits(a.v.y, b.v.y) &&
         sameBits(a.v.z, b.v.z);
}

}  // namespace

int runTrace(const TraceOptions& o) {
  ThreadLimit threads(1);
  Input in = setup::readInput(o.input);
  Model m = setup::preprocessWithProgress(std::move(in.nurbs), true);
  setup::printWarnings(m.warnings);
  const ResolvedRender view =
      setup::resolveRender(in.scene ? &*in.scene : nullptr, m, o.view, o.kernel);
  int col = 0, row = 0;
  char comma = 0;
  std::istringstream ss(o.pixel);
  if (!(ss >> col >> comma >> row) || comma != ',' || !ss.eof())
    throw ModelError("command line", -1, "--pixel", fmt::format("'{}' is not COL,ROW", o.pixel));
  if (col < 0 || row < 0 || col >= view.camera.width || row >= view.camera.height)
    throw ModelError("command line", -1, "--pixel",
                     fmt::format("{},{} is outside the {}x{} image", col, row, view.camera.width,
                                 view.camera.height));
  const RenderSettings& s = view.settings;
  const CameraFrame<double> cf = cameraFrame(view.camera);
  const glm::dvec3 d = rayDirection(cf, row, col);
  std::printf(
      "pixel col %d row %d of %dx%d, view %s: ray origin (%.9g, %.9g, %.9g) direction "
      "(%.9g, %.9g, %.9g), footprint %.4g per unit depth\n",
      col, row, view.camera.width, view.camera.height, view.viewName.c_str(), cf.eye.x, cf.eye.y,
      cf.eye.z, d.x, d.y, d.z, pixelPerT(cf));
  RenderOutput out;
  if (s.device == Device::Cpu) {
    out = traceFrame(m, view.camera, s, row, col, [](const TraceRecord& r) {
      std::printf("%s\n", formatTraceRecord(r).c_str());
    });
  } else {
    // The GPU's steps beside the CPU's (the reference, --device cpu), and the first
    // step where they differ: event, integers and values to the last bit.
    std::vector<TraceRecord> cpu, gpu;
    RenderSettings cs = s;
    cs.device = Device::Cpu;
    const RenderOutput ref =
        traceFrame(m, view.camera, cs, row, col, [&](const TraceRecord& r) { cpu.push_back(r); });
    out = setup::traceOn(m, view.camera, s, row, col,
                         [&](const TraceRecord& r) { gpu.push_back(r); });
    std::printf("%s on %s beside the CPU's (lines marked '!' differ):\n", deviceName(s.device),
                out.deviceName.c_str());
    const size_t n = std::max(cpu.size(), gpu.size());
    size_t first = n;
    for (size_t k = 0; k < n; ++k) {
      const bool same = k < cpu.size() && k < gpu.size() && sameRecord(cpu[k], gpu[k]);
      if (!same && first == n) first = k;
      if (k < cpu.size())
        std::printf("%c cpu %4zu %s\n", same ? ' ' : '!', k, formatTraceRecord(cpu[k]).c_str());
      if (!same && k < gpu.size())
        std::printf("! gpu %4zu %s\n", k, formatTraceRecord(gpu[k]).c_str());
    }
    if (first == n)
      std::printf("every one of the %zu steps is the same on the GPU, to the last bit\n", n);
    else
      std::printf("first difference: step %zu of %zu (cpu %zu steps, gpu %zu)\n", first, n,
                  cpu.size(), gpu.size());
    const Framebuffer& rf = ref.fb;
    std::printf(
        "cpu result: kind %g  Z %.12g  Ziso %.12g  RGBA (%.4f %.4f %.4f %.4f)  cell %g  uvw "
        "(%.6f %.6f %.6f)\n",
        rf.at(kKind, row, col), rf.at(kZ, row, col), rf.at(kZiso, row, col), rf.at(kR, row, col),
        rf.at(kG, row, col), rf.at(kB, row, col), rf.at(kA, row, col), rf.at(kCell, row, col),
        rf.at(kU, row, col), rf.at(kV, row, col), rf.at(kW, row, col));
    std::printf("gpu ");
  }
  const Framebuffer& fb = out.fb;
  std::printf(
      "result: kind %g  Z %.12g  Ziso %.12g  RGBA (%.4f %.4f %.4f %.4f)  cell %g  uvw (%.6f %.6f "
      "%.6f)\n",
      fb.at(kKind, row, col), fb.at(kZ, row, col), fb.at(kZiso, row, col), fb.at(kR, row, col),
      fb.at(kG, row, col), fb.at(kB, row, col), fb.at(kA, row, col), fb.at(kCell, row, col),
      fb.at(kU, row, col), fb.at(kV, row, col), fb.at(kW, row, col));
  const RayCounters& c = out.counters;
  std::printf(
      "counters: intervals %u, point evaluations %u, Newton iterations %u, samples %u, face "
      "roots %u, bisection steps %u, isosurface hits %u, anomalies %u\n",
      c.intervals, c.pointEvaluations, c.newtonIterations, c.samples, c.faceRoots, c.bisectionSteps,
      c.isoHits, c.anomalies);
  return 0;
}

}  // namespace igacast::cli

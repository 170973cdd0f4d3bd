// igacast diff a.exr b.exr: per-channel error of a against the reference b; exit 1
// past a tolerance.
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "cli/commands.h"
#include "model/error.h"
#include "render/compare.h"

namespace igacast::cli {

int runDiff(const DiffOptions& o) {
  const ExrImage a = readExr(o.a);
  const ExrImage b = readExr(o.b);
  const std::optional<Camera> cam = b.camera ? b.camera : a.camera;
  if (!cam) throw ModelError(o.b, -1, "header", "neither image carries the igacast camera");
  const DiffReport r = compareImages(a, b, *cam, o.silhouettePx);
  nlohmann::json j = r.json();
  // What each file says it is (the igacast.* header strings: producer, device, kernel,
  // precision, front end, ...), where they differ: a diff of a GPU render against the
  // CPU's, or of float against double, says so in its first lines.
  nlohmann::json differs = nlohmann::json::object();
  std::string differsText;
  for (const auto* info : {&a.info, &b.info})
    for (const auto& kv : *info) {
      const std::string& key = kv.first;
      if (differs.contains(key)) continue;
      const auto ia = a.info.find(key), ib = b.info.find(key);
      const std::string va = ia == a.info.end() ? "-" : ia->second;
      const std::string vb = ib == b.info.end() ? "-" : ib->second;
      if (va == vb) continue;
      differs[key] = {va, vb};
      differsText += fmt::format("{}{} ({} | {})", differsText.empty() ? "" : ", ", key, va, vb);
    }
  j["header_differences"] = differs;
  if (!o.json.empty()) {
    std::ofstream f(o.json);
    if (!f) throw ModelError(o.json, -1, "--json", "cannot be opened for writing");
    f << j.dump(2) << "\n";
  }
  std::printf("%s vs %s (%dx%d)\n", o.a.c_str(), o.b.c_str(), r.width, r.height);
  std::printf("header          %s\n", differsText.empty()
                                          ? "the same igacast attributes"
                                          : ("a | b differ in " + differsText).c_str());
  std::printf("kind mismatch   %zu pixels (%.4f%%): %zu at silhouettes, %zu away from them\n",
              r.kindMismatch, 100.0 * r.kindMismatch / std::max<size_t>(1, r.pixels),
              r.kindMismatchSilhouette, r.kindMismatchInterior);
  std::printf("NaN pixels      %zu\n", r.nanPixels);
  auto line = [](const char* what, const ErrorStats& w, const ErrorStats& px) {
    std::printf(
        "%-15s %zu pixels: median %.3g p99 %.3g max %.3g (world) | median %.3g p99 %.3g "
        "max %.3g (pixel footprints)\n",
        what, w.count, w.median, w.p99, w.max, px.median, px.p99, px.max);
  };
  line("Z error", r.depth, r.depthPx);
  line("Ziso error", r.iso, r.isoPx);
  std::printf(
      "away from silhouettes: Z %zu pixels max %.3g px, Ziso %zu pixels max %.3g px; %zu "
      "silhouette pixels with depth errors above 1 px\n",
      r.depthInteriorPx.count, r.depthInteriorPx.max, r.isoInteriorPx.count, r.isoInteriorPx.max,
      r.silhouetteDepthOutliers);
  std::printf("Ziso only in a  %zu, only in b %zu\n", r.isoOnlyA, r.isoOnlyB);
  std::printf("cell mismatch   %zu\n", r.cellMismatch);
  std::printf("colour mismatch %zu pixels (RGBA by more than %.4g): %zu away from silhouettes\n",
              r.colourMismatch, kColourTolerance, r.colourMismatchInterior);
  std::printf("max |a - b|    ");
  for (const auto& [k, v] : r.maxAbs) std::printf(" %s %.3g", k.c_str(), v);
  std::printf("\n");
  for (size_t i = 0; i < r.mismatches.size() && static_cast<int>(i) < o.list; ++i) {
    const auto& p = r.mismatches[i];
    std::printf("  mismatch at col %d row %d: kind %g vs %g%s\n", p.col, p.row, p.kindA, p.kindB,
                p.silhouette ? " (silhouette)" : "");
  }
  for (size_t i = 0; i < r.worst.size() && static_cast<int>(i) < o.list; ++i) {
    const auto& w = r.worst[i];
    std::printf("  %s error at col %d row %d: %.4g pixel footprints\n", w.iso ? "Ziso" : "Z", w.col,
                w.row, w.px);
  }
  for (size_t i = 0; i < r.isoOnly.size() && static_cast<int>(i) < o.list; ++i) {
    const auto& q = r.isoOnly[i];
    std::printf("  Ziso only in %s at col %d row %d: depth %.9g\n", q.inA ? "a" : "b", q.col, q.row,
                q.ziso);
  }
  for (size_t i = 0; i < r.colourInterior.size() && static_cast<int>(i) < o.list; ++i) {
    const auto& c = r.colourInterior[i];
    std::printf("  colour differs at col %d row %d by %.3g (away from silhouettes)\n", c.col, c.row,
                c.delta);
  }
  bool fail = false;
  const double fraction = r.pixels ? double(r.kindMismatch) / double(r.pixels) : 0.0;
  if (o.maxKindMismatch >= 0 && fraction > o.maxKindMismatch) {
    std::printf("FAIL: kind mismatch %.5f > %.5f\n", fraction, o.maxKindMismatch);
    fail = true;
  }
  if (o.maxInteriorMismatch >= 0 &&
      static_cast<double>(r.kindMismatchInterior) > o.maxInteriorMismatch) {
    std::printf("FAIL: %zu kind mismatches away from silhouettes > %g\n", r.kindMismatchInterior,
                o.maxInteriorMismatch);
    fail = true;
  }
  const double worst = std::max(r.depthInteriorPx.max, r.isoInteriorPx.max);
  if (o.maxDepthPx >= 0 && worst > o.maxDepthPx) {
    std::printf("FAIL: depth error %.4g pixel footprints > %.4g away from silhouettes\n", worst,
                o.maxDepthPx);
    fail = true;
  }
  const double worstP99 = std::max(r.depthPx.p99, r.isoPx.p99);
  if (o.maxDepthP99Px >= 0 && worstP99 > o.maxDepthP99Px) {
    std::printf("FAIL: p99 depth error %.4g pixel footprints > %.4g\n", worstP99, o.maxDepthP99Px);
    fail = true;
  }
  if (o.failOnNan && r.nanPixels > 0) {
    std::printf("FAIL: %zu pixels with NaN\n", r.nanPixels);
    fail = true;
  }
  return fail ? 1 : 0;
}

}  // namespace igacast::cli

#include "render/compare.h"
#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

namespace igacast {

namespace {

ErrorStats statsOf(std::vector<double>& v) {
  ErrorStats s;
  s.count = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.median = v[v.size() / 2];
  s.p99 = v[std::min(v.size() - 1, static_cast<size_t>(std::ceil(0.99 * v.size())) - 1)];
  s.max = v.back();
  return s;
}

nlohmann::json statsJson(const ErrorStats& s) {
  return {{"count", s.count}, {"median", s.median}, {"p99", s.p99}, {"max", s.max}};
}

const std::vector<float>& need(const ExrImage& img, const char* name) {
  const std::vector<float>* c = img.channel(name);
  if (!c) throw std::runtime_error(fmt::format("image has no channel '{}'", name));
  return *c;
}

}  // namespace

nlohmann::json DiffReport::json() const {
  nlohmann::json j;
  j["width"] = width;
  j["height"] = height;
  j["pixels"] = pixels;
  j["kind_mismatch"] = {{"total", kindMismatch},
                        {"silhouette", kindMismatchSilhouette},
                        {"interior", kindMismatchInterior},
                        {"fraction", pixels ? double(kindMismatch) / double(pixels) : 0.0}};
  j["nan_pixels"] = nanPixels;
  j["depth_world"] = statsJson(depth);
  j["depth_px"] = statsJson(depthPx);
  j["iso_world"] = statsJson(iso);
  j["iso_px"] = statsJson(isoPx);
  j["depth_interior_px"] = statsJson(depthInteriorPx);
  j["iso_interior_px"] = statsJson(isoInteriorPx);
  j["silhouette_depth_outliers"] = silhouetteDepthOutliers;
  j["iso_only_a"] = isoOnlyA;
  j["iso_only_b"] = isoOnlyB;
  j["cell_mismatch"] = cellMismatch;
  j["colour_mismatch"] = colourMismatch;
  j["colour_mismatch_interior"] = colourMismatchInterior;
  j["max_abs"] = maxAbs;
  return j;
}

ExrImage toImage(const Framebuffer& fb) {
  ExrImage img;
  img.width = fb.width;
  img.height = fb.height;
  for (int c = 0; c < kChannelCount; ++c) img.channels[kChannelNames[c]] = fb.plane[c];
  return img;
}

DiffReport compareImages(const ExrImage& a, const ExrImage& b, const Camera& camera, int sil) {
  if (a.width != b.width || a.height != b.height)
    throw std::runtime_error(
        fmt::format("image sizes differ: {}x{} vs {}x{}", a.width, a.height, b.width, b.height));
  DiffReport r;
  r.width = a.width;
  r.height = a.height;
  r.pixels = static_cast<size_t>(a.width) * a.height;
  const CameraFrame<double> k = cameraFrame(camera);
  const double footprintPerT = pixelPerT(k);
  const auto& ka = need(a, "kind");
  const auto& kb = need(b, "kind");
  const auto& za = need(a, "Z");
  const auto& zb = need(b, "Z");
  const auto& ia = need(a, "Ziso");
  const auto& ib = need(b, "Ziso");
  const auto& ca = need(a, "cell");
  const auto& cb = need(b, "cell");
  // Silhouette pixels: a different kind in b within `sil` pixels.
  auto nearChange = [&](int row, int col) {
    const float k0 = kb[static_cast<size_t>(row) * a.width + col];
    for (int dr = -sil; dr <= sil; ++dr)
      for (int dc = -sil; dc <= sil; ++dc) {
        const int r2 = row + dr, c2 = col + dc;
        if (r2 < 0 || c2 < 0 || r2 >= a.height || c2 >= a.width) continue;
        if (kb[static_cast<size_t>(r2) * a.width + c2] != k0) return true;
      }
    return false;
  };
  // Depth silhouettes: a jump of Z (or Ziso) in b by more than 4 footprints nearby.
  auto nearJump = [&](const std::vector<float>& z, int row, int col) {
    const double z0 = z[static_cast<size_t>(row) * a.width + col];
    for (int dr = -sil; dr <= sil; ++dr)
      for (int dc = -sil; dc <= sil; ++dc) {
        const int r2 = row + dr, c2 = col + dc;
        if (r2 < 0 || c2 < 0 || r2 >= a.height || c2 >= a.width) continue;
        const double z1 = z[static_cast<size_t>(r2) * a.width + c2];
        if (!(std::abs(z1 - z0) <= 4.0 * footprintPerT * z0)) return true;  // also inf vs finite
      }
    return false;
  };
  std::vector<double> dz, dzPx, di, diPx, dzIn, diIn;
  const char* others[] = {"R", "G", "B", "A", "N.X", "N.Y", "N.Z", "u", "v", "w"};
  for (const char* n : others) r.maxAbs[n] = 0.0;
  const char* rgba[4] = {"R", "G", "B", "A"};
  const std::vector<float>*rgbaA[4], *rgbaB[4];
  for (int q = 0; q < 4; ++q) rgbaA[q] = a.channel(rgba[q]), rgbaB[q] = b.channel(rgba[q]);
  for (int row = 0; row < a.height; ++row)
    for (int col = 0; col < a.width; ++col) {
      const size_t p = static_cast<size_t>(row) * a.width + col;
      bool nan = false;
      for (const auto& [name, ch] : a.channels) nan = nan || std::isnan(ch[p]);
      r.nanPixels += nan;
      double colour = 0.0;
      for (int q = 0; q < 4; ++q)
        if (rgbaA[q] && rgbaB[q])
          colour = std::max(colour, double(std::abs((*rgbaA[q])[p] - (*rgbaB[q])[p])));
      if (colour > kColourTolerance) {
        ++r.colourMismatch;
        // (nearJump compares with a finite depth: inf - inf is no jump but NaN.)
        if (!nearChange(row, col) && !(std::isfinite(zb[p]) && nearJump(zb, row, col)) &&
            !(std::isfinite(ib[p]) && nearJump(ib, row, col))) {
          ++r.colourMismatchInterior;
          if (r.colourInterior.size() < 1000) r.colourInterior.push_back({row, col, colour});
        }
      }
      if (ka[p] != kb[p]) {
        ++r.kindMismatch;
        const bool silhouette = nearChange(row, col);
        if (silhouette)
          ++r.kindMismatchSilhouette;
        else
          ++r.kindMismatchInterior;
        if (r.mismatches.size() < 1000)
          r.mismatches.push_back({row, col, ka[p], kb[p], silhouette});
      } else if (ka[p] != 0) {
        const double e = std::abs(double(za[p]) - double(zb[p]));
        dz.push_back(e);
        dzPx.push_back(e / (footprintPerT * double(zb[p])));
        r.worst.push_back({row, col, dzPx.back(), false});
        if (!nearChange(row, col) && !nearJump(zb, row, col))
          dzIn.push_back(dzPx.back());
        else if (dzPx.back() > 1.0)
          ++r.silhouetteDepthOutliers;
        if (ca[p] != cb[p]) ++r.cellMismatch;
        for (const char* n : others)
          if (a.channel(n) && b.channel(n))
            r.maxAbs[n] =
                std::max(r.maxAbs[n], double(std::abs((*a.channel(n))[p] - (*b.channel(n))[p])));
      }
      if (std::isfinite(ia[p]) != std::isfinite(ib[p])) {
        const bool inA = std::isfinite(ia[p]);
        (inA ? r.isoOnlyA : r.isoOnlyB) += 1;
        if (r.isoOnly.size() < 1000)
          r.isoOnly.push_back({row, col, inA, double(inA ? ia[p] : ib[p])});
      }
      if (std::isfinite(ia[p]) && std::isfinite(ib[p])) {
        const double e = std::abs(double(ia[p]) - double(ib[p]));
        di.push_back(e);
        diPx.push_back(e / (footprintPerT * double(ib[p])));
        r.worst.push_back({row, col, diPx.back(), true});
        if (!nearJump(ib, row, col))
          diIn.push_back(diPx.back());
        else if (diPx.back() > 1.0)
          ++r.silhouetteDepthOutliers;
      }
    }
  std::sort(
      r.worst.begin(), r.worst.end(),
      [](const DiffReport::DepthError& x, const DiffReport::DepthError& y) { return x.px > y.px; });
  if (r.worst.size() > 20) r.worst.resize(20);
  r.depth = statsOf(dz);
  r.depthPx = statsOf(dzPx);
  r.iso = statsOf(di);
  r.isoPx = statsOf(diPx);
  r.depthInteriorPx = statsOf(dzIn);
  r.isoInteriorPx = statsOf(diIn);
  return r;
}

}  // namespace igacast

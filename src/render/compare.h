// Comparing two renders channel by channel (igacast diff, and the tests): pixels whose
// kind differs, split into those at silhouettes and those away from them, and depth
// errors in world units and in pixel footprints.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kernel/camera.h"
#include "render/image_io.h"

namespace igacast {

struct ErrorStats {
  size_t count = 0;
  double median = 0, p99 = 0, max = 0;
};

// 8 levels of an 8-bit channel: far above rounding, far below a transparent layer.
inline constexpr double kColourTolerance = 1.0 / 32.0;

struct DiffReport {
  int width = 0, height = 0;
  size_t pixels = 0;
  size_t kindMismatch = 0;            // all pixels whose kind differs
  size_t kindMismatchSilhouette = 0;  // ... within silhouettePx of a kind change in b
  size_t kindMismatchInterior = 0;    // ... elsewhere
  size_t nanPixels = 0;               // NaN in any channel of a
  ErrorStats depth, depthPx;          // Z where both hit with the same kind
  ErrorStats iso, isoPx;              // Ziso where both have one
  // The same, away from silhouettes: no change of kind and no depth jump of more than
  // 4 footprints in b within silhouettePx (corner slivers and grazing edges excluded).
  ErrorStats depthInteriorPx, isoInteriorPx;
  size_t silhouetteDepthOutliers = 0;  // silhouette pixels with a depth error > 1 footprint
  size_t isoOnlyA = 0, isoOnlyB = 0;   // an isosurface hit in one image only
  size_t cellMismatch = 0;             // same kind, different cell
  // Pixels whose colour (R, G, B or A) differs by more than kColourTolerance, and those
  // of them away from silhouettes (as for the depths: no change of kind, no jump of Z or
  // Ziso in b within silhouettePx). Where both see the same layers, shading from the
  // same parameters differs by rounding; a layer one image lacks (a boundary shown where
  // the other sees the model's inside) changes the colour by a layer's opacity.
  size_t colourMismatch = 0, colourMismatchInterior = 0;
  std::map<std::string, double> maxAbs;  // other channels where both hit, same kind
  struct Pixel {
    int row, col;
    float kindA, kindB;
    bool silhouette;
  };
  std::vector<Pixel> mismatches;  // the first 1000 kind mismatches
  struct DepthError {
    int row, col;
    double px;  // in pixel footprints
    bool iso;   // Ziso (else Z)
  };
  std::vector<DepthError> worst;  // the 20 largest depth errors, largest first
  struct ColourError {
    int row, col;
    double delta;  // the largest |a - b| of R, G, B, A
  };
  std::vector<ColourError>
      colourInterior;  // the first 1000 colour mismatches away from silhouettes
  struct IsoOnly {
    int row, col;
    bool inA;     // the hit is a's (else b's)
    double ziso;  // its depth
  };
  std::vector<IsoOnly> isoOnly;  // the first 1000 pixels with an isosurface hit in one image

  nlohmann::json json() const;
};

// a: the image under test, b: the reference. The camera gives the pixel footprint;
// silhouettePx: how far from a change of kind in b a mismatch counts as silhouette.
DiffReport compareImages(const ExrImage& a, const ExrImage& b, const Camera& camera,
                         int silhouettePx = 1);

ExrImage toImage(const Framebuffer& fb);

}  // namespace igacast

// The front-end interface (DESIGN.md): a front end is built from the preprocessed
// model and the current isovalue(s) and hands every ray's candidate intervals,
// front to back, to the one shared kernel. How it finds them is its own business:
// lists (rasterized hulls, multi-pass), grid and octree (single-pass traversal),
// embree (a BVH over the hulls), brute (every hull triangle against every ray, the
// reference). Selected by name through makeFrontEnd.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "kernel/camera.h"
#include "kernel/scene.h"
#include "model/model.h"

namespace igacast {

struct FrontEndOptions {
  int tileSize = 32;
  // lists (paper section 7)
  int pageSize = 4;
  int allocGrid = 64;
  double listBudgetMb = 256.0;
  bool cull = true;
  std::string sort = "insertion";  // insertion | std | bubble
  // grid: cells along the model's longest side; 0 chooses about one grid cell per
  // surface (autoGridResolution).
  int gridRes = 0;
  // octree: maximum depth, and the box count at or below which a node stays a leaf
  // (8 and 32 were the fastest of depth 6..12 x leaf 4..64 on the bridge and turbine
  // views; deeper trees with small leaves spend more in traversal and build than
  // they save in box tests).
  int octreeDepth = 8;
  int octreeLeaf = 32;
  // grid, octree: face-parameter guesses from the ray's crossings of the face's convex
  // hull instead of the box fit. Set by the renderer for `--faces heuristic`, whose two
  // Newton starts are defined as the hull's entry and exit (DESIGN.md).
  bool hullGuesses = false;
};

// Everything a front end needs for one frame.
struct FrameSetup {
  const Model* model = nullptr;
  CameraFrame<double> camera;
  PixelWindow window;  // pixels to render (the whole image, or one pixel for trace)
  // Camera depth of the frame's near plane (kernel/camera.h nearPlaneDepth): the hull
  // front ends rasterize at it or start their rays there; the kernel clamps to it.
  double tNear = 0;
  int attribute = -1;
  std::vector<double> isovalues;
  bool boundary = true;  // outer surfaces are needed (boundary not off)
  FrontEndOptions options;
  std::function<void(double)> progress;  // fraction of the frame cast; may be empty
};

// Passes and their measurements, reported into the stats.
struct FrontEndReport {
  double buildMs = 0, generateMs = 0, sortMs = 0, castMs = 0;
  std::map<std::string, double> counters;  // fragments, intervals, overflows, ...
  std::map<std::string, double> memory;    // bytes
};

// The kernel behind one interface: per thread a walker that takes one pixel's
// intervals in order (multi-pass front ends) or as a traversal finds them
// (single-pass: flush(t) declares that no later interval starts before t).
class PixelWalker {
 public:
  virtual ~PixelWalker() = default;
  virtual void begin(int row, int col) = 0;
  virtual void add(const Interval& iv) = 0;
  virtual void flush(double tSafe) = 0;
  virtual bool done() const = 0;
  virtual void end() = 0;  // writes the pixel
};

class PixelCaster {
 public:
  virtual ~PixelCaster() = default;
  virtual std::unique_ptr<PixelWalker> walker() const = 0;
};

class FrontEnd {
 public:
  virtual ~FrontEnd() = default;
  virtual const char* name() const = 0;
  // The front end's own structure for this model and these isovalues (may compute
  // the hulls it needs, hence the non-const model).
  virtual void build(Model& model, const FrameSetup& setup, FrontEndReport& report) = 0;
  // One frame: every pixel of setup.window cast through caster.
  virtual void render(const FrameSetup& setup, const PixelCaster& caster,
                      FrontEndReport& report) = 0;
};

// All three read the one registry of front ends (accel/registry.h), in its order; the
// first is the default.
std::vector<std::string> frontEndNames();
// Throws std::invalid_argument listing the valid names for an unknown one.
std::unique_ptr<FrontEnd> makeFrontEnd(const std::string& name);
// The default front end: the registry's first.
std::string defaultFrontEnd();

}  // namespace igacast

// The preprocessed model (paper section 4 and Fig. 3, step 1): cells, faces and
// adjacency, proxies and attribute bins, with the time of every stage.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "model/bins.h"
#include "model/cells.h"
#include "model/faces.h"
#include "model/kernel_arrays.h"
#include "model/nurbs.h"
#include "model/proxies.h"

namespace igacast {

struct PreprocessOptions {
  FaceOptions faces;
  int bins = 64;
  bool allHulls = false;  // hulls of every surface, not only the outer ones
  // Progress of the current stage in [0, 1]; may be empty.
  std::function<void(std::string_view stage, double fraction)> progress;
};

struct StageTime {
  std::string name;
  double ms = 0.0;
};

struct Model {
  NurbsModel nurbs;
  CellSet cells;
  std::vector<PatchCells> patches;
  FaceSet faces;
  std::vector<Parallelepiped> parallelepipeds;  // per surface
  HullSet hulls;                                // per surface, on demand
  std::vector<AttributeBins> bins;              // per attribute
  glm::dvec3 lo{0.0}, hi{0.0};                  // bounding box of all control points
  double size = 0.0;                            // its diagonal: the model size
  double flatTolerance = 0.0;                   // faces this close to a plane get polygon hulls
  std::vector<glm::dvec2> attributeRange;
  std::vector<StageTime> times;
  std::vector<std::string> warnings;
  std::vector<std::string> notes;  // findings that are by design (see NurbsModel)
  // The kernel's float copies and w a, made on a frame's first use (model/kernel_arrays.h):
  // derived data, so a const model fills it too.
  mutable KernelArraysCache kernelArrays;

  double preprocessMs() const;
};

// Validates and preprocesses; throws ModelError on bad input.
Model preprocess(NurbsModel nurbs, const PreprocessOptions& options = {});

// Surfaces a render of `attribute` at `isovalues` can need: every outer surface (if
// withBoundary) and every surface of a cell whose attribute bounds hold an isovalue.
std::vector<uint32_t> renderedSurfaces(const Model& model, int attribute,
                                       const std::vector<double>& isovalues, bool withBoundary);

// Computes the missing hulls of `surfaces`; returns the time spent in ms.
double ensureHulls(Model& model, const std::vector<uint32_t>& surfaces);

}  // namespace igacast

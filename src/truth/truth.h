// The brute-force reference renderer, independent of the kernel's code: it works on
// the NURBS patches themselves (de Boor evaluation), samples every ray densely in
// world space (a step well below the pixel footprint) where it crosses the bound of a
// piece of a knot span (truth/spans.h), inverts each sample inside such a bound by a
// projected Newton with continuation from the previous sample and several starts,
// refines inside/outside changes by bisection and polishes them on the patch face,
// and refines attribute sign changes by bisection to ~1e-12 of the model size.
// Slow by design, for images up to about 128x128; it writes the render's channels.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "accel/accel.h"
#include "kernel/camera.h"
#include "kernel/options.h"
#include "model/nurbs.h"
#include "render/framebuffer.h"
#include "truth/spans.h"

namespace igacast {

// The truth's revision: raised with every change of what it renders, so that truths
// cached by it (bench/runner/truth_cache.cpp) are made again. 2: every start of the
// inversion is tried (locate). 3: pieces of the knot spans bounded by the convex
// hulls of their Bezier control points (truth/spans.h: rays clipped to them, points
// outside them are outside the piece). 4: the sphere tracing's shortest step 0.01 ->
// 0.001 of a step (kSliverStep): edge slivers of 0.0016 footprints were skipped.
// 5: isosurface crossings searched in each patch up to the interface with the next:
// an attribute's jump over the isovalue at a non-conforming interface read as a
// crossing (4 pixels of the bridge's closeup at 128x128). 6: and in each piece of a
// patch between its interior knots of full multiplicity (degree + 1), where the
// attribute may jump as across an interface; where the geometry is torn there too,
// the pieces' faces are boundary faces (the render's matcher has them so). No model of
// the suite has such a knot: their truths are those of revision 5 to the bit.
inline constexpr int kTruthRevision = 6;

// The shortest step of the truth's sphere tracing outside the model, as a fraction of
// its sample spacing: with the default 0.2 footprints, a sliver of the model longer
// than 0.0002 footprints along a ray is seen (at 0.01, the bridge's closeup at 128x128
// lost a silhouette pixel whose ray crosses a cell's edge for 0.0016 footprints, and
// the tricubic grazing view at 96x96 a depth by 46 footprints). Truth time +0 to 16%.
inline constexpr double kSliverStep = 0.001;

// About how many pieces the truth cuts the model's knot spans into for its bounds
// (truth/spans.h): models with few spans get tight hulls, large models one per span.
inline constexpr int kTruthPieces = 512;

struct TruthSettings {
  int attribute = -1;
  std::vector<IsoStyle<double>> iso;
  BoundaryMode boundary = BoundaryMode::Opaque;
  double boundaryOpacity = KernelOptions<double>().boundaryOpacity;
  double opacityCutoff = KernelOptions<double>().opacityCutoff;
  double legendLo = 0, legendHi = 1;
  double stepPx = 0.2;              // sample spacing in pixel footprints
  double sliverStep = kSliverStep;  // the shortest step outside the model, of stepPx
  std::optional<PixelWindow> window;
  std::function<void(double)> progress;
};

// Where the ray crosses the model's boundary or an isosurface.
struct TruthEvent {
  double t;
  bool iso;       // isosurface crossing (else boundary)
  int isoIndex;   // which isovalue
  bool entering;  // boundary: into the model
  int patch;
  glm::dvec3 u;  // patch parameters
  int face;      // boundary: the patch face (2 d + side) it lies on
};

class TruthRenderer {
 public:
  TruthRenderer(const NurbsModel& model, const TruthSettings& settings);

  // Every event along one ray, in depth order, up to the first boundary hit if
  // stopAtBoundary (an opaque boundary hides the rest).
  std::vector<TruthEvent> traceRay(const glm::dvec3& o, const glm::dvec3& d, double pixelPerT,
                                   bool stopAtBoundary, uint64_t* evaluations = nullptr) const;

  Framebuffer render(const Camera& camera) const;

 private:
  struct Inside {
    bool inside = false;
    int patch = -1;
    glm::dvec3 u{0.0};
    double distance = 0.0;  // outside: the distance to the model as far as known
  };
  Inside locate(const glm::dvec3& p, const std::vector<int>& candidates, const Inside& previous,
                uint64_t& evals) const;
  // Inside: reached p; Outside: stuck at a local minimum of the distance on the
  // boundary of the parameter box (p is not in the patch there); Failed: neither.
  enum class Inversion { Inside, Outside, Failed };
  Inversion invertInPatch(int patch, const glm::dvec3& p, glm::dvec3& u, int maxIterations,
                          uint64_t& evals) const;
  // A boundary point's face: 2 d + side as a cell's, and the value of parameter d on it
  // (the patch's range limit, or a tear: the render matches the faces of a patch's
  // pieces at its knots of full multiplicity as it matches the patch's own).
  struct BoundaryFace {
    int face;
    double value;
  };
  double polishOnFace(int patch, BoundaryFace face, const glm::dvec3& o, const glm::dvec3& d,
                      glm::dvec3& u, double tGuess, uint64_t& evals) const;
  BoundaryFace boundaryFace(int patch, const glm::dvec3& u) const;
  void cellOf(int patch, const glm::dvec3& u, uint32_t& cell, glm::dvec3& local) const;
  // Whether two inside points lie in one piece: the same patch, and between the same of
  // its interior knots of full multiplicity in every direction (tears_).
  bool samePiece(const Inside& a, const Inside& b) const;

  const NurbsModel& m_;
  TruthSettings s_;
  double size_ = 1;
  double attributeSpan_ = 0;  // max - min of the attribute's control values
  std::vector<TruthSpan> spans_;
  std::vector<glm::dvec3> patchLo_, patchHi_;  // parameter ranges
  std::vector<uint32_t> patchFirstCell_;
  std::vector<std::array<std::vector<double>, 3>> breaks_;  // non-empty span boundaries
  // Interior knots of multiplicity degree + 1 (the basis, so the attribute, may jump
  // there), per patch and direction, ascending.
  std::vector<std::array<std::vector<double>, 3>> tears_;
  // The tears where the geometry is torn too (the pieces' faces differ): boundary faces.
  std::vector<std::array<std::vector<double>, 3>> torn_;
};

}  // namespace igacast

#include "model/model.h"

#include <chrono>

#include <tbb/parallel_for.h>

#include "kernel/scene.h"

namespace igacast {

namespace {

class Stopwatch {
 public:
  Stopwatch() : t0_(std::chrono::steady_clock::now()) {}
  double ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0_)
        .count();
  }

 private:
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace

double Model::preprocessMs() const {
  double t = 0.0;
  for (const auto& s : times) t += s.ms;
  return t;
}

Model preprocess(NurbsModel nurbs, const PreprocessOptions& opt) {
  Model m;
  auto report = [&](std::string_view stage, double f) {
    if (opt.progress) opt.progress(stage, f);
  };
  const int stages = 6;
  int stage = 0;
  auto run = [&](const char* name, auto&& fn) {
    report(name, double(stage) / stages);
    Stopwatch sw;
    fn();
    m.times.push_back({name, sw.ms()});
    ++stage;
  };

  run("validate", [&] { validateModel(nurbs); });
  m.nurbs = std::move(nurbs);
  m.warnings = m.nurbs.warnings;
  run("extract", [&] { extractCells(m.nurbs, m.cells, m.patches); });
  m.lo = glm::dvec3(1e300);
  m.hi = glm::dvec3(-1e300);
  for (size_t c = 0; c < m.cells.count(); ++c) {
    m.lo = glm::min(m.lo, m.cells.lo[c]);
    m.hi = glm::max(m.hi, m.cells.hi[c]);
  }
  m.size = glm::length(m.hi - m.lo);
  m.flatTolerance = opt.faces.degenerateTolerance * m.size;
  run("faces", [&] {
    buildFaces(m.nurbs, m.cells, m.patches, m.size, opt.faces, m.faces, m.warnings, m.notes);
  });
  run("parallelepipeds", [&] { computeParallelepipeds(m.cells, m.faces, m.parallelepipeds); });
  run("hulls", [&] {
    std::vector<uint32_t> want;
    for (size_t s = 0; s < m.faces.surfaces.size(); ++s)
      if (opt.allHulls || m.faces.kind[m.faces.surfaces[s]] == FaceKind::Outer)
        want.push_back(static_cast<uint32_t>(s));
    computeHulls(m.cells, m.faces, want, m.flatTolerance, m.hulls);
  });
  run("bins", [&] {
    const size_t na = m.nurbs.attributeNames.size();
    m.bins.resize(na);
    m.attributeRange.resize(na);
    tbb::parallel_for(size_t(0), na, [&](size_t a) {
      buildBins(m.cells, static_cast<int>(a), opt.bins, m.bins[a]);
      m.attributeRange[a] = glm::dvec2(m.bins[a].lo, m.bins[a].hi);
    });
  });
  report("done", 1.0);
  return m;
}

std::vector<uint32_t> renderedSurfaces(const Model& m, int attribute,
                                       const std::vector<double>& isovalues, bool withBoundary) {
  std::vector<uint8_t> need(m.faces.surfaces.size(), 0);
  bool partialContact = false;
  if (withBoundary)
    for (size_t s = 0; s < m.faces.surfaces.size(); ++s)
      if (m.faces.kind[m.faces.surfaces[s]] == FaceKind::Outer) {
        need[s] = 1;
        partialContact =
            partialContact || m.faces.kernelKind[m.faces.surfaces[s]] == kKindPartialContact;
      }
  // A partial-contact face is boundary except where a transition without a twin of
  // another cell covers it (kernel/walk.h coveredContact): with the boundary shown,
  // those transitions are candidates too, whatever their cells hold.
  if (partialContact)
    for (size_t s = 0; s < m.faces.surfaces.size(); ++s) {
      const uint32_t f = m.faces.surfaces[s];
      if (m.faces.kind[f] == FaceKind::Inner && m.faces.twin[f] < 0) need[s] = 1;
    }
  if (attribute >= 0)
    for (double v : isovalues)
      for (uint32_t c : cellsContaining(m.cells, attribute, m.bins[attribute], v))
        for (int f = 0; f < kFacesPerCell; ++f) {
          const int32_t s = m.faces.surfaceOf[static_cast<size_t>(c) * kFacesPerCell + f];
          if (s >= 0) need[s] = 1;
        }
  std::vector<uint32_t> out;
  for (size_t s = 0; s < need.size(); ++s)
    if (need[s]) out.push_back(static_cast<uint32_t>(s));
  return out;
}

double ensureHulls(Model& m, const std::vector<uint32_t>& surfaces) {
  Stopwatch sw;
  computeHulls(m.cells, m.faces, surfaces, m.flatTolerance, m.hulls);
  return sw.ms();
}

}  // namespace igacast

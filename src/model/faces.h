// Faces of the Bezier cells: outer boundary, inner transitions (with the same face
// seen from the neighbouring cell), and degenerate faces (paper sections 4 and 8).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "kernel/face.h"
#include "model/cells.h"

namespace igacast {

enum class FaceKind : uint8_t {
  Outer = 0,       // part of the model's surface
  Inner = 1,       // shared by two cells (a transition)
  Degenerate = 2,  // collapsed to an edge or a point: excluded from rendering
};

inline constexpr uint8_t kFaceNonConforming = 1;   // inner, but meets a non-matching face
inline constexpr uint8_t kFacePartialContact = 2;  // outer, partly touching another patch

// Face id = 6 * cell + local face (kernel/face.h). Inner faces that match another
// face have twin = that face id; its parameters map to ours by twinOrientation
// (bit 0: swap s,t; bit 1: flip s; bit 2: flip t, applied in that order).
struct FaceSet {
  std::vector<FaceKind> kind;
  std::vector<int32_t> twin;
  std::vector<uint8_t> twinOrientation;
  std::vector<uint8_t> flags;
  // The kernel's kind of each face (kernel/scene.h): kind, with the outer faces partly in
  // contact with another patch (kFacePartialContact) as kKindPartialContact.
  std::vector<uint8_t> kernelKind;
  size_t outer = 0, inner = 0, degenerate = 0, nonConforming = 0;  // unique surfaces

  // A surface is one geometric face: an outer face, or a pair of twin inner faces.
  // Proxies (hulls, parallelepipeds) and culling work on surfaces.
  std::vector<uint32_t> surfaces;  // the primary face id of each surface
  std::vector<int32_t> surfaceOf;  // per face id: its surface, -1 for degenerate faces

  size_t count() const { return kind.size(); }
  // One face id per geometric surface: outer faces, and the lower id of a twin pair.
  bool primary(size_t f) const {
    return kind[f] == FaceKind::Outer ||
           (kind[f] == FaceKind::Inner && (twin[f] < 0 || static_cast<size_t>(twin[f]) > f));
  }
};

// The control net of one face: (ns+1) x (nt+1) cartesian points with weights,
// index i + (ns+1) j, i along s.
struct FaceNet {
  int ns = 0, nt = 0;
  glm::dvec3 p[kMaxOrder * kMaxOrder];
  double w[kMaxOrder * kMaxOrder];
  int count() const { return (ns + 1) * (nt + 1); }
  const glm::dvec3& at(int i, int j) const { return p[i + (ns + 1) * j]; }
};
FaceNet faceNet(const CellSet& cells, uint32_t cell, int local);

struct FaceOptions {
  double matchTolerance = 1e-7;  // relative to the model size
  // How far apart (relative to the model size) the two sides of an interface that the
  // file declares (NurbsModel::interfaces) may be and still be joined where their faces
  // do not match (MFEM's test meshes with mirrored knot breaks: c200 7.8e-6, s01
  // 3.2e-5, c204 6.4e-4 apart); a guard against a misread file, not a measure of fit.
  double declaredTolerance = 1e-2;
  double degenerateTolerance = 1e-9;  // relative to the model size
};

// Classifies every face and links the inner ones: inside a patch by span structure,
// across patches (and across seams and C-1 knots) by matching control points within
// matchTolerance * modelSize under any of the 8 parameter orientations. Faces that
// overlap without matching get a warning naming the file and the patches.
void buildFaces(const NurbsModel& model, const CellSet& cells,
                const std::vector<PatchCells>& patches, double modelSize,
                const FaceOptions& options, FaceSet& faces, std::vector<std::string>& warnings,
                std::vector<std::string>& notes);

std::string faceName(int local);  // "u=0", "u=1", "v=0", ...

}  // namespace igacast

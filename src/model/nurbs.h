// Trivariate NURBS patches and models as read from a file or made by a generator.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace igacast {

// One trivariate NURBS patch (paper eq. 1). Control points are cartesian with their
// weight, (x, y, z, w), flat index i + n0 (j + n1 k). Attributes are rational with the
// geometry's weights: a(u) = sum N_I w_I a_I / sum N_I w_I.
struct NurbsPatch {
  std::array<int, 3> degree{};
  std::array<std::vector<double>, 3> knots;
  std::array<int, 3> size{};
  std::vector<glm::dvec4> control;
  std::vector<std::vector<double>> attributes;  // one array per model attribute name

  int controlCount() const { return size[0] * size[1] * size[2]; }
  int index(int i, int j, int k) const { return i + size[0] * (j + size[1] * k); }
};

// Two patch faces that the file declares joined (MFEM: two elements share a face),
// face = 2 d + side as a cell's (kernel/face.h). The matcher joins the cells on them even
// where their Bezier faces do not match (knot breaks at mirrored positions).
struct PatchInterface {
  std::array<int, 2> patch{};
  std::array<int, 2> face{};
};

struct NurbsModel {
  std::string name;
  std::string source;  // the file (or generator) it came from; named in every error
  std::vector<std::string> attributeNames;
  std::vector<NurbsPatch> patches;
  std::vector<std::string> warnings;  // non-fatal findings of the reader
  // Set by generators whose parts touch on purpose (the bridge's columns stand on the
  // ribs): the non-conforming interfaces found are reported as notes, not warnings.
  bool contactsByDesign = false;
  std::vector<PatchInterface> interfaces;  // declared by the file; may be empty

  int attributeIndex(const std::string& name) const;  // -1 if absent
};

// The attributes every model has besides its own: the coordinates themselves.
inline constexpr const char* kCoordinateAttributes[3] = {"x", "y", "z"};
inline constexpr int kMaxSupportedDegree = 7;

// Checks every rule of the format (degrees, open non-decreasing knots, sizes, finite
// values, positive weights, attribute lengths). Throws ModelError naming the file,
// the patch and the field of the first violation.
void validateModel(const NurbsModel& model);

// Appends the exact attributes x, y, z (the control coordinates as control values).
// Throws ModelError if the model already has an attribute of one of these names.
void addCoordinateAttributes(NurbsModel& model);

// Knot range [U[p], U[n]] of direction d.
std::array<double, 2> knotRange(const NurbsPatch& patch, int d);

}  // namespace igacast

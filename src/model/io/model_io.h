// Model files, recognised by content: the project's JSON (nurbs-volume-model v1),
// G+Smo XML (TensorBSpline3, TensorNurbs3, MultiPatch), MFEM NURBS meshes with
// GridFunction attributes and VTK .vtu files of Bezier or Lagrange hexahedra. Every
// reader throws ModelError naming file, patch, field.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "model/nurbs.h"

namespace igacast {

enum class ModelFormat { Json, Gismo, Mfem, Vtu, Unknown };

ModelFormat detectFormat(const std::string& content);
const char* formatName(ModelFormat f);

// An attribute given in a separate file (an MFEM GridFunction on a NURBS space of the mesh).
struct AttributeFile {
  std::string name;
  std::string path;
};

// Reads, adds the attribute files, validates and appends the coordinate attributes
// x, y, z. Throws ModelError.
NurbsModel loadModel(const std::string& path, const std::vector<AttributeFile>& attributes = {});

std::string readTextFile(const std::string& path);  // ModelError if unreadable

NurbsModel readJsonModel(const std::string& content, const std::string& path);
// Writes the model in the project's format; the coordinate attributes x, y, z are
// left out (every reader adds them).
std::string writeJsonModel(const NurbsModel& model);

NurbsModel readGismoModel(const std::string& content, const std::string& path);

namespace mfem {
struct Mesh;  // the patch topology and knot vectors (model/io/mfem_dofs.h)
}
// MFEM: the reader keeps, per patch, the global dof of each control point, so that
// GridFunctions on the same space can be attached as attributes, and the topology and
// knot vectors, so that GridFunctions on other NURBS spaces of the mesh (order-elevated,
// their own weights) can be numbered too (mfem_space.cpp).
struct MfemDofMap {
  std::vector<std::vector<int>> dofOf;  // [patch][control index] -> dof
  int dofCount = 0;
  std::shared_ptr<const mfem::Mesh> mesh;
  std::vector<double> weights;       // the mesh's, per dof
  std::vector<NurbsPatch> geometry;  // the patches as read: their weights' function
  // Whether the model's patches are still the mesh's own (control point = dof), and per
  // patch whether their weights are still the geometry's function (elevated).
  bool meshSpace = true;
  std::vector<char> geometryDenominator;
};
NurbsModel readMfemModel(const std::string& content, const std::string& path, MfemDofMap* dofs);
// VTK XML UnstructuredGrid of Bezier (79) and Lagrange (72) hexahedra (vtu_read.cpp):
// one patch of one Bezier element per cell; the writer is in model/io/vtu.h.
NurbsModel readVtuModel(const std::string& content, const std::string& path);

// Attaches a GridFunction (one attribute per component). On another space than the
// mesh's, the patches (geometry and attributes so far) are re-expressed exactly on a
// common basis of both (mfem_space.cpp); the map records that.
void addMfemGridFunction(NurbsModel& model, MfemDofMap& dofs, const std::string& name,
                         const std::string& path);

}  // namespace igacast

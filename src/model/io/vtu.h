// VTK XML UnstructuredGrid (.vtu) files of higher-order hexahedra (docs/toolchain.md
// "VTK's higher-order cells"), written and read by igacast itself (no libvtk).
#pragma once

#include <string>

#include "model/cells.h"
#include "model/nurbs.h"

namespace igacast {

enum class VtuEncoding { Compressed, Binary, Ascii };

struct VtuWriteOptions {
  VtuEncoding encoding = VtuEncoding::Compressed;  // zlib blocks in base64, as VTK
  bool appended = false;    // the arrays in <AppendedData> (VTK's default writer mode)
  bool rawAppended = true;  // appended bytes raw, else base64
  int headerBytes = 8;      // header_type UInt64 (8) or UInt32 (4)
};

// One VTK_BEZIER_HEXAHEDRON (79) per cell, each with its own points (cartesian, in
// VTK's point order), the weights as PointData marked RationalWeights, the degrees as
// CellData marked HigherOrderDegrees, every attribute but the coordinates x, y, z as
// PointData (its Bezier coefficients), and CellData `patch` and `cell` (the cell's
// index in `cells`, which the EXR's cell channel holds).
std::string writeVtuModel(const NurbsModel& model, const CellSet& cells,
                          const VtuWriteOptions& options = {});

}  // namespace igacast

// igacast export SCENE|MODEL -o model.vtu|model.json: the model (a scene's model, or a
// model file of any format) as VTK Bezier hexahedra, one per rational Bezier cell
// (model/io/vtu.h), or in the project's JSON format.
#include <cstdio>
#include <fstream>

#include <fmt/format.h>

#include "cli/commands.h"
#include "model/error.h"
#include "model/io/vtu.h"

namespace igacast::cli {

namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

int runExport(const ExportOptions& o) {
  const bool vtu = endsWith(o.output, ".vtu"), json = endsWith(o.output, ".json");
  if (!vtu && !json)
    throw ModelError("command line", -1, "-o",
                     fmt::format("'{}' ends in neither .vtu (VTK Bezier hexahedra) nor .json "
                                 "(nurbs-volume-model)",
                                 o.output));
  Input in = setup::readInput(o.input);
  setup::printWarnings(in.nurbs.warnings);
  std::string text;
  size_t cellCount = 0;
  if (vtu) {
    CellSet cells;
    std::vector<PatchCells> patches;
    extractCells(in.nurbs, cells, patches);
    text = writeVtuModel(in.nurbs, cells);
    cellCount = cells.count();
  } else {
    text = writeJsonModel(in.nurbs);
  }
  std::ofstream f(o.output, std::ios::binary);
  if (!f) throw ModelError(o.output, -1, "-o", "cannot be opened for writing");
  f << text;
  f.close();
  if (!f) throw ModelError(o.output, -1, "-o", "write failed");
  if (!o.input.quiet) {
    if (vtu)
      std::fprintf(stderr, "wrote %zu Bezier hexahedra of %s to %s\n", cellCount, in.name.c_str(),
                   o.output.c_str());
    else
      std::fprintf(stderr, "wrote %zu patches of %s to %s\n", in.nurbs.patches.size(),
                   in.name.c_str(), o.output.c_str());
  }
  return 0;
}

}  // namespace igacast::cli

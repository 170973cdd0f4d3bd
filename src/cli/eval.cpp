// igacast eval MODEL --points pts.json -o out.json: evaluates the model at patch
// parameters through its Bezier cells (the kernel's evaluation), reporting the point,
// the Jacobian d x_r / d u_c, every attribute and its parameter gradient.
#include <cstdio>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "kernel/evaluate.h"
#include "model/error.h"
#include "model/io/eval_points.h"

namespace igacast::cli {

int runEval(const EvalOptions& o) {
  Input in = setup::readInput(o.input);
  Model m = setup::preprocessWithProgress(std::move(in.nurbs), o.input.quiet);
  setup::printWarnings(m.warnings);
  const std::vector<EvalPoint> pts = readEvalPoints(readTextFile(o.points), o.points, m.nurbs);
  nlohmann::json out = nlohmann::json::array();
  for (const EvalPoint& p : pts) {
    const int patch = p.patch;
    const glm::dvec3 uvw = p.uvw;
    const CellLocation loc = locateCell(m.patches[patch], uvw);
    const auto& span = m.cells.spanBounds[loc.cell];
    nlohmann::json r;
    r["patch"] = patch;
    r["uvw"] = {uvw.x, uvw.y, uvw.z};
    nlohmann::json attrs = nlohmann::json::object(), grads = nlohmann::json::object();
    CellPoint<double> g = evaluateCell(m.cells.view(loc.cell), loc.local);
    for (size_t a = 0; a < m.nurbs.attributeNames.size(); ++a) {
      const CellSample<double> s =
          evaluateCellWithAttribute(m.cells.view(loc.cell, static_cast<int>(a)), loc.local);
      attrs[m.nurbs.attributeNames[a]] = s.a;
      // Local parameters span [0,1] over the cell's knot span: scale to patch units.
      grads[m.nurbs.attributeNames[a]] = {s.da[0] / (span[0].y - span[0].x),
                                          s.da[1] / (span[1].y - span[1].x),
                                          s.da[2] / (span[2].y - span[2].x)};
    }
    r["xyz"] = {g.x.x, g.x.y, g.x.z};
    nlohmann::json J = nlohmann::json::array();
    for (int row = 0; row < 3; ++row) {
      nlohmann::json line = nlohmann::json::array();
      for (int c = 0; c < 3; ++c) line.push_back(g.J[c][row] / (span[c].y - span[c].x));
      J.push_back(line);
    }
    r["jacobian"] = J;
    r["attributes"] = attrs;
    r["attribute_gradient_uvw"] = grads;
    out.push_back(r);
  }
  std::ofstream f(o.output);
  if (!f) throw ModelError(o.output, -1, "-o", "cannot be opened for writing");
  f << out.dump(1) << "\n";
  if (!f) throw ModelError(o.output, -1, "-o", "write failed");
  if (!o.input.quiet)
    std::fprintf(stderr, "wrote %zu points to %s\n", out.size(), o.output.c_str());
  return 0;
}

}  // namespace igacast::cli

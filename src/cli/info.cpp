// igacast info SCENE|MODEL: patches, degrees, cells, faces, attributes and their
// ranges, the bounding box, and the time of every preprocessing stage.
#include <cstdio>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"

namespace igacast::cli {

int runInfo(const InfoOptions& o) {
  Input in = setup::readInput(o.input);
  Model m = setup::preprocessWithProgress(std::move(in.nurbs), o.input.quiet);
  setup::printWarnings(m.warnings);
  for (const auto& n : m.notes) std::fprintf(stderr, "note: %s\n", n.c_str());
  std::map<std::string, size_t> degreeCount;
  for (size_t c = 0; c < m.cells.count(); ++c)
    ++degreeCount[fmt::format("{}x{}x{}", m.cells.degree[c][0], m.cells.degree[c][1],
                              m.cells.degree[c][2])];
  const size_t bezierPoints = m.cells.pointCount();
  size_t nurbsPoints = 0;
  for (const auto& p : m.nurbs.patches) nurbsPoints += p.controlCount();
  if (o.json) {
    nlohmann::json j;
    j["model"] = m.nurbs.name;
    j["source"] = m.nurbs.source;
    if (in.scene) j["scene"] = in.scene->path;
    nlohmann::json patches = nlohmann::json::array();
    for (size_t p = 0; p < m.nurbs.patches.size(); ++p) {
      const auto& P = m.nurbs.patches[p];
      patches.push_back({{"degrees", P.degree},
                         {"size", P.size},
                         {"spans", m.patches[p].spans},
                         {"knot_range", {knotRange(P, 0), knotRange(P, 1), knotRange(P, 2)}}});
    }
    j["patches"] = patches;
    j["nurbs_control_points"] = nurbsPoints;
    j["cells"] = m.cells.count();
    j["bezier_control_points"] = bezierPoints;
    j["cell_degrees"] = degreeCount;
    j["faces"] = {{"outer", m.faces.outer},
                  {"inner", m.faces.inner},
                  {"non_conforming", m.faces.nonConforming},
                  {"degenerate", m.faces.degenerate},
                  {"surfaces", m.faces.surfaces.size()},
                  {"hulls", m.hulls.count()}};
    nlohmann::json attrs = nlohmann::json::object();
    for (size_t a = 0; a < m.nurbs.attributeNames.size(); ++a)
      attrs[m.nurbs.attributeNames[a]] = {m.attributeRange[a].x, m.attributeRange[a].y};
    j["attributes"] = attrs;
    j["bounding_box"] = {{m.lo.x, m.lo.y, m.lo.z}, {m.hi.x, m.hi.y, m.hi.z}};
    j["model_size"] = m.size;
    nlohmann::json t = nlohmann::json::object();
    t["load"] = in.loadMs;
    for (const auto& s : m.times) t[s.name] = s.ms;
    t["preprocess_total"] = m.preprocessMs();
    j["timings_ms"] = t;
    j["warnings"] = m.warnings;
    j["notes"] = m.notes;
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  std::printf("model       %s (%s)\n", m.nurbs.name.c_str(), m.nurbs.source.c_str());
  if (in.scene) std::printf("scene       %s\n", in.scene->path.c_str());
  std::printf("patches     %zu (%zu NURBS control points)\n", m.nurbs.patches.size(), nurbsPoints);
  const size_t shown = m.nurbs.patches.size() <= 20 ? m.nurbs.patches.size() : 8;
  for (size_t p = 0; p < shown; ++p) {
    const auto& P = m.nurbs.patches[p];
    const auto r0 = knotRange(P, 0), r1 = knotRange(P, 1), r2 = knotRange(P, 2);
    std::printf(
        "  patch %-4zu degrees %dx%dx%d  control points %dx%dx%d  spans %dx%dx%d  "
        "range [%g,%g]x[%g,%g]x[%g,%g]\n",
        p, P.degree[0], P.degree[1], P.degree[2], P.size[0], P.size[1], P.size[2],
        m.patches[p].spans[0], m.patches[p].spans[1], m.patches[p].spans[2], r0[0], r0[1], r1[0],
        r1[1], r2[0], r2[1]);
  }
  if (shown < m.nurbs.patches.size())
    std::printf("  ... %zu more patches\n", m.nurbs.patches.size() - shown);
  std::string degs;
  for (const auto& [k, n] : degreeCount)
    degs += fmt::format("{}{}: {}", degs.empty() ? "" : ", ", k, n);
  std::printf("cells       %zu (degrees %s; %zu Bezier control points)\n", m.cells.count(),
              degs.c_str(), bezierPoints);
  std::printf("faces       outer %zu, inner %zu (non-conforming %zu), degenerate %zu\n",
              m.faces.outer, m.faces.inner, m.faces.nonConforming, m.faces.degenerate);
  std::printf("attributes ");
  for (size_t a = 0; a < m.nurbs.attributeNames.size(); ++a)
    std::printf(" %s [%.6g, %.6g]", m.nurbs.attributeNames[a].c_str(), m.attributeRange[a].x,
                m.attributeRange[a].y);
  std::printf("\nbounds      [%.6g, %.6g, %.6g] - [%.6g, %.6g, %.6g], size %.6g\n", m.lo.x, m.lo.y,
              m.lo.z, m.hi.x, m.hi.y, m.hi.z, m.size);
  std::printf("time (ms)   load %.1f |", in.loadMs);
  for (const auto& s : m.times) std::printf(" %s %.1f", s.name.c_str(), s.ms);
  std::printf(" | preprocess total %.1f (%zu outer hulls)\n", m.preprocessMs(), m.hulls.count());
  return 0;
}

}  // namespace igacast::cli

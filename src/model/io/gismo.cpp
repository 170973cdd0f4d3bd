// G+Smo XML: <Geometry type="TensorBSpline3"> / "TensorNurbs3" with a tensor basis of
// three BSplineBasis/KnotVector elements and <coefs geoDim="3"> (cartesian, first
// index fastest); TensorNurbs3 keeps its <weights> in a TensorNurbsBasis3 around the
// B-spline basis. A <MultiPatch> lists which geometries form the model.
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "model/error.h"
#include "model/io/model_io.h"
#include "model/io/xml.h"

namespace igacast {

namespace {

std::vector<double> numbers(const std::string& text, const std::string& file, int patch,
                            const std::string& field) {
  std::vector<double> v;
  std::istringstream in(text);
  std::string tok;
  while (in >> tok) {
    try {
      size_t used = 0;
      v.push_back(std::stod(tok, &used));
      if (used != tok.size()) throw std::invalid_argument(tok);
    } catch (const std::exception&) {
      throw ModelError(file, patch, field, fmt::format("'{}' is not a number", tok));
    }
  }
  return v;
}

const xml::Element* childBasis(const xml::Element& e, const std::string& type) {
  for (const xml::Element* b : e.childrenNamed("Basis")) {
    const std::string* t = b->attribute("type");
    if (t && *t == type) return b;
  }
  return nullptr;
}

NurbsPatch readGeometry(const xml::Element& g, const std::string& file, int pi) {
  const std::string* type = g.attribute("type");
  const std::string where = fmt::format("Geometry (line {})", g.line);
  if (!type) throw ModelError(file, pi, where, "has no type attribute");
  const bool rational = *type == "TensorNurbs3";
  if (!rational && *type != "TensorBSpline3")
    throw ModelError(
        file, pi, where + " type",
        fmt::format("'{}' is not supported (TensorBSpline3, TensorNurbs3 are)", *type));
  const xml::Element* basis = nullptr;
  const xml::Element* weights = nullptr;
  if (rational) {
    const xml::Element* nb = childBasis(g, "TensorNurbsBasis3");
    if (!nb) throw ModelError(file, pi, "Basis", "TensorNurbs3 without a TensorNurbsBasis3");
    basis = childBasis(*nb, "TensorBSplineBasis3");
    weights = nb->firstChild("weights");
    if (!weights) throw ModelError(file, pi, "weights", "TensorNurbsBasis3 without <weights>");
  } else {
    basis = childBasis(g, "TensorBSplineBasis3");
  }
  if (!basis) throw ModelError(file, pi, "Basis", "no TensorBSplineBasis3");
  NurbsPatch p;
  const auto dirs = basis->childrenNamed("Basis");
  if (dirs.size() != 3)
    throw ModelError(file, pi, "Basis",
                     fmt::format("TensorBSplineBasis3 has {} bases, expected 3", dirs.size()));
  bool seen[3] = {false, false, false};
  for (size_t k = 0; k < 3; ++k) {
    const xml::Element* b = dirs[k];
    int d = static_cast<int>(k);
    if (const std::string* idx = b->attribute("index")) d = std::atoi(idx->c_str());
    if (d < 0 || d > 2 || seen[d])
      throw ModelError(file, pi, fmt::format("Basis (line {}) index", b->line),
                       "not 0, 1 or 2, or repeated");
    seen[d] = true;
    const std::string* bt = b->attribute("type");
    if (!bt || *bt != "BSplineBasis")
      throw ModelError(file, pi, fmt::format("Basis[{}] type", d), "expected BSplineBasis");
    const xml::Element* kv = b->firstChild("KnotVector");
    if (!kv) throw ModelError(file, pi, fmt::format("knots[{}]", d), "no <KnotVector>");
    const std::string* deg = kv->attribute("degree");
    if (!deg) throw ModelError(file, pi, fmt::format("degrees[{}]", d), "KnotVector has no degree");
    p.degree[d] = std::atoi(deg->c_str());
    p.knots[d] = numbers(kv->text, file, pi, fmt::format("knots[{}]", d));
    p.size[d] = static_cast<int>(p.knots[d].size()) - p.degree[d] - 1;
    if (p.size[d] < 1)
      throw ModelError(
          file, pi, fmt::format("knots[{}]", d),
          fmt::format("{} knots are too few for degree {}", p.knots[d].size(), p.degree[d]));
  }
  const xml::Element* coefs = g.firstChild("coefs");
  if (!coefs) throw ModelError(file, pi, "coefs", "missing");
  int geoDim = 3;
  if (const std::string* gd = coefs->attribute("geoDim")) geoDim = std::atoi(gd->c_str());
  if (geoDim != 3) throw ModelError(file, pi, "coefs geoDim", fmt::format("{} is not 3", geoDim));
  const std::vector<double> c = numbers(coefs->text, file, pi, "coefs");
  const size_t n = static_cast<size_t>(p.size[0]) * p.size[1] * p.size[2];
  if (c.size() != 3 * n)
    throw ModelError(
        file, pi, "coefs",
        fmt::format("has {} numbers, but {} points x 3 coordinates are {}", c.size(), n, 3 * n));
  std::vector<double> w(n, 1.0);
  if (weights) {
    w = numbers(weights->text, file, pi, "weights");
    if (w.size() != n)
      throw ModelError(file, pi, "weights",
                       fmt::format("has {} values, but the basis has {} functions", w.size(), n));
  }
  p.control.resize(n);
  for (size_t i = 0; i < n; ++i)
    p.control[i] = glm::dvec4(c[3 * i], c[3 * i + 1], c[3 * i + 2], w[i]);
  return p;
}

}  // namespace

NurbsModel readGismoModel(const std::string& content, const std::string& path) {
  std::unique_ptr<xml::Element> doc;
  try {
    doc = xml::parse(content);
  } catch (const std::runtime_error& e) {
    throw ModelError(path, -1, "xml", e.what());
  }
  const xml::Element* root = doc->firstChild("xml");
  if (!root) throw ModelError(path, -1, "xml", "no <xml> root element (not a G+Smo file)");
  NurbsModel m;
  m.source = path;
  const auto geoms = root->childrenNamed("Geometry");
  std::vector<const xml::Element*> chosen;
  if (const xml::Element* mp = root->firstChild("MultiPatch")) {
    const xml::Element* pl = mp->firstChild("patches");
    if (!pl) throw ModelError(path, -1, "MultiPatch", "has no <patches>");
    const std::string* t = pl->attribute("type");
    const std::vector<double> v = numbers(pl->text, path, -1, "MultiPatch patches");
    const auto patchId = [&](double x) {
      if (!(std::abs(x) <= 1e9) || x != std::floor(x))
        throw ModelError(path, -1, "MultiPatch patches", fmt::format("{} is not a patch id", x));
      return static_cast<int>(x);
    };
    std::vector<int> ids;
    if (t && *t == "id_range") {
      if (v.size() != 2) throw ModelError(path, -1, "MultiPatch patches", "id_range needs 2 ids");
      const int first = patchId(v[0]), last = patchId(v[1]);
      if (last - first >= static_cast<int>(geoms.size()))
        throw ModelError(path, -1, "MultiPatch patches",
                         fmt::format("id_range {} {} names more patches than the file's {}", first,
                                     last, geoms.size()));
      for (int i = first; i <= last; ++i) ids.push_back(i);
    } else {
      for (double x : v) ids.push_back(patchId(x));
    }
    for (int id : ids) {
      const xml::Element* found = nullptr;
      for (const xml::Element* g : geoms) {
        const std::string* gid = g->attribute("id");
        if (gid && std::atoi(gid->c_str()) == id) found = g;
      }
      if (!found)
        throw ModelError(path, -1, "MultiPatch patches", fmt::format("no Geometry with id {}", id));
      chosen.push_back(found);
    }
  } else {
    chosen = geoms;
  }
  if (chosen.empty()) throw ModelError(path, -1, "Geometry", "the file has no <Geometry>");
  for (size_t i = 0; i < chosen.size(); ++i)
    m.patches.push_back(readGeometry(*chosen[i], path, static_cast<int>(i)));
  if (m.name.empty()) {
    const size_t s = path.find_last_of('/');
    m.name = path.substr(s == std::string::npos ? 0 : s + 1);
  }
  return m;
}

}  // namespace igacast

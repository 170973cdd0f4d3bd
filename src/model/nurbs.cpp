#include "model/nurbs.h"

#include <cmath>

#include <fmt/format.h>

#include "model/error.h"

namespace igacast {

ModelError::ModelError(std::string file, int patch, std::string field, const std::string& message)
    : std::runtime_error(patch >= 0
                             ? fmt::format("{}: patch {}: {}: {}", file, patch, field, message)
                             : fmt::format("{}: {}: {}", file, field, message)),
      file_(std::move(file)),
      patch_(patch),
      field_(std::move(field)),
      message_(message) {}

int NurbsModel::attributeIndex(const std::string& n) const {
  for (size_t i = 0; i < attributeNames.size(); ++i)
    if (attributeNames[i] == n) return static_cast<int>(i);
  return -1;
}

std::array<double, 2> knotRange(const NurbsPatch& patch, int d) {
  const auto& U = patch.knots[d];
  return {U[patch.degree[d]], U[patch.size[d]]};
}

namespace {

void validatePatch(const NurbsModel& m, int pi) {
  const NurbsPatch& p = m.patches[pi];
  const std::string& f = m.source;
  for (int d = 0; d < 3; ++d) {
    const std::string deg = fmt::format("degrees[{}]", d);
    const std::string kn = fmt::format("knots[{}]", d);
    if (p.degree[d] < 1)
      throw ModelError(f, pi, deg, fmt::format("degree {} is below 1", p.degree[d]));
    if (p.degree[d] > kMaxSupportedDegree)
      throw ModelError(f, pi, deg,
                       fmt::format("degree {} is above the supported maximum {}", p.degree[d],
                                   kMaxSupportedDegree));
    const auto& U = p.knots[d];
    for (size_t i = 0; i < U.size(); ++i)
      if (!std::isfinite(U[i]))
        throw ModelError(f, pi, kn, fmt::format("knot {} is not a finite number", i));
    for (size_t i = 1; i < U.size(); ++i)
      if (U[i] < U[i - 1])
        throw ModelError(
            f, pi, kn, fmt::format("knots decrease at index {} ({} after {})", i, U[i], U[i - 1]));
    if (p.size[d] < p.degree[d] + 1)
      throw ModelError(f, pi, fmt::format("size[{}]", d),
                       fmt::format("{} control points is fewer than degree + 1 = {}", p.size[d],
                                   p.degree[d] + 1));
    const int expect = p.size[d] + p.degree[d] + 1;
    if (static_cast<int>(U.size()) != expect)
      throw ModelError(f, pi, kn,
                       fmt::format("has {} knots, but size {} + degree {} + 1 = {}", U.size(),
                                   p.size[d], p.degree[d], expect));
    const int q = p.degree[d];
    for (int i = 1; i <= q; ++i) {
      if (U[i] != U[0])
        throw ModelError(f, pi, kn,
                         fmt::format("not open: the first {} knots must be equal (knot {} is {}, "
                                     "knot 0 is {})",
                                     q + 1, i, U[i], U[0]));
      if (U[U.size() - 1 - i] != U.back())
        throw ModelError(f, pi, kn,
                         fmt::format("not open: the last {} knots must be equal", q + 1));
    }
    if (!(U.back() > U.front()))
      throw ModelError(f, pi, kn, "empty knot range (first knot equals last knot)");
    // A knot of multiplicity above degree + 1 makes a basis function vanish.
    int run = 1;
    for (size_t i = 1; i < U.size(); ++i) {
      run = (U[i] == U[i - 1]) ? run + 1 : 1;
      if (run > q + 1)
        throw ModelError(
            f, pi, kn,
            fmt::format("knot {} has multiplicity {} (above degree + 1 = {})", U[i], run, q + 1));
    }
  }
  const size_t n = static_cast<size_t>(p.controlCount());
  if (p.control.size() != n)
    throw ModelError(f, pi, "control_points",
                     fmt::format("has {} points, but size {}x{}x{} needs {}", p.control.size(),
                                 p.size[0], p.size[1], p.size[2], n));
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec4& c = p.control[i];
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z))
      throw ModelError(f, pi, "control_points",
                       fmt::format("point {} has a coordinate that is not finite", i));
    if (!std::isfinite(c.w) || !(c.w > 0.0))
      throw ModelError(
          f, pi, "weights",
          fmt::format("weight of point {} is {}; weights must be finite and > 0", i, c.w));
  }
  if (p.attributes.size() != m.attributeNames.size())
    throw ModelError(f, pi, "attributes",
                     fmt::format("has {} attribute arrays, but the model names {}",
                                 p.attributes.size(), m.attributeNames.size()));
  for (size_t a = 0; a < p.attributes.size(); ++a) {
    const std::string field = fmt::format("attributes.{}", m.attributeNames[a]);
    if (p.attributes[a].size() != n)
      throw ModelError(f, pi, field,
                       fmt::format("has {} values, but the patch has {} control points",
                                   p.attributes[a].size(), n));
    for (size_t i = 0; i < n; ++i)
      if (!std::isfinite(p.attributes[a][i]))
        throw ModelError(f, pi, field, fmt::format("value {} is not a finite number", i));
  }
}

}  // namespace

void validateModel(const NurbsModel& m) {
  if (m.patches.empty()) throw ModelError(m.source, -1, "patches", "the model has no patch");
  for (size_t a = 0; a < m.attributeNames.size(); ++a) {
    if (m.attributeNames[a].empty())
      throw ModelError(m.source, -1, "attribute_names", fmt::format("name {} is empty", a));
    for (size_t b = 0; b < a; ++b)
      if (m.attributeNames[a] == m.attributeNames[b])
        throw ModelError(m.source, -1, "attribute_names",
                         fmt::format("'{}' appears twice", m.attributeNames[a]));
  }
  for (size_t i = 0; i < m.patches.size(); ++i) validatePatch(m, static_cast<int>(i));
}

void addCoordinateAttributes(NurbsModel& m) {
  for (const char* name : kCoordinateAttributes) {
    if (m.attributeIndex(name) >= 0)
      throw ModelError(m.source, -1, "attribute_names",
                       fmt::format("'{}' is reserved: every model has the coordinate attributes "
                                   "x, y, z",
                                   name));
  }
  for (int c = 0; c < 3; ++c) m.attributeNames.emplace_back(kCoordinateAttributes[c]);
  for (NurbsPatch& p : m.patches) {
    for (int c = 0; c < 3; ++c) {
      std::vector<double> v(p.control.size());
      for (size_t i = 0; i < v.size(); ++i) v[i] = p.control[i][c];
      p.attributes.push_back(std::move(v));
    }
  }
}

}  // namespace igacast

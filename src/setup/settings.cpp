#include "setup/settings.h"

#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include "accel/common/intervals.h"
#include "model/error.h"
#include "render/camera.h"
#include "render/names.h"

namespace igacast::setup {

namespace {

glm::dvec3 parseVec3(const std::string& s, const std::string& what) {
  glm::dvec3 v;
  char c1 = 0, c2 = 0;
  std::istringstream in(s);
  if (!(in >> v.x >> c1 >> v.y >> c2 >> v.z) || c1 != ',' || c2 != ',' || !in.eof() ||
      !std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
    throw ModelError("command line", -1, what, fmt::format("'{}' is not x,y,z", s));
  return v;
}

// Colours of isosurfaces given on the command line, in order.
const glm::dvec3 kPalette[] = {{0.95, 0.55, 0.15}, {0.25, 0.65, 0.95}, {0.45, 0.85, 0.35},
                               {0.90, 0.30, 0.55}, {0.70, 0.50, 0.95}, {0.95, 0.85, 0.25}};

// The camera of the named view, the scene's default view, or an automatic one.
Camera baseCamera(const Scene* s, const Model& m, const ViewOptions& v, const std::string& src,
                  std::string& viewName) {
  if (!v.view.empty()) {
    if (!s) throw ModelError(src, -1, "--view", "views come from scene files; this is a model");
    const Camera* c = s->view(v.view);
    if (!c) {
      std::string names;
      for (const auto& [n, cam] : s->views) names += (names.empty() ? "" : ", ") + n;
      throw ModelError(src, -1, "--view", fmt::format("no view '{}' (views: {})", v.view, names));
    }
    viewName = v.view;
    return *c;
  }
  if (s) {
    viewName = s->defaultView;
    return *s->view(s->defaultView);
  }
  Camera c;
  const glm::dvec3 centre = 0.5 * (m.lo + m.hi);
  c.target = centre;
  c.eye = centre + glm::normalize(glm::dvec3(1.0, -1.3, 0.9)) * (1.6 * m.size);
  c.up = glm::dvec3(0, 0, 1);
  c.fovYDeg = 40;
  c.width = c.height = 512;
  viewName = "auto";
  return c;
}

}  // namespace

ResolvedRender resolveRender(const Scene* s, const Model& m, const ViewOptions& v,
                             const KernelCliOptions& k) {
  ResolvedRender r;
  const std::string src = s ? s->path : m.nurbs.source;
  // Camera: the scene's (or the automatic one), then the command line.
  r.camera = baseCamera(s, m, v, src, r.viewName);
  if (!v.eye.empty()) r.camera.eye = parseVec3(v.eye, "--eye"), r.viewName = "custom";
  if (!v.target.empty()) r.camera.target = parseVec3(v.target, "--target"), r.viewName = "custom";
  if (!v.up.empty()) r.camera.up = parseVec3(v.up, "--up");
  if (!std::isnan(v.fov)) {
    if (!(v.fov > 0.0 && v.fov < 180.0))
      throw ModelError("command line", -1, "--fov",
                       fmt::format("{} is not in (0, 180) degrees", v.fov));
    r.camera.fovYDeg = v.fov;
  }
  if (!v.size.empty()) {
    int w = 0, h = 0;
    if (!parseImageSize(v.size, w, h))
      throw ModelError("command line", -1, "--size",
                       fmt::format("'{}' is not WxH (1..16384)", v.size));
    r.camera.width = w;
    r.camera.height = h;
  }
  try {
    cameraFrame(r.camera);
  } catch (const std::invalid_argument& e) {
    throw ModelError(src, -1, "camera", e.what());
  }

  // The front end and kernel: the command line's (whose defaults are the defaults).
  RenderSettings& rs = r.settings;
  rs = k.render;
  try {
    sortMethod(rs.frontEndOptions.sort);
    makeFrontEnd(rs.frontEnd);
  } catch (const std::invalid_argument& e) {
    throw ModelError("command line", -1, "--accel/--sort", e.what());
  }

  // What is shown: attribute, isovalues and boundary, the scene's unless given.
  KernelOptions<double>& o = rs.kernel;
  r.attributeName = !v.attribute.empty() ? v.attribute : (s ? s->attribute : std::string());
  if (!r.attributeName.empty()) {
    rs.attribute = m.nurbs.attributeIndex(r.attributeName);
    if (rs.attribute < 0) {
      std::string names;
      for (const auto& n : m.nurbs.attributeNames) names += (names.empty() ? "" : ", ") + n;
      throw ModelError(
          src, -1, "--attribute",
          fmt::format("no attribute '{}' (the model has: {})", r.attributeName, names));
    }
  }
  std::vector<IsoStyle<double>> iso;
  if (!v.iso.empty()) {
    for (size_t i = 0; i < v.iso.size(); ++i) {
      if (!std::isfinite(v.iso[i]))
        throw ModelError("command line", -1, "--iso", fmt::format("{} is not finite", v.iso[i]));
      iso.push_back({v.iso[i], kPalette[i % std::size(kPalette)], 1.0});
    }
  } else if (s && v.attribute.empty()) {
    iso = s->iso;
  }
  if (!iso.empty() && rs.attribute < 0)
    throw ModelError(src, -1, "--iso", "isovalues need an attribute (--attribute NAME)");
  if (iso.size() > static_cast<size_t>(kMaxIsovalues))
    throw ModelError(src, -1, "--iso", fmt::format("at most {} isovalues", kMaxIsovalues));
  o.isoCount = static_cast<int>(iso.size());
  for (int i = 0; i < o.isoCount; ++i) o.iso[i] = iso[i];
  if (!v.boundary.empty()) {
    const int b = valueOf(kBoundaryModeNames, v.boundary);
    if (b < 0)
      throw ModelError("command line", -1, "--boundary",
                       fmt::format("'{}' is not {}", v.boundary, nameList(kBoundaryModeNames)));
    o.boundary = static_cast<BoundaryMode>(b);
  } else {
    o.boundary = s ? s->boundary : BoundaryMode::Opaque;
  }
  o.boundaryOpacity = v.boundaryOpacity;
  o.haveAttribute = rs.attribute >= 0;
  if (rs.attribute >= 0) {
    o.legendLo = m.attributeRange[rs.attribute].x;
    o.legendHi = m.attributeRange[rs.attribute].y;
  }
  return r;
}

TruthSettings truthSettings(const RenderSettings& r, double stepPx) {
  TruthSettings t;
  t.attribute = r.attribute;
  for (int i = 0; i < r.kernel.isoCount; ++i) t.iso.push_back(r.kernel.iso[i]);
  t.boundary = r.kernel.boundary;
  t.boundaryOpacity = r.kernel.boundaryOpacity;
  t.opacityCutoff = r.kernel.opacityCutoff;
  t.legendLo = r.kernel.legendLo;
  t.legendHi = r.kernel.legendHi;
  t.stepPx = stepPx;
  t.window = r.window;
  return t;
}

bool parseImageSize(const std::string& s, int& w, int& h) {
  char x = 0;
  std::istringstream ss(s);
  return (ss >> w >> x >> h) && (x == 'x' || x == 'X') && ss.eof() && w >= 1 && h >= 1 &&
         w <= 16384 && h <= 16384;
}

std::string isoValuesText(const RenderSettings& s) {
  std::string iso;
  for (int i = 0; i < s.kernel.isoCount; ++i)
    iso += (iso.empty() ? "" : ",") + fmt::format("{}", s.kernel.iso[i].value);
  return iso;
}

nlohmann::json optionsJson(const ResolvedRender& r, const KernelCliOptions& k) {
  nlohmann::json j = kernelOptionsJson(k);
  nlohmann::json iso = nlohmann::json::array();
  for (int i = 0; i < r.settings.kernel.isoCount; ++i)
    iso.push_back(r.settings.kernel.iso[i].value);
  j["boundary"] = boundaryName(r.settings.kernel.boundary);
  j["boundary_opacity"] = r.settings.kernel.boundaryOpacity;
  j["attribute"] = r.attributeName;
  j["iso"] = iso;
  return j;
}

StatsContext statsContext(const std::string& scene, const std::string& input,
                          const ResolvedRender& r, const KernelCliOptions& k, const Model& m,
                          int threads) {
  StatsContext ctx;
  ctx.scene = scene;
  ctx.input = input;
  ctx.view = r.viewName;
  ctx.threads = threads;
  ctx.preprocessMs = m.preprocessMs();
  ctx.options = optionsJson(r, k);
  return ctx;
}

std::map<std::string, std::string> exrInfo(const std::string& scene, const ResolvedRender& r,
                                           const std::string& producer) {
  const bool truth = producer == "truth";
  return {{"producer", producer},
          {"scene", scene},
          {"view", r.viewName},
          {"accel", truth ? "truth" : r.settings.frontEnd},
          {"attribute", r.attributeName},
          {"isovalues", isoValuesText(r.settings)},
          {"precision", truth ? "double" : precisionName(r.settings.precision)}};
}

struct ThreadLimit::Impl {
  tbb::global_control control;
};

ThreadLimit::ThreadLimit(int threads)
    : threads_(threads > 0 ? threads : tbb::info::default_concurrency()) {
  impl_.reset(new Impl{tbb::global_control(tbb::global_control::max_allowed_parallelism,
                                           static_cast<size_t>(threads_))});
}

ThreadLimit::~ThreadLimit() = default;

}  // namespace igacast::setup

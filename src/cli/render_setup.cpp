#include "cli/render_setup.h"

#include <sstream>

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include "accel/common/intervals.h"
#include "model/error.h"
#include "render/camera.h"

namespace igacast::cli {

namespace {

glm::dvec3 parseVec3(const std::string& s, const std::string& what) {
  glm::dvec3 v;
  char c1 = 0, c2 = 0;
  std::istringstream in(s);
  if (!(in >> v.x >> c1 >> v.y >> c2 >> v.z) || c1 != ',' || c2 != ',' || !in.eof())
    throw ModelError("command line", -1, what, fmt::format("'{}' is not x,y,z", s));
  return v;
}

const glm::dvec3 kPalette[] = {{0.95, 0.55, 0.15}, {0.25, 0.65, 0.95}, {0.45, 0.85, 0.35},
                               {0.90, 0.30, 0.55}, {0.70, 0.50, 0.95}, {0.95, 0.85, 0.25}};

}  // namespace

void addViewOptions(CLI::App* app, ViewOptions& v) {
  app->add_option("--view", v.view, "a named view of the scene file");
  app->add_option("--eye", v.eye, "camera position x,y,z");
  app->add_option("--target", v.target, "camera target x,y,z");
  app->add_option("--up", v.up, "camera up x,y,z");
  app->add_option("--fov", v.fov, "vertical field of view, degrees");
  app->add_option("--size", v.size, "image size WxH");
  app->add_option("--attribute", v.attribute, "attribute to isosurface and colour the boundary by");
  app->add_option("--iso", v.iso, "isovalue (repeatable for several isosurfaces)");
  app->add_option("--boundary", v.boundary, "opaque | transparent | off");
  app->add_option("--boundary-opacity", v.boundaryOpacity, "opacity of a transparent boundary")
      ->check(CLI::Range(0.0, 1.0));
}

void addKernelOptions(CLI::App* app, KernelCliOptions& k) {
  app->add_option("--accel", k.accel, "front end: lists (default) | grid | octree | embree");
  app->add_option("--faces", k.faces, "face intersection: rootiso (default) | heuristic");
  app->add_flag("--no-cubic-check", k.noCubic, "no resampling at cubic-interpolated extrema");
  app->add_option("--sampling", k.sampling,
                  "isosurface sampling: adaptive (default) | equidistant");
  app->add_option("--tmax-scale", k.tmaxScale, "t_max = scale * S / n (default 1)")
      ->check(CLI::PositiveNumber);
  app->add_option("--step-px", k.stepPx, "equidistant step in pixel footprints (default 1)")
      ->check(CLI::PositiveNumber);
  app->add_option("--eps-px", k.epsPx, "Newton tolerance in pixel footprints (default 1e-3)")
      ->check(CLI::PositiveNumber);
  app->add_option("--bisect-px", k.bisectPx,
                  "bisection tolerance in pixel footprints (default 1e-4)")
      ->check(CLI::PositiveNumber);
  app->add_option("--max-newton", k.maxNewton, "Newton iteration cap (default 24)")
      ->check(CLI::Range(1, 1000));
  app->add_option("--precision", k.precision, "float | double (default)");
  app->add_option("--threads", k.threads,
                  "worker threads (default: all cores; 1: the calling thread)")
      ->check(CLI::NonNegativeNumber);
  app->add_option("--tile-size", k.frontEnd.tileSize, "screen tile size in pixels (default 32)")
      ->check(CLI::Range(1, 4096));
  app->add_option("--page-size", k.frontEnd.pageSize, "lists: fragments per page (default 4)")
      ->check(CLI::Range(1, 1024));
  app->add_option("--alloc-grid", k.frontEnd.allocGrid, "lists: allocation grid size (default 64)")
      ->check(CLI::Range(1, 4096));
  app->add_option("--list-budget-mb", k.frontEnd.listBudgetMb,
                  "lists: fragment budget in MiB (default 256)")
      ->check(CLI::PositiveNumber);
  app->add_flag(
      "--no-cull", [&k](int64_t) { k.frontEnd.cull = false; },
      "no culling by isovalue: every surface is a candidate");
  app->add_option("--sort", k.frontEnd.sort,
                  "lists, embree: per-pixel sort: insertion (default) | std | bubble");
  app->add_option("--grid-res", k.frontEnd.gridRes,
                  "grid: cells along the model's longest side (default 0: about one grid cell "
                  "per surface)")
      ->check(CLI::Range(0, 4096));
  app->add_option("--octree-depth", k.frontEnd.octreeDepth, "octree: maximum depth (default 8)")
      ->check(CLI::Range(0, 24));
  app->add_option("--octree-leaf", k.frontEnd.octreeLeaf,
                  "octree: a node with at most this many boxes is a leaf (default 32)")
      ->check(CLI::Range(1, 1 << 20));
}

ResolvedView resolveView(const Input& in, const Model& m, const ViewOptions& v) {
  ResolvedView r;
  const Scene* s = in.scene ? &*in.scene : nullptr;
  const std::string src = s ? s->path : m.nurbs.source;
  // Camera: a named scene view, else the scene's default view, else an automatic one.
  if (!v.view.empty()) {
    if (!s) throw ModelError(src, -1, "--view", "views come from scene files; this is a model");
    const Camera* c = s->view(v.view);
    if (!c) {
      std::string names;
      for (const auto& [n, cam] : s->views) names += (names.empty() ? "" : ", ") + n;
      throw ModelError(src, -1, "--view", fmt::format("no view '{}' (views: {})", v.view, names));
    }
    r.camera = *c;
    r.viewName = v.view;
  } else if (s) {
    r.camera = *s->view(s->defaultView);
    r.viewName = s->defaultView;
  } else {
    const glm::dvec3 centre = 0.5 * (m.lo + m.hi);
    r.camera.target = centre;
    r.camera.eye = centre + glm::normalize(glm::dvec3(1.0, -1.3, 0.9)) * (1.6 * m.size);
    r.camera.up = glm::dvec3(0, 0, 1);
    r.camera.fovYDeg = 40;
    r.camera.width = r.camera.height = 512;
    r.viewName = "auto";
  }
  if (!v.eye.empty()) r.camera.eye = parseVec3(v.eye, "--eye"), r.viewName = "custom";
  if (!v.target.empty()) r.camera.target = parseVec3(v.target, "--target"), r.viewName = "custom";
  if (!v.up.empty()) r.camera.up = parseVec3(v.up, "--up");
  if (v.fov > 0) r.camera.fovYDeg = v.fov;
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
  r.attributeName = !v.attribute.empty() ? v.attribute : (s ? s->attribute : std::string());
  if (!r.attributeName.empty()) {
    r.attribute = m.nurbs.attributeIndex(r.attributeName);
    if (r.attribute < 0) {
      std::string names;
      for (const auto& n : m.nurbs.attributeNames) names += (names.empty() ? "" : ", ") + n;
      throw ModelError(
          src, -1, "--attribute",
          fmt::format("no attribute '{}' (the model has: {})", r.attributeName, names));
    }
  }
  if (!v.iso.empty()) {
    for (size_t i = 0; i < v.iso.size(); ++i) r.iso.push_back({v.iso[i], kPalette[i % 6], 1.0});
  } else if (s && v.attribute.empty()) {
    r.iso = s->iso;
  }
  if (!r.iso.empty() && r.attribute < 0)
    throw ModelError(src, -1, "--iso", "isovalues need an attribute (--attribute NAME)");
  if (r.iso.size() > static_cast<size_t>(kMaxIsovalues))
    throw ModelError(src, -1, "--iso", fmt::format("at most {} isovalues", kMaxIsovalues));
  const std::string b =
      !v.boundary.empty() ? v.boundary : (s ? s->boundary : std::string("opaque"));
  if (b == "opaque")
    r.boundary = BoundaryMode::Opaque;
  else if (b == "transparent")
    r.boundary = BoundaryMode::Transparent;
  else if (b == "off")
    r.boundary = BoundaryMode::Off;
  else
    throw ModelError("command line", -1, "--boundary",
                     fmt::format("'{}' is not opaque, transparent or off", b));
  r.boundaryOpacity = v.boundaryOpacity;
  return r;
}

bool parseImageSize(const std::string& s, int& w, int& h) {
  char x = 0;
  std::istringstream ss(s);
  return (ss >> w >> x >> h) && (x == 'x' || x == 'X') && ss.eof() && w >= 1 && h >= 1 &&
         w <= 16384 && h <= 16384;
}

const char* boundaryName(BoundaryMode b) {
  return b == BoundaryMode::Opaque        ? "opaque"
         : b == BoundaryMode::Transparent ? "transparent"
                                          : "off";
}

std::string isoValuesText(const ResolvedView& v) {
  std::string iso;
  for (const IsoSetting& i : v.iso) iso += (iso.empty() ? "" : ",") + fmt::format("{}", i.value);
  return iso;
}

RenderSettings makeSettings(const ResolvedView& view, const Model& m, const KernelCliOptions& k) {
  RenderSettings s;
  s.accel = k.accel;
  s.frontEnd = k.frontEnd;
  try {
    sortMethod(k.frontEnd.sort);
    makeFrontEnd(k.accel);
  } catch (const std::invalid_argument& e) {
    throw ModelError("command line", -1, "--accel/--sort", e.what());
  }
  KernelOptions<double>& o = s.kernel;
  if (k.faces == "rootiso")
    o.faces = FaceMethod::RootIso;
  else if (k.faces == "heuristic")
    o.faces = FaceMethod::Heuristic;
  else
    throw ModelError("command line", -1, "--faces",
                     fmt::format("'{}' is not rootiso or heuristic", k.faces));
  if (k.sampling == "adaptive")
    o.sampling = SamplingMethod::Adaptive;
  else if (k.sampling == "equidistant")
    o.sampling = SamplingMethod::Equidistant;
  else
    throw ModelError("command line", -1, "--sampling",
                     fmt::format("'{}' is not adaptive or equidistant", k.sampling));
  if (k.precision == "double")
    s.precision = Precision::Double;
  else if (k.precision == "float")
    s.precision = Precision::Float;
  else
    throw ModelError("command line", -1, "--precision",
                     fmt::format("'{}' is not float or double", k.precision));
  o.cubicCheck = !k.noCubic;
  o.tmaxScale = k.tmaxScale;
  o.stepPx = k.stepPx;
  o.epsPx = k.epsPx;
  o.bisectPx = k.bisectPx;
  o.maxNewton = k.maxNewton;
  o.boundary = view.boundary;
  o.boundaryOpacity = view.boundaryOpacity;
  o.isoCount = static_cast<int>(view.iso.size());
  for (int i = 0; i < o.isoCount; ++i) {
    o.iso[i].value = view.iso[i].value;
    o.iso[i].color = view.iso[i].color;
    o.iso[i].opacity = view.iso[i].opacity;
  }
  s.attribute = view.attribute;
  o.haveAttribute = view.attribute >= 0;
  if (view.attribute >= 0) {
    o.legendLo = m.attributeRange[view.attribute].x;
    o.legendHi = m.attributeRange[view.attribute].y;
  }
  return s;
}

struct ThreadLimit::Impl {
  tbb::global_control control;
};

ThreadLimit::ThreadLimit(int threads)
    : impl_(nullptr), threads_(threads > 0 ? threads : tbb::info::default_concurrency()) {
  impl_ = new Impl{tbb::global_control(tbb::global_control::max_allowed_parallelism,
                                       static_cast<size_t>(threads_))};
}

ThreadLimit::~ThreadLimit() {
  delete impl_;
}

}  // namespace igacast::cli

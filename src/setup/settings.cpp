#include "setup/settings.h"

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include "accel/common/intervals.h"
#include "accel/grid/grid_build.h"
#include "accel/lists/fragment_lists.h"
#include "model/error.h"
#include "render/camera.h"
#include "render/framebuffer.h"
#include "render/image_io.h"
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

std::string text(const glm::dvec3& v) {
  return fmt::format("{},{},{}", v.x, v.y, v.z);
}

// An impossible camera, blamed on the option that made it (the scene's own views were
// checked when the scene was read).
[[noreturn]] void failCamera(const CameraError& e, const ViewOptions& v, const Camera& c,
                             const std::string& src) {
  const char* moved = !v.eye.empty() ? "--eye" : !v.target.empty() ? "--target" : nullptr;
  const std::string& movedValue = !v.eye.empty() ? v.eye : v.target;
  if (e.field() == CameraField::Eye && moved)
    throw ModelError(
        "command line", -1, moved,
        fmt::format("'{}' is the same point as the {} {}: no view direction", movedValue,
                    moved[2] == 'e' ? "target" : "eye", text(moved[2] == 'e' ? c.target : c.eye)));
  if (e.field() == CameraField::Up && !v.up.empty())
    throw ModelError("command line", -1, "--up",
                     fmt::format("'{}' is parallel to the view direction {} (or zero)", v.up,
                                 text(glm::normalize(c.target - c.eye))));
  if (e.field() == CameraField::Up && moved)
    throw ModelError("command line", -1, moved,
                     fmt::format("'{}' makes the view direction {} parallel to up {}; give --up",
                                 movedValue, text(glm::normalize(c.target - c.eye)), text(c.up)));
  throw ModelError(src, -1, "camera", e.what());
}

std::string bytesText(double bytes) {
  return bytes >= 1024.0 * 1024.0 * 1024.0
             ? fmt::format("{:.1f} GiB", bytes / (1024.0 * 1024.0 * 1024.0))
             : fmt::format("{:.1f} MiB", bytes / (1024.0 * 1024.0));
}

// Refuses a frame whose buffers would not fit in memory, naming the option that asks for
// them: the image (--size, or the scene's size), the list budget, the grid.
void checkMemory(const ResolvedRender& r, const ViewOptions& v, const Model& m,
                 const std::string& src) {
  // 90% of what is available: the model, its cells and the threads' buffers need the rest.
  const double usable = static_cast<double>(usableMemoryBytes()), avail = 0.9 * usable;
  const double pixels = double(r.camera.width) * r.camera.height;
  const double perPixel =
      double(kFramebufferBytesPerPixel + FragmentLists::kBytesPerPixel + kPngBytesPerPixel);
  const double frame = pixels * perPixel;
  const std::string size = fmt::format("{}x{}", r.camera.width, r.camera.height);
  if (frame > avail)
    throw ModelError(
        v.size.empty() ? src : "command line", -1, v.size.empty() ? "size" : "--size",
        fmt::format("{} needs about {} ({} bytes a pixel: {} EXR channels and two "
                    "depths, list heads, PNG rows), more than 90% of the {} of memory available",
                    size, bytesText(frame), perPixel, int(kChannelCount), bytesText(usable)));
  const FrontEndOptions& fo = r.settings.frontEndOptions;
  if (r.settings.frontEnd == "lists") {
    const double budget = fo.listBudgetMb * 1024.0 * 1024.0;
    if (frame + budget > avail)
      throw ModelError("command line", -1, "--list-budget-mb",
                       fmt::format("{} needs {}, which with the {} image's {} is more than 90% of "
                                   "the {} of memory available",
                                   fo.listBudgetMb, bytesText(budget), size, bytesText(frame),
                                   bytesText(usable)));
  }
  if (r.settings.frontEnd == "grid" && fo.gridRes > 0) {
    const glm::ivec3 res = gridResolution(m.lo, m.hi, fo.gridRes);
    const double bytes = double(res.x) * res.y * res.z * double(kGridBuildBytesPerCell);
    if (frame + bytes > avail)
      throw ModelError(
          "command line", -1, "--grid-res",
          fmt::format("{} makes a {}x{}x{} grid that needs about {} ({} bytes a grid "
                      "cell) besides the image's {}, more than 90% of the {} of memory available",
                      fo.gridRes, res.x, res.y, res.z, bytesText(bytes), kGridBuildBytesPerCell,
                      bytesText(frame), bytesText(usable)));
  }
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
  } catch (const CameraError& e) {
    failCamera(e, v, r.camera, src);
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
  // The GPU twin mirrors the scalar kernel: what its frame is diffed against.
  if (rs.device == Device::Vulkan) rs.cpuKernel = CpuKernel::Scalar;
  checkMemory(r, v, m, src);
  return r;
}

uint64_t usableMemoryBytes() {
  // Linux's estimate of what new allocations can get without swapping (MemAvailable),
  // else the physical memory.
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  uint64_t limit = pages > 0 && page > 0 ? uint64_t(pages) * uint64_t(page) : UINT64_MAX;
  {
    std::ifstream in("/proc/meminfo");
    std::string key;
    uint64_t kb = 0;
    while (in >> key >> kb) {
      if (key == "MemAvailable:") limit = std::min(limit, kb * 1024);
      in.ignore(64, '\n');
    }
  }
  // A container's limit less its use (cgroup v2): "max" or a number of bytes.
  {
    std::ifstream max("/sys/fs/cgroup/memory.max"), cur("/sys/fs/cgroup/memory.current");
    uint64_t m = 0, c = 0;
    if (max >> m && cur >> c && m > c) limit = std::min(limit, m - c);
  }
  for (int res : {RLIMIT_AS, RLIMIT_DATA}) {
    rlimit rl{};
    if (getrlimit(res, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY)
      limit = std::min<uint64_t>(limit, rl.rlim_cur);
  }
  return limit;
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
          {"precision", truth ? "double" : precisionName(r.settings.precision)},
          {"device", truth ? "cpu" : deviceName(r.settings.device)},
          // The GPU twin mirrors the scalar kernel, whatever --kernel says (the CPU's).
          {"kernel", truth                                 ? "truth"
                     : r.settings.device == Device::Vulkan ? "glsl"
                                                           : cpuKernelName(r.settings.cpuKernel)}};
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

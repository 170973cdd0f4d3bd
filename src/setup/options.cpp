#include "setup/options.h"

#include <cmath>

#include <fmt/format.h>

#include "accel/accel.h"
#include "accel/common/intervals.h"
#include "render/names.h"

namespace igacast::setup {

namespace {

template <size_t N>
std::vector<std::string> names(const char* const (&n)[N]) {
  return std::vector<std::string>(std::begin(n), std::end(n));
}

std::vector<std::string> faceNames() {
  return names(kFaceMethodNames);
}
std::vector<std::string> samplingNames() {
  return names(kSamplingMethodNames);
}
std::vector<std::string> precisionNames() {
  return names(kPrecisionNames);
}
std::vector<std::string> deviceNames() {
  return names(kDeviceNames);
}
std::vector<std::string> cpuKernelNames() {
  return names(kCpuKernelNames);
}
std::vector<std::string> sortNames() {
  return names(kSortMethodNames);
}

double indexOf(const std::vector<std::string>& names, const std::string& s) {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == s) return static_cast<double>(i);
  return -1.0;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

// Field accessors of the table: a getter and a setter per field, no state.
#define IGACAST_FIELD(expr)                                              \
  [](const KernelCliOptions& k) { return static_cast<double>(k.expr); }, \
      [](KernelCliOptions& k, double v) { k.expr = static_cast<decltype(k.expr)>(v); }

// clang-format off
const std::vector<OptionRow> kOptionTable = {
  {"--accel", "accel", "front end", OptionType::Choice, 0, 0, frontEndNames,
   [](const KernelCliOptions& k) { return indexOf(frontEndNames(), k.render.frontEnd); },
   [](KernelCliOptions& k, double v) { k.render.frontEnd = frontEndNames()[size_t(v)]; }},
  {"--tile-size", "tile_size", "screen tile size in pixels", OptionType::Int, 1, 4096, nullptr,
   IGACAST_FIELD(render.frontEndOptions.tileSize)},
  {"--no-cull", "cull", "no culling by isovalue: every surface is a candidate", OptionType::Flag,
   0, 0, nullptr, IGACAST_FIELD(render.frontEndOptions.cull)},
  {"--sort", "sort", "per-pixel sort (lists, embree)", OptionType::Choice, 0, 0, sortNames,
   [](const KernelCliOptions& k) { return indexOf(sortNames(), k.render.frontEndOptions.sort); },
   [](KernelCliOptions& k, double v) { k.render.frontEndOptions.sort = sortNames()[size_t(v)]; }},
  {"--page-size", "page_size", "lists: fragments per page", OptionType::Int, 1, 1024, nullptr,
   IGACAST_FIELD(render.frontEndOptions.pageSize)},
  {"--alloc-grid", "alloc_grid", "lists: allocation grid size", OptionType::Int, 1, 4096, nullptr,
   IGACAST_FIELD(render.frontEndOptions.allocGrid)},
  {"--list-budget-mb", "list_budget_mb",
   "lists: fragment budget in MiB (tiles whose fragments do not fit are rendered again)",
   OptionType::PositiveReal, 0, kInf, nullptr, IGACAST_FIELD(render.frontEndOptions.listBudgetMb)},
  {"--grid-res", "grid_res",
   "grid: cells along the model's longest side (0: about one grid cell per surface)",
   OptionType::Int, 0, 4096, nullptr, IGACAST_FIELD(render.frontEndOptions.gridRes)},
  {"--octree-depth", "octree_depth", "octree: maximum depth", OptionType::Int, 0, 24, nullptr,
   IGACAST_FIELD(render.frontEndOptions.octreeDepth)},
  {"--octree-leaf", "octree_leaf", "octree: a node with at most this many parallelepipeds is a leaf",
   OptionType::Int, 1, 1 << 20, nullptr, IGACAST_FIELD(render.frontEndOptions.octreeLeaf)},
  {"--faces", "faces", "face intersection",
   OptionType::Choice, 0, 0, faceNames, IGACAST_FIELD(render.kernel.faces)},
  {"--no-cubic-check", "cubic_check", "no resampling at cubic-interpolated extrema",
   OptionType::Flag, 0, 0, nullptr, IGACAST_FIELD(render.kernel.cubicCheck)},
  {"--sampling", "sampling", "isosurface sampling", OptionType::Choice, 0, 0, samplingNames,
   IGACAST_FIELD(render.kernel.sampling)},
  {"--tmax-scale", "tmax_scale", "t_max = scale * S / n", OptionType::PositiveReal, 0, kInf,
   nullptr, IGACAST_FIELD(render.kernel.tmaxScale)},
  {"--step-px", "step_px", "equidistant step in pixel footprints", OptionType::PositiveReal, 0,
   kInf, nullptr, IGACAST_FIELD(render.kernel.stepPx)},
  {"--eps-px", "eps_px", "Newton tolerance in pixel footprints", OptionType::PositiveReal, 0,
   kInf, nullptr, IGACAST_FIELD(render.kernel.epsPx)},
  {"--bisect-px", "bisect_px", "isosurface crossing bracket width in pixel footprints",
   OptionType::PositiveReal, 0, kInf, nullptr, IGACAST_FIELD(render.kernel.bisectPx)},
  {"--max-newton", "max_newton", "Newton iteration cap", OptionType::Int, 1, 1000, nullptr,
   IGACAST_FIELD(render.kernel.maxNewton)},
  {"--precision", "precision", "kernel scalar", OptionType::Choice, 0, 0, precisionNames,
   IGACAST_FIELD(render.precision)},
  {"--kernel", "kernel",
   "CPU point evaluation (scalar: the reference the GLSL twin mirrors; simd: vectorised, "
   "fused multiply-adds)",
   OptionType::Choice, 0, 0, cpuKernelNames, IGACAST_FIELD(render.cpuKernel)},
  {"--device", "device", "render device (vulkan: the GPU twin, --accel lists only)",
   OptionType::Choice, 0, 0, deviceNames, IGACAST_FIELD(render.device)},
  {"--threads", nullptr, "worker threads (0: all cores; 1: the calling thread)",
   OptionType::Int, 0, 4096, nullptr, IGACAST_FIELD(threads)},
};
// clang-format on

#undef IGACAST_FIELD

std::string formatValue(const OptionRow& row, double v) {
  switch (row.type) {
    case OptionType::Int:
      return fmt::format("{}", static_cast<long long>(v));
    case OptionType::Flag:
      return v != 0 ? "on" : "off";
    case OptionType::Choice:
      return row.choices()[static_cast<size_t>(v)];
    default:
      return fmt::format("{}", v);
  }
}

// Accepts one of the row's names; the message names what the option is and the
// valid names ("unknown front end 'x' (valid: lists, grid, ...)").
CLI::Validator choiceValidator(const OptionRow& row) {
  return CLI::Validator(
      [row](std::string& s) -> std::string {
        const std::vector<std::string> c = row.choices();
        if (indexOf(c, s) >= 0) return {};
        std::string valid;
        for (const std::string& n : c) valid += (valid.empty() ? "" : ", ") + n;
        const std::string what(row.help);  // its noun: up to a parenthesis
        return fmt::format("unknown {} '{}' (valid: {})", what.substr(0, what.find(" (")), s,
                           valid);
      },
      "NAME");
}

}  // namespace

const std::vector<OptionRow>& optionTable() {
  return kOptionTable;
}

std::string optionHelp(const OptionRow& row) {
  const KernelCliOptions defaults;  // (a named object: GCC 12 warns of the temporary)
  const double def = row.get(defaults);
  if (row.type == OptionType::Flag) return row.help;
  if (row.type == OptionType::Choice) {
    std::string r = std::string(row.help) + ":";
    const std::vector<std::string> c = row.choices();
    for (size_t i = 0; i < c.size(); ++i)
      r += (i ? " | " : " ") + c[i] + (double(i) == def ? " (default)" : "");
    return r;
  }
  return fmt::format("{} (default {})", row.help, formatValue(row, def));
}

void addKernelOptions(CLI::App* app, KernelCliOptions& k) {
  app->add_option("--gpu", k.render.gpu,
                  "--device vulkan: the device whose name contains NAME (default: the first "
                  "discrete, else integrated, else CPU device; igacast devices lists them)");
  for (const OptionRow& row : kOptionTable) {
    const std::string help = optionHelp(row);
    switch (row.type) {
      case OptionType::Int:
        app->add_option_function<int>(
               row.flag, [&k, row](const int& v) { row.set(k, v); }, help)
            ->check(CLI::Range(static_cast<int>(row.lo), static_cast<int>(row.hi)));
        break;
      case OptionType::PositiveReal:
        app->add_option_function<double>(
               row.flag, [&k, row](const double& v) { row.set(k, v); }, help)
            ->check(CLI::PositiveNumber);
        break;
      case OptionType::Flag:
        app->add_flag_callback(
            row.flag, [&k, row] { row.set(k, 0.0); }, help);
        break;
      case OptionType::Choice:
        app->add_option_function<std::string>(
               row.flag, [&k, row](const std::string& v) { row.set(k, indexOf(row.choices(), v)); },
               help)
            ->check(choiceValidator(row));
        break;
    }
  }
}

void addViewOptions(CLI::App* app, ViewOptions& v) {
  app->add_option("--view", v.view, "a named view of the scene file");
  app->add_option("--eye", v.eye, "camera position x,y,z");
  app->add_option("--target", v.target, "camera target x,y,z");
  app->add_option("--up", v.up, "camera up x,y,z");
  app->add_option("--fov", v.fov, "vertical field of view, degrees, in (0, 180)");
  app->add_option("--size", v.size, "image size WxH");
  app->add_option("--attribute", v.attribute, "attribute to isosurface and colour the boundary by");
  app->add_option("--iso", v.iso, "isovalue (repeatable for several isosurfaces)");
  app->add_option("--boundary", v.boundary,
                  "the model's boundary: " + nameList(kBoundaryModeNames, " | ", " | ") +
                      " (default: the scene's, else opaque)");
  app->add_option("--boundary-opacity", v.boundaryOpacity,
                  fmt::format("opacity of a transparent boundary (default {})", v.boundaryOpacity))
      ->check(CLI::Range(0.0, 1.0));
}

nlohmann::json kernelOptionsJson(const KernelCliOptions& k) {
  nlohmann::json j = nlohmann::json::object();
  for (const OptionRow& row : kOptionTable) {
    if (!row.key) continue;
    const double v = row.get(k);
    switch (row.type) {
      case OptionType::Int:
        j[row.key] = static_cast<int>(v);
        break;
      case OptionType::Flag:
        j[row.key] = v != 0;
        break;
      case OptionType::Choice:
        j[row.key] = row.choices()[static_cast<size_t>(v)];
        break;
      default:
        j[row.key] = v;
        break;
    }
  }
  return j;
}

}  // namespace igacast::setup

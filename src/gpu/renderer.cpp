#include "gpu/renderer.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <optional>
#include <span>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "accel/common/surfaces.h"
#include "gpu/buffer.h"
#include "gpu/compute.h"
#include "gpu/error.h"
#include "gpu/kernel_options.h"
#include "gpu/lists_passes.h"
#include "render/kernel_data.h"

namespace igacast::gpu {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// cast.comp's bindings 0..24 (its header says what each holds).
constexpr uint32_t kCastBindings = 25;
constexpr uint32_t kTraceCapacity = 1u << 16;  // events of the traced pixel

struct CastPush {
  uint64_t ctrlAddress, attrAddress;
  int32_t width, height;
  int32_t row0, row1, col0, col1;
  uint32_t hasAttr;
  int32_t traceRow, traceCol;
};

// A buffer holding a copy of data[0 .. n) (one zero element if none: Vulkan has no
// empty buffers), bound or reached by its device address. A uint8 or int8 array
// uploaded as it is is what scene.glsl reads as words of 4 packed bytes (the bytes
// are little-endian, and Buffer rounds its size up to a word).
template <class T>
Buffer copyBuffer(Context& ctx, const T* data, std::size_t n, const char* label,
                  BufferAccess access = BufferAccess::Binding) {
  const T zero{};
  if (data == nullptr || n == 0) data = &zero, n = 1;
  Buffer b(ctx, n * sizeof(T), label, access);
  std::memcpy(b.data(), data, n * sizeof(T));
  return b;
}

// Where the cast pass's intervals come from: the GPU's generate and sort passes, or
// (castIntervalsVulkan) intervals given by the host.
struct GivenIntervals {
  const std::vector<uint32_t>* begin;
  const std::vector<uint32_t>* count;
  const std::vector<Interval>* intervals;
};

template <class T>
RenderOutput run(Context& ctx, Model& model, const Camera& camera, const RenderSettings& s,
                 const TraceSink* sink, int traceRow, int traceCol, const GivenIntervals* given) {
  if (s.frontEnd != "lists")
    throw std::invalid_argument(fmt::format(
        "--device vulkan renders with the paper's passes, --accel lists (got --accel {})",
        s.frontEnd));
  RenderOutput out;
  out.device = "vulkan";
  out.deviceName = ctx.device().name;
  const FrameSetup setup = makeFrameSetup(model, camera, s);
  FrontEndReport& report = out.report;

  // Build, as ListsFrontEnd::build: the surfaces to rasterize and their hulls.
  auto t0 = Clock::now();
  const std::vector<uint32_t> surfaces = renderedSurfaces(model, setup);
  const double hullMs = ensureHulls(model, surfaces);
  report.buildMs += msSince(t0);
  reportSurfaces(surfaces.size(), model, report);
  report.counters["hull_ms"] = hullMs;

  // Upload: the scene's KernelScene arrays, the options, the frame.
  t0 = Clock::now();
  KernelData<T> data;
  makeKernelData(model, s.attribute, data);
  report.counters["kernel_arrays_ms"] = data.arraysMs;
  const KernelScene<T>& ks = data.scene;
  const CellSet& cells = model.cells;
  const std::size_t nc = cells.count(), nf = kFacesPerCell * nc;
  const std::size_t ns = model.faces.surfaces.size();
  const bool hasAttr = ks.attr != nullptr;
  // The control points and attribute values by device address (a large model's exceed
  // one binding); bindings 0 and 1 get a word each.
  Buffer ctrl = copyBuffer(ctx, ks.ctrl, cells.ctrl.size(), "ctrl", BufferAccess::DeviceAddress);
  Buffer attr = copyBuffer(ctx, ks.attr, hasAttr ? cells.attr[s.attribute].size() : 0, "attr",
                           BufferAccess::DeviceAddress);
  std::vector<Buffer> scene;
  const uint32_t unused = 0;
  scene.push_back(copyBuffer(ctx, &unused, 1, "unusedCtrlBinding"));
  scene.push_back(copyBuffer(ctx, &unused, 1, "unusedAttrBinding"));
  scene.push_back(copyBuffer(ctx, ks.cellOffset, nc, "cellOffset"));
  scene.push_back(copyBuffer(ctx, ks.cellStride, 2 * nc, "cellStride"));
  scene.push_back(copyBuffer(ctx, ks.cellDegree, 3 * nc, "cellDegree"));
  scene.push_back(copyBuffer(ctx, ks.cellSize, nc, "cellSize"));
  scene.push_back(copyBuffer(ctx, ks.attrBounds, hasAttr ? 2 * nc : 0, "attrBounds"));
  scene.push_back(copyBuffer(ctx, ks.cellOrientation, nc, "cellOrientation"));
  scene.push_back(copyBuffer(ctx, ks.cellLo, 3 * nc, "cellLo"));
  scene.push_back(copyBuffer(ctx, ks.cellHi, 3 * nc, "cellHi"));
  scene.push_back(copyBuffer(ctx, ks.surfaceFace, ns, "surfaceFace"));
  scene.push_back(copyBuffer(ctx, ks.faceKind, nf, "faceKind"));
  scene.push_back(copyBuffer(ctx, ks.faceTwin, nf, "faceTwin"));
  scene.push_back(copyBuffer(ctx, ks.twinOrientation, nf, "twinOrientation"));
  const PackedKernelOptions<T> packed = packKernelOptions(convertOptions<T>(s.kernel));
  Buffer options = copyBuffer(ctx, &packed, 1, "kernelOptions");
  const CameraFrame<double>& k = setup.camera;
  const double frameValues[15] = {k.eye.x, k.eye.y, k.eye.z,   k.f.x,    k.f.y,
                                  k.f.z,   k.r.x,   k.r.y,     k.r.z,    k.u.x,
                                  k.u.y,   k.u.z,   k.tanHalf, k.aspect, setup.tNear};
  Buffer frame = copyBuffer(ctx, frameValues, 15, "frame");
  const std::size_t pixels = static_cast<std::size_t>(camera.width) * camera.height;
  Buffer outChannels(ctx, pixels * kChannelCount * sizeof(float), "outChannels");
  Buffer outDepth(ctx, pixels * 2 * sizeof(T), "outDepth");
  Buffer outCounters(ctx, pixels * 8 * sizeof(uint32_t), "outCounters");
  Buffer outLimited(ctx, pixels * sizeof(uint32_t), "outLimited");
  Buffer traceInts(ctx, sink ? 16 + 12 * std::size_t(kTraceCapacity) : 16, "traceInts");
  Buffer traceValues(ctx, sink ? 5 * sizeof(T) * kTraceCapacity : 8, "traceValues");
  if (sink) {
    uint32_t* head = traceInts.as<uint32_t>().data();
    head[0] = 0, head[1] = kTraceCapacity, head[2] = 0;
  }
  double uploadMs = msSince(t0);

  // Generate and sort (or the given intervals).
  std::optional<ListsPasses> lists;
  std::vector<Buffer> givenBuffers;
  Buffer* intervalBegin = nullptr;
  Buffer* intervalCount = nullptr;
  Buffer* intervals = nullptr;
  double passesWallMs = 0;
  if (given == nullptr) {
    lists.emplace(ctx);
    const auto p0 = Clock::now();
    const ListsPassesReport& lr = lists->run(model, setup, surfaces);
    passesWallMs = msSince(p0);
    uploadMs += lr.uploadMs;
    report.generateMs = lr.generateMs;
    report.sortMs = lr.sortMs;
    // The CPU lists front end's counter names, where they mean the same.
    report.counters["fragments"] = double(lr.fragments);
    report.counters["intervals"] = double(lr.intervals);
    report.counters["max_fragments_per_pixel"] = double(lr.maxFragmentsPerPixel);
    report.counters["hull_triangles"] = double(lr.triangles);
    report.counters["list_rerenders"] = double(lr.reRenders);
    report.memory["list_budget"] = double(lr.listBudget);
    report.memory["list_extent"] = double(lr.listExtent);
    if (lr.fragments > 0 && lr.reRenders == 0)
      report.counters["list_memory_overhead"] =
          double(lr.listExtent) / (double(lr.fragments) * 16.0) - 1.0;
    for (const auto& [label, bytes] : lr.bufferBytes) report.memory["gpu_" + label] = double(bytes);
    intervalBegin = &lists->intervalBegin();
    intervalCount = &lists->intervalCount();
    intervals = &lists->intervals();
  } else {
    const auto u0 = Clock::now();
    std::vector<GpuInterval> records;
    records.reserve(given->intervals->size());
    for (const Interval& iv : *given->intervals)
      records.push_back(
          {iv.surface, iv.tIn, iv.tOut, {iv.stIn[0], iv.stIn[1]}, {iv.stOut[0], iv.stOut[1]}, 0u});
    givenBuffers.push_back(
        copyBuffer(ctx, given->begin->data(), given->begin->size(), "intervalBegin"));
    givenBuffers.push_back(
        copyBuffer(ctx, given->count->data(), given->count->size(), "intervalCount"));
    givenBuffers.push_back(copyBuffer(ctx, records.data(), records.size(), "intervals"));
    intervalBegin = &givenBuffers[0];
    intervalCount = &givenBuffers[1];
    intervals = &givenBuffers[2];
    uploadMs += msSince(u0);
  }

  // Cast.
  static_assert(kChannelCount == 15, "cast.comp writes 15 channels per pixel");
  // A GPU gets the degree variants of the contractions (evaluate.glsl, unrolled loops of
  // constant trip count); a CPU device (lavapipe) the generic loop, whose bits are the
  // same: there the variants made the cast 3.4x slower and its compile 3.5x longer
  // (bridge closeup 256x256, docs/gpu.md). A trace is the reference walk of one pixel.
  const bool variants = ctx.device().type != VK_PHYSICAL_DEVICE_TYPE_CPU;
  const char* shader = sink ? (sizeof(T) == 4 ? "cast_trace_float" : "cast_trace_double")
                       : variants ? (sizeof(T) == 4 ? "cast_variants_float" : "cast_variants_double")
                                  : (sizeof(T) == 4 ? "cast_float" : "cast_double");
  ComputePipeline& cast = ctx.pipeline(shader, kCastBindings, sizeof(CastPush));
  std::vector<Buffer*> bind;
  for (Buffer& b : scene) bind.push_back(&b);
  bind.push_back(&options);
  bind.push_back(&traceInts);
  bind.push_back(&traceValues);
  bind.push_back(&frame);
  bind.push_back(intervalBegin);
  bind.push_back(intervalCount);
  bind.push_back(intervals);
  bind.push_back(&outChannels);
  bind.push_back(&outDepth);
  bind.push_back(&outCounters);
  bind.push_back(&outLimited);
  cast.bind(std::span<Buffer* const>(bind.data(), bind.size()));
  const PixelWindow& w = setup.window;
  const CastPush push{ctrl.address(), attr.address(), camera.width, camera.height,     w.row0,
                      w.row1,         w.col0,         w.col1,       hasAttr ? 1u : 0u, traceRow,
                      traceCol};
  // The cast's time is the host's around its submit, not Vulkan timestamps: lavapipe
  // (Mesa 22.3) writes both timestamps around this dispatch before it runs, barriers
  // or not (measured: 0.08 ms for a dispatch the submit waits seconds for). The
  // generate and sort timestamps do add up: with the upload they make the passes'
  // host time (passes_wall) to within 3% (bridge closeup, 128x128).
  const auto c0 = Clock::now();
  ctx.submitAndWait([&](VkCommandBuffer cmd) {
    cast.dispatchWith(cmd, push, groupsFor(uint64_t(w.col1 - w.col0), 8),
                      groupsFor(uint64_t(w.row1 - w.row0), 8));
    computeToHostBarrier(cmd);
  });
  report.castMs = msSince(c0);
  const std::span<const uint32_t> count = intervalCount->as<uint32_t>();
  const std::span<const uint32_t> limited = outLimited.as<uint32_t>();
  const auto isLimited = [&](int r, int c) {
    const std::size_t p = static_cast<std::size_t>(r) * camera.width + c;
    return count[p] != 0 && limited[p] != 0;
  };
  // lavapipe's loop limiter (loop_limit.glsl): the pixels of the bundles that ran into
  // it are cast again, each alone in its workgroup (and so in its SIMD bundle); those
  // that hit it even alone are counted (the CLI warns), their values not the kernel's.
  // (A traced frame casts its one pixel alone already.)
  std::vector<std::pair<int, int>> again;
  for (int r = w.row0; r < w.row1; ++r)
    for (int c = w.col0; c < w.col1; ++c)
      if (isLimited(r, c)) again.emplace_back(r, c);
  if (!again.empty() && sink != nullptr) {
    report.counters["loop_limited_pixels"] = double(again.size());
  } else if (!again.empty()) {
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
      for (const auto& [r, c] : again) {
        CastPush one = push;
        one.row0 = r, one.row1 = r + 1, one.col0 = c, one.col1 = c + 1;
        cast.dispatchWith(cmd, one, 1, 1);
      }
      computeToHostBarrier(cmd);
    });
    report.counters["loop_limit_recasts"] = double(again.size());
    std::size_t stillLimited = 0;  // only the pixels cast again can be
    for (const auto& [r, c] : again) stillLimited += isLimited(r, c);
    report.counters["loop_limited_pixels"] = double(stillLimited);
  }
  const double castWallMs = msSince(c0);

  // Readback: the pixels that had intervals (the others stay misses, as on the CPU).
  t0 = Clock::now();
  out.fb.resize(camera.width, camera.height);
  const std::span<const float> ch = outChannels.as<float>();
  const std::span<const T> depth = outDepth.as<T>();
  const std::span<const uint32_t> cnt = outCounters.as<uint32_t>();
  for (int r = w.row0; r < w.row1; ++r)
    for (int c = w.col0; c < w.col1; ++c) {
      const std::size_t p = static_cast<std::size_t>(r) * camera.width + c;
      if (count[p] == 0) continue;
      for (int q = 0; q < kChannelCount; ++q)
        out.fb.at(static_cast<Channel>(q), r, c) = ch[kChannelCount * p + q];
      out.fb.depth[p] = static_cast<double>(depth[2 * p]);
      out.fb.depthIso[p] = static_cast<double>(depth[2 * p + 1]);
      const uint32_t* n = &cnt[8 * p];
      RayCounters rc;
      rc.intervals = n[0], rc.pointEvaluations = n[1], rc.newtonIterations = n[2];
      rc.samples = n[3], rc.faceRoots = n[4], rc.bisectionSteps = n[5], rc.isoHits = n[6];
      rc.anomalies = n[7];
      out.counters.add(rc);
    }
  if (sink) {
    const std::span<const uint32_t> head = traceInts.as<uint32_t>();
    const std::span<const int32_t> ints = traceInts.as<int32_t>();
    const std::span<const T> vals = traceValues.as<T>();
    const uint32_t n = std::min(head[0], kTraceCapacity);
    for (uint32_t e = 0; e < n; ++e) {
      const int32_t* ie = &ints[3 + 3 * std::size_t(e)];
      const T* v = &vals[5 * std::size_t(e)];
      (*sink)({static_cast<TraceEvent>(ie[0]), double(v[0]), double(v[1]), ie[1], ie[2],
               glm::dvec3(double(v[2]), double(v[3]), double(v[4]))});
    }
    if (head[2] > 0) report.counters["trace_events_dropped"] = head[2];
  }
  const double readbackMs = msSince(t0);

  out.hostTimingsMs["upload"] = uploadMs;
  out.hostTimingsMs["readback"] = readbackMs;
  out.hostTimingsMs["cast_wall"] = castWallMs;
  if (given == nullptr) out.hostTimingsMs["passes_wall"] = passesWallMs;
  out.totalMs = passesWallMs + castWallMs;
  for (const Buffer& b : scene) report.memory["gpu_" + b.label()] = double(b.size());
  report.memory["gpu_ctrl"] = double(ctrl.size());
  report.memory["gpu_attr"] = double(attr.size());
  for (const Buffer* b : {&options, &frame, &outChannels, &outDepth, &outCounters, &outLimited})
    report.memory["gpu_" + b->label()] = double(b->size());
  if (sink) {
    report.memory["gpu_traceInts"] = double(traceInts.size());
    report.memory["gpu_traceValues"] = double(traceValues.size());
  }
  out.rays = static_cast<std::size_t>(w.row1 - w.row0) * static_cast<std::size_t>(w.col1 - w.col0);
  return out;
}

}  // namespace

RenderOutput renderFrameVulkan(Context& context, Model& model, const Camera& camera,
                               const RenderSettings& settings) {
  if (settings.precision == Precision::Float)
    return run<float>(context, model, camera, settings, nullptr, -1, -1, nullptr);
  return run<double>(context, model, camera, settings, nullptr, -1, -1, nullptr);
}

RenderOutput traceFrameVulkan(Context& context, Model& model, const Camera& camera,
                              const RenderSettings& settings, int row, int col,
                              const TraceSink& sink) {
  RenderSettings s = settings;
  s.window = PixelWindow::pixel(row, col);
  s.progress = nullptr;
  if (s.precision == Precision::Float)
    return run<float>(context, model, camera, s, &sink, row, col, nullptr);
  return run<double>(context, model, camera, s, &sink, row, col, nullptr);
}

RenderOutput castIntervalsVulkan(Context& context, Model& model, const Camera& camera,
                                 const RenderSettings& settings,
                                 const std::vector<uint32_t>& intervalBegin,
                                 const std::vector<uint32_t>& intervalCount,
                                 const std::vector<Interval>& intervals) {
  const GivenIntervals given{&intervalBegin, &intervalCount, &intervals};
  if (settings.precision == Precision::Float)
    return run<float>(context, model, camera, settings, nullptr, -1, -1, &given);
  return run<double>(context, model, camera, settings, nullptr, -1, -1, &given);
}

}  // namespace igacast::gpu

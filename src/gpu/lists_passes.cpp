#include "gpu/lists_passes.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "accel/common/tiles.h"
#include "accel/lists/raster.h"
#include "gpu/compute.h"
#include "gpu/context.h"
#include "gpu/error.h"

namespace igacast::gpu {

namespace {

// generate.glsl's tables and push constants.
constexpr uint32_t kTriangleInts = 12, kTriangleDoubles = 24;

struct GeneratePush {
  uint64_t pool, next, order;
  uint32_t width, height, pageSize, gridX, gridY, pagesPerCounter;
};
static_assert(sizeof(GeneratePush) == 48);

struct SortPush {
  uint64_t pool, next, scratch, order;
  uint32_t pixels, pageSize, tNearBits, pad;
};

struct PrefixPush {
  uint32_t n, phase, totalIndex;
};

// status[]: what the passes report back.
enum StatusWord : uint32_t {
  kOverflow = 0,
  kMaxPerPixel = 1,
  kTotalFragments = 2,
  kTotalIntervals = 3
};

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Every earlier command's memory writes visible to every later command and the host.
void fullBarrier(VkCommandBuffer cmd) {
  VkMemoryBarrier2 m{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  m.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  m.srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT;
  m.dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT | VK_PIPELINE_STAGE_2_HOST_BIT;
  m.dstAccessMask =
      VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT | VK_ACCESS_2_HOST_READ_BIT;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.memoryBarrierCount = 1;
  dep.pMemoryBarriers = &m;
  vkCmdPipelineBarrier2(cmd, &dep);
}

// The generate pass's graphics pipeline: generate_vert + generate_frag, `bindings`
// storage buffers of set 0 seen by both stages, push constants for both, dynamic
// rendering with no attachments at all (docs/gpu.md: lavapipe drops fragments with
// side effects under a colour attachment), viewport and scissor dynamic.
class GeneratePipeline {
 public:
  GeneratePipeline(Context& ctx, uint32_t bindings)
      : device_(ctx.handle()),
        set_(ctx.handle(), "generate", bindings, kStages, sizeof(GeneratePush)) {
    VkShaderModule modules[2] = {createShaderModule(device_, "generate_vert"), VK_NULL_HANDLE};
    try {
      modules[1] = createShaderModule(device_, "generate_frag");
    } catch (...) {
      vkDestroyShaderModule(device_, modules[0], nullptr);
      throw;
    }
    VkPipelineShaderStageCreateInfo stages[2] = {
        {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
        {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    stages[0].module = modules[0];
    stages[0].pName = "main";
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = modules[1];
    stages[1].pName = "main";
    VkPipelineVertexInputStateCreateInfo vi{
        VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    VkPipelineInputAssemblyStateCreateInfo ia{
        VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    vp.viewportCount = 1;
    vp.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo rs{
        VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    rs.polygonMode = VK_POLYGON_MODE_FILL;
    rs.cullMode = VK_CULL_MODE_NONE;
    rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    rs.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo ms{
        VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo ds{
        VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    VkPipelineColorBlendStateCreateInfo cb{
        VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    const VkDynamicState dyn[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dy{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dy.dynamicStateCount = 2;
    dy.pDynamicStates = dyn;
    VkPipelineRenderingCreateInfo ri{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    ri.colorAttachmentCount = 0;
    VkGraphicsPipelineCreateInfo gi{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    gi.pNext = &ri;
    gi.stageCount = 2;
    gi.pStages = stages;
    gi.pVertexInputState = &vi;
    gi.pInputAssemblyState = &ia;
    gi.pViewportState = &vp;
    gi.pRasterizationState = &rs;
    gi.pMultisampleState = &ms;
    gi.pDepthStencilState = &ds;
    gi.pColorBlendState = &cb;
    gi.pDynamicState = &dy;
    gi.layout = set_.layout();
    const VkResult r =
        vkCreateGraphicsPipelines(device_, VK_NULL_HANDLE, 1, &gi, nullptr, &pipeline_);
    for (VkShaderModule m : modules) vkDestroyShaderModule(device_, m, nullptr);
    if (r != VK_SUCCESS)
      throw GpuError(fmt::format("generate: vkCreateGraphicsPipelines failed: {}", resultName(r)));
    ctx.setName(VK_OBJECT_TYPE_PIPELINE, reinterpret_cast<uint64_t>(pipeline_), "generate");
  }
  ~GeneratePipeline() {
    if (pipeline_ != VK_NULL_HANDLE) vkDestroyPipeline(device_, pipeline_, nullptr);
  }
  GeneratePipeline(const GeneratePipeline&) = delete;
  GeneratePipeline& operator=(const GeneratePipeline&) = delete;

  void bind(const std::vector<Buffer*>& buffers) { set_.bind(buffers); }

  // Inside a dynamic-rendering instance of width x height with no attachments.
  void draw(VkCommandBuffer cmd, const GeneratePush& push, uint32_t vertices) const {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    set_.record(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, &push, sizeof push);
    const VkViewport viewport{0, 0, float(push.width), float(push.height), 0, 1};
    const VkRect2D scissor{{0, 0}, {push.width, push.height}};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdDraw(cmd, vertices, 1, 0, 0);
  }

 private:
  static constexpr VkShaderStageFlags kStages =
      VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  VkDevice device_;
  StorageBufferSet set_;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
};

}  // namespace

struct ListsPasses::Impl {
  explicit Impl(Context& ctx)
      : generate(ctx, 6),
        sortCount(ctx, "sort_count", 7, sizeof(SortPush)),
        sortFragments(ctx, "sort_fragments", 7, sizeof(SortPush)),
        sortIntervals(ctx, "sort_intervals", 7, sizeof(SortPush)),
        prefixFragments(ctx, "prefix", 4, sizeof(PrefixPush)),
        prefixIntervals(ctx, "prefix", 4, sizeof(PrefixPush)) {}

  GeneratePipeline generate;
  ComputePipeline sortCount, sortFragments, sortIntervals, prefixFragments, prefixIntervals;
  // The buffers of the last run, remade when a size changes.
  std::unique_ptr<Buffer> triInts, triDoubles, camera, heads, counters, status, pool, next, order,
      count, fragBegin, blocks, scratch;
};

ListsPasses::ListsPasses(Context& context)
    : ctx_(context), impl_(std::make_unique<Impl>(context)) {}

ListsPasses::~ListsPasses() = default;

namespace {

// `b` holding at least `bytes` (remade, zeroed, when it does not or does not exist).
void ensure(Context& ctx, std::unique_ptr<Buffer>& b, std::size_t bytes, const char* label,
            BufferAccess access = BufferAccess::Binding, bool exact = false) {
  bytes = std::max<std::size_t>(bytes, 16);
  if (b && (exact ? b->size() == bytes : b->size() >= bytes)) return;
  b.reset();  // the old memory goes back first
  b = std::make_unique<Buffer>(ctx, bytes, label, access);
}

}  // namespace

const ListsPassesReport& ListsPasses::run(const Model& model, const FrameSetup& setup,
                                          const std::vector<uint32_t>& surfaces) {
  Impl& I = *impl_;
  report_ = {};
  const CameraFrame<double>& cam = setup.camera;
  const FrontEndOptions& opt = setup.options;
  const PixelWindow& win = setup.window;
  width_ = cam.width, height_ = cam.height;
  const std::size_t pixels = static_cast<std::size_t>(width_) * height_;

  // Host: the hulls projected and near-clipped as ListsFrontEnd::render does, binned as
  // there (a hull scans the tiles its pixel range touches), the triangles set up as
  // rasterizeHull does (raster.h forEachRasterTriangle).
  auto t0 = std::chrono::steady_clock::now();
  HullProjection proj;
  proj.project(model, cam, surfaces, setup.tNear);
  const ScreenTiles grid(win, opt.tileSize);
  std::vector<uint32_t> ints;
  std::vector<double> doubles;
  for (const ScreenHull& sh : proj.hulls()) {
    if (!(sh.x1 >= sh.x0)) continue;
    const int c0 = std::max(win.col0, static_cast<int>(std::ceil(sh.x0 - 0.5)));
    const int c1 = std::min(win.col1 - 1, static_cast<int>(std::floor(sh.x1 - 0.5)));
    const int r0 = std::max(win.row0, static_cast<int>(std::ceil(sh.y0 - 0.5)));
    const int r1 = std::min(win.row1 - 1, static_cast<int>(std::floor(sh.y1 - 0.5)));
    if (c0 > c1 || r0 > r1) continue;
    const PixelWindow first = grid.tile(grid.index(grid.tileRow(r0), grid.tileCol(c0)));
    const PixelWindow last = grid.tile(grid.index(grid.tileRow(r1), grid.tileCol(c1)));
    uint32_t flagsBase = sh.surface;
    forEachRasterTriangle(model, proj, sh, first.row0, last.row1, first.col0, last.col1,
                          [&](const RasterTriangle& t) {
                            if (t.c0 > t.c1 || t.r0 > t.r1) return;
                            uint32_t flags = flagsBase;
                            if (sh.flat)
                              flags |= Fragment::kFlat;
                            else if (t.back)
                              flags |= Fragment::kBack;
                            uint32_t bits = 0;
                            for (int k = 0; k < 3; ++k)
                              if (t.topLeft[k]) bits |= 1u << k;
                            if (t.back) bits |= 8u;
                            if (t.sign > 0) bits |= 16u;
                            const uint32_t row[kTriangleInts] = {static_cast<uint32_t>(t.c0),
                                                                 static_cast<uint32_t>(t.c1),
                                                                 static_cast<uint32_t>(t.r0),
                                                                 static_cast<uint32_t>(t.r1),
                                                                 t.id[0],
                                                                 t.id[1],
                                                                 t.id[2],
                                                                 bits,
                                                                 flags,
                                                                 0,
                                                                 0,
                                                                 0};
                            ints.insert(ints.end(), row, row + kTriangleInts);
                            for (int k = 0; k < 3; ++k) {
                              const ScreenVertex& v = t.v[k];
                              const double d[8] = {v.world.x, v.world.y, v.world.z, v.uv.x,
                                                   v.uv.y,    v.x,       v.y,       v.z};
                              doubles.insert(doubles.end(), d, d + 8);
                            }
                          });
  }
  const uint64_t triangles = ints.size() / kTriangleInts;
  report_.triangles = triangles;
  if (triangles * 6 > 0xffffffffull)
    throw GpuError("generate: too many hull triangles for one draw");
  ensure(ctx_, I.triInts, ints.size() * 4, "lists triangle ints");
  ensure(ctx_, I.triDoubles, doubles.size() * 8, "lists triangle doubles");
  if (!ints.empty()) std::memcpy(I.triInts->data(), ints.data(), ints.size() * 4);
  if (!doubles.empty()) std::memcpy(I.triDoubles->data(), doubles.data(), doubles.size() * 8);
  const double camData[16] = {cam.eye.x,   cam.eye.y,  cam.eye.z,         cam.f.x,
                              cam.f.y,     cam.f.z,    cam.r.x,           cam.r.y,
                              cam.r.z,     cam.u.x,    cam.u.y,           cam.u.z,
                              cam.tanHalf, cam.aspect, double(cam.width), double(cam.height)};
  ensure(ctx_, I.camera, sizeof camData, "lists camera");
  std::memcpy(I.camera->data(), camData, sizeof camData);
  ensure(ctx_, I.heads, pixels * 8, "lists heads", BufferAccess::Binding, true);
  const uint32_t gx = static_cast<uint32_t>(opt.allocGrid), gy = gx;
  if (opt.pageSize < 1 || opt.allocGrid < 1)
    throw GpuError("lists: page size and allocation grid must be positive");
  const uint64_t G = uint64_t(gx) * gy;
  ensure(ctx_, I.counters, G * 4, "lists grid counters", BufferAccess::Binding, true);
  ensure(ctx_, I.status, 16, "lists status");
  ensure(ctx_, I.count, pixels * 4, "lists count", BufferAccess::Binding, true);
  ensure(ctx_, I.fragBegin, pixels * 4, "lists fragment begin", BufferAccess::Binding, true);
  if (!intervalCount_ || intervalCount_->size() != pixels * 4) {
    intervalCount_.reset();
    intervalCount_ = std::make_unique<Buffer>(ctx_, std::max<std::size_t>(pixels * 4, 16),
                                              "lists interval count");
    intervalBegin_.reset();
    intervalBegin_ = std::make_unique<Buffer>(ctx_, std::max<std::size_t>(pixels * 4, 16),
                                              "lists interval begin");
  }
  ensure(ctx_, I.blocks, (pixels + 255) / 256 * 4, "lists prefix blocks");
  if (!intervals_) intervals_ = std::make_unique<Buffer>(ctx_, 32, "lists intervals");
  report_.uploadMs += msSince(t0);

  // Pass 1: generate, again with twice the budget while a counter runs out of pages.
  const uint32_t P = static_cast<uint32_t>(opt.pageSize);
  double budget = opt.listBudgetMb * 1024.0 * 1024.0;
  uint64_t pagesPerCounter = 0;
  for (;;) {
    t0 = std::chrono::steady_clock::now();
    const uint64_t pages =
        static_cast<uint64_t>(budget) / (sizeof(Fragment) * P + sizeof(uint32_t));
    // At least one page per counter (the CPU refuses less).
    pagesPerCounter = std::max<uint64_t>(1, pages / G);
    if (pagesPerCounter * G > 0xffffffffull)
      throw GpuError("lists: more pages than 32-bit page numbers hold");
    const std::size_t poolBytes = pagesPerCounter * G * P * sizeof(Fragment);
    ensure(ctx_, I.pool, poolBytes, "lists fragment pool", BufferAccess::DeviceAddress, true);
    ensure(ctx_, I.next, pagesPerCounter * G * 4, "lists next page", BufferAccess::DeviceAddress,
           true);
    ensure(ctx_, I.order, pagesPerCounter * G * P * 4, "lists fragment triangle",
           BufferAccess::DeviceAddress, true);
    report_.listBudget = poolBytes;
    I.generate.bind({I.triInts.get(), I.triDoubles.get(), I.camera.get(), I.heads.get(),
                     I.counters.get(), I.status.get()});
    GeneratePush push{I.pool->address(),
                      I.next->address(),
                      I.order->address(),
                      static_cast<uint32_t>(width_),
                      static_cast<uint32_t>(height_),
                      P,
                      gx,
                      gy,
                      static_cast<uint32_t>(pagesPerCounter)};
    report_.uploadMs += msSince(t0);
    TimestampQueries times(ctx_, 2);
    ctx_.submitAndWait([&](VkCommandBuffer cmd) {
      times.reset(cmd);
      fullBarrier(cmd);
      vkCmdFillBuffer(cmd, I.heads->handle(), 0, VK_WHOLE_SIZE, 0);
      vkCmdFillBuffer(cmd, I.counters->handle(), 0, VK_WHOLE_SIZE, 0);
      vkCmdFillBuffer(cmd, I.status->handle(), 0, VK_WHOLE_SIZE, 0);
      fullBarrier(cmd);
      times.write(cmd, 0);
      if (triangles > 0 && width_ > 0 && height_ > 0) {
        VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
        ri.renderArea = {{0, 0}, {static_cast<uint32_t>(width_), static_cast<uint32_t>(height_)}};
        ri.layerCount = 1;
        vkCmdBeginRendering(cmd, &ri);
        I.generate.draw(cmd, push, static_cast<uint32_t>(triangles * 6));
        vkCmdEndRendering(cmd);
      }
      times.write(cmd, 1);
      fullBarrier(cmd);
    });
    report_.generateMs += times.millis(times.ticks(), 0, 1);
    if (I.status->as<uint32_t>()[kOverflow] == 0) break;
    ++report_.reRenders;
    budget *= 2;
  }
  // FragmentLists::memoryExtent.
  {
    const auto c = I.counters->as<uint32_t>();
    uint64_t top = 0;
    for (uint64_t k = 0; k < G; ++k) {
      const uint64_t n = std::min<uint64_t>(c[k], pagesPerCounter);
      if (n > 0) top = std::max(top, (n - 1) * G + k + 1);
    }
    report_.listExtent = top * P * sizeof(Fragment);
  }

  // Pass 2: sort.
  SortPush sp{I.pool->address(),
              I.next->address(),
              0,
              I.order->address(),
              static_cast<uint32_t>(pixels),
              P,
              std::bit_cast<uint32_t>(static_cast<float>(setup.tNear)),
              0};
  auto bindSort = [&] {
    for (ComputePipeline* p : {&I.sortCount, &I.sortFragments, &I.sortIntervals})
      p->bind({I.heads.get(), I.count.get(), I.fragBegin.get(), intervalCount_.get(),
               intervalBegin_.get(), intervals_.get(), I.status.get()});
  };
  auto prefix = [&](VkCommandBuffer cmd, ComputePipeline& p, uint32_t totalIndex) {
    const uint32_t n = static_cast<uint32_t>(pixels);
    for (uint32_t phase = 0; phase < 3; ++phase) {
      p.dispatchWith(cmd, PrefixPush{n, phase, totalIndex}, phase == 1 ? 1 : groupsFor(n, 256));
      fullBarrier(cmd);
    }
  };
  const uint32_t groups = groupsFor(pixels, 64);
  bindSort();
  I.prefixFragments.bind({I.count.get(), I.fragBegin.get(), I.blocks.get(), I.status.get()});
  I.prefixIntervals.bind(
      {intervalCount_.get(), intervalBegin_.get(), I.blocks.get(), I.status.get()});
  {
    TimestampQueries times(ctx_, 2);
    ctx_.submitAndWait([&](VkCommandBuffer cmd) {
      times.reset(cmd);
      fullBarrier(cmd);
      times.write(cmd, 0);
      if (pixels > 0) {
        I.sortCount.dispatchWith(cmd, sp, groups);
        fullBarrier(cmd);
        prefix(cmd, I.prefixFragments, kTotalFragments);
      }
      times.write(cmd, 1);
      fullBarrier(cmd);
    });
    report_.sortMs += times.millis(times.ticks(), 0, 1);
  }
  report_.fragments = I.status->as<uint32_t>()[kTotalFragments];
  report_.maxFragmentsPerPixel = I.status->as<uint32_t>()[kMaxPerPixel];
  t0 = std::chrono::steady_clock::now();
  // Per fragment: the fragment and (triangle, CPU walk position, 0, 0).
  ensure(ctx_, I.scratch, report_.fragments * 2 * sizeof(Fragment), "lists sort scratch",
         BufferAccess::DeviceAddress);
  sp.scratch = I.scratch->address();
  report_.uploadMs += msSince(t0);
  {
    TimestampQueries times(ctx_, 2);
    ctx_.submitAndWait([&](VkCommandBuffer cmd) {
      times.reset(cmd);
      fullBarrier(cmd);
      times.write(cmd, 0);
      if (pixels > 0) {
        I.sortFragments.dispatchWith(cmd, sp, groups);
        fullBarrier(cmd);
        prefix(cmd, I.prefixIntervals, kTotalIntervals);
      }
      times.write(cmd, 1);
      fullBarrier(cmd);
    });
    report_.sortMs += times.millis(times.ticks(), 0, 1);
  }
  report_.intervals = I.status->as<uint32_t>()[kTotalIntervals];
  t0 = std::chrono::steady_clock::now();
  const std::size_t ivBytes = std::max<std::size_t>(report_.intervals * sizeof(GpuInterval), 32);
  if (intervals_->size() != ivBytes) {
    intervals_.reset();
    intervals_ = std::make_unique<Buffer>(ctx_, ivBytes, "lists intervals");
  }
  bindSort();
  report_.uploadMs += msSince(t0);
  {
    TimestampQueries times(ctx_, 2);
    ctx_.submitAndWait([&](VkCommandBuffer cmd) {
      times.reset(cmd);
      fullBarrier(cmd);
      times.write(cmd, 0);
      if (pixels > 0) I.sortIntervals.dispatchWith(cmd, sp, groups);
      times.write(cmd, 1);
      fullBarrier(cmd);
    });
    report_.sortMs += times.millis(times.ticks(), 0, 1);
  }

  for (const Buffer* b :
       {I.triInts.get(), I.triDoubles.get(), I.camera.get(), I.heads.get(), I.counters.get(),
        I.status.get(), I.pool.get(), I.next.get(), I.order.get(), I.count.get(), I.fragBegin.get(),
        I.blocks.get(), I.scratch.get(), intervalCount_.get(), intervalBegin_.get(),
        intervals_.get()})
    report_.bufferBytes[b->label()] = b->size();
  return report_;
}

std::vector<std::vector<Interval>> ListsPasses::readIntervals() const {
  const std::size_t pixels = static_cast<std::size_t>(width_) * height_;
  std::vector<std::vector<Interval>> out(pixels);
  if (!intervals_ || !intervalBegin_) return out;
  const auto begin = intervalBegin_->as<uint32_t>();
  const auto count = intervalCount_->as<uint32_t>();
  const auto iv = intervals_->as<GpuInterval>();
  for (std::size_t p = 0; p < pixels; ++p) {
    for (uint32_t i = begin[p]; i < begin[p] + count[p]; ++i) {
      const GpuInterval& g = iv[i];
      out[p].push_back(
          {g.surface, g.tIn, g.tOut, {g.stIn[0], g.stIn[1]}, {g.stOut[0], g.stOut[1]}});
    }
  }
  return out;
}

}  // namespace igacast::gpu

// The GPU twin of the lists front end's first two passes (accel/lists/lists.cpp; paper
// sections 6.1-6.2 and 7; docs/gpu.md "The generate and sort passes"):
//   1 generate: a graphics pipeline with no attachments rasterizes, per hull triangle
//     of HullProjection (near-clipped as on the CPU), the quad of the pixel centres its
//     screen bounding box covers; the fragment shader re-does raster.cpp's edge test and
//     fragment in double and appends to lock-free paged per-pixel lists (an allocation
//     grid of page counters; an overflow is detected and rendered again with twice the
//     budget, never lost);
//   2 sort: compute; per pixel the fragments sorted by a total order, paired into
//     intervals as fragmentsToIntervals does, sorted by intervalBefore.
// Afterwards, for every pixel p = row * width + col of the image, intervalCount[p]
// intervals start at intervalBegin[p] in `intervals`, each bit for bit the CPU's.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "accel/accel.h"
#include "gpu/buffer.h"
#include "kernel/scene.h"
#include "model/model.h"

namespace igacast::gpu {

class Context;

// kernel/scene.h Interval plus a pad: 32 bytes, std430 (lists.glsl GpuInterval).
struct GpuInterval {
  uint32_t surface;
  float tIn, tOut;
  float stIn[2], stOut[2];
  uint32_t pad;
};
static_assert(sizeof(GpuInterval) == 32);

struct ListsPassesReport {
  double generateMs = 0;  // timestamps around every render of pass 1 (re-renders included)
  double sortMs = 0;      // timestamps around the sort pass's dispatches
  double uploadMs = 0;    // host: projection, triangle set-up and writing the tables
  uint64_t triangles = 0;  // hull triangles drawn (as quads)
  uint64_t fragments = 0, intervals = 0, maxFragmentsPerPixel = 0;
  int reRenders = 0;          // renders of pass 1 again after an overflow
  uint64_t listBudget = 0;    // bytes of the fragment pool of the last render
  uint64_t listExtent = 0;    // as FragmentLists::memoryExtent
  std::map<std::string, uint64_t> bufferBytes;  // every buffer, by label
};

class ListsPasses {
 public:
  explicit ListsPasses(Context& context);
  ~ListsPasses();
  ListsPasses(const ListsPasses&) = delete;
  ListsPasses& operator=(const ListsPasses&) = delete;

  // Both passes for one frame over the whole image (setup.camera's width x height):
  // the hulls of `surfaces` (accel/common/surfaces.h renderedSurfaces; computed with
  // ensureHulls, as ListsFrontEnd::build does), setup.options' pageSize, allocGrid and
  // listBudgetMb, setup.tNear. The buffers below stay until the next run.
  const ListsPassesReport& run(const Model& model, const FrameSetup& setup,
                               const std::vector<uint32_t>& surfaces);

  Buffer& intervalBegin() { return *intervalBegin_; }  // uint per pixel
  Buffer& intervalCount() { return *intervalCount_; }  // uint per pixel
  Buffer& intervals() { return *intervals_; }          // GpuInterval
  const ListsPassesReport& report() const { return report_; }
  int width() const { return width_; }
  int height() const { return height_; }

  // Host readback (tests): the intervals of every pixel p = row * width + col.
  std::vector<std::vector<Interval>> readIntervals() const;

 private:
  struct Impl;
  Context& ctx_;
  std::unique_ptr<Impl> impl_;
  std::unique_ptr<Buffer> intervalBegin_, intervalCount_, intervals_;
  ListsPassesReport report_;
  int width_ = 0, height_ = 0;
};

}  // namespace igacast::gpu

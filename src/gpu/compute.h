// A compute pipeline from an embedded SPIR-V module, its descriptor set (N storage
// buffers at bindings 0..N-1 of set 0) and push constants (gpu/descriptors.h); barriers between
// passes; timestamp queries that give each pass its time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/descriptors.h"

namespace igacast::gpu {

class Buffer;
class Context;

// Workgroups of `local` invocations that cover n items.
inline uint32_t groupsFor(uint64_t n, uint32_t local) {
  return static_cast<uint32_t>((n + local - 1) / local);
}

class ComputePipeline {
 public:
  // `shader`: an embeddedShader() name; entry point "main". The shader's set 0 must
  // declare exactly bindings 0..storageBuffers-1 as storage buffers and at most
  // `pushConstantBytes` of push constants (validation checks the match).
  ComputePipeline(Context& context, std::string shader, uint32_t storageBuffers,
                  uint32_t pushConstantBytes = 0);
  ~ComputePipeline();
  ComputePipeline(const ComputePipeline&) = delete;
  ComputePipeline& operator=(const ComputePipeline&) = delete;

  // Points binding i at buffers[i] (whole buffer). Only between submits: the
  // descriptor set is shared by every dispatch recorded from this pipeline.
  void bind(std::span<Buffer* const> buffers) { set_.bind(buffers); }
  void bind(std::initializer_list<Buffer*> buffers) {
    bind(std::span<Buffer* const>(buffers.begin(), buffers.size()));
  }

  // Binds pipeline and set, pushes `push` (a struct matching the shader's
  // push_constant block), and dispatches. Two names, not overloads: with integer
  // push constants an overload set would silently pick the wrong one.
  template <class Push>
  void dispatchWith(VkCommandBuffer cmd, const Push& push, uint32_t groupsX, uint32_t groupsY = 1,
                    uint32_t groupsZ = 1) const {
    record(cmd, &push, sizeof(Push), groupsX, groupsY, groupsZ);
  }
  void dispatch(VkCommandBuffer cmd, uint32_t groupsX, uint32_t groupsY = 1,
                uint32_t groupsZ = 1) const {
    record(cmd, nullptr, 0, groupsX, groupsY, groupsZ);
  }
  void record(VkCommandBuffer cmd, const void* push, std::size_t pushBytes, uint32_t groupsX,
              uint32_t groupsY, uint32_t groupsZ) const;

  const std::string& shader() const { return set_.owner(); }

 private:
  VkDevice device_;
  StorageBufferSet set_;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
};

// Shader writes of one dispatch visible to the next dispatch's reads and writes.
void computeToComputeBarrier(VkCommandBuffer cmd);
// Shader writes visible to the host once the submit's fence has signalled.
void computeToHostBarrier(VkCommandBuffer cmd);

// `count` timestamps, written around the passes of one command buffer.
class TimestampQueries {
 public:
  TimestampQueries(Context& context, uint32_t count);
  ~TimestampQueries();
  TimestampQueries(const TimestampQueries&) = delete;
  TimestampQueries& operator=(const TimestampQueries&) = delete;

  // Once per command buffer, before any write (outside a render pass).
  void reset(VkCommandBuffer cmd) const;
  // Timestamp `index` once every earlier command has finished its work.
  void write(VkCommandBuffer cmd, uint32_t index) const;
  // After the submit has completed: every timestamp in ticks (VK_QUERY_RESULT_WAIT).
  std::vector<uint64_t> ticks() const;
  // Milliseconds from timestamp `from` to `to` (timestampPeriod ns per tick, valid bits masked).
  double millis(const std::vector<uint64_t>& ticks, uint32_t from, uint32_t to) const;

 private:
  VkDevice device_;
  VkQueryPool pool_ = VK_NULL_HANDLE;
  uint32_t count_;
  double periodNs_;
  uint64_t mask_;
};

}  // namespace igacast::gpu

// The Embree scene of the embree front end: one triangle geometry holding the convex
// hulls (the same triangles the lists front end rasterizes) of the surfaces that
// survive culling, in a BVH built by Embree 3 (robust, watertight traversal), with
// per triangle its surface, its flatness and its vertices' face parameters.
#pragma once

#include <atomic>
#include <cstdint>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include "model/model.h"

namespace igacast {

struct EmbreeTriangle {
  uint32_t surface;
  bool flat;
  uint32_t v[3];     // indices into Model::hulls.position / uv
  glm::vec3 normal;  // outward (unnormalized): a crossing is a back one if n . d > 0
};

class EmbreeScene {
 public:
  EmbreeScene() = default;
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;
  ~EmbreeScene();

  // Builds the BVH over the hulls of `surfaces` (which must have hulls); `filter` is
  // the intersection filter that collects the crossings (embree_trace.h).
  void build(const Model& m, const std::vector<uint32_t>& surfaces, RTCFilterFunctionN filter);

  RTCScene scene() const { return scene_; }
  const std::vector<EmbreeTriangle>& triangles() const { return tris_; }
  size_t bytes() const { return bytes_.load() > 0 ? static_cast<size_t>(bytes_.load()) : 0; }

 private:
  static bool monitor(void* self, ssize_t bytes, bool post);
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  std::vector<EmbreeTriangle> tris_;
  std::atomic<long long> bytes_{0};  // Embree's allocations, from its memory monitor
};

}  // namespace igacast

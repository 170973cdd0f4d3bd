#include "accel/embree/embree_scene.h"

#include <stdexcept>

#include <fmt/format.h>

namespace igacast {

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
}

bool EmbreeScene::monitor(void* self, ssize_t bytes, bool) {
  static_cast<EmbreeScene*>(self)->bytes_ += bytes;
  return true;
}

void EmbreeScene::build(const Model& m, const std::vector<uint32_t>& surfaces,
                        RTCFilterFunctionN filter) {
  device_ = rtcNewDevice(nullptr);
  if (!device_)
    throw std::runtime_error(
        fmt::format("embree: no device (error {})", static_cast<int>(rtcGetDeviceError(nullptr))));
  rtcSetDeviceMemoryMonitorFunction(device_, &EmbreeScene::monitor, this);
  tris_.clear();
  for (uint32_t s : surfaces) {
    const int32_t h = m.hulls.of[s];
    if (h < 0) continue;
    const uint32_t v0 = m.hulls.vertexBegin[h];
    for (uint32_t k = m.hulls.triangleBegin[h]; k < m.hulls.triangleBegin[h + 1]; ++k) {
      const auto& t = m.hulls.triangles[k];
      EmbreeTriangle e{s, m.hulls.flat[h] != 0, {v0 + t[0], v0 + t[1], v0 + t[2]}, {}};
      const glm::dvec3 &a = m.hulls.position[e.v[0]], &b = m.hulls.position[e.v[1]],
                       &c = m.hulls.position[e.v[2]];
      e.normal = glm::vec3(glm::cross(b - a, c - a));
      tris_.push_back(e);
    }
  }
  scene_ = rtcNewScene(device_);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  // Vertices are the hull vertices, in float (Embree's precision); depths are
  // recomputed in double from the barycentrics of each crossing.
  const size_t nv = m.hulls.position.size();
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0,
                                                         RTC_FORMAT_FLOAT3, 3 * sizeof(float), nv));
  for (size_t v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k) vb[3 * v + k] = static_cast<float>(m.hulls.position[v][k]);
  auto* ib = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), tris_.size()));
  for (size_t t = 0; t < tris_.size(); ++t)
    for (int k = 0; k < 3; ++k) ib[3 * t + k] = tris_[t].v[k];
  rtcSetGeometryIntersectFilterFunction(g, filter);
  rtcCommitGeometry(g);
  rtcAttachGeometry(scene_, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(scene_);
  if (rtcGetDeviceError(device_) != RTC_ERROR_NONE)
    throw std::runtime_error("embree: building the BVH failed");
}

}  // namespace igacast

// The peer's triangle file and its Embree caster (peer_mesh.h).
#include "peer_mesh.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include <embree3/rtcore.h>
#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "model/error.h"
#include "render/camera.h"

namespace igacast::bench {

namespace {

constexpr char kMagic[8] = {'I', 'G', 'T', 'R', 'I', '0', '0', '1'};

template <class T>
void readArray(std::ifstream& f, std::vector<T>& v, size_t n, const std::string& path) {
  v.resize(n);
  f.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
  if (!f) throw ModelError(path, -1, "", fmt::format("is shorter than its {} entries", n));
}

// A scene over the triangles `ids` of the mesh, vertices relative to `origin`.
RTCScene buildScene(RTCDevice device, const PeerMesh& m, const std::vector<uint32_t>& ids,
                    const glm::dvec3& origin) {
  RTCScene scene = rtcNewScene(device);
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.vertices.size()));
  tbb::parallel_for(size_t(0), m.vertices.size(), [&](size_t v) {
    const glm::dvec3 p = m.vertices[v] - origin;
    for (int k = 0; k < 3; ++k) vb[3 * v + k] = static_cast<float>(p[k]);
  });
  auto* ib = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), ids.size()));
  for (size_t t = 0; t < ids.size(); ++t)
    for (int k = 0; k < 3; ++k) ib[3 * t + k] = m.triangles[ids[t]][k];
  rtcCommitGeometry(g);
  rtcAttachGeometry(scene, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(scene);
  if (rtcGetDeviceError(device) != RTC_ERROR_NONE)
    throw std::runtime_error("embree: building the peer's BVH failed");
  return scene;
}

struct Hit {
  double t = std::numeric_limits<double>::infinity();
  uint32_t triangle = 0;
  float tf = 0.0f;  // Embree's float depth, where the next hit is looked for after
};

// The first hit of the ray (eye + t d) in `scene` past Embree's depth tnear, its depth
// in double: the plane of the triangle Embree found, intersected in double (Embree's
// float t where the ray is parallel to it).
Hit firstHit(RTCScene scene, const std::vector<uint32_t>* ids, const PeerMesh& m,
             const glm::dvec3& eye, const glm::dvec3& origin, const glm::dvec3& d,
             float tnear = 0.0f) {
  Hit h;
  if (!scene) return h;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  std::memset(&rh, 0, sizeof rh);
  const glm::dvec3 o = eye - origin;
  rh.ray.org_x = float(o.x), rh.ray.org_y = float(o.y), rh.ray.org_z = float(o.z);
  rh.ray.dir_x = float(d.x), rh.ray.dir_y = float(d.y), rh.ray.dir_z = float(d.z);
  rh.ray.tnear = tnear;
  rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.mask = 0xFFFFFFFFu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return h;
  h.triangle = ids ? (*ids)[rh.hit.primID] : rh.hit.primID;
  h.tf = rh.ray.tfar;
  const auto& tri = m.triangles[h.triangle];
  const glm::dvec3 a = m.vertices[tri[0]], b = m.vertices[tri[1]], c = m.vertices[tri[2]];
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double dn = glm::dot(n, d);
  const double t = dn != 0.0 ? glm::dot(n, a - eye) / dn : double(rh.ray.tfar);
  h.t = std::isfinite(t) && t > 0.0 ? t : double(rh.ray.tfar);
  return h;
}

// The first isosurface hit behind `first` (a boundary hit) that the render reaches: the
// boundary layers in front of it composite as kernel/shade.h composites them, and
// once the opacity reaches the cutoff the render stops (kernel/walk.h: composite).
// Each layer is looked for past the last one's float depth, one part in 1e6 further,
// so that two triangles meeting at an edge the ray passes count once.
Hit isoBehind(RTCScene all, const PeerMesh& m, const glm::dvec3& eye, const glm::dvec3& origin,
              const glm::dvec3& d, const Hit& first, const KernelOptions<double>& opt) {
  double alpha = 0;
  for (Hit h = first; std::isfinite(h.t);
       h = firstHit(all, nullptr, m, eye, origin, d, h.tf * (1.0f + 1e-6f))) {
    if (m.kind[h.triangle] == 2) return h;
    alpha += (1 - alpha) * opt.boundaryOpacity;
    if (alpha >= opt.opacityCutoff) break;
  }
  return Hit{};
}

}  // namespace

size_t PeerMesh::count(uint8_t k) const {
  size_t n = 0;
  for (uint8_t x : kind) n += x == k;
  return n;
}

PeerMesh readPeerMesh(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw ModelError(path, -1, "", "cannot be read");
  char magic[8];
  uint64_t nv = 0, nt = 0;
  f.read(magic, 8);
  f.read(reinterpret_cast<char*>(&nv), 8);
  f.read(reinterpret_cast<char*>(&nt), 8);
  if (!f || std::memcmp(magic, kMagic, 8) != 0)
    throw ModelError(path, -1, "", "is not a peer triangle file (IGTRI001)");
  if (nv > (uint64_t(1) << 32) || nt > (uint64_t(1) << 34))
    throw ModelError(path, -1, "", fmt::format("has {} vertices and {} triangles", nv, nt));
  PeerMesh m;
  std::vector<double> xyz;
  readArray(f, xyz, 3 * nv, path);
  m.vertices.resize(nv);
  for (size_t v = 0; v < nv; ++v) m.vertices[v] = {xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]};
  readArray(f, m.triangles, nt, path);
  readArray(f, m.kind, nt, path);
  for (size_t t = 0; t < nt; ++t) {
    for (uint32_t v : m.triangles[t])
      if (v >= nv)
        throw ModelError(path, -1, fmt::format("triangle {}", t),
                         fmt::format("names vertex {} of {}", v, nv));
    if (m.kind[t] != 1 && m.kind[t] != 2)
      throw ModelError(path, -1, fmt::format("triangle {}", t),
                       fmt::format("has kind {} (1 boundary or 2 isosurface)", int(m.kind[t])));
  }
  return m;
}

void writePeerMesh(const std::string& path, const PeerMesh& m) {
  std::ofstream f(path, std::ios::binary);
  const uint64_t nv = m.vertices.size(), nt = m.triangles.size();
  f.write(kMagic, 8);
  f.write(reinterpret_cast<const char*>(&nv), 8);
  f.write(reinterpret_cast<const char*>(&nt), 8);
  for (const glm::dvec3& p : m.vertices) f.write(reinterpret_cast<const char*>(&p[0]), 24);
  f.write(reinterpret_cast<const char*>(m.triangles.data()), std::streamsize(nt * 12));
  f.write(reinterpret_cast<const char*>(m.kind.data()), std::streamsize(nt));
  if (!f) throw ModelError(path, -1, "", "cannot be written");
}

PeerCaster::PeerCaster(const PeerMesh& mesh, const glm::dvec3& origin)
    : mesh_(mesh), origin_(origin) {
  if (mesh.kind.size() != mesh.triangles.size())
    throw std::invalid_argument("peer mesh: one kind per triangle");
  RTCDevice device = rtcNewDevice(nullptr);
  if (!device)
    throw std::runtime_error(
        fmt::format("embree: no device (error {})", static_cast<int>(rtcGetDeviceError(nullptr))));
  device_ = device;
  std::vector<uint32_t> every(mesh.triangles.size());
  for (size_t t = 0; t < every.size(); ++t) {
    every[t] = uint32_t(t);
    if (mesh.kind[t] == 2) isoIds_.push_back(uint32_t(t));
  }
  if (!every.empty()) all_ = buildScene(device, mesh, every, origin);
  if (!isoIds_.empty()) iso_ = buildScene(device, mesh, isoIds_, origin);
}

PeerCaster::~PeerCaster() {
  for (void* s : {all_, iso_})
    if (s) rtcReleaseScene(static_cast<RTCScene>(s));
  if (device_) rtcReleaseDevice(static_cast<RTCDevice>(device_));
}

Framebuffer PeerCaster::cast(const Camera& camera, const KernelOptions<double>& opt) const {
  const BoundaryMode boundary = opt.boundary;
  const CameraFrame<double> k = cameraFrame(camera);
  Framebuffer fb;
  fb.resize(camera.width, camera.height);
  const auto all = static_cast<RTCScene>(boundary == BoundaryMode::Off ? iso_ : all_);
  tbb::parallel_for(0, camera.height, [&](int row) {
    for (int col = 0; col < camera.width; ++col) {
      const glm::dvec3 d = rayDirection(k, row, col);
      const Hit first = firstHit(all, boundary == BoundaryMode::Off ? &isoIds_ : nullptr, mesh_,
                                 k.eye, origin_, d);
      if (!std::isfinite(first.t)) continue;
      const size_t p = static_cast<size_t>(row) * fb.width + col;
      const uint8_t kind = mesh_.kind[first.triangle];
      const auto& tri = mesh_.triangles[first.triangle];
      glm::dvec3 n = glm::cross(mesh_.vertices[tri[1]] - mesh_.vertices[tri[0]],
                                mesh_.vertices[tri[2]] - mesh_.vertices[tri[0]]);
      const double len = glm::length(n);
      if (len > 0) n /= len;
      if (glm::dot(n, d) > 0) n = -n;  // towards the viewer, as the render's headlight
      fb.plane[kZ][p] = float(first.t);
      fb.depth[p] = first.t;
      fb.plane[kKind][p] = float(kind);
      fb.plane[kNX][p] = float(n.x), fb.plane[kNY][p] = float(n.y), fb.plane[kNZ][p] = float(n.z);
      fb.plane[kA][p] = 1.0f;
      Hit firstIso;
      if (kind == 2)
        firstIso = first;
      else if (boundary == BoundaryMode::Transparent)
        firstIso = isoBehind(static_cast<RTCScene>(all_), mesh_, k.eye, origin_, d, first, opt);
      if (std::isfinite(firstIso.t)) {
        fb.plane[kZiso][p] = float(firstIso.t);
        fb.depthIso[p] = firstIso.t;
      }
    }
  });
  return fb;
}

}  // namespace igacast::bench

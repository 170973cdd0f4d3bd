// The peer's triangles and their caster (`igacast bench-peer`, peer.h). VTK's filters
// (scripts/bench_peer.py) give triangles, each marked boundary or isosurface; they are
// cast here at exactly igacast's pixel centres (kernel/camera.h: rayDirection) with
// Embree over the triangles, so that the peer's image has the channels of ours and is
// compared with the truth by the same code (truth_cache.h).
//
// The triangle file (.tri, little-endian): the 8 bytes "IGTRI001", uint64 vertex count
// V, uint64 triangle count T, V x 3 float64 coordinates, T x 3 uint32 vertex indices,
// T uint8 kinds (1 boundary, 2 isosurface: the EXR's `kind`).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "kernel/camera.h"
#include "kernel/options.h"
#include "render/framebuffer.h"

namespace igacast::bench {

struct PeerMesh {
  std::vector<glm::dvec3> vertices;
  std::vector<std::array<uint32_t, 3>> triangles;
  std::vector<uint8_t> kind;  // per triangle: 1 boundary, 2 isosurface
  size_t count(uint8_t k) const;
};

// ModelError naming the file for a short, malformed or inconsistent file.
PeerMesh readPeerMesh(const std::string& path);
void writePeerMesh(const std::string& path, const PeerMesh& mesh);

// Embree's BVH over a mesh's triangles (float vertices relative to `origin`, the
// camera's eye, so that float keeps the precision near the viewer), and one over its
// isosurface triangles alone. Depths are recomputed in double from the double vertices
// of the triangle Embree hit.
class PeerCaster {
 public:
  PeerCaster(const PeerMesh& mesh, const glm::dvec3& origin);
  PeerCaster(const PeerCaster&) = delete;
  PeerCaster& operator=(const PeerCaster&) = delete;
  ~PeerCaster();

  // One ray per pixel centre, on every thread. Per pixel, as the render composites
  // (kernel/shade.h): Z, kind, N and the double depth of the first hit; Ziso and its
  // double depth of the first isosurface hit, behind a transparent boundary too (while
  // the boundary layers in front of it stay below opt.opacityCutoff, where the render
  // stops), but not behind an opaque one; with the boundary off, boundary triangles
  // are ignored. Of opt only the boundary and the opacities are read. `cell` stays -1:
  // the triangles have no cells.
  Framebuffer cast(const Camera& camera, const KernelOptions<double>& opt) const;

 private:
  const PeerMesh& mesh_;
  glm::dvec3 origin_;
  void* device_ = nullptr;
  void* all_ = nullptr;           // RTCScene of every triangle (null if none)
  void* iso_ = nullptr;           // RTCScene of the isosurface triangles (null if none)
  std::vector<uint32_t> isoIds_;  // their indices in mesh_
};

}  // namespace igacast::bench

// What every front end shares around its own structure: the surfaces a frame needs,
// the near plane of the hull front ends, pass timings, and the stats counters of
// culling and of occupancy (grid cells, octree leaves).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "accel/accel.h"
#include "accel/common/occupancy.h"
#include "model/model.h"
#include "kernel/camera.h"

namespace igacast {

inline double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The surfaces a render of the setup needs (6.1.1: outer surfaces, and those of cells
// whose attribute bounds hold an isovalue, found through the attribute bins); every
// surface with culling off.
std::vector<uint32_t> renderedSurfaces(const Model& model, const FrameSetup& setup);

// surfaces_rendered and surfaces_culled.
void reportSurfaces(size_t rendered, const Model& model, FrontEndReport& report);

// Camera depth of the near plane of the hull front ends (lists rasterizes at it,
// embree starts its rays there).
inline double hullNearPlane(const Model& m, const CameraFrame<double>& cam) {
  return nearPlaneDepth(cam, m.size, 0.5 * (m.lo + m.hi));
}

// <per>_max, <per>_mean, and <with>_0_faces, <with>_1_to_1_faces, ... per bucket,
// e.g. per = "grid_faces_per_cell", with = "grid_cells_with".
void reportOccupancy(const Occupancy& o, const std::string& per, const std::string& with,
                     FrontEndReport& report);

}  // namespace igacast

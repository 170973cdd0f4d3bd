// The surfaces a frame renders (paper 6.1.1): the outer surfaces, and those of cells
// whose attribute bounds hold an isovalue (found through the attribute bins); every
// surface with culling off. One set, as a list (hull front ends) or a mask (box
// front ends), and its counters.
#pragma once

#include <cstdint>
#include <vector>

#include "accel/accel.h"
#include "model/model.h"

namespace igacast {

std::vector<uint32_t> renderedSurfaces(const Model& model, const FrameSetup& setup);

// Per surface: 1 if it is one of renderedSurfaces.
std::vector<uint8_t> renderedSurfaceMask(const Model& model, const FrameSetup& setup);

// surfaces_rendered and surfaces_culled.
void reportSurfaces(size_t rendered, const Model& model, FrontEndReport& report);

}  // namespace igacast

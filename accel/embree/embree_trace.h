// Ray tracing the hulls with Embree: every crossing of a ray with a hull triangle is
// collected by an intersection filter that records it and rejects it (so that the
// traversal goes on to the next one), as the lists front end's fragments: depth (in
// double, from the crossing's barycentrics), surface, front/back/flat, face parameters.
#pragma once

#include <vector>

#include <embree3/rtcore.h>

#include "accel/common/fragment.h"
#include "accel/embree/embree_scene.h"

namespace igacast {

// The filter to register with EmbreeScene::build.
void embreeCollectFilter(const RTCFilterFunctionNArguments* args);

// Appends the hull crossings of the ray o + t d, t >= tNear (d of unit length).
void traceHullCrossings(const EmbreeScene& scene, const Model& m, const glm::dvec3& o,
                        const glm::dvec3& d, double tNear, std::vector<Fragment>& out);

}  // namespace igacast

// What generate.vert and generate.frag share: the per-triangle tables written by
// src/gpu/lists_passes.cpp, the push constants and the list buffers.
#ifndef IGACAST_GENERATE_GLSL
#define IGACAST_GENERATE_GLSL

#include "lists.glsl"

// Per triangle, kTriangleInts uints: c0, c1, r0, r1 (the inclusive pixel range), the
// three canonical vertex ids, bits (1 << k: top-left flag of edge k; 8: back; 16: the
// winding sign is +1), the fragment's surfaceAndFlags, 3 unused.
const uint kTriangleInts = 12u;
// Per triangle, kTriangleDoubles doubles: per vertex world x, y, z, uv s, t, screen x, y, z.
const uint kTriangleDoubles = 24u;

layout(set = 0, binding = 0, std430) readonly buffer TriangleInts { uint triInt[]; };
layout(set = 0, binding = 1, std430) readonly buffer TriangleDoubles { double triDouble[]; };
// The camera frame: eye, f, r, u (3 each), tanHalf, aspect, width, height (as doubles).
layout(set = 0, binding = 2, std430) readonly buffer Camera { double cameraData[]; };
layout(set = 0, binding = 3, std430) buffer Heads { uint64_t head[]; };
layout(set = 0, binding = 4, std430) buffer Counters { uint counter[]; };
// [0]: overflow (1 if a counter ran past its pages).
layout(set = 0, binding = 5, std430) buffer Status { uint status[]; };

layout(push_constant) uniform Push {
  uint64_t pool;  // FragmentPool
  uint64_t next;  // UintArray
  uint64_t order;  // UintArray: per pool slot, the triangle that wrote it
  uint width, height;
  uint pageSize, gridX, gridY, pagesPerCounter;
}
pc;

#endif  // IGACAST_GENERATE_GLSL

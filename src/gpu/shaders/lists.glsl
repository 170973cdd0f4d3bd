// The fragment lists of the lists front end's GPU twin (src/gpu/lists_passes.h; paper
// section 7; the CPU's accel/lists/fragment_lists.h), as generate.frag writes them and
// sort.comp reads them.
//
// - A fragment is accel/common/fragment.h's Fragment, 16 bytes, kept as its bits:
//   uvec4(t, surfaceAndFlags, s, u) (x, z, w are float bits).
// - The pool: pages of `pageSize` fragments, reached by device address (it may be
//   larger than one binding). Page k of allocation-grid counter c is page k G + c
//   (G = gridX gridY); pixel (col, row) asks counter (col mod gridX) + gridX (row mod gridY).
// - next[page]: the pixel's previous page + 1 (0: none), by device address too.
// - head[pixel]: uint64, high word the newest page + 1 (0: empty list), low word the
//   fragments in that page. Appends are lock-free (listAppend): no invocation ever waits
//   for another.
#ifndef IGACAST_LISTS_GLSL
#define IGACAST_LISTS_GLSL

#extension GL_EXT_buffer_reference : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require

const uint kFragmentBack = 1u << 31;
const uint kFragmentFlat = 1u << 30;

layout(buffer_reference, std430, buffer_reference_align = 16) buffer FragmentPool { uvec4 fragment[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) buffer UintArray { uint value[]; };

// The interval handed to pass 3, 32 bytes (std430): kernel/scene.h Interval plus a pad.
struct GpuInterval {
  uint surface;
  float tIn;
  float tOut;
  float stIn[2];
  float stOut[2];
  uint pad;
};

uint fragmentSurface(uvec4 f) { return f.y & ~(kFragmentBack | kFragmentFlat); }

// Page + 1 and count from a head word, and back.
uint headPage(uint64_t h) { return uint(h >> 32); }
uint headCount(uint64_t h) { return uint(h & 0xffffffffUL); }
uint64_t makeHead(uint page1, uint count) { return (uint64_t(page1) << 32) | uint64_t(count); }

#endif  // IGACAST_LISTS_GLSL
